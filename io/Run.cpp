#include "io/Run.hpp"

#include "io/CavityLog.hpp"
#include "io/Checkpoint.hpp"
#include "io/ParameterTools.hpp"
#include "io/Snapshot.hpp"
#include "physics/Simulation.hpp"

#include <Teuchos_XMLParameterListHelpers.hpp>
#include <omp.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace plunge {

namespace fs = std::filesystem;

namespace {
using Clock = std::chrono::steady_clock;

std::string clockText(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  return buf;
}

// Output/Fields: which particle fields the snapshots hold (position always).
struct OutputFields {
  bool velocity = false, pressure = false, density = false, kind = false, body = false, id = false;
  explicit OutputFields(const std::string& list) {
    for (const auto& name : splitFieldList(list)) {
      velocity |= name == "velocity";
      pressure |= name == "pressure";
      density |= name == "density";
      kind |= name == "kind";
      body |= name == "body";
      id |= name == "id";
    }
  }
};

// Collective in a distributed run: every rank writes its owned particles as the rows of their global
// ids (parallel HDF5), so the file is the one a single rank writes.
template <int Dim>
void writeParticles(const fs::path& dir, const Simulation<Dim>& sim, const OutputFields& fields,
                    std::vector<XdmfEntry>& series) {
  const std::string name = snapshotFileName(sim.stepCount());
  if (!series.empty() && series.back().h5File == name) return;  // already written at this step
  const auto& ps = sim.particles();
  SnapshotFields f;
  f.dim = Dim;
  f.n = ps.nOwned;
  if (sim.distributed()) {
    f.comm = sim.ranks().comm();
    f.row = ps.gid.data();
    f.globalRows = static_cast<std::size_t>(sim.count());
  }
  f.position = ps.x.data();
  f.velocity = fields.velocity ? ps.v.data() : nullptr;
  f.pressure = fields.pressure ? ps.p.data() : nullptr;
  f.density = fields.density ? ps.rho.data() : nullptr;
  f.kind = fields.kind ? ps.kind.data() : nullptr;
  f.body = fields.body ? ps.body.data() : nullptr;
  f.id = fields.id ? ps.gid.data() : nullptr;
  f.time = sim.time();
  f.step = sim.stepCount();
  series.push_back({name, sim.time()});
  writeSnapshot((dir / name).string(), f);
  if (!sim.ranks().root()) return;
  if (sim.distributed()) f.n = f.globalRows;  // the file's layout
  writeXdmfSeries((dir / "particles.xmf").string(), series, f);
}

// The snapshots a restart continues: the entries of the existing particles.xmf (as written by
// writeXdmfSeries) up to the checkpoint's step whose files are still there.
std::vector<XdmfEntry> existingSeries(const fs::path& dir, long long step) {
  std::vector<XdmfEntry> series;
  std::ifstream in(dir / "particles.xmf");
  if (!in) return series;
  std::stringstream text;
  text << in.rdbuf();
  const std::string xmf = text.str(), timeTag = "<Time Value=\"", positions = ":/position</DataItem>";
  for (std::size_t at = xmf.find(timeTag); at != std::string::npos; at = xmf.find(timeTag, at)) {
    at += timeTag.size();
    const double time = std::strtod(xmf.c_str() + at, nullptr);  // written exactly (to_chars)
    const std::size_t end = xmf.find(positions, at);
    if (end == std::string::npos) break;
    const std::size_t begin = xmf.rfind('>', end) + 1;
    const std::string file = xmf.substr(begin, end - begin);
    long long fileStep = -1;
    if (std::sscanf(file.c_str(), "particles_%lld.h5", &fileStep) == 1 && fileStep <= step &&
        fs::exists(dir / file))
      series.push_back({file, time});
  }
  return series;
}

// A per-step CSV (diagnostics.csv, bodies.csv): a fresh run starts it with the header; a restart
// appends to it, first dropping the rows past the checkpoint's step (from a run killed after its
// last checkpoint) and a cut-off last line, so every step appears once.
std::ofstream openStepCsv(const fs::path& file, const std::string& header, bool restart, long long step) {
  if (!Communicator().root()) return std::ofstream();  // rank 0 writes; writes to a closed stream do nothing
  if (restart && fs::exists(file)) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    in.close();
    std::string kept, line;
    bool changed = false;
    while (std::getline(text, line)) {
      char* end = nullptr;
      const long long rowStep = std::strtoll(line.c_str(), &end, 10);
      if (text.eof() || (end != line.c_str() && *end == ',' && rowStep > step)) {
        changed = true;
        continue;
      }
      kept += line + '\n';
    }
    if (changed) {
      const fs::path tmp = file.string() + ".tmp";
      std::ofstream rewritten(tmp, std::ios::trunc);
      rewritten << kept;
      rewritten.close();
      if (!rewritten) throw std::runtime_error("'" + tmp.string() + "': writing the trimmed " + file.filename().string() + " failed");
      fs::rename(tmp, file);
    }
    return std::ofstream(file, std::ios::app);
  }
  std::ofstream csv(file, std::ios::trunc);
  csv << header << "\n";
  return csv;
}

const char* const kDiagnosticsHeader =
    "step,time,dt,ppe_iterations,ppe_residual,max_speed,fluid_ke,fluid_pe,volume,"
    "t_neighbours,t_predictor,t_assembly,t_matrix,t_precond,t_solve,t_other,body_ke,body_pe,total_energy";

// bodies.csv: one row per body per step, from step 0 (the start). In 2D z, vz, wx, wy, fz, tx, ty are 0 and forces,
// torques and energies are per metre of depth; p_probe is the lowest surface point's probe,
// p_probe_1... the block's further Probes (empty where a body has fewer).
template <int Dim>
std::string bodiesHeader(const RigidBodies<Dim>& bodies) {
  std::size_t extra = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) extra = std::max(extra, bodies[i].spec.probes.size() - 1);
  std::string h = "step,time,body,x,y,z,vx,vy,vz,wx,wy,wz,ke_trans,ke_rot,fx,fy,fz,tx,ty,tz,p_probe,"
                  "angle,qw,qx,qy,qz,pe";
  for (std::size_t j = 1; j <= extra; ++j) h += ",p_probe_" + std::to_string(j);
  return h;
}

template <int Dim>
void writeBodyRows(std::ostream& csv, const Simulation<Dim>& sim) {
  const auto& bodies = sim.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto& b = bodies[i];
    csv << sim.stepCount() << ',' << sim.time() << ',' << i;
    for (const auto* v : {&b.X, &b.V, &b.Omega})
      for (int d = 0; d < 3; ++d) csv << ',' << (*v)[d];
    csv << ',' << b.translationalEnergy() << ',' << b.rotationalEnergy();
    for (const auto* v : {&b.force, &b.torque})
      for (int d = 0; d < 3; ++d) csv << ',' << (*v)[d];
    csv << ',' << b.probePressure[0] << ',' << b.q.angleZ() << ',' << b.q.w << ',' << b.q.x << ',' << b.q.y << ','
        << b.q.z << ',' << b.potentialEnergy(bodies.gravity());
    for (std::size_t j = 1; j < b.probePressure.size(); ++j) csv << ',' << b.probePressure[j];
    csv << '\n';
  }
}

// SIGINT/SIGTERM ask the run to stop after the current step. The handler only records the signal
// (nothing else is async-signal-safe); SA_RESETHAND lets a second one kill at once.
volatile std::sig_atomic_t stopSignal = 0;

void recordStopSignal(int signal) { stopSignal = signal; }

class StopOnSignal {
 public:
  StopOnSignal() {
    stopSignal = 0;
    struct sigaction action {};
    action.sa_handler = recordStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART | SA_RESETHAND;  // SA_RESTART: I/O in progress is not cut short
    sigaction(SIGINT, &action, &oldInt_);
    sigaction(SIGTERM, &action, &oldTerm_);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  ~StopOnSignal() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  int signal() const { return stopSignal; }

 private:
  struct sigaction oldInt_ {}, oldTerm_ {};
};

// One word for a POSIX shell: as it is if it is plain, else single-quoted.
std::string shellWord(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./:,@%") ==
                        std::string::npos)
    return s;
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command that continues this run from `checkpoint`, with the same output folder and overrides.
std::string resumeCommand(const SceneInput& scene, const RunOptions& options, const fs::path& checkpoint) {
  std::string cmd = "plunge run " + shellWord(scene.path);
  if (!options.outputDir.empty()) cmd += " --output " + shellWord(options.outputDir);
  if (options.threads > 0) cmd += " --threads " + std::to_string(options.threads);
  cmd += " --restart " + shellWord(checkpoint.string());
  for (const auto& o : options.overrides) cmd += " --set " + shellWord(o);
  return cmd;
}

// Progress on stderr: rewritten in place on a terminal, plain periodic lines otherwise.
class Progress {
 public:
  // The run's clock goes from `startTime` (below 0 when the scene settles first) to `endTime`.
  Progress(double startTime, double endTime, double interval)
      : begin_(startTime), end_(endTime), interval_(interval), tty_(isatty(2)) {}
  void update(double t, long long step, bool force = false) {
    const auto now = Clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    if (!force && std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    const double frac = fraction(t);
    const double sps = wall > 0 ? (step - firstStep_) / wall : 0.0;
    const double eta = frac > firstFrac_ ? wall * (1.0 - frac) / (frac - firstFrac_) : NAN;
    std::ostringstream line;
    line << "t = " << std::setprecision(5) << t << " s  " << std::fixed << std::setprecision(1)
         << 100.0 * frac << " %  step " << step << "  " << std::setprecision(1) << sps
         << " steps/s  elapsed " << clockText(wall) << "  ETA " << clockText(eta);
    if (tty_) std::cerr << "\r" << line.str() << "   " << std::flush;
    else std::cerr << line.str() << "\n";
  }
  void start(double t, long long step) {
    firstStep_ = step;
    firstFrac_ = fraction(t);
  }
  void finish() {
    if (tty_) std::cerr << "\n";
  }

 private:
  double fraction(double t) const { return end_ > begin_ ? std::min(1.0, (t - begin_) / (end_ - begin_)) : 1.0; }
  double begin_, end_, interval_;
  bool tty_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
  long long firstStep_ = 0;
  double firstFrac_ = 0.0;
};

template <int Dim>
int run(const SceneInput& scene, const RunOptions& options) {
  const auto& p = *scene.params;
  const auto& out = p.sublist("Output");
  const fs::path dir = options.outputDir.empty() ? fs::path(out.get<std::string>("Directory")) : fs::path(options.outputDir);
  const Communicator ranks;
  if (ranks.root()) {
    fs::create_directories(dir);
    // The fully resolved scene, so the run can be repeated from its output alone.
    Teuchos::writeParameterListToXmlFile(p, (dir / "scene.resolved.xml").string());
  }
  ranks.barrier();

  Simulation<Dim> sim(p);
  const long long nParticles = sim.count();
  const long long nFluid = sim.count(ParticleKind::Fluid), nWall = sim.count(ParticleKind::Wall),
                  nBody = sim.count(ParticleKind::Body);
  std::cout << "plunge: " << scene.path << " (" << Dim << "D), " << nParticles << " particles: " << nFluid
            << " fluid, " << nWall << " wall, " << nBody << " body; " << omp_get_max_threads() << " threads"
            << (ranks.size() > 1 ? " on each of " + std::to_string(ranks.size()) + " MPI ranks" : std::string()) << "\n";
  if (ranks.size() > 1) {
    const auto& ps = sim.particles();
    const long long owned = static_cast<long long>(ps.nOwned), ghosts = static_cast<long long>(ps.size() - ps.nOwned);
    std::cout << "decomposition: " << ranks.size() << " ranks own " << -ranks.max(-owned) << " to " << ranks.max(owned)
              << " particles each and hold up to " << ranks.max(ghosts) << " ghosts\n";
  }
  std::cout << "modules:";
  for (const auto& m : sim.composedModules()) std::cout << " [" << m << "]";
  std::cout << "\npressure solver: " << sim.solverDescription() << "\n";
  for (std::size_t i = 0; i < sim.bodies().size(); ++i) {
    std::cout << describe(sim.bodies()[i]);
    if (ranks.size() > 1)  // its force and torque are summed over these ranks
      std::cout << "; owned by " << ranks.sum(static_cast<long long>(sim.bodies().ownedMembers(i) > 0)) << " of "
                << ranks.size() << " ranks";
    std::cout << "\n";
  }
  std::cout << "output: " << dir.string() << "\n";
  const bool restart = !options.restartFile.empty();
  if (restart) {
    readCheckpoint(options.restartFile, sim);
    std::cout << "restart: " << options.restartFile << " at step " << sim.stepCount() << ", t = " << sim.time()
              << " s\n";
  }

  std::ofstream csv = openStepCsv(dir / "diagnostics.csv", kDiagnosticsHeader, restart, sim.stepCount());
  csv << std::setprecision(10);
  std::ofstream bodiesCsv;
  if (!sim.bodies().empty()) {
    bodiesCsv = openStepCsv(dir / "bodies.csv", bodiesHeader(sim.bodies()), restart, sim.stepCount());
    bodiesCsv << std::setprecision(10);
    if (!restart) writeBodyRows(bodiesCsv, sim);  // step 0: the bodies as the scene places them
  }
  const CavityLog<Dim> cavity(p, sim);
  const bool logCavity = cavity.due(0);
  std::ofstream cavityCsv;
  if (logCavity) {
    cavityCsv = openStepCsv(dir / "cavity.csv", CavityLog<Dim>::header(), restart, sim.stepCount());
    cavityCsv << std::setprecision(10);
    if (!restart) cavity.writeRow(cavityCsv, sim);
  }
  const double snapInterval = out.get<double>("Snapshot Interval");
  const int snapEvery = out.get<int>("Snapshot Every Steps");
  // Snapshot times are interval, 2 interval, ... summed from t = 0 as the run proceeds, so a restart
  // that skips those already due at its time writes the same series as an uninterrupted run.
  double nextSnapshot = snapInterval > 0 ? snapInterval : 1e300;
  const OutputFields fields(out.get<std::string>("Fields"));
  std::vector<XdmfEntry> series;
  if (restart) {
    series = existingSeries(dir, sim.stepCount());
    if (snapInterval > 0)
      while (nextSnapshot <= sim.time() * (1 + 1e-12)) nextSnapshot += snapInterval;
  } else if (snapInterval > 0 || snapEvery > 0) {
    writeParticles(dir, sim, fields, series);
  }

  const int checkpointEvery = out.get<int>("Checkpoint Every Steps");
  const fs::path checkpointPath = dir / out.get<std::string>("Checkpoint File");
  long long checkpointStep = -1;  // the step this run last wrote a checkpoint at
  auto checkpoint = [&] {
    if (checkpointStep == sim.stepCount()) return;
    csv.flush();  // diagnostics.csv (and bodies.csv) reach at least as far as the checkpoint
    if (bodiesCsv.is_open()) bodiesCsv.flush();
    if (cavityCsv.is_open()) cavityCsv.flush();
    writeCheckpoint(checkpointPath.string(), sim, p);
    checkpointStep = sim.stepCount();
  };

  Progress progress(sim.startTime(), sim.endTime(), out.get<double>("Progress Interval"));
  progress.start(sim.time(), sim.stepCount());
  StepTimings total;
  long long iterSum = 0, steps = 0;
  int iterMax = 0;
  long long fallbacks = 0;
  const auto wall0 = Clock::now();
  const StopOnSignal stop;
  // The signal received, agreed on by the ranks so that all stop after the same step (collective).
  auto agreedSignal = [&] {
    return ranks.size() > 1 ? static_cast<int>(ranks.max(static_cast<long long>(stop.signal()))) : stop.signal();
  };
  try {
    int signalled = 0;
    while (!sim.finished() && !(signalled = agreedSignal())) {
      const bool wasSettling = sim.settling();
      sim.step();
      const StepDiagnostics d = sim.diagnostics();
      csv << d.step << ',' << d.time << ',' << d.dt << ',' << d.ppeIterations << ',' << d.ppeResidual << ','
          << d.maxSpeed << ',' << d.fluidKE << ',' << d.fluidPE << ',' << d.volume << ',' << d.timings.neighbours
          << ',' << d.timings.predictor << ',' << d.timings.assembly << ',' << d.timings.matrix << ','
          << d.timings.precond << ',' << d.timings.solve << ','
          << d.timings.other << ',' << d.bodyKE << ',' << d.bodyPE << ',' << d.fluidKE + d.fluidPE + d.bodyKE + d.bodyPE
          << '\n';
      if (bodiesCsv.is_open()) writeBodyRows(bodiesCsv, sim);
      if (logCavity && cavity.due(sim.stepCount())) cavity.writeRow(cavityCsv, sim);
      total += d.timings;
      iterSum += d.ppeIterations;
      iterMax = std::max(iterMax, d.ppeIterations);
      if (!d.ppeFallback.empty()) {
        ++fallbacks;
        std::cerr << "warning: step " << d.step << " (t = " << d.time << " s): " << d.ppeFallback
                  << "; solved by the fallback solver\n";
      }
      ++steps;
      const bool settled = wasSettling && !sim.settling();  // t = 0: the settled state
      if (sim.time() >= nextSnapshot * (1 - 1e-12) || (snapEvery > 0 && sim.stepCount() % snapEvery == 0) ||
          (settled && (snapInterval > 0 || snapEvery > 0))) {
        writeParticles(dir, sim, fields, series);
        while (nextSnapshot <= sim.time() * (1 + 1e-12)) nextSnapshot += snapInterval;
      }
      if (checkpointEvery > 0 && sim.stepCount() % checkpointEvery == 0) checkpoint();
      progress.update(sim.time(), sim.stepCount());
    }
    // Interrupted: the checkpoint holds the state (no off-schedule snapshot, so a resumed series
    // matches an uninterrupted one). Finished: the final state, so the run can be extended.
    if (signalled || checkpointEvery > 0) checkpoint();
  } catch (const std::exception& e) {
    progress.finish();
    csv.flush();
    if (bodiesCsv.is_open()) bodiesCsv.flush();
    std::cerr << "plunge: run failed at " << e.what() << "\n";
    writeParticles(dir, sim, fields, series);  // the last good state (the step restored it)
    std::cerr << "plunge: last good state written to " << (dir / snapshotFileName(sim.stepCount())).string()
              << "\n";
    return 1;
  }
  progress.update(sim.time(), sim.stepCount(), true);
  progress.finish();
  const int stoppedBy = agreedSignal();
  if (!stoppedBy) writeParticles(dir, sim, fields, series);  // always the final state
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();

  const double sum = total.total();
  auto row = [&](const char* name, double t) {
    std::cout << "  " << std::left << std::setw(22) << name << std::right << std::fixed << std::setprecision(3)
              << std::setw(10) << t << " s " << std::setw(6) << std::setprecision(1)
              << (sum > 0 ? 100 * t / sum : 0.0) << " %\n";
  };
  const char* signalName = stoppedBy == SIGINT ? "SIGINT" : "SIGTERM";
  std::cout << "\n" << (stoppedBy ? std::string("run interrupted by ") + signalName : std::string("run finished"))
            << ": " << steps << " steps to t = " << sim.time() << " s in " << std::fixed
            << std::setprecision(2) << wall << " s wall (" << (wall > 0 ? steps / wall : 0.0) << " steps/s, "
            << std::scientific << std::setprecision(3)
            << (wall > 0 ? double(steps) * nParticles / wall / omp_get_max_threads() / ranks.size() : 0.0)
            << " particle-steps/s per thread)\n" << std::defaultfloat;
  row("neighbour search", total.neighbours);
  row("predictor (forces)", total.predictor);
  row("PPE assembly", total.assembly);
  row("PPE matrix (Tpetra)", total.matrix);
  row("preconditioner", total.precond);
  row("Krylov solve", total.solve);
  row("other", total.other);
  std::cout << "  PPE iterations: mean " << std::setprecision(1) << std::fixed
            << (steps ? double(iterSum) / steps : 0.0) << ", max " << iterMax
            << (fallbacks ? ", " + std::to_string(fallbacks) + " steps solved by the fallback solver" : std::string())
            << "\n"
            << (ranks.size() > 1 ? "  ghosts exchanged anew " + std::to_string(sim.exchanges()) + " times (space cut anew " +
                                       std::to_string(sim.rebalances()) + " times)\n"
                                 : std::string())
            << "output: " << fs::absolute(dir).string() << " (diagnostics.csv, " << series.size()
            << " snapshots, particles.xmf for ParaView)\n" << std::defaultfloat;
  if (stoppedBy) {
    std::cout << std::flush;
    std::cerr << "plunge: " << signalName << ": stopped after step " << sim.stepCount() << " (t = "
              << std::setprecision(10) << sim.time() << " s); checkpoint written to " << checkpointPath.string()
              << "\nplunge: resume with: " << resumeCommand(scene, options, checkpointPath) << "\n";
    return 128 + stoppedBy;
  }
  return 0;
}
}  // namespace

int runScene(const SceneInput& scene, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  // Distributed runs: rank 0 reports, progress and warnings included (a rank whose step fails says
  // so itself, on the C stderr, as it ends the job: Simulation::step).
  struct Null : std::streambuf {
    int overflow(int c) override { return c; }
  } null;
  std::streambuf* const cout = std::cout.rdbuf();
  std::streambuf* const cerr = std::cerr.rdbuf();
  if (!Communicator().root()) {
    std::cout.rdbuf(&null);
    std::cerr.rdbuf(&null);
  }
  struct Restore {
    std::streambuf *out, *err;
    ~Restore() {
      std::cout.rdbuf(out);
      std::cerr.rdbuf(err);
    }
  } restore{cout, cerr};
  return scene.dimension == 3 ? run<3>(scene, options) : run<2>(scene, options);
}

}  // namespace plunge
