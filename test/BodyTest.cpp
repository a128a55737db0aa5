// Rigid bodies: the shape abstraction (signed distance, normals, layouts and their mass
// properties), the body's own integration (free flight is exact for the predictor-corrector), the
// exact exchange of momentum with the fluid, and the set-up checks of a Kind = Body block.
#include "core/Shape.hpp"
#include "io/Scene.hpp"
#include "physics/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <iostream>
#include <string>

using namespace plunge;

namespace {
std::string data(const std::string& name) { return std::string(PLUNGE_SOURCE_DIR) + "/test/data/" + name; }
std::string example(const std::string& name) {
  return std::string(PLUNGE_SOURCE_DIR) + "/examples/" + name + "/scene.xml";
}

Shape<2> ellipse(double a, double b) { return {ShapeType::Ellipsoid, {a, b}}; }

double total(const std::vector<LayoutPoint<2>>& pts, int power) {
  double s = 0.0;
  for (const auto& p : pts) s += p.volume * std::pow(p.x[0] * p.x[0] + p.x[1] * p.x[1], power / 2.0);
  return s;
}
}  // namespace

TEST(Shape, SignedDistanceOfCircleBoxAndEllipse) {
  const Shape<2> circle = ellipse(0.5, 0.5), box{ShapeType::Box, {1.0, 0.5}};
  EXPECT_DOUBLE_EQ(circle.signedDistance({1.0, 0.0}), 0.5);
  EXPECT_DOUBLE_EQ(circle.signedDistance({0.0, 0.0}), -0.5);
  EXPECT_DOUBLE_EQ(box.signedDistance({2.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(box.signedDistance({0.0, 0.1}), -0.4);
  EXPECT_DOUBLE_EQ(box.signedDistance({2.0, 1.5}), std::sqrt(2.0));
  const auto nb = box.outwardNormal({0.2, -0.45});
  EXPECT_DOUBLE_EQ(nb[0], 0.0);
  EXPECT_DOUBLE_EQ(nb[1], -1.0);

  // Ellipse 2 x 1: points at distance d along the normal of a surface point, inside (d > -r_min,
  // r_min = b^2 / a = 0.5) and outside, in every quadrant.
  const Shape<2> e = ellipse(2.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 24; ++k) {
    const double t = 2.0 * M_PI * (k + 0.3) / 24;
    const Vec<2> s{2.0 * std::cos(t), std::sin(t)};
    Vec<2> n{s[0] / 4.0, s[1] / 1.0};
    const double len = std::hypot(n[0], n[1]);
    n = {n[0] / len, n[1] / len};
    for (double d : {-0.4, -0.1, 0.0, 0.3, 1.5}) {
      const Vec<2> x{s[0] + d * n[0], s[1] + d * n[1]};
      worst = std::max(worst, std::abs(e.signedDistance(x) - d));
      const auto m = e.outwardNormal(x);
      worst = std::max(worst, std::hypot(m[0] - n[0], m[1] - n[1]));
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(e.signedDistance({0.0, 0.0}), -1.0, 1e-12);
}

TEST(Shape, ConformingLayoutCarriesTheExactAreaAndFollowsTheSurface) {
  const double R = 0.5, dx = 0.05;
  const Shape<2> circle = ellipse(R, R);
  const auto pts = circle.conformingLayout(dx, 4);
  const double area = total(pts, 0), I = total(pts, 2);
  EXPECT_NEAR(area, M_PI * R * R, 1e-12);
  Vec<2> com{};
  for (const auto& p : pts)
    for (int d = 0; d < 2; ++d) com[d] += p.volume * p.x[d] / area;
  EXPECT_LT(std::hypot(com[0], com[1]), 1e-12 * R);
  // The outer ring lies on the circle of radius R - dx/2, one particle per spacing.
  int outer = 0;
  for (const auto& p : pts)
    if (std::abs(std::hypot(p.x[0], p.x[1]) - (R - 0.5 * dx)) < 1e-9) ++outer;
  EXPECT_EQ(outer, std::lround(2 * M_PI * (R - 0.5 * dx) / dx));
  // Second moment (point masses): the ring quadrature misses O(dx^2) of each band's own moment.
  const double exact = M_PI * std::pow(R, 4) / 2;
  std::cout << "conforming circle R/dx = " << R / dx << ": " << pts.size() << " particles, area error "
            << area / (M_PI * R * R) - 1 << ", point-mass second moment error " << I / exact - 1 << "\n";
  EXPECT_LT(std::abs(I / exact - 1), 2.0 * std::pow(dx / R, 2));

  // An ellipse of aspect ratio 2 keeps its area too.
  const Shape<2> e = ellipse(0.4, 0.2);
  EXPECT_NEAR(total(e.conformingLayout(dx, 4), 0), M_PI * 0.4 * 0.2, 1e-12);
}

// A sphere's conforming layout: shells at depths (k + 1/2) dx with one particle per dx^2 of their
// area, the exact volume, the centre of mass at the centre, the point-mass inertia within the ring
// quadrature's O(dx^2), every shell particle's nearest neighbour within 25 % of dx (the golden
// spiral is uniform to that) and no two particles closer than half a spacing.
TEST(Shape, ConformingSphereIsShellsAtTheSpacing) {
  const double R = 0.5, dx = 0.05;
  const Shape<3> sphere{ShapeType::Ellipsoid, {R, R, R}};
  const auto pts = sphere.conformingLayout(dx, 4);
  double volume = 0.0, I = 0.0;
  Vec<3> com{};
  for (const auto& p : pts) {
    volume += p.volume;
    I += p.volume * (p.x[0] * p.x[0] + p.x[1] * p.x[1]);
    for (int d = 0; d < 3; ++d) com[d] += p.volume * p.x[d];
  }
  EXPECT_NEAR(volume, 4.0 * M_PI / 3.0 * R * R * R, 1e-12);
  EXPECT_LT(std::hypot(com[0], com[1], com[2]) / volume, 1e-3 * dx);
  const double exact = 8.0 * M_PI / 15.0 * std::pow(R, 5);  // integral of x^2 + y^2 over the ball
  std::cout << "conforming sphere R/dx = " << R / dx << ": " << pts.size() << " particles, point-mass "
            << "moment error " << I / exact - 1 << "\n";
  EXPECT_LT(std::abs(I / exact - 1), 2.0 * std::pow(dx / R, 2));
  int outer = 0;
  for (const auto& p : pts) {
    const double r = std::hypot(p.x[0], p.x[1], p.x[2]);
    outer += std::abs(r - (R - 0.5 * dx)) < 1e-9;
    double nearest = 1e9;
    for (const auto& q : pts)
      if (&q != &p) nearest = std::min(nearest, std::hypot(p.x[0] - q.x[0], p.x[1] - q.x[1], p.x[2] - q.x[2]));
    ASSERT_GT(nearest, 0.5 * dx) << "overlap at r = " << r;
    if (r > R - 4 * dx) {
      ASSERT_GT(nearest, 0.75 * dx) << "shell particle at r = " << r;
      ASSERT_LT(nearest, 1.25 * dx) << "shell particle at r = " << r;
    }
  }
  EXPECT_EQ(outer, std::lround(4 * M_PI * std::pow(R - 0.5 * dx, 2) / (dx * dx)));
  EXPECT_THROW((Shape<3>{ShapeType::Ellipsoid, {R, R, 0.5 * R}}.conformingLayout(dx, 4)), std::invalid_argument);
}

TEST(Shape, LatticeLayoutIsAStaircaseWithinHalfASpacing) {
  const double R = 0.5, dx = 0.05;
  const auto pts = ellipse(R, R).latticeLayout(Lattice::square(dx));
  // Every lattice point inside, none outside: the area error is bounded by the perimeter times dx/2.
  const double err = std::abs(total(pts, 0) / (M_PI * R * R) - 1);
  std::cout << "lattice circle R/dx = " << R / dx << ": " << pts.size() << " particles, area error " << err << "\n";
  EXPECT_LT(err, (2 * M_PI * R * 0.5 * dx) / (M_PI * R * R));
  for (const auto& p : pts) EXPECT_LT(std::hypot(p.x[0], p.x[1]), R);
}

// Away from the fluid the body is a projectile: the predictor-corrector integrates constant
// gravity exactly (R^{n+1} = R^n + dt (V^n + V^{n+1}) / 2) and a constant spin to round-off.
TEST(RigidBody, FreeFlightIsExact) {
  const auto scene = loadScene(data("body_free_fall.xml"), {"Time Stepping/Maximum Steps=100"});
  Simulation<2> sim(*scene.params);
  ASSERT_EQ(sim.bodies().size(), 1u);
  const Vec3 X0 = sim.bodies()[0].X;
  while (!sim.finished()) sim.step();
  const auto& b = sim.bodies()[0];
  const double t = sim.time(), g = -9.81;
  EXPECT_NEAR(t, 0.1, 1e-12);
  EXPECT_NEAR(b.X[0], X0[0] + 1.0 * t, 1e-12);
  EXPECT_NEAR(b.X[1], X0[1] + 2.0 * t + 0.5 * g * t * t, 1e-12);
  EXPECT_NEAR(b.V[1], 2.0 + g * t, 1e-12);
  EXPECT_NEAR(b.Omega[2], 5.0, 1e-12);
  EXPECT_NEAR(b.q.angleZ(), 5.0 * t, 1e-12);
  EXPECT_NEAR(b.force[1], 0.0, 1e-12);  // no fluid within reach
  // Its particles moved with it, rigidly: each at X + R(angle) (its offset at the start).
  const auto& ps = sim.particles();
  const double c = std::cos(5.0 * t), s = std::sin(5.0 * t);
  double worst = 0.0;
  for (std::size_t k : sim.bodies().members(0)) {
    const Vec3& l = b.offset(ps, k);
    worst = std::max(worst, std::abs(ps.x(k, 0) - (b.X[0] + c * l[0] - s * l[1])));
    worst = std::max(worst, std::abs(ps.v(k, 1) - (b.V[1] + 5.0 * (c * l[0] - s * l[1]))));
  }
  EXPECT_LT(worst, 1e-12);
}

// Body + fluid linear momentum in a periodic box without gravity: the body receives exactly the
// opposite of each pressure and viscous pair term the fluid gets from it, and the symmetric
// gradient and the Morris viscosity are antisymmetric between fluid pairs, so the total is
// constant to round-off whatever the solver's tolerance.
// With the Added Mass Stabilisation c > 0 the body's momentum lags the exchanged impulse by
// m~ dt (A^N - A^0), m~ = c max(0, rho_w / rho_b - 1) M (physics/RigidBodies.cpp): bounded by that.
class Coupling : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(Coupling, MomentumIsConserved) {
  const auto [coupling, c] = GetParam();
  const auto scene = loadScene(data("body_periodic_box.xml"), {"Rigid Bodies/Pressure Coupling=" + coupling,
                                                               "Rigid Bodies/Added Mass Stabilisation=" + std::to_string(c)});
  Simulation<2> sim(*scene.params);
  auto momentum = [&] {
    const auto& ps = sim.particles();
    Vec3 P = sim.bodies()[0].V;
    for (int d = 0; d < 3; ++d) P[d] *= sim.bodies()[0].mass;
    for (std::size_t a = 0; a < ps.nOwned; ++a)
      if (ps.kindOf(a) == ParticleKind::Fluid)
        for (int d = 0; d < 2; ++d) P[d] += ps.mass(a) * ps.v(a, d);
    return P;
  };
  const Vec3 P0 = momentum(), V0 = sim.bodies()[0].V;
  while (!sim.finished()) sim.step();
  const Vec3 P = momentum(), V = sim.bodies()[0].V;
  const double scale = std::hypot(P0[0], P0[1]);
  std::cout << "body + fluid momentum after " << sim.stepCount() << " steps: (" << P[0] << ", " << P[1]
            << ") from (" << P0[0] << ", " << P0[1] << "); body velocity (" << V[0] << ", " << V[1] << ") from ("
            << V0[0] << ", " << V0[1] << ")\n";
  const auto& b = sim.bodies()[0];
  const double lag = c * std::max(0.0, 1000.0 / b.spec.density - 1.0) * b.mass * 1e-3 * std::hypot(b.A[0], b.A[1]);
  EXPECT_LE(std::hypot(P[0] - P0[0], P[1] - P0[1]), lag * (1 + 1e-9) + 1e-11 * scale);
  // The exchange is real: the body has given a good part of its momentum to the water.
  EXPECT_LT(V[0], 0.9 * V0[0]);
}
INSTANTIATE_TEST_SUITE_P(RigidBody, Coupling,
                         ::testing::Combine(::testing::Values("Solid", "Passive Fluid"), ::testing::Values(0.0, 1.0)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param) == "Solid" ? "Solid" : "PassiveFluid") +
                                  (std::get<1>(info.param) > 0 ? "Stabilised" : "Explicit");
                         });

TEST(RigidBody, SetUpRefusesBodiesThatDoNotFit) {
  auto expectRefused = [](const std::vector<std::string>& overrides, const std::string& part) {
    const auto scene = loadScene(example("greenhow_lin"), overrides);
    try {
      Simulation<2> sim(*scene.params);
      ADD_FAILURE() << "accepted: " << part;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("Geometry/Blocks/Cylinder"), std::string::npos) << msg;
      EXPECT_NE(msg.find(part), std::string::npos) << msg;
    }
  };
  expectRefused({"Geometry/Blocks/Cylinder/Centre={0.03, 0.355}"}, "overlaps a wall");
  expectRefused({"Geometry/Blocks/Cylinder/Centre={0.5, 1.17}"}, "outside the Domain");
  expectRefused({"Geometry/Blocks/Cylinder/Semi-Axes={0.055, 0.006}"}, "thinner than the kernel support");
  // Two bodies on top of each other.
  const auto two = loadScene(std::string(PLUNGE_SOURCE_DIR) + "/examples/body_stress/two_cylinders.xml",
                             {"Geometry/Blocks/Right/Centre={0.45, 0.355}"});
  try {
    Simulation<2> sim(*two.params);
    ADD_FAILURE() << "accepted two overlapping bodies";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps the body 'Right'"), std::string::npos) << e.what();
  }
}

// Equivalent Entry Speed: a body spinning at 40 rad/s enters with the kinetic energy of the
// non-spinning one at U = 2.955 m/s, translation + rotation from its own particles' mass and inertia
// (the paper's spin cases), along the Initial Velocity's direction; a spin with more energy than
// that is refused.
TEST(RigidBody, EquivalentEntrySpeedGivesTheNonSpinningBodysEnergy) {
  const double U = 2.955;
  const auto scene = loadScene(example("greenhow_lin"), {"Geometry/Blocks/Cylinder/Initial Angular Velocity={40}",
                                                         "Geometry/Blocks/Cylinder/Equivalent Entry Speed=2.955"});
  Simulation<2> sim(*scene.params);
  const auto& b = sim.bodies()[0];
  const double energy = b.translationalEnergy() + b.rotationalEnergy();
  EXPECT_NEAR(energy, 0.5 * b.mass * U * U, 1e-12 * energy);
  EXPECT_EQ(b.V[0], 0.0);
  EXPECT_LT(b.V[1], 0.0);
  EXPECT_GT(b.V[1], -U);
  EXPECT_DOUBLE_EQ(b.Omega[2], 40.0);
  const auto tooFast = loadScene(example("greenhow_lin"), {"Geometry/Blocks/Cylinder/Initial Angular Velocity={40}",
                                                           "Geometry/Blocks/Cylinder/Equivalent Entry Speed=1.0"});
  try {
    Simulation<2> refused(*tooFast.params);
    ADD_FAILURE() << "accepted a spin with more energy than the equivalent speed gives";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Geometry/Blocks/Cylinder: Equivalent Entry Speed"), std::string::npos) << e.what();
  }
}

// Fixed Degrees Of Freedom hold those velocity components at their initial value while the others
// respond to the fluid: "x rotation" in the periodic box leaves only the vertical motion free.
TEST(RigidBody, FixedDegreesOfFreedomKeepTheirInitialVelocity) {
  const auto scene = loadScene(data("body_periodic_box.xml"), {"Geometry/Blocks/Body/Fixed Degrees Of Freedom=x rotation",
                                                               "Time Stepping/Maximum Steps=20"});
  Simulation<2> sim(*scene.params);
  while (!sim.finished()) sim.step();
  const auto& b = sim.bodies()[0];
  EXPECT_EQ(b.V[0], 0.5);
  EXPECT_EQ(b.Omega[2], 3.0);
  EXPECT_LT(b.V[1], 0.19);  // the free component lost momentum to the water
  EXPECT_NE(b.force[0], 0.0);  // the fluid does push along the held axis
}

// A body lighter than the water (density 200) under water: its added mass exceeds its mass, so
// the explicit coupling's force alternates from step to step and grows (the fluid reacts a step
// late to the body's acceleration); the added-mass stabilisation keeps it smooth. Measured over
// steps 20-80 as the largest step-to-step change of the fluid's vertical force, against the
// buoyancy rho g V.
TEST(RigidBody, LightBodyUnderWaterIsStableWithTheAddedMassStabilisation) {
  auto jitter = [](double c) {
    const auto scene = loadScene(std::string(PLUNGE_SOURCE_DIR) + "/examples/body_stress/light_box.xml",
                                 {"Geometry/Particle Spacing=0.01", "Time Stepping/Maximum Steps=80",
                                  "Rigid Bodies/Added Mass Stabilisation=" + std::to_string(c)});
    Simulation<2> sim(*scene.params);
    double previous = 0.0, worst = 0.0;
    while (!sim.finished()) {
      sim.step();
      const double fy = sim.bodies()[0].force[1];
      if (sim.stepCount() > 20) worst = std::max(worst, std::abs(fy - previous));
      previous = fy;
    }
    const double buoyancy = 1000.0 * 9.81 * sim.bodies()[0].mass / 200.0;
    return worst / buoyancy;
  };
  const double stabilised = jitter(1.0), explicitCoupling = jitter(0.0);
  std::cout << "largest step-to-step change of the force / buoyancy: " << stabilised << " stabilised, "
            << explicitCoupling << " explicit\n";
  EXPECT_LT(stabilised, 0.1);
  EXPECT_GT(explicitCoupling, 0.5);  // the instability the stabilisation removes
}

// The 3D path end to end: a spinning sphere (lattice layout) dropped into a small tank. After 30
// steps it is in the water: the fluid pushes it up (it falls slower than in free flight), its
// spin axis stays where it was (the pressure of a sphere has no torque about its centre: the spin
// changes by viscosity only, here by under 5 %), and its orientation quaternion stays a unit one.
TEST(RigidBody, SphereEntersWaterIn3D) {
  const auto scene = loadScene(data("sphere_drop3d.xml"), {"Time Stepping/Maximum Steps=30"});
  Simulation<3> sim(*scene.params);
  while (!sim.finished()) sim.step();
  const auto& b = sim.bodies()[0];
  const double t = sim.time();
  EXPECT_GT(b.force[2], 0.0);
  EXPECT_GT(b.V[2], -1.0 - 9.81 * t + 0.05);  // decelerated by the water
  EXPECT_NEAR(b.Omega[0], 3.0, 0.15);
  EXPECT_NEAR(b.Omega[2], 4.0, 0.2);
  EXPECT_NEAR(b.q.w * b.q.w + b.q.x * b.q.x + b.q.y * b.q.y + b.q.z * b.q.z, 1.0, 1e-12);
  std::cout << "sphere after " << sim.stepCount() << " steps (t = " << t << " s): vz = " << b.V[2]
            << " m/s (free flight " << -1.0 - 9.81 * t << "), fz = " << b.force[2] << " N, omega = (" << b.Omega[0]
            << ", " << b.Omega[1] << ", " << b.Omega[2] << ")\n";
}
