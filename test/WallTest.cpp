// Walls are Shapes (physics/Wall.hpp): a box tank with open faces and a circular tank answer the
// distance, normal, extent and particle questions of the modules; water at rest in a circular tank
// is hydrostatic.
#include "io/Scene.hpp"
#include "physics/Simulation.hpp"
#include "physics/Wall.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace plunge;

namespace {
std::string example(const std::string& name) {
  return std::string(PLUNGE_SOURCE_DIR) + "/examples/" + name + "/scene.xml";
}
// The hydrostatic tank (1 m x 1 m open box, Layers 4) on a square lattice of dx, with overrides.
SceneInput tank(double dx, std::vector<std::string> sets = {}) {
  sets.push_back("Geometry/Particle Spacing=" + std::to_string(dx));
  sets.push_back("Geometry/Lattice=Square");
  return loadScene(example("hydrostatic_tank"), sets);
}
}  // namespace

TEST(Wall, AnOpenTopBoxMeasuresDistanceToItsWalledFacesOnly) {
  const auto walls = sceneWalls<2>(*tank(0.05).params);
  ASSERT_EQ(walls.size(), 1u);
  const auto& w = walls[0];  // [0, 1] x [0, 1], walled left, right, bottom
  const double inside[2] = {0.3, 0.9}, above[2] = {0.5, 1.5}, wallSide[2] = {-0.1, 0.5}, corner[2] = {-0.03, -0.04};
  EXPECT_DOUBLE_EQ(w.fluidDistance(inside), 0.3);   // the left face, not the open top 0.1 away
  EXPECT_DOUBLE_EQ(w.fluidDistance(above), 0.5);    // above the open top: still the fluid side
  EXPECT_DOUBLE_EQ(w.fluidDistance(wallSide), -0.1);
  EXPECT_NEAR(w.fluidDistance(corner), -0.05, 1e-15);  // Euclidean to the corner
  const auto n = w.inwardNormal(corner);
  EXPECT_NEAR(n[0], 0.6, 1e-15);
  EXPECT_NEAR(n[1], 0.8, 1e-15);
  EXPECT_TRUE(w.holds(inside));
  EXPECT_FALSE(w.holds(above));  // the fluid side of a wall particle's support ends at the box
  EXPECT_TRUE(w.alongside(wallSide, 0.0));
  const double overTheTop[2] = {-0.1, 1.2};  // splash beyond the left wall, above it: not a crossing
  EXPECT_FALSE(w.alongside(overTheTop, 0.05));
  // Its particles are the box's wall layers.
  BoxFaces<2> faces = {{{true, true}, {true, false}}};
  EXPECT_EQ(w.particles(Lattice::square(0.05)).size(),
            wallLayers<2>({0.0, 0.0}, {1.0, 1.0}, 0.05, 4, faces).size());
}

TEST(Wall, ACircularTankIsWalledAllRoundAtTheLayersDepth) {
  const double dx = 0.02, R = 0.5;
  auto scene = tank(dx, {"Geometry/Blocks/Tank/Shape=Ellipsoid", "Geometry/Blocks/Tank/Centre={0.5, 0.5}",
                         "Geometry/Blocks/Tank/Semi-Axes={0.5, 0.5}"});
  const auto w = sceneWalls<2>(*scene.params).at(0);
  const auto pts = w.particles(Lattice::square(dx));
  // Every particle in the band 0 <= d < 4 dx outside the circle, and as many as its area holds (to
  // the lattice's staircase: one row of particles along the perimeter each way).
  for (const auto& p : pts) {
    const double r = std::hypot(p[0] - 0.5, p[1] - 0.5);
    EXPECT_GE(r, R);
    EXPECT_LT(r, R + 4 * dx);
  }
  const double band = M_PI * (std::pow(R + 4 * dx, 2) - R * R) / (dx * dx), perimeter = 2 * M_PI * R / dx;
  EXPECT_NEAR(static_cast<double>(pts.size()), band, perimeter);
  const double centre[2] = {0.5, 0.5}, right[2] = {1.05, 0.5};
  EXPECT_DOUBLE_EQ(w.fluidDistance(centre), R);
  EXPECT_NEAR(w.fluidDistance(right), -0.05, 1e-15);
  EXPECT_NEAR(w.inwardNormal(right)[0], -1.0, 1e-15);
  EXPECT_TRUE(w.alongside(right, 0.0));
  const double far[2] = {1.5, 0.5};
  EXPECT_FALSE(w.alongside(far, 4 * dx));
}

// Water in the lower half of a circular tank (R = 0.5 m, the hydrostatic tank's lattice and walls):
// the fluid block is clipped to the container, and with the hydrostatically consistent
// (extrapolated) walls the first step's pressure is rho g (H - y) up to the method's surface level
// (a constant: the free surface sits a fraction of a spacing above the block's top; 0.52 dx here, the
// same in a box tank). Tolerances: the pressure varies from rho g (H - y) by less than 5 % of
// rho g dx across the water beyond a kernel support from the surface (a hydrostatic gradient), and
// it is the box tank's to the same 5 %: a curved wall does not change the interior.
TEST(Wall, WaterInACircularTankIsHydrostatic) {
  const double dx = 0.025, R = 0.5, H = 0.5, g = 9.81, rho = 1000.0;
  auto firstStep = [&](const std::string& shape) {
    auto scene = loadScene(example("hydrostatic_tank"),
                           {"Geometry/Particle Spacing=0.025", "Geometry/Blocks/Tank/Shape=" + shape,
                            "Geometry/Blocks/Tank/Centre={0.5, 0.5}", "Geometry/Blocks/Tank/Semi-Axes={0.5, 0.5}",
                            "Geometry/Blocks/Water/Upper Corner={1.0, 0.5}", "Time Stepping/Maximum Steps=1",
                            "Physics/Body Force/Ramp Time=0", "Time Stepping/Settling Time=0"});
    auto sim = std::make_unique<Simulation<2>>(*scene.params);
    sim->step();
    return sim;
  };
  const auto circle = firstStep("Ellipsoid"), box = firstStep("Box");
  const auto& ps = circle->particles();
  const auto& pb = box->particles();
  std::size_t fluid = 0, interior = 0;
  double lo = 1e300, hi = -1e300, maxDiff = 0.0;
  for (std::size_t a = 0; a < ps.size(); ++a) {
    if (ps.kindOf(a) != ParticleKind::Fluid) continue;
    ++fluid;
    const double x = ps.x(a, 0), y = ps.x(a, 1), r = std::hypot(x - 0.5, y - 0.5);
    EXPECT_LT(r, R) << "fluid made beyond the wall";
    if (y > H - 4 * dx) continue;  // a support below the surface
    ++interior;
    const double offset = (ps.p(a) - rho * g * (H - y)) / (rho * g * dx);
    lo = std::min(lo, offset);
    hi = std::max(hi, offset);
    for (std::size_t b = 0; b < pb.size(); ++b)  // the same lattice point in the box tank
      if (pb.kindOf(b) == ParticleKind::Fluid && std::hypot(pb.x(b, 0) - x, pb.x(b, 1) - y) < 0.1 * dx)
        maxDiff = std::max(maxDiff, std::abs(ps.p(a) - pb.p(b)) / (rho * g * dx));
  }
  std::cout << "circular tank, one step: (p - rho g (H - y)) / (rho g dx) from " << lo << " to " << hi
            << " over " << interior << " particles; max |p - p_box| = " << maxDiff << " rho g dx\n";
  EXPECT_NEAR(static_cast<double>(fluid), 0.5 * M_PI * R * R / (dx * dx), M_PI * R / dx);
  EXPECT_GT(interior, 100u);
  EXPECT_LT(hi - lo, 0.05);
  EXPECT_LT(maxDiff, 0.05);
}
