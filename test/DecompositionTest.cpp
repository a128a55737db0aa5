// The domain decomposition (core/Partition.hpp, core/Halo.hpp) on however many ranks mpirun gives
// (ctest runs it on 1, 2 and 3): every rank builds the same global particle set, keeps a share,
// and the decomposed neighbour lists, ghost values and migrations are checked against the global
// set. Failures are reported by the rank that sees them; collectives are reached on every rank.
#include "core/Geometry.hpp"
#include "core/Halo.hpp"
#include "core/NeighbourSearch.hpp"
#include "ShareByGlobalId.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace plunge;

namespace {
// A jittered lattice in the unit box (the same on every rank): positions off the cell edges and
// velocities that identify the particle.
template <int Dim>
ParticleSet<Dim> globalParticles(double dx) {
  Vec<Dim> lo{}, hi;
  hi.fill(1.0);
  auto pts = fillBox<Dim>(lo, hi, dx);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx);
  for (auto& x : pts)
    for (int d = 0; d < Dim; ++d) x[d] = std::clamp(x[d] + jitter(rng), 0.0, 1.0 - 1e-12);
  ParticleBuilder<Dim> b;
  b.add(pts, ParticleKind::Fluid, 1000.0, dx);
  ParticleSet<Dim> ps = b.build();
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (int d = 0; d < Dim; ++d) ps.v(i, d) = ps.gid(i) + 0.25 * d;
  return ps;
}

template <int Dim>
Domain<Dim> unitDomain(bool periodicX) {
  Domain<Dim> dom;
  dom.lo.fill(0.0);
  dom.hi.fill(1.0);
  dom.periodic[0] = periodicX;
  return dom;
}

// Every owned particle's neighbours (by global id) are those of the global set, and every global
// particle is owned by exactly one rank.
template <int Dim>
void expectGlobalNeighbours(double dx, bool periodicX) {
  const Communicator comm;
  const auto dom = unitDomain<Dim>(periodicX);
  const double radius = 2.0 * 1.5 * dx;
  const ParticleSet<Dim> all = globalParticles<Dim>(dx);
  const NeighbourList ref = NeighbourSearch<Dim>::bruteForce(all, dom, radius);

  ParticleSet<Dim> ps = test::share(all, comm);
  Partition<Dim> partition(dom, radius, comm);
  partition.balance(ps);
  Halo<Dim> halo(comm);
  halo.update(ps, partition);
  NeighbourSearch<Dim> search(dom, radius);
  NeighbourList list;
  search.build(ps, list);
  ASSERT_EQ(list.rows(), ps.nOwned);

  // Balanced to within the particles of a few cells per cut.
  const double perCell = std::pow(radius / dx, Dim);
  const double mean = double(all.size()) / comm.size();
  EXPECT_LE(std::abs(double(ps.nOwned) - mean), 2.0 * perCell + 1.0)
      << "rank " << comm.rank() << " owns " << ps.nOwned << " of " << all.size();
  EXPECT_EQ(comm.sum(static_cast<long long>(ps.nOwned)), static_cast<long long>(all.size()));
  if (comm.size() > 1) { EXPECT_GT(halo.ghosts(), 0u); }
  EXPECT_EQ(halo.ghosts(), ps.size() - ps.nOwned);

  long long pairs = 0;
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    EXPECT_EQ(partition.owner(&ps.x(a, 0)), comm.rank());
    const GlobalId g = ps.gid(a);
    ASSERT_EQ(all.gid(g), g);
    std::set<GlobalId> mine, expected;
    for (std::size_t k = list.offsets(a); k < list.offsets(a + 1); ++k) mine.insert(ps.gid(list.indices(k)));
    for (std::size_t k = ref.offsets(g); k < ref.offsets(g + 1); ++k) expected.insert(all.gid(ref.indices(k)));
    EXPECT_EQ(mine, expected) << "rank " << comm.rank() << ", particle " << g;
    pairs += list.count(a);
    for (int d = 0; d < Dim; ++d) EXPECT_EQ(ps.v(a, d), all.v(g, d));
  }
  EXPECT_EQ(comm.sum(pairs), static_cast<long long>(ref.indices.extent(0)));
  // Owned particles in global-id order, ghosts by source rank then global id.
  for (std::size_t a = 1; a < ps.nOwned; ++a) EXPECT_LT(ps.gid(a - 1), ps.gid(a));
}
}  // namespace

TEST(Decomposition, GhostsCompleteTheNeighbourLists2D) { expectGlobalNeighbours<2>(0.02, false); }
TEST(Decomposition, GhostsCompleteTheNeighbourListsAcrossAPeriodicAxis2D) { expectGlobalNeighbours<2>(0.02, true); }
TEST(Decomposition, GhostsCompleteTheNeighbourLists3D) { expectGlobalNeighbours<3>(0.05, false); }

// Partition::allowance: after every particle moved up to its allowance from where the halo was made
// (cells of 2 search radii, as Simulation uses them), the halo made before the moves still completes
// every owned particle's neighbour list; moves of a whole cell do not keep it (the test can fail).
// Each particle moves along a direction fixed by its global id, so every rank moves it the same way.
template <int Dim>
long long missedNeighbours(double dx, double moveFactor, bool cellMoves, long long* interior = nullptr) {
  const Communicator comm;
  const auto dom = unitDomain<Dim>(false);
  const double radius = 3.0 * dx, cell = 2.0 * radius;
  const ParticleSet<Dim> all = globalParticles<Dim>(dx);
  ParticleSet<Dim> ps = test::share(all, comm);
  Partition<Dim> partition(dom, cell, comm);
  partition.balance(ps);
  Halo<Dim> halo(comm);
  halo.update(ps, partition);
  long long deep = 0;
  auto move = [&](ParticleSet<Dim>& set, std::size_t i) {
    const double allowed = partition.allowance(&set.x(i, 0), radius);
    deep += allowed > cell - radius;
    std::mt19937 rng(static_cast<unsigned>(set.gid(i)));
    std::normal_distribution<double> normal;
    Vec<Dim> dir;
    for (int d = 0; d < Dim; ++d) dir[d] = normal(rng);
    const double step = moveFactor * (cellMoves ? cell : allowed) / std::sqrt(dot<Dim>(dir, dir));
    for (int d = 0; d < Dim; ++d) set.x(i, d) = std::clamp(set.x(i, d) + step * dir[d], 0.0, 1.0 - 1e-12);
  };
  ParticleSet<Dim> allMoved = test::share(all, Communicator(MPI_COMM_SELF));  // a copy
  for (std::size_t i = 0; i < allMoved.size(); ++i) move(allMoved, i);
  deep = 0;
  for (std::size_t a = 0; a < ps.nOwned; ++a) move(ps, a);
  halo.refreshPositions(ps);
  const NeighbourList ref = NeighbourSearch<Dim>::bruteForce(allMoved, dom, radius);
  NeighbourSearch<Dim> search(dom, radius);
  NeighbourList list;
  search.build(ps, list);
  long long missed = 0;
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    const GlobalId g = ps.gid(a);
    std::set<GlobalId> mine;
    for (std::size_t k = list.offsets(a); k < list.offsets(a + 1); ++k) mine.insert(ps.gid(list.indices(k)));
    for (std::size_t k = ref.offsets(g); k < ref.offsets(g + 1); ++k) missed += !mine.count(allMoved.gid(ref.indices(k)));
  }
  if (interior) *interior = comm.sum(deep);
  return comm.sum(missed);
}

TEST(Decomposition, MovesWithinTheAllowanceKeepEveryNeighbour2D) {
  long long interior = 0;
  EXPECT_EQ(missedNeighbours<2>(0.01, 0.999, false, &interior), 0);
  EXPECT_GT(interior, 0);  // particles deep inside a rank's part take the larger allowance
  if (Communicator().size() > 1) { EXPECT_GT(missedNeighbours<2>(0.01, 1.0, true), 0); }
}
TEST(Decomposition, MovesWithinTheAllowanceKeepEveryNeighbour3D) {
  EXPECT_EQ(missedNeighbours<3>(0.04, 0.999, false), 0);
}

// refresh() brings the owners' new values to the ghosts, for any per-particle array.
TEST(Decomposition, RefreshCopiesOwnersValuesToGhosts) {
  const Communicator comm;
  const auto dom = unitDomain<2>(true);
  const double dx = 0.02, radius = 3.0 * dx;
  ParticleSet<2> ps = test::share(globalParticles<2>(dx), comm);
  Partition<2> partition(dom, radius, comm);
  partition.balance(ps);
  Halo<2> halo(comm);
  halo.update(ps, partition);
  auto value = [](GlobalId g, int d) { return std::sin(0.001 * g) + d; };
  for (std::size_t a = 0; a < ps.size(); ++a) {
    const bool owned = a < ps.nOwned;
    ps.p(a) = owned ? value(ps.gid(a), 0) : -1.0;
    for (int d = 0; d < 2; ++d) ps.v(a, d) = owned ? value(ps.gid(a), d) : -1.0;
  }
  std::vector<int> tag(ps.size(), -1);
  for (std::size_t a = 0; a < ps.nOwned; ++a) tag[a] = static_cast<int>(ps.gid(a) % 1000);
  halo.refreshState(ps);
  halo.refresh(tag.data());
  for (std::size_t a = ps.nOwned; a < ps.size(); ++a) {
    EXPECT_EQ(ps.p(a), value(ps.gid(a), 0));
    for (int d = 0; d < 2; ++d) EXPECT_EQ(ps.v(a, d), value(ps.gid(a), d));
    EXPECT_EQ(tag[a], ps.gid(a) % 1000);
  }
}

// Particles that cross a partition boundary move to the rank that owns their new cell, with
// everything they carry; none is lost or duplicated.
TEST(Decomposition, MigrationFollowsTheParticlesAcrossBoundaries) {
  const Communicator comm;
  auto dom = unitDomain<2>(true);
  dom.periodic[1] = true;
  const double dx = 0.02, radius = 3.0 * dx;
  const ParticleSet<2> all = globalParticles<2>(dx);
  ParticleSet<2> ps = test::share(all, comm);
  Partition<2> partition(dom, radius, comm);
  partition.balance(ps);
  Halo<2> halo(comm);
  halo.update(ps, partition);
  // Move every owned particle by (0.37, 0.29) in the periodic box (most cross to another rank's
  // cells), and mark it.
  const double shift[2] = {0.37, 0.29};
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    for (int d = 0; d < 2; ++d) ps.x(a, d) = std::fmod(ps.x(a, d) + shift[d], 1.0);
    ps.p(a) = 2.0 * ps.gid(a);
  }
  const long long before = comm.sum(static_cast<long long>(ps.nOwned));
  const auto counts = halo.update(ps, partition);
  const long long out = comm.sum(static_cast<long long>(counts.migratedOut));
  const long long in = comm.sum(static_cast<long long>(counts.migratedIn));
  EXPECT_EQ(out, in);
  if (comm.size() > 1) { EXPECT_GT(out, 0); }
  EXPECT_EQ(comm.sum(static_cast<long long>(ps.nOwned)), before);
  long long gidSum = 0;
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    const GlobalId g = ps.gid(a);
    EXPECT_EQ(partition.owner(&ps.x(a, 0)), comm.rank());
    for (int d = 0; d < 2; ++d) EXPECT_EQ(ps.x(a, d), std::fmod(all.x(g, d) + shift[d], 1.0));
    EXPECT_EQ(ps.v(a, 0), all.v(g, 0));
    EXPECT_EQ(ps.p(a), 2.0 * g);
    gidSum += g;
  }
  const long long n = static_cast<long long>(all.size());
  EXPECT_EQ(comm.sum(gidSum), n * (n - 1) / 2);  // each global id once
  // The ghosts carry the moved particles' new values too.
  for (std::size_t a = ps.nOwned; a < ps.size(); ++a) EXPECT_EQ(ps.p(a), 2.0 * ps.gid(a));
}

// Balancing by work: with walls counting half, each rank gets an equal share of fluid + wall / 2.
TEST(Decomposition, BalanceSharesTheWork) {
  const Communicator comm;
  const auto dom = unitDomain<2>(false);
  const double dx = 0.02, radius = 3.0 * dx;
  ParticleSet<2> ps = test::share(globalParticles<2>(dx), comm);
  for (std::size_t a = 0; a < ps.nOwned; ++a)
    if (ps.x(a, 1) < 0.3) ps.kind(a) = static_cast<int>(ParticleKind::Wall);  // the bottom 30 %: walls
  Partition<2> partition(dom, radius, comm);
  partition.balance(ps, 0.5);
  Halo<2> halo(comm);
  halo.update(ps, partition);
  double work = 0.0;
  for (std::size_t a = 0; a < ps.nOwned; ++a) work += ps.solid(a) ? 0.5 : 1.0;
  const double mean = comm.sum(work) / comm.size();
  const double perCell = std::pow(radius / dx, 2);
  EXPECT_LE(std::abs(work - mean), 2.0 * perCell + 1.0) << "rank " << comm.rank() << ": work " << work;
  // By count the shares differ: the ranks holding walls own more particles.
  if (comm.size() > 1) {
    const long long n = static_cast<long long>(ps.nOwned);
    EXPECT_GT(comm.max(n) + comm.max(-n), 2.0 * perCell);
  }
}
