// Cell-linked-list neighbour search against brute force, in 2D and 3D, on random and lattice
// particles, with particles on cell edges, periodic axes, and particles outside the domain.
#include "core/Geometry.hpp"
#include "core/NeighbourSearch.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

using namespace plunge;

namespace {
template <int Dim>
ParticleSet<Dim> makeParticles(const std::vector<Vec<Dim>>& pts) {
  ParticleBuilder<Dim> b;
  b.add(pts, ParticleKind::Fluid, 1000.0, 0.1);
  return b.build();
}

template <int Dim>
void expectSameAsBruteForce(const std::vector<Vec<Dim>>& pts, const Domain<Dim>& dom, double radius) {
  auto ps = makeParticles<Dim>(pts);
  NeighbourSearch<Dim> search(dom, radius);
  NeighbourList list;
  search.build(ps, list);
  const NeighbourList ref = NeighbourSearch<Dim>::bruteForce(ps, dom, radius);
  ASSERT_EQ(list.rows(), ps.size());
  EXPECT_TRUE(list.sameStructure(ref));
  std::size_t total = 0;
  for (std::size_t a = 0; a < list.rows(); ++a) {
    ASSERT_EQ(list.count(a), ref.count(a)) << "particle " << a;
    for (std::size_t k = list.offsets(a); k < list.offsets(a + 1); ++k)
      EXPECT_EQ(list.indices(k), ref.indices(k));
    total += list.count(a);
  }
  EXPECT_GT(total, 0u);
}

template <int Dim>
Domain<Dim> unitDomain(bool periodic = false) {
  Domain<Dim> d;
  d.lo.fill(0.0);
  d.hi.fill(1.0);
  d.periodic.fill(periodic);
  return d;
}

template <int Dim>
std::vector<Vec<Dim>> randomPoints(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<Dim>> pts(n);
  for (auto& p : pts)
    for (auto& c : p) c = u(gen);
  return pts;
}
}  // namespace

TEST(NeighbourSearch, Random2D) { expectSameAsBruteForce<2>(randomPoints<2>(3000, 1), unitDomain<2>(), 0.05); }
TEST(NeighbourSearch, Random3D) { expectSameAsBruteForce<3>(randomPoints<3>(3000, 2), unitDomain<3>(), 0.12); }
TEST(NeighbourSearch, RandomPeriodic2D) {
  expectSameAsBruteForce<2>(randomPoints<2>(2000, 3), unitDomain<2>(true), 0.07);
}
TEST(NeighbourSearch, RandomPeriodic3D) {
  expectSameAsBruteForce<3>(randomPoints<3>(2000, 4), unitDomain<3>(true), 0.15);
}

// Lattice particles sit exactly on cell edges (spacing 0.05 = radius / 2, cells of 0.1), and
// pairs sit exactly at distance = radius: the strict < radius criterion must agree.
TEST(NeighbourSearch, LatticeOnCellEdges2D) {
  std::vector<Vec<2>> pts;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) pts.push_back({i * 0.05, j * 0.05});
  expectSameAsBruteForce<2>(pts, unitDomain<2>(), 0.1);
  expectSameAsBruteForce<2>(pts, unitDomain<2>(), 0.1000001);
}
TEST(NeighbourSearch, LatticeOnCellEdges3D) {
  std::vector<Vec<3>> pts;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 10; ++k) pts.push_back({i * 0.1, j * 0.1, k * 0.1});
  expectSameAsBruteForce<3>(pts, unitDomain<3>(), 0.2);
}
TEST(NeighbourSearch, LatticeFromGeometry3D) {
  expectSameAsBruteForce<3>(fillBox<3>({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 0.1), unitDomain<3>(), 0.3);
}

TEST(NeighbourSearch, SameResultWithOneAndTwoThreads) {
  auto ps = makeParticles<2>(randomPoints<2>(5000, 7));
  NeighbourSearch<2> search(unitDomain<2>(), 0.04);
  NeighbourList one, two;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  search.build(ps, one);
  omp_set_num_threads(2);
  search.build(ps, two);
  omp_set_num_threads(saved);
  EXPECT_TRUE(one.sameStructure(two));
}

TEST(NeighbourSearch, ParticleOutsideDomainIsAClearError) {
  auto pts = randomPoints<2>(100, 5);
  pts[42] = {1.5, 0.5};
  auto ps = makeParticles<2>(pts);
  NeighbourSearch<2> search(unitDomain<2>(), 0.1);
  NeighbourList list;
  try {
    search.build(ps, list);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("particle 42"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside the domain"), std::string::npos) << msg;
  }
  pts[42] = {std::nan(""), 0.5};
  auto ps2 = makeParticles<2>(pts);
  EXPECT_THROW(search.build(ps2, list), std::runtime_error);
}

TEST(NeighbourSearch, ParticlesOnTheDomainBoundaryAreKept) {
  std::vector<Vec<2>> pts = {{0.0, 0.0}, {1.0, 1.0}, {1.0, 0.0}, {0.0, 1.0}, {0.97, 0.97}, {0.5, 1.0}};
  expectSameAsBruteForce<2>(pts, unitDomain<2>(), 0.1);
  expectSameAsBruteForce<2>(pts, unitDomain<2>(true), 0.1);  // corners are periodic images
}

TEST(NeighbourSearch, PeriodicDomainTooSmallIsRejected) {
  // A periodic axis needs 5 cells of radius / 2 (2.5 radii): 1 / 0.45 is 2.2.
  EXPECT_THROW(NeighbourSearch<2>(unitDomain<2>(true), 0.45), std::invalid_argument);
  expectSameAsBruteForce<2>(randomPoints<2>(200, 5), unitDomain<2>(true), 0.4);  // 5 cells: each once
  EXPECT_THROW(NeighbourSearch<2>(unitDomain<2>(), 0.0), std::invalid_argument);
}
