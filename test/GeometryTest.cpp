// Geometry generators: counts, spacing, and wall layers on the same lattice as the fluid.
#include "core/Geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace plunge;

TEST(Geometry, BoxFillCountAndPlacement) {
  const auto pts = fillBox<2>({0.0, 0.0}, {1.0, 0.5}, 0.1);
  ASSERT_EQ(pts.size(), 50u);
  EXPECT_NEAR(pts.front()[0], 0.05, 1e-12);
  EXPECT_NEAR(pts.back()[1], 0.45, 1e-12);
  EXPECT_EQ(fillBox<3>({0, 0, 0}, {0.2, 0.3, 0.4}, 0.1).size(), 24u);
  EXPECT_THROW(fillBox<2>({0.0, 0.0}, {1.05, 1.0}, 0.1), std::invalid_argument);
  EXPECT_THROW(fillBox<2>({0.0, 0.0}, {1.0, 1.0}, -0.1), std::invalid_argument);
}

TEST(Geometry, CircleAndSphereVolumes) {
  const double dx = 0.01;
  const auto disc = fillEllipsoid<2>({0.3, -0.2}, {1.0, 1.0}, dx);
  EXPECT_NEAR(disc.size() * dx * dx, M_PI, 2e-3 * M_PI);
  for (const auto& p : disc) EXPECT_LT(std::hypot(p[0] - 0.3, p[1] + 0.2), 1.0);
  const auto ellipse = fillEllipsoid<2>({0.0, 0.0}, {2.0, 0.5}, dx);
  EXPECT_NEAR(ellipse.size() * dx * dx, M_PI, 3e-3 * M_PI);
  const auto ball = fillEllipsoid<3>({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 0.04);
  EXPECT_NEAR(ball.size() * std::pow(0.04, 3), 4.0 / 3.0 * M_PI, 5e-3 * 4.0 / 3.0 * M_PI);
}

TEST(Geometry, WallLayersAroundAnOpenTank) {
  const double dx = 0.1;
  BoxFaces<2> faces = {{{true, true}, {true, false}}};  // left, right, bottom; open top
  const auto walls = wallLayers<2>({0.0, 0.0}, {1.0, 0.8}, dx, 3, faces);
  // (10 + 2*3) * 3 bottom + 2 * 3 * 8 sides
  EXPECT_EQ(walls.size(), 16u * 3 + 2 * 3 * 8);
  const auto fluid = fillBox<2>({0.0, 0.0}, {1.0, 0.8}, dx);
  std::set<std::pair<long, long>> cells;
  for (const auto& p : fluid) cells.insert({std::lround(p[0] / dx * 2), std::lround(p[1] / dx * 2)});
  for (const auto& p : walls) {
    EXPECT_TRUE(cells.insert({std::lround(p[0] / dx * 2), std::lround(p[1] / dx * 2)}).second)
        << "wall particle overlaps another particle";
    EXPECT_LT(p[1], 0.8);
    EXPECT_GT(p[0], -0.3);
  }
  BoxFaces<3> closed;
  for (auto& f : closed) f = {true, true};
  EXPECT_EQ(wallLayers<3>({0, 0, 0}, {0.2, 0.2, 0.2}, dx, 1, closed).size(), 64u - 8u);
  EXPECT_THROW(wallLayers<2>({0.0, 0.0}, {1.0, 0.8}, dx, 0, faces), std::invalid_argument);
}
