// The step composes only the modules a scene names; a module not named is never constructed.
#include "io/Scene.hpp"
#include "physics/ModuleRegistry.hpp"
#include "io/Snapshot.hpp"
#include "physics/Simulation.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <iostream>

using namespace plunge;

namespace {
std::string example(const std::string& name) {
  return std::string(PLUNGE_SOURCE_DIR) + "/examples/" + name + "/scene.xml";
}
bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

TEST(Simulation, OnlyNamedModulesAreConstructedAndRun) {
  auto& registry = ModuleRegistry<2>::instance();
  const int viscosityBefore = registry.constructed("Viscosity");
  const int shiftingBefore = registry.constructed("Shifting");
  const int bodyForceBefore = registry.constructed("Body Force");
  auto scene = loadScene(example("hydrostatic_tank"),
                         {"Physics/Modules=Body Force, Free Surface, Pressure Projection",
                          "Geometry/Particle Spacing=0.025", "Time Stepping/Maximum Steps=3"});
  Simulation<2> sim(*scene.params);
  const auto modules = sim.composedModules();
  EXPECT_EQ(modules.size(), 3u);
  EXPECT_TRUE(contains(modules, "Body Force"));
  EXPECT_FALSE(contains(modules, "Viscosity"));
  EXPECT_FALSE(contains(modules, "Walls"));
  while (!sim.finished()) sim.step();
  EXPECT_EQ(sim.stepCount(), 3);
  EXPECT_EQ(registry.constructed("Viscosity"), viscosityBefore);
  EXPECT_EQ(registry.constructed("Shifting"), shiftingBefore);
  EXPECT_EQ(registry.constructed("Body Force"), bodyForceBefore + 1);
  // Predictor modules run before the projection, post-step ones after.
  EXPECT_EQ(modules.back(), "Pressure Projection");
}

TEST(Simulation, ParticlesOutsideTheDomainAreRejectedAtSetUp) {
  // 3 wall layers of 0.05 reach x = -0.15, beyond the domain's -0.1.
  auto scene = loadScene(example("hydrostatic_tank"), {"Geometry/Particle Spacing=0.05"});
  try {
    Simulation<2> sim(*scene.params);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("initial particles"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside the domain"), std::string::npos) << msg;
  }
}

TEST(Simulation, UnknownModuleIsAClearError) {
  try {
    loadScene(example("hydrostatic_tank"), {"Physics/Modules=Body Force, Viscosty"});
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Physics/Modules"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Viscosty"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Shifting"), std::string::npos) << msg;
  }
}

TEST(Simulation, FailedStepNamesStepAndParticleAndKeepsLastGoodState) {
  // A fluid block outside the domain's upper half moves out under a huge initial velocity.
  auto scene = loadScene(example("hydrostatic_tank"),
                         {"Geometry/Particle Spacing=0.025", "Time Stepping/Mode=Fixed",
                          "Time Stepping/Time Step=0.01", "Physics/Modules=Pressure Projection, Free Surface"});
  scene.params->sublist("Geometry").sublist("Blocks").sublist("Water").set(
      "Initial Velocity", Teuchos::Array<double>{std::initializer_list<double>{0.0, 50.0}});
  Simulation<2> sim(*scene.params);
  const double y0 = sim.particles().x(0, 1);
  try {
    sim.step();
    FAIL() << "expected the step to fail";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside the domain"), std::string::npos) << msg;
    EXPECT_NE(msg.find("global id"), std::string::npos) << msg;
  }
  EXPECT_EQ(sim.stepCount(), 0);
  EXPECT_EQ(sim.particles().x(0, 1), y0);
}

TEST(Simulation, SnapshotOfALiveStateReadsBackExactly) {
  auto scene = loadScene(example("taylor_green"), {"Geometry/Particle Spacing=0.05", "Time Stepping/Maximum Steps=2"});
  Simulation<2> sim(*scene.params);
  while (!sim.finished()) sim.step();
  const auto& ps = sim.particles();
  SnapshotFields f;
  f.dim = 2;
  f.n = ps.size();
  f.position = ps.x.data();
  f.velocity = ps.v.data();
  f.pressure = ps.p.data();
  f.density = ps.rho.data();
  f.kind = ps.kind.data();
  f.body = ps.body.data();
  f.id = ps.gid.data();
  f.time = sim.time();
  f.step = sim.stepCount();
  const std::string path = ::testing::TempDir() + "/plunge-live-snapshot.h5";
  writeSnapshot(path, f);
  const SnapshotData d = readSnapshot(path);
  ASSERT_EQ(d.n, ps.size());
  EXPECT_EQ(d.step, 2);
  EXPECT_EQ(d.time, sim.time());
  for (std::size_t a = 0; a < ps.size(); ++a) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(d.position[2 * a + k], ps.x(a, k));
      EXPECT_EQ(d.velocity[2 * a + k], ps.v(a, k));
    }
    EXPECT_EQ(d.pressure[a], ps.p(a));
    EXPECT_EQ(d.density[a], ps.rho(a));
    EXPECT_EQ(d.kind[a], ps.kind(a));
    EXPECT_EQ(d.body[a], ps.body(a));
    EXPECT_EQ(d.id[a], ps.gid(a));
  }
  EXPECT_NE(ps.p(ps.size() / 2), 0.0);  // a real pressure field, not zeros
}

// One step of the tank at rest under full gravity: with extrapolated walls the projection gives
// the hydrostatic pressure (up to the free surface's half-spacing offset) and leaves the fluid at
// rest; with Laplacian (Koshizuka) walls the first-step pressure is 12 % low (measured).
TEST(Simulation, ExtrapolatedWallsGiveHydrostaticPressureInOneStep) {
  auto scene = loadScene(example("hydrostatic_tank"),
                         {"Geometry/Particle Spacing=0.025", "Time Stepping/Maximum Steps=1",
                          "Physics/Body Force/Ramp Time=0", "Pressure/Wall Pressure=Extrapolated",
                          "Linear Solver/Include=bicgstab-ilut.xml"});
  Simulation<2> sim(*scene.params);
  sim.step();
  const auto& ps = sim.particles();
  const double g = 9.81, rho = 1000.0, dt = sim.diagnostics().dt;
  double maxPressureError = 0.0, meanSpeed = 0.0;
  std::size_t interior = 0;
  for (std::size_t a = 0; a < ps.size(); ++a) {
    if (ps.kindOf(a) != ParticleKind::Fluid) continue;
    const double y = ps.x(a, 1), x = ps.x(a, 0);
    meanSpeed += std::hypot(ps.v(a, 0), ps.v(a, 1));
    if (y > 0.9 || x < 0.1 || x > 0.9) continue;
    ++interior;
    maxPressureError = std::max(maxPressureError, std::abs(ps.p(a) - rho * g * (1.0 - y)) / (rho * g));
  }
  meanSpeed /= ps.count(ParticleKind::Fluid);
  std::cout << "one step, extrapolated walls: max |p - rho g (H - y)| / (rho g H) = " << maxPressureError
            << " over " << interior << " particles; mean speed / (g dt) = " << meanSpeed / (g * dt) << "\n";
  EXPECT_LT(maxPressureError, 0.01);
  EXPECT_LT(meanSpeed, 0.02 * g * dt);
}

// Where the free surface meets a wall, the wall particles above the water are at ambient
// pressure. Pushing with the corner particle's own pressure (Dry Wall Gradient = Wall) throws it
// sideways off the wall at 6 % of g in the first step (measured at dx = 0.02, square lattice,
// Wendland C2, h = 1.5 dx); treated
// as air, like the missing neighbours above the surface, the sideways residual is 0.1 % of g
// (h = 2 dx: 8.7 % and 2 %).
TEST(Simulation, DryWallsAboveTheWaterDoNotPushTheSurfaceCorner) {
  auto cornerResidual = [](const std::string& dryWalls) {
    auto scene = loadScene(example("hydrostatic_tank"),
                           {"Geometry/Lattice=Square", "Kernel/Type=Wendland C2",
                            "Geometry/Blocks/Tank/Upper Corner={1.0, 1.2}",
                            "Kernel/Smoothing Length Factor=1.5", "Geometry/Blocks/Tank/Layers=3",
                            "Time Stepping/Maximum Steps=1", "Time Stepping/Mode=Fixed", "Time Stepping/Time Step=0.002",
                            "Physics/Body Force/Ramp Time=0", "Pressure/Dry Wall Gradient=" + dryWalls});
    Simulation<2> sim(*scene.params);
    sim.step();
    const auto& ps = sim.particles();
    const double g = 9.81, dt = sim.diagnostics().dt;
    double corner = 0.0;  // max |a_x| / g of the top-left and top-right particles: a = (u - 0) / dt
    for (std::size_t a = 0; a < ps.size(); ++a)
      if (ps.kindOf(a) == ParticleKind::Fluid && ps.x(a, 1) > 0.98 && (ps.x(a, 0) < 0.02 || ps.x(a, 0) > 0.98))
        corner = std::max(corner, std::abs(ps.v(a, 0)) / (g * dt));
    return corner;
  };
  const double air = cornerResidual("Air"), wall = cornerResidual("Wall");
  std::cout << "surface-corner sideways residual / g: dry walls as air " << air << ", as wall " << wall << "\n";
  EXPECT_LT(air, 0.005);
  EXPECT_GT(wall, 0.03);
}

TEST(Simulation, SettlingDampsTheFluidThenStartsFromRestAtTimeZero) {
  // Body force only, fixed dt = 0.03 s, 0.1 s of settling with tau = 0.05 s: the clock runs
  // -0.1, -0.07, -0.04, -0.01, then lands on 0; the gravity ramp (0.2 s) counts from -0.1.
  const double dt = 0.03, tau = 0.05, ramp = 0.2, g = 9.81, u0 = 0.5;
  auto scene = loadScene(example("hydrostatic_tank"),
                         {"Geometry/Particle Spacing=0.025", "Physics/Modules=Body Force",
                          "Physics/Body Force/Ramp Time=0.2", "Time Stepping/Mode=Fixed",
                          "Time Stepping/Time Step=0.03", "Time Stepping/Settling Time=0.1",
                          "Time Stepping/Settling Damping Time=0.05", "Time Stepping/End Time=0.06"});
  scene.params->sublist("Geometry").sublist("Blocks").sublist("Water").set(
      "Initial Velocity", Teuchos::Array<double>{std::initializer_list<double>{0.0, u0}});
  Simulation<2> sim(*scene.params);
  EXPECT_DOUBLE_EQ(sim.time(), -0.1);
  EXPECT_TRUE(sim.settling());
  const auto rampAt = [&](double t) { return 0.5 * (1.0 - std::cos(M_PI * (t + 0.1) / ramp)); };
  double v = u0, t = -0.1;
  for (int k = 0; k < 3; ++k) {
    sim.step();
    t += dt;
    v = (v - rampAt(t) * g * dt) * std::exp(-dt / tau);  // u* = u + dt g, then damped
    EXPECT_NEAR(sim.time(), t, 1e-14);
    EXPECT_NEAR(sim.particles().v(0, 1), v, 1e-12) << "step " << k + 1;
  }
  EXPECT_NE(v, 0.0);
  sim.step();  // lands on t = 0 exactly (dt = 0.01) and leaves the fluid at rest
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_FALSE(sim.settling());
  EXPECT_NEAR(sim.diagnostics().dt, 0.01, 1e-14);
  for (std::size_t a = 0; a < sim.particles().nOwned; ++a) ASSERT_EQ(sim.particles().v(a, 1), 0.0) << a;
  sim.step();  // no damping after t = 0
  EXPECT_NEAR(sim.particles().v(0, 1), -rampAt(dt) * g * dt, 1e-12);
  sim.step();
  EXPECT_TRUE(sim.finished());
}

// The elliptical-drop scene at rest (dx = 0.05) whose particles carry `deficit` too little mass,
// after one step of 1 ms with the given Density Relaxation and Clamp Fluid Suction; `inspect` reads
// the particles.
template <class F>
void afterOneStepOfAnExpandedDrop(double deficit, double alpha, bool clamp, F&& inspect) {
  auto scene = loadScene(example("elliptical_drop"),
                         {"Geometry/Particle Spacing=0.05", "Geometry/Blocks/Drop/Initial Strain Rate={0, 0}",
                          "Time Stepping/Time Step=0.001", "Time Stepping/Maximum Steps=1",
                          std::string("Pressure/Clamp Fluid Suction=") + (clamp ? "true" : "false"),
                          "Pressure/Density Relaxation=" + std::to_string(alpha)});
  Simulation<2> sim(*scene.params);
  auto& ps = sim.particles();
  for (std::size_t a = 0; a < ps.nOwned; ++a) ps.mass(a) *= 1.0 - deficit;
  sim.step();
  inspect(static_cast<const ParticleSet<2>&>(ps));
}

// Density Relaxation: a drop at rest whose particles carry 2 % too little volume for their
// spacing (Shepard sum S = 0.98 S0) contracts. Inside the full-support region the source is
// uniform, div u = -alpha/dt (1 - S/S0) = -D, so u_r = -D r / 2 there; without the term the drop
// stays at rest.
TEST(Simulation, DensityRelaxationContractsAnExpandedDropAtTheRequestedRate) {
  const double dt = 1e-3, deficit = 0.02;
  for (const double alpha : {0.0, 0.1}) {
    // The contraction is driven by tension: no clamp.
    afterOneStepOfAnExpandedDrop(deficit, alpha, false, [&](const ParticleSet<2>& ps) {
      const double D = alpha / dt * deficit;
      double maxSpeed = 0.0, worst = 0.0;
      int compared = 0;
      for (std::size_t a = 0; a < ps.nOwned; ++a) {
        const double x = ps.x(a, 0), y = ps.x(a, 1), r = std::hypot(x, y);
        maxSpeed = std::max(maxSpeed, std::hypot(ps.v(a, 0), ps.v(a, 1)));
        if (alpha == 0.0 || r < 0.1 || r > 0.5) continue;
        const double ur = (ps.v(a, 0) * x + ps.v(a, 1) * y) / r;
        worst = std::max(worst, std::abs(ur / (-0.5 * D * r) - 1.0));
        ++compared;
      }
      if (alpha == 0.0) {
        EXPECT_LT(maxSpeed, 1e-9);
      } else {
        EXPECT_GT(compared, 200);
        EXPECT_LT(worst, 0.05) << "u_r / (-D r / 2) - 1 at 0.1 < r < 0.5";
      }
    });
  }
}

// Clamp Fluid Suction clips negative fluid pressure before the gradient: the same contracting drop
// (a PPE solution p < 0 throughout) then gets no pressure force at all.
TEST(Simulation, ClampFluidSuctionRemovesTension) {
  for (const bool clamp : {false, true}) {
    afterOneStepOfAnExpandedDrop(0.02, 0.1, clamp, [&](const ParticleSet<2>& ps) {
      double maxSpeed = 0.0, minP = 0.0;
      for (std::size_t a = 0; a < ps.nOwned; ++a) {
        maxSpeed = std::max(maxSpeed, std::hypot(ps.v(a, 0), ps.v(a, 1)));
        minP = std::min(minP, ps.p(a));
      }
      if (clamp) {
        EXPECT_EQ(minP, 0.0);
        EXPECT_LT(maxSpeed, 1e-12);
      } else {
        EXPECT_LT(minP, 0.0);
        EXPECT_GT(maxSpeed, 1e-3);
      }
    });
  }
}

// Every loop is a gather over the owned particles (no atomics, no thread-ordered sums), so 1 and 2
// OpenMP threads take the same steps: after whole steps of the dam break, of the Greenhow & Lin
// entry (a body: force and torque summed over its particles) and of a spinning sphere entering a 3D
// tank, positions, velocities and pressures agree to the solver tolerance (1e-8 relative residual;
// measured: identical in 2D; 8e-11 in the pressure of the 3D sphere after 10 steps, which two
// 1-thread runs in one process differ by too: its Ifpack2 Chebyshev starts its power iteration from
// a random vector).
template <int Dim>
void expectSameStepsOnOneAndTwoThreads(const std::string& path, const std::vector<std::string>& overrides, int steps) {
  const int threads = omp_get_max_threads();
  std::vector<ParticleSet<Dim>> results;
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    Simulation<Dim> sim(*loadScene(path, overrides).params);
    for (int i = 0; i < steps; ++i) sim.step();
    results.push_back(sim.particles());
  }
  omp_set_num_threads(threads);
  const auto &a = results[0], &b = results[1];
  ASSERT_EQ(a.size(), b.size());
  auto worst = [&](auto field, int comps) {
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int d = 0; d < comps; ++d) {
        diff = std::max(diff, std::abs(field(a, i, d) - field(b, i, d)));
        scale = std::max(scale, std::abs(field(a, i, d)));
      }
    return scale > 0.0 ? diff / scale : diff;
  };
  const double dx = worst([](const ParticleSet<Dim>& s, std::size_t i, int d) { return s.x(i, d); }, Dim);
  const double dv = worst([](const ParticleSet<Dim>& s, std::size_t i, int d) { return s.v(i, d); }, Dim);
  const double dp = worst([](const ParticleSet<Dim>& s, std::size_t i, int) { return s.p(i); }, 1);
  std::cout << path << ": 1 vs 2 threads after " << steps << " steps: " << dx << " (x), " << dv << " (v), " << dp
            << " (p)\n";
  EXPECT_LE(dx, 1e-8) << path;
  EXPECT_LE(dv, 1e-8) << path;
  EXPECT_LE(dp, 1e-8) << path;
}

TEST(Simulation, OneAndTwoThreadsGiveTheSameSteps) {
  expectSameStepsOnOneAndTwoThreads<2>(example("dam_break"), {"Geometry/Particle Spacing=0.0073"}, 20);
  expectSameStepsOnOneAndTwoThreads<2>(example("greenhow_lin"), {"Geometry/Particle Spacing=0.01"}, 20);
  expectSameStepsOnOneAndTwoThreads<3>(std::string(PLUNGE_SOURCE_DIR) + "/test/data/sphere_drop3d.xml",
                                       {}, 10);
}
