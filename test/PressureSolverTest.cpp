// Solver wiring: every preset in parameter-lists/ gives the same pressure, graph and
// preconditioner reuse, non-convergence reporting, and clear errors for bad names.
#include "PoissonProblem.hpp"
#include "io/ParameterTools.hpp"
#include "io/Scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace plunge;
namespace fs = std::filesystem;

namespace {
std::vector<fs::path> presets() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(parameterListsDirectory()))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("plunge-solver-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const char* kPresetTemplate = R"(<ParameterList name="Linear Solver">
  <Parameter name="Solver Type" type="string" value="%SOLVER%"/>
  <Parameter name="Preconditioner Type" type="string" value="%PREC%"/>
  %EXTRA%
</ParameterList>)";

std::string preset(const std::string& solver, const std::string& prec, const std::string& extra = "") {
  std::string s = kPresetTemplate;
  s.replace(s.find("%SOLVER%"), 8, solver);
  s.replace(s.find("%PREC%"), 6, prec);
  s.replace(s.find("%EXTRA%"), 7, extra);
  return s;
}
// The free-surface PPE of a unit disc of lattice particles (h = 1.5 dx, rhs 1), assembled from
// the particles' current positions.
struct DiscSystem {
  ParticleSet<2> ps;
  Domain<2> dom;
  Kernel<2> kernel;
  FreeSurfaceCondition<2> condition;
  NeighbourList list;
  PressureSystem sys;

  explicit DiscSystem(double dx)
      : kernel(KernelType::WendlandC2, 1.5 * dx), condition(FreeSurfaceSettings{}, kernel, Lattice::square(dx)) {
    ParticleBuilder<2> b;
    b.add(fillEllipsoid<2>({0.0, 0.0}, {1.0, 1.0}, dx), ParticleKind::Fluid, 1.0, dx);
    ps = b.build();
    dom.lo = {-1.5, -1.5};
    dom.hi = {1.5, 1.5};
    assemble();
  }
  void assemble(double scale = 1.0) {
    NeighbourSearch<2>(dom, kernel.supportRadius()).build(ps, list);
    Neighbourhood<2> nb{ps, list, kernel, dom};
    std::vector<SurfaceRow> rows;
    condition.classify(nb, 1.0, rows);
    buildPressureGraph(list, sys);
    assemblePressureMatrix<2>(nb, rows, condition.fullSupportK(), sys);
    for (std::size_t i = 0; i < sys.values.extent(0); ++i) sys.values(i) *= scale;
    for (std::size_t a = 0; a < sys.rows(); ++a) sys.rhs(a) = 1.0;
  }
};
}  // namespace

TEST(PressureSolver, EveryPresetGivesTheSamePressure) {
  const auto files = presets();
  ASSERT_GE(files.size(), 4u);
  std::vector<double> reference;
  for (const auto& f : files) {
    auto params = loadSublistFile(f.string());
    params->sublist("Solver Parameters").set("Convergence Tolerance", 1e-12);
    const auto r = test::solvePoissonBall<2>(0.05, FreeSurfaceSettings{}, *params);
    std::cout << f.filename().string() << ": " << r.report.iterations << " iterations, residual "
              << r.report.relativeResidual << ", precond " << r.report.tPrecond << " s, solve "
              << r.report.tSolve << " s\n";
    EXPECT_TRUE(r.report.converged) << f;
    EXPECT_LE(r.report.relativeResidual, 1e-11) << f;
    if (reference.empty()) {
      reference = r.p;
      continue;
    }
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < r.p.size(); ++i) {
      diff = std::max(diff, std::abs(r.p[i] - reference[i]));
      scale = std::max(scale, std::abs(reference[i]));
    }
    EXPECT_LT(diff / scale, 1e-6) << f;
  }
}

TEST(PressureSolver, ReusesGraphWhileStructureIsUnchanged) {
  DiscSystem disc(0.1);
  auto& ps = disc.ps;
  auto& sys = disc.sys;
  for (const char* package : {"Ifpack2", "MueLu"}) {
    Teuchos::ParameterList params = *linearSolverValidParameters();
    params.set("Preconditioner Package", package);
    params.sublist("Solver Parameters").set("Convergence Tolerance", 1e-12);
    PressureSolver solver(params);
    ScalarView p1("p1", ps.size()), p2("p2", ps.size());
    const auto first = solver.solve(sys, ps.gid, p1);
    EXPECT_FALSE(first.graphReused);
    // Same graph, matrix doubled: the graph is reused and the solution halves.
    for (std::size_t i = 0; i < sys.values.extent(0); ++i) sys.values(i) *= 2.0;
    const auto second = solver.solve(sys, ps.gid, p2);
    EXPECT_TRUE(second.graphReused) << package;
    for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_NEAR(p2(i), 0.5 * p1(i), 1e-9 * std::abs(p1(0)));
    for (std::size_t i = 0; i < sys.values.extent(0); ++i) sys.values(i) *= 0.5;
  }
}

TEST(PressureSolver, NonConvergenceIsAnErrorOrAWarning) {
  Teuchos::ParameterList params = *linearSolverValidParameters();
  params.sublist("Solver Parameters").set("Maximum Iterations", 1);
  params.set("Preconditioner Package", "None");
  const std::string msg = messageOf([&] { test::solvePoissonBall<2>(0.05, FreeSurfaceSettings{}, params); });
  EXPECT_NE(msg.find("did not converge"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1 iterations"), std::string::npos) << msg;
  EXPECT_NE(msg.find("relative residual"), std::string::npos) << msg;
  params.set("On Failure", "Warn");
  const auto r = test::solvePoissonBall<2>(0.05, FreeSurfaceSettings{}, params);
  EXPECT_FALSE(r.report.converged);
  EXPECT_GT(r.report.relativeResidual, 1e-8);
}

// On Failure = Fallback: a step the first solver cannot finish (one iteration allowed) is solved
// again by the Fallback solver from the same initial guess, to the fallback's tolerance, and the
// report says why; the times and iterations are both solvers'.
TEST(PressureSolver, AFailedSolveIsSolvedAgainByTheFallback) {
  Teuchos::ParameterList params = *linearSolverValidParameters();
  params.sublist("Solver Parameters").set("Maximum Iterations", 1);
  params.set("Preconditioner Package", "None");
  params.set("On Failure", "Fallback");
  Teuchos::ParameterList& fallback = params.sublist("Fallback");
  fallback.set("Solver Type", "GMRES");
  fallback.set("Preconditioner Type", "RILUK");
  const auto r = test::solvePoissonBall<2>(0.05, FreeSurfaceSettings{}, params);
  EXPECT_TRUE(r.report.converged);
  EXPECT_LE(r.report.relativeResidual, 1e-8);
  EXPECT_NE(r.report.fallback.find("did not converge"), std::string::npos) << r.report.fallback;
  EXPECT_NE(r.report.fallback.find("BiCGStab"), std::string::npos) << r.report.fallback;
  EXPECT_GT(r.report.iterations, 1);
  // The same answer as the fallback solver alone.
  Teuchos::ParameterList alone = *linearSolverValidParameters();
  alone.set("Solver Type", "GMRES");
  alone.set("Preconditioner Type", "RILUK");
  const auto direct = test::solvePoissonBall<2>(0.05, FreeSurfaceSettings{}, alone);
  ASSERT_EQ(direct.p.size(), r.p.size());
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < r.p.size(); ++i) {
    diff = std::max(diff, std::abs(r.p[i] - direct.p[i]));
    scale = std::max(scale, std::abs(direct.p[i]));
  }
  EXPECT_LT(diff / scale, 1e-6);
}

// A parameter that Ifpack2 or MueLu rejects at set-up is bad input: an InputError naming it, not a
// step handed to the fallback solver (which would hide the typo behind a warning per step).
TEST(PressureSolver, APreconditionerParameterRejectedAtSetUpIsAnInputErrorNotAFallback) {
  Teuchos::ParameterList params = *linearSolverValidParameters();
  params.set("Solver Type", "CG");
  params.set("Preconditioner Package", "MueLu");
  Teuchos::ParameterList& muelu = params.sublist("Preconditioner Parameters");
  muelu.set("coarse: max size", 50);  // two levels at least: the fine level has a smoother
  muelu.set("smoother: type", "RELAXATION");
  muelu.sublist("smoother: params").set("chebyshev: degree", 2);
  params.set("On Failure", "Fallback");
  params.sublist("Fallback").set("Solver Type", "GMRES");
  std::string msg;
  try {
    test::solvePoissonBall<2>(0.05, FreeSurfaceSettings{}, params);
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("Linear Solver/Preconditioner Parameters"), std::string::npos) << msg;
  EXPECT_NE(msg.find("chebyshev: degree"), std::string::npos) << msg;
}

TEST(PressureSolver, AFallbackWithoutItsSolverOrWithAFallbackOfItsOwnIsAnError) {
  std::string msg = messageOf([] {
    loadSublistFile(writeTemp("no-fallback.xml", preset("CG", "ILUT", R"(<Parameter name="On Failure" type="string" value="Fallback"/>)")));
  });
  EXPECT_NE(msg.find("no-fallback.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Linear Solver/Fallback"), std::string::npos) << msg;
  msg = messageOf([] {
    loadSublistFile(writeTemp("chain.xml", preset("CG", "ILUT", R"(<Parameter name="On Failure" type="string" value="Fallback"/>
      <ParameterList name="Fallback"><Parameter name="Solver Type" type="string" value="GMRES"/>
      <Parameter name="On Failure" type="string" value="Fallback"/></ParameterList>)")));
  });
  EXPECT_NE(msg.find("chain.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Fallback/On Failure"), std::string::npos) << msg;
  msg = messageOf([] {
    loadSublistFile(writeTemp("bad-fallback.xml", preset("CG", "ILUT", R"(<Parameter name="On Failure" type="string" value="Fallback"/>
      <ParameterList name="Fallback"><Parameter name="Solver Type" type="string" value="GMRESS"/></ParameterList>)")));
  });
  EXPECT_NE(msg.find("bad-fallback.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("GMRESS"), std::string::npos) << msg;
}

TEST(PressureSolver, BadNamesAreClearErrors) {
  std::string msg = messageOf([] { loadSublistFile(writeTemp("bad-solver.xml", preset("BiCGStabb", "ILUT"))); });
  EXPECT_NE(msg.find("bad-solver.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Linear Solver/Solver Type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("BICGSTAB"), std::string::npos) << msg;  // the allowed list

  msg = messageOf([] { loadSublistFile(writeTemp("bad-prec.xml", preset("GMRES", "ILUTT"))); });
  EXPECT_NE(msg.find("Linear Solver/Preconditioner Type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("RILUK"), std::string::npos) << msg;

  msg = messageOf([] {
    loadSublistFile(writeTemp("bad-key.xml", preset("GMRES", "ILUT", R"(<Parameter name="Solver Typo" type="int" value="1"/>)")));
  });
  EXPECT_NE(msg.find("bad-key.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Solver Typo"), std::string::npos) << msg;

  msg = messageOf([] {
    loadSublistFile(writeTemp("bad-belos-key.xml",
                              preset("GMRES", "ILUT",
                                     R"(<ParameterList name="Solver Parameters"><Parameter name="Maximum Iteration" type="int" value="3"/></ParameterList>)")));
  });
  EXPECT_NE(msg.find("Solver Parameters/Maximum Iteration"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Maximum Iterations"), std::string::npos) << msg;

  msg = messageOf([] {
    loadSublistFile(writeTemp("bad-package.xml",
                              preset("GMRES", "ILUT", R"(<Parameter name="Preconditioner Package" type="string" value="Ifpack"/>)")));
  });
  EXPECT_NE(msg.find("Preconditioner Package"), std::string::npos) << msg;
  EXPECT_NE(msg.find("MueLu"), std::string::npos) << msg;

  msg = messageOf([] {
    loadSublistFile(writeTemp("muelu-reuse.xml",
                              preset("CG", "ILUT", R"(<Parameter name="Preconditioner Package" type="string" value="MueLu"/>
        <ParameterList name="Preconditioner Parameters"><Parameter name="reuse: type" type="string" value="tP"/></ParameterList>)")));
  });
  EXPECT_NE(msg.find("muelu-reuse.xml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("reuse: type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Preconditioner Reuse"), std::string::npos) << msg;
}

// Preconditioner Reuse = 3: the first solve (index 0) sets the preconditioner up, the next two
// apply it unchanged (the third after the particles moved: another graph, a new matrix) and still
// reach the tolerance, the fourth (index 3) sets up again.
TEST(PressureSolver, ReusesThePreconditionerForTheRequestedNumberOfSolves) {
  DiscSystem disc(0.05);
  auto& ps = disc.ps;
  for (const char* package : {"Ifpack2", "MueLu"}) {
    Teuchos::ParameterList params = *linearSolverValidParameters();
    params.set("Preconditioner Package", package);
    params.set("Preconditioner Reuse", 3);
    params.sublist("Solver Parameters").set("Convergence Tolerance", 1e-10);
    PressureSolver solver(params);
    ScalarView p("p", ps.size());
    std::vector<SolveReport> reports;
    for (int step = 0; step < 4; ++step) {
      if (step == 2)  // the particles move by up to 0.2 dx: some pairs enter or leave the support
        for (std::size_t a = 0; a < ps.size(); ++a) ps.x(a, 0) += 0.01 * std::sin(37.0 * a);
      disc.assemble(1.0 + 0.02 * step);
      Kokkos::deep_copy(p, 0.0);
      reports.push_back(solver.solve(disc.sys, ps.gid, p, step));
      EXPECT_TRUE(reports.back().converged) << package << " solve " << step;
      EXPECT_LE(reports.back().relativeResidual, 1e-9) << package << " solve " << step;
    }
    EXPECT_FALSE(reports[0].preconditionerReused) << package;
    EXPECT_TRUE(reports[1].preconditionerReused) << package;
    EXPECT_TRUE(reports[2].preconditionerReused) << package;
    EXPECT_FALSE(reports[2].graphReused) << package;
    EXPECT_FALSE(reports[3].preconditionerReused) << package;
    for (std::size_t a = 0; a < ps.size(); ++a) ps.x(a, 0) -= 0.01 * std::sin(37.0 * a);
  }
}
