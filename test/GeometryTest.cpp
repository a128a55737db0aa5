// Geometry generators: counts, spacing, and wall layers on the same lattice as the fluid.
#include "core/Geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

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

// Hexagonal lattice fitted to a box: whole rows, the box's area exactly, every particle's nearest
// neighbours at the two triangle edge lengths (within 1 % of each other), and wall layers that
// continue the lattice without overlaps or gaps.
TEST(Geometry, HexagonalLatticeFillsTheBoxAndWallsContinueIt) {
  const double dx = 0.02, W = 1.0, H = 1.0;
  const Lattice lattice = Lattice::hexagonal(dx, W, H);
  const Vec<2> s{2.0 * lattice.step[0], lattice.step[1]};  // a, c
  EXPECT_NEAR(s[0] * s[1], dx * dx, 0.01 * dx * dx);
  EXPECT_NEAR(s[0] / s[1], 2.0 / std::sqrt(3.0), 0.01 * 2.0 / std::sqrt(3.0));
  EXPECT_NEAR(H / s[1], std::round(H / s[1]), 1e-9);  // whole rows
  const auto fluid = fillBox<2>({0.0, 0.0}, {W, H}, lattice);
  EXPECT_NEAR(fluid.size() * lattice.cellVolume<2>(), W * H, 1e-12);
  for (const auto& p : fluid) {
    EXPECT_GE(p[0], 0.0);
    EXPECT_LT(p[0], W);
    EXPECT_GE(p[1], 0.0);
    EXPECT_LT(p[1], H);
  }
  BoxFaces<2> faces = {{{true, true}, {true, false}}};  // left, right, bottom; open top
  const auto walls = wallLayers<2>({0.0, 0.0}, {W, 1.2}, lattice, 4, faces);
  std::vector<Vec<2>> all = fluid;
  all.insert(all.end(), walls.begin(), walls.end());
  const double diagonal = std::hypot(s[0] / 2, s[1]);
  for (const auto& w : walls) {
    EXPECT_LT(w[1], 1.2);
    EXPECT_GE(w[1], -4 * dx);
    EXPECT_GE(w[0], -4 * dx);
    EXPECT_LT(w[0], W + 4 * dx);
  }
  // Nearest neighbours of every particle away from the outer edges of the walls and the water's top.
  for (const auto& p : all) {
    if (p[0] < -2.5 * dx || p[0] > W + 2.5 * dx || p[1] < -2.5 * dx || p[1] > H - 2 * dx) continue;
    double nearest = 1e9;
    int edges = 0;
    for (const auto& q : all) {
      const double r = std::hypot(p[0] - q[0], p[1] - q[1]);
      if (r == 0.0) continue;
      nearest = std::min(nearest, r);
      edges += r < 1.01 * std::max(s[0], diagonal);
    }
    ASSERT_GT(nearest, 0.99 * std::min(s[0], diagonal)) << "overlap at " << p[0] << ", " << p[1];
    ASSERT_EQ(edges, 6) << "not six neighbours at " << p[0] << ", " << p[1];
  }
  EXPECT_THROW(fillBox<3>({0, 0, 0}, {1, 1, 1}, Lattice::hexagonal(dx)), std::invalid_argument);
}

// The lattice's neighbour offsets are those of a particle in the middle of a filled box.
TEST(Geometry, LatticeNeighbourOffsetsMatchAFilledBox) {
  const double dx = 0.02, R = 3.95 * dx;  // no lattice distance within 1 % of R
  for (const Lattice& lattice : {Lattice::square(dx), Lattice::hexagonal(dx, 1.0, 1.0)}) {
    const auto pts = fillBox<2>({0.0, 0.0}, {1.0, 1.0}, lattice);
    for (const Vec<2>& centre : {Vec<2>{0.5, 0.5}, Vec<2>{0.5, 0.51}}) {  // an even and an odd row
      std::size_t c = 0;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (std::hypot(pts[i][0] - centre[0], pts[i][1] - centre[1]) <
            std::hypot(pts[c][0] - centre[0], pts[c][1] - centre[1]))
          c = i;
      std::multiset<long> box, offsets;
      for (const auto& q : pts) {
        const double r = std::hypot(q[0] - pts[c][0], q[1] - pts[c][1]);
        if (r > 0.0 && r < R) box.insert(std::lround(r / dx * 1e6));
      }
      lattice.forEachNeighbour<2>(R, [&](double r) { offsets.insert(std::lround(r / dx * 1e6)); });
      EXPECT_EQ(box, offsets);
    }
  }
}

namespace {
double distance3(const Vec<3>& p, const Vec<3>& q) { return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]); }

// A shell of neighbours: `count` of them at distance `r`.
struct Shell {
  double r;
  int count;
};

// The staggered 3D lattices filled into the box [0, hi) with wall layers on all faces but the top
// (y = hi[1] side open): every particle away from the open side and the outer wall layers has its
// nearest neighbours in the given shells (12 at one distance on the close-packed lattices; within 5 %:
// the fit stretches the steps by up to 4.5 %) and none
// nearer (the walls continue the lattice without overlaps), and the lattice's neighbour offsets are
// those of a particle in the middle of the box.
void expectStaggeredLatticeFillsTheBox(const Lattice& lattice, const Vec<3>& hi, const std::vector<Shell>& shells) {
  const double dx = lattice.dx;
  const auto fluid = fillBox<3>({0.0, 0.0, 0.0}, hi, lattice);
  BoxFaces<3> faces = {{{true, true}, {true, false}, {true, true}}};  // all but the top
  const auto walls = wallLayers<3>({0.0, 0.0, 0.0}, {hi[0], hi[1] + 0.05, hi[2]}, lattice, 3, faces);
  std::vector<Vec<3>> all = fluid;
  all.insert(all.end(), walls.begin(), walls.end());
  for (const auto& p : all) {
    bool interior = true;
    for (int d = 0; d < 3; ++d) interior = interior && p[d] > -2 * dx && p[d] < hi[d] + 2 * dx;
    if (!interior || p[1] > hi[1] - 2 * dx) continue;
    double nearest = 1e9;
    std::vector<int> found(shells.size(), 0);
    for (const auto& q : all) {
      const double r = distance3(p, q);
      if (r == 0.0) continue;
      nearest = std::min(nearest, r);
      for (std::size_t k = 0; k < shells.size(); ++k) found[k] += std::abs(r - shells[k].r) < 0.05 * shells[k].r;
    }
    ASSERT_GT(nearest, 0.95 * shells.front().r) << "overlap at " << p[0] << ", " << p[1] << ", " << p[2];
    for (std::size_t k = 0; k < shells.size(); ++k)
      ASSERT_EQ(found[k], shells[k].count) << "shell " << k << " at " << p[0] << ", " << p[1] << ", " << p[2];
  }
  const double R = 2.95 * dx;
  const Vec<3> centre{0.5 * hi[0], 0.5 * hi[1], 0.5 * hi[2]};
  std::size_t c = 0;
  for (std::size_t i = 0; i < fluid.size(); ++i)
    if (distance3(fluid[i], centre) < distance3(fluid[c], centre)) c = i;
  std::multiset<long> box, offsets;
  for (const auto& q : fluid) {
    const double r = distance3(q, fluid[c]);
    if (r > 0.0 && r < R) box.insert(std::lround(r / dx * 1e4));
  }
  lattice.forEachNeighbour<3>(R, [&](double r) { offsets.insert(std::lround(r / dx * 1e4)); });
  EXPECT_EQ(box, offsets);
}

// Whole multiples of `multiple` steps of `lattice` along axis d of a box edge L.
void expectStepMultiple(const Lattice& lattice, double L, int d, int multiple) {
  const double n = L / lattice.step[d] / multiple;
  EXPECT_NEAR(n, std::round(n), 1e-9) << "axis " << d << ": " << L / lattice.step[d] << " steps";
}
}  // namespace

// Face-centred cubic lattice fitted to a box: the box's volume to half a particle, steps within 4 %
// of dx / 2^(1/3), every interior particle with its 12 nearest neighbours at sqrt(2) step, wall
// layers that continue the lattice without overlaps, and neighbour offsets as in the filled box.
TEST(Geometry, FaceCentredCubicLatticeFillsTheBoxAndWallsContinueIt) {
  const double dx = 0.02;
  const Vec<3> hi{0.3, 0.25, 0.2};
  const Lattice lattice = Lattice::faceCentredCubic(dx, {hi[0], hi[1], hi[2]});
  const double s0 = dx / std::cbrt(2.0);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(lattice.step[d], s0, 0.04 * s0);
    expectStepMultiple(lattice, hi[d], d, 1);
  }
  const auto fluid = fillBox<3>({0.0, 0.0, 0.0}, hi, lattice);
  EXPECT_NEAR(fluid.size() * lattice.cellVolume<3>(), hi[0] * hi[1] * hi[2], 0.5 * lattice.cellVolume<3>() + 1e-15);
  expectStaggeredLatticeFillsTheBox(lattice, hi, {{std::sqrt(2.0) * s0, 12}});
  // A periodic axis gets an even number of steps, so the pattern repeats across the period.
  const Lattice periodic = Lattice::faceCentredCubic(dx, {hi[0], hi[1], hi[2]}, {true, true, false});
  for (int d = 0; d < 2; ++d) expectStepMultiple(periodic, hi[d], d, 2);
  EXPECT_THROW(fillBox<2>({0, 0}, {1, 1}, Lattice::faceCentredCubic(dx)), std::invalid_argument);
}

// The face-centred cubic construction with its layers stretched apart to the axial ratio c/a = 1.8:
// square layers of edge a, 4 neighbours at a in a particle's own layer and 8 at sqrt(a^2/2 + c^2/4)
// in the layers above and below (over the hollows), volume dx^3 a particle; c/a = sqrt(2) gives the
// face-centred cubic lattice exactly; a ratio that is not positive is refused.
TEST(Geometry, BodyCentredTetragonalLatticeIsTheCubicOneStretchedVertically) {
  const double dx = 0.02, ratio = 1.8;
  const Vec<3> hi{0.25, 0.25, 0.2};  // square: x and y fitted alike
  const Lattice lattice = Lattice::bodyCentredTetragonal(dx, ratio, {hi[0], hi[1], hi[2]});
  const double q = ratio / std::sqrt(2.0), s0 = dx / std::cbrt(2.0 * q);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(lattice.step[d], (d == 2 ? q : 1.0) * s0, 0.04 * s0) << "axis " << d;
    expectStepMultiple(lattice, hi[d], d, 1);
  }
  EXPECT_NEAR(lattice.cellVolume<3>(), dx * dx * dx, 0.1 * dx * dx * dx);
  const auto fluid = fillBox<3>({0.0, 0.0, 0.0}, hi, lattice);
  EXPECT_NEAR(fluid.size() * lattice.cellVolume<3>(), hi[0] * hi[1] * hi[2], 0.5 * lattice.cellVolume<3>() + 1e-15);
  const double a = std::sqrt(lattice.step[0] * lattice.step[0] + lattice.step[1] * lattice.step[1]);
  const double diagonal = std::hypot(lattice.step[0], lattice.step[2]);
  EXPECT_NEAR(2 * lattice.step[2] / a, ratio, 0.04 * ratio);
  expectStaggeredLatticeFillsTheBox(lattice, hi, {{a, 4}, {diagonal, 8}});
  const Lattice cubic = Lattice::bodyCentredTetragonal(dx, std::sqrt(2.0));
  const Lattice fcc = Lattice::faceCentredCubic(dx);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(cubic.step[d], fcc.step[d], 1e-15);
  EXPECT_THROW(Lattice::bodyCentredTetragonal(dx, 0.0), std::invalid_argument);
  EXPECT_THROW(fillBox<2>({0, 0}, {1, 1}, lattice), std::invalid_argument);
  EXPECT_EQ(latticeTypeFromName("Body Centred Tetragonal"), LatticeType::BodyCentredTetragonal);
}

// The same lattice with its close-packed planes horizontal: triangle-lattice layers of edge
// a = 2^(1/6) dx stacked A B C at a sqrt(2/3), fitted to the box (an even number of x steps, a
// multiple of 3 y steps, whole layers; the periodic multiples 2, 6, 3), volume dx^3 a particle. Each
// layer holds every point of its class once: the box holds its volume to a row of particles (the
// classes of the last incomplete A B C period differ by one row per layer). Every particle sits over
// a hollow of the layer below: its three nearest neighbours there at a, none right below.
TEST(Geometry, ClosePackedLayersFillTheBoxAndWallsContinueThem) {
  const double dx = 0.02;
  const Vec<3> hi{0.3, 0.25, 0.2};
  const Lattice lattice = Lattice::closePackedLayers(dx, {hi[0], hi[1], hi[2]});
  const double a = dx * std::pow(2.0, 1.0 / 6.0);
  const std::array<double, 3> step0{a / 2, a * std::sqrt(3.0) / 6, a * std::sqrt(2.0 / 3.0)};
  const std::array<int, 3> multiple{2, 3, 1};
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(lattice.step[d], step0[d], 0.08 * step0[d]) << "axis " << d;
    expectStepMultiple(lattice, hi[d], d, multiple[d]);
  }
  // x and y stretched alike, as near as whole step counts of this box allow (28 and 39 steps: -4.5 %
  // and -1.1 %; the counts nearest each edge alone, 26 and 39, would stretch by +2.8 and -1.1 %).
  EXPECT_NEAR(lattice.step[0] / step0[0], lattice.step[1] / step0[1], 0.04);
  // A box of whole rows (13 a by 15 c) keeps the layers exactly equilateral, unstretched; a box along
  // one horizontal axis only stretches the other alike.
  const Lattice exact = Lattice::closePackedLayers(dx, {13 * a, 15 * std::sqrt(3.0) / 2 * a, hi[2]});
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(exact.step[d], step0[d], 1e-12 * step0[d]) << "axis " << d;
  const Lattice alongX = Lattice::closePackedLayers(dx, {hi[0], 0.0, hi[2]});
  EXPECT_NEAR(alongX.step[0] / step0[0], alongX.step[1] / step0[1], 1e-12);
  EXPECT_NEAR(lattice.cellVolume<3>(), dx * dx * dx, 0.1 * dx * dx * dx);
  const auto fluid = fillBox<3>({0.0, 0.0, 0.0}, hi, lattice);
  const double row = hi[0] / a;  // particles in a row
  EXPECT_NEAR(fluid.size() * lattice.cellVolume<3>(), hi[0] * hi[1] * hi[2], (row + 1) * lattice.cellVolume<3>());
  // Layers: horizontal planes lattice.step[2] apart, each particle over a hollow of the one below.
  const double layer = lattice.step[2];
  for (const auto& p : fluid) {
    if (p[2] < layer || p[0] < 2 * dx || p[0] > hi[0] - 2 * dx || p[1] < 2 * dx || p[1] > hi[1] - 2 * dx) continue;
    int below = 0;
    for (const auto& q : fluid) {
      if (std::abs(q[2] - (p[2] - layer)) > 1e-9) continue;
      ASSERT_GT(std::hypot(q[0] - p[0], q[1] - p[1]), 0.5 * a) << "a particle right below " << p[0] << ", " << p[1];
      below += distance3(p, q) < 1.05 * a;
    }
    ASSERT_EQ(below, 3) << "not over a hollow at " << p[0] << ", " << p[1] << ", " << p[2];
  }
  expectStaggeredLatticeFillsTheBox(lattice, hi, {{a, 12}});
  const Lattice periodic = Lattice::closePackedLayers(dx, {hi[0], hi[1], hi[2]}, {true, true, true});
  for (int d = 0; d < 3; ++d) expectStepMultiple(periodic, hi[d], d, std::array<int, 3>{2, 6, 3}[d]);
  EXPECT_THROW(fillBox<2>({0, 0}, {1, 1}, Lattice::closePackedLayers(dx)), std::invalid_argument);
  EXPECT_EQ(latticeTypeFromName("Close Packed Layers"), LatticeType::ClosePackedLayers);
}
