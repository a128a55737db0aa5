// The plunge command line:
//   plunge run SCENE.xml [--output DIR] [--threads N] [--restart CHECKPOINT.h5] [--set "A/B/Name=VALUE"]...
//   plunge check FILE.xml [--set ...]    validate and print the resolved list with its docs
//   plunge --help                        usage and the complete input reference
#include "core/Communicator.hpp"
#include "io/ParameterTools.hpp"
#include "io/Run.hpp"
#include "io/Scene.hpp"
#include "physics/Simulation.hpp"

#include <Tpetra_Core.hpp>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage = R"(usage:
  plunge run SCENE.xml [--output DIR] [--threads N] [--restart CHECKPOINT.h5]
             [--set "Sublist/Parameter=VALUE"]...
  plunge check FILE.xml [--set "Sublist/Parameter=VALUE"]...
  plunge --help

run    simulates the scene; writes diagnostics.csv, particles_NNNNNN.h5 snapshots and
       particles.xmf (ParaView) to DIR (default: the scene's Output/Directory).
       Ctrl-C (SIGINT) or SIGTERM stops it after the current step, writing a checkpoint
       (DIR/checkpoint.h5; exit status 130 or 143); Output/Checkpoint Every Steps writes
       them periodically.
check  validates a scene, or a reusable sublist such as parameter-lists/*.xml, and prints
       it fully resolved: defaults filled in, each parameter with its doc string.
--set  overrides one parameter, validated exactly like the file (repeatable), e.g.
       --set "Geometry/Particle Spacing=0.01" --set "Linear Solver/Include=gmres-riluk.xml"
--restart CHECKPOINT.h5
       continues a run of the same scene from its checkpoint to the scene's end time,
       appending to diagnostics.csv and the snapshot series in DIR. Maximum Steps counts
       from step 0: raise it (--set) to go beyond the first run's.
)";

struct Args {
  std::string command, file, output, restart;
  int threads = 0;
  std::vector<std::string> overrides;
};

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> rest(argv + 1, argv + argc);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const std::string& s = rest[i];
    auto value = [&](const char* flag) {
      if (i + 1 >= rest.size()) throw plunge::InputError(std::string(flag) + " needs a value");
      return rest[++i];
    };
    if (s == "--help" || s == "-h") a.command = "help";
    else if (s == "--output") a.output = value("--output");
    else if (s == "--restart") a.restart = value("--restart");
    else if (s == "--threads") {
      const std::string v = value("--threads");
      char* end = nullptr;
      a.threads = static_cast<int>(std::strtol(v.c_str(), &end, 10));
      if (*end != '\0' || a.threads < 1) throw plunge::InputError("--threads needs a positive integer, got '" + v + "'");
    } else if (s == "--set") a.overrides.push_back(value("--set"));
    else if (s.rfind("--", 0) == 0) throw plunge::InputError("unknown option '" + s + "'");
    else if (a.command.empty()) a.command = s;
    else if (a.file.empty()) a.file = s;
    else throw plunge::InputError("unexpected argument '" + s + "'");
  }
  return a;
}

template <int Dim>
std::string particleSummary(const Teuchos::ParameterList& scene) {
  try {
    const plunge::Simulation<Dim> sim(scene);
    const auto& ps = sim.particles();
    std::string text = std::to_string(ps.size()) + " particles (" +
                       std::to_string(ps.count(plunge::ParticleKind::Fluid)) + " fluid, " +
                       std::to_string(ps.count(plunge::ParticleKind::Wall)) + " wall, " +
                       std::to_string(ps.count(plunge::ParticleKind::Body)) + " body)";
    for (std::size_t i = 0; i < sim.bodies().size(); ++i) text += "\n  " + plunge::describe(sim.bodies()[i]);
    return text;
  } catch (const std::invalid_argument& e) {
    throw plunge::InputError(std::string("scene geometry: ") + e.what());
  }
}

// A file whose root list is named like a scene sublist ("Linear Solver", ...) is a preset.
bool isSublistFile(const std::string& path) {
  const auto list = plunge::readParameterFile(path, {plunge::parameterListsDirectory()});
  return plunge::sceneValidParameters()->isSublist(list->name());
}

int check(const Args& a) {
  if (isSublistFile(a.file)) {
    const auto list = plunge::loadSublistFile(a.file, a.overrides);
    std::cout << a.file << ": valid '" << list->name() << "' sublist\n" << list->name() << ":\n";
    plunge::printWithDocs(*list, std::cout, 2);
    return 0;
  }
  const auto scene = plunge::loadScene(a.file, a.overrides);
  // Build the particles too: geometry errors (a box that is not a whole number of spacings, a
  // block outside the domain) show here rather than at the start of a run.
  const std::string particles = scene.dimension == 3 ? particleSummary<3>(*scene.params)
                                                      : particleSummary<2>(*scene.params);
  plunge::printWithDocs(*scene.params, std::cout);
  std::cout << a.file << ": valid " << scene.dimension << "D scene, " << particles << "\n";
  return 0;
}

int dispatch(const Args& a) {
  if (a.command.empty() || a.command == "help") {
    std::cout << kUsage << "\nInput reference (every parameter of a scene, with its default):\n\n";
    plunge::printWithDocs(*plunge::sceneValidParameters(), std::cout);
    std::cout << "\nEach sublist of Geometry/Blocks:\n";
    plunge::printWithDocs(*plunge::blockValidParameters(2), std::cout, 2);
    return a.command.empty() ? 2 : 0;
  }
  if (a.command != "run" && a.command != "check")
    throw plunge::InputError("unknown command '" + a.command + "' (run, check or --help)");
  if (a.file.empty()) throw plunge::InputError("plunge " + a.command + " needs an XML file");
  if (a.command == "check") return check(a);
  return plunge::runScene(plunge::loadScene(a.file, a.overrides), {a.output, a.threads, a.restart, a.overrides});
}

}  // namespace

int main(int argc, char** argv) {
  // MPI and Kokkos see only the program name: Kokkos would otherwise take plunge's own
  // --threads for its option and abort.
  int mpiArgc = 1;
  char** mpiArgv = argv;
  Tpetra::ScopeGuard scope(&mpiArgc, &mpiArgv);
  // An error that reaches here is every rank's (the scene, the set-up, the collective output): rank
  // 0 reports it. A rank whose step fails reports it itself and ends the job (Simulation::step).
  const bool reports = plunge::Communicator().root();
  try {
    return dispatch(parse(argc, argv));
  } catch (const plunge::InputError& e) {
    if (reports) std::cerr << "plunge: " << e.what() << "\n";
  } catch (const std::exception& e) {
    if (reports) std::cerr << "plunge: error: " << e.what() << "\n";
  }
  return 1;
}
