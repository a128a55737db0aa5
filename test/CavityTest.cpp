// core/Cavity.hpp on particle sets whose cavity is known: water in [0, 1]^2 (surface y = 1) with a
// body disc (R = 0.1 at (0.5, 0.5)) at the bottom of an air channel 0.1 wide up to the surface;
// then the same channel closed by a water plug (a sealed cavity). With the boundary correction
// (core/Cavity.hpp) the measured areas may differ from the exact ones by the boundary's length times
// half a cell (whether a cell on the boundary counts), lengths by a cell.
#include "core/Cavity.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace plunge;

namespace {
constexpr double dx = 0.01, R = 0.1;

bool inChannel(double x, double y, double plugLo, double plugHi) {
  return std::abs(x - 0.5) < 0.05 && y > 0.5 && !(y > plugLo && y < plugHi);
}

// Water with the disc and the channel (a plug of water between plugLo and plugHi), plus two drops:
// a splash at (0.1, 1.2) and a central jet drop at (0.5, 1.1).
// With `pocket`, an air pocket 0.05 x 0.05 at (0.1 .. 0.15, 0.2 .. 0.25) away from the body.
ParticleSet<2> scene(double plugLo, double plugHi, bool pocket = false) {
  std::vector<Vec<2>> water, disc;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      if (pocket && x > 0.1 && x < 0.15 && y > 0.2 && y < 0.25) continue;
      if (std::hypot(x - 0.5, y - 0.5) < R) disc.push_back({x, y});
      else if (!inChannel(x, y, plugLo, plugHi)) water.push_back({x, y});
    }
  water.push_back({0.1, 1.2});
  water.push_back({0.5, 1.1});
  ParticleBuilder<2> b;
  b.add(water, ParticleKind::Fluid, 1000.0, dx);
  b.add(disc, ParticleKind::Body, 1000.0, dx, 0);
  return b.build();
}

CavitySettings<2> settings() {
  CavitySettings<2> s;
  s.lo = {0.0, 0.0};
  s.hi = {1.0, 1.5};
  s.surfaceLevel = 1.0;
  s.cell = 0.5 * dx;
  s.wetRadius = dx;
  s.spacing = dx;
  return s;
}
}  // namespace

TEST(Cavity, AnOpenChannelToTheBodyIsAnOpenCavity) {
  const auto m = measureCavity<2>(scene(2.0, 2.0), settings(), {0.5, 0.5}, R);
  // The channel above the disc: 0.1 wide from the disc's top (y = 0.6 on the axis, 0.587 at the
  // channel's sides) to the surface.
  const double area = 0.1 * 0.4 + 0.1 * 0.0065, perimeter = 2 * 0.41 + 0.1;
  std::cout << "open channel: area " << m.openVolume << " (exact " << area << "), width " << m.width << ", bottom "
            << m.bottom << ", splash " << m.splash << ", jet " << m.jet << "\n";
  EXPECT_NEAR(m.openVolume, area, perimeter * 0.25 * dx);
  EXPECT_TRUE(m.connected);
  EXPECT_EQ(m.attachedVolume, 0.0);
  EXPECT_EQ(m.bubbles, 0);
  EXPECT_NEAR(m.width, 0.1, 0.5 * dx);
  EXPECT_NEAR(m.bottom, 0.413, 0.5 * dx);
  EXPECT_DOUBLE_EQ(m.splash, 0.2);
  EXPECT_NEAR(m.jet, 0.1, 1e-12);
  EXPECT_NEAR(m.raisedVolume, 2 * dx * dx, 1e-15);              // the two drops
  EXPECT_NEAR(m.axisLevel, 0.6 - 1.0, 0.5 * dx);                // open: the disc's top
  EXPECT_NEAR(m.bodyBelow, M_PI * R * R, 2 * M_PI * R * dx / 2);  // the disc, to its staircase
}

TEST(Cavity, APluggedChannelIsASealedBubbleAttachedToTheBody) {
  const auto m = measureCavity<2>(scene(0.8, 0.9), settings(), {0.5, 0.5}, R);
  const double below = 0.1 * 0.2 + 0.1 * 0.0065, above = 0.1 * 0.1;
  std::cout << "plugged channel: attached " << m.attachedVolume << " (exact " << below << "), open " << m.openVolume
            << " (exact " << above << "), seal at y = " << m.sealPoint[1] << "\n";
  EXPECT_FALSE(m.connected);
  EXPECT_NEAR(m.attachedVolume, below, (2 * 0.21 + 0.1) * 0.25 * dx);
  EXPECT_NEAR(m.openVolume, above, (2 * 0.1 + 0.1) * 0.25 * dx);
  EXPECT_EQ(m.bubbles, 1);
  EXPECT_NEAR(m.sealPoint[0], 0.5, 0.05);
  EXPECT_NEAR(m.sealPoint[1], 0.8, dx);  // the plug's lower face: where the walls met (a cell centre)
  EXPECT_NEAR(m.bottom, 0.1, 0.5 * dx);  // the open part ends at the plug's top
  EXPECT_NEAR(m.axisLevel, 0.9 - 1.0, 0.5 * dx);  // sealed: the plug's top
}

TEST(Cavity, AClosedBubbleAwayFromTheBodyIsABubbleButNotTheCavity) {
  // The plug reaches down into the disc (no air left at the body); a separate air pocket 0.05 x 0.05
  // in the water is a bubble, not attached to the body.
  const auto m = measureCavity<2>(scene(0.55, 0.9, true), settings(), {0.5, 0.5}, R);
  EXPECT_EQ(m.attachedVolume, 0.0);
  EXPECT_FALSE(m.connected);
  EXPECT_EQ(m.bubbles, 1);
  EXPECT_NEAR(m.closedVolume, 0.05 * 0.05, 4 * 0.05 * 0.25 * dx);
  EXPECT_NEAR(m.openVolume, 0.01, (2 * 0.1 + 0.1) * 0.25 * dx);
}

// The same measurement in 3D: a sphere (R = 0.1 at the centre of a 0.4 m cube of water, surface
// z = 0.4) under a square shaft 0.16 x 0.16 up to the surface: the open volume is the shaft's above
// the sphere's cap (at least the part above the cap's top, at most the shaft above the centre), to
// its wall area times half a cell.
TEST(Cavity, AShaftAboveASphereIsItsOpenVolumeIn3D) {
  const double h = 0.02, Rs = 0.1, side = 0.16;
  std::vector<Vec<3>> water, ball;
  auto inShaft = [&](double x, double y, double z) {
    return std::abs(x - 0.2) < side / 2 && std::abs(y - 0.2) < side / 2 && z > 0.2;
  };
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) {
        const double x = (i + 0.5) * h, y = (j + 0.5) * h, z = (k + 0.5) * h;
        if (std::sqrt(std::pow(x - 0.2, 2) + std::pow(y - 0.2, 2) + std::pow(z - 0.2, 2)) < Rs) ball.push_back({x, y, z});
        else if (!inShaft(x, y, z)) water.push_back({x, y, z});
      }
  ParticleBuilder<3> b;
  b.add(water, ParticleKind::Fluid, 1000.0, h);
  b.add(ball, ParticleKind::Body, 1000.0, h, 0);
  CavitySettings<3> s;
  s.lo = {0.0, 0.0, 0.0};
  s.hi = {0.4, 0.4, 0.5};
  s.surfaceLevel = 0.4;
  s.cell = 0.5 * h;
  s.wetRadius = h;
  s.spacing = h;
  const auto m = measureCavity<3>(b.build(), s, {0.2, 0.2, 0.2}, Rs);
  // Exact: the shaft above z = 0.2 less the sphere's cap inside it (midpoint quadrature).
  double cap = 0.0;
  const int nq = 400;
  for (int i = 0; i < nq; ++i)
    for (int j = 0; j < nq; ++j) {
      const double x = side * ((i + 0.5) / nq - 0.5), y = side * ((j + 0.5) / nq - 0.5);
      cap += std::sqrt(std::max(0.0, Rs * Rs - x * x - y * y)) * std::pow(side / nq, 2);
    }
  const double exact = side * side * 0.2 - cap, capTop = 0.2 + Rs;
  const double walls = 4 * side * (0.4 - 0.2) + side * side;  // the shaft's walls and the cap's area, about
  std::cout << "3D shaft: open volume " << m.openVolume << " (exact " << exact << "), connected " << m.connected
            << ", axis level " << m.axisLevel << "\n";
  EXPECT_TRUE(m.connected);
  EXPECT_NEAR(m.openVolume, exact, walls * 0.25 * h);
  EXPECT_NEAR(m.axisLevel, capTop - 0.4, h);
  EXPECT_NEAR(m.width, side, 0.5 * h);
}

// On a lattice whose rows are closer than the spacing (the hexagonal one: rows c = 0.93 dx apart,
// columns dx^2 / c, odd rows offset by half a column), water filling [0, 1]^2 in whole rows with an
// open pit 0.1 wide and 0.2 deep at the top: the top row is half a row below the surface, so a fluid
// particle's cell is a row high (layerSpacing) and the air below the surface is moved back by half a
// row. With the spacing instead (layerSpacing 0) the top row would reach 0.033 dx above the surface.
TEST(Cavity, OnRowsCloserThanTheSpacingTheSurfaceIsWhereTheRowsEnd) {
  const int rows = 107;
  const double c = 1.0 / rows, a = dx * dx / c;
  std::vector<Vec<2>> water;
  for (int j = 0; j < rows; ++j)
    for (double x = (j % 2 ? a : 0.5 * a); x < 1.0; x += a) {
      const double y = (j + 0.5) * c;
      if (!(std::abs(x - 0.5) < 0.05 && y > 0.8)) water.push_back({x, y});
    }
  ParticleBuilder<2> b;
  b.add(water, ParticleKind::Fluid, 1000.0, dx);
  const auto ps = b.build();
  auto s = settings();
  s.layerSpacing = c;
  const auto m = measureCavity<2>(ps, s, {0.5, 0.5}, R);
  const double pit = 0.1 * 0.2, perimeter = 2 * 0.2 + 0.1;
  std::cout << "pit on rows " << c / dx << " dx apart: open " << m.openVolume << " (exact " << pit << "), raised "
            << m.raisedVolume << ", bottom " << m.bottom << "\n";
  EXPECT_NEAR(m.raisedVolume, 0.0, 1e-12);
  EXPECT_NEAR(m.openVolume, pit, perimeter * 0.25 * dx);
  EXPECT_NEAR(m.bottom, 0.2, 0.5 * dx);
  // With cells dx high each particle of the top row (0.9 of the width, c / dx^2 per metre, volume
  // dx^2) reaches 0.5 (dx - c) above the surface.
  s.layerSpacing = 0.0;
  const double wrong = 0.9 * (c / (dx * dx)) * dx * dx * (0.5 * (dx - c) / dx);
  EXPECT_NEAR(measureCavity<2>(ps, s, {0.5, 0.5}, R).raisedVolume, wrong, 0.05 * wrong);
}
