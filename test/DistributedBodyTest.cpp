// A rigid body whose particles are spread over the ranks mpirun gives (ctest runs it on 1, 2 and 3):
// the body of test/data/body_periodic_box.xml, moving and spinning through water in a periodic box.
// Each rank also runs the whole scene alone (MPI_COMM_SELF) as the reference. Checked: the body's
// copies (owned and ghost) sit rigidly where its state puts them, its loads and motion are those
// of the one-process run to the pressure solver's tolerance, and body + fluid momentum summed over
// the ranks is conserved to round-off, as on one process (RigidBody.MomentumIsConserved): a load
// summed twice, or missed, on a rank boundary would break all three.
#include "io/Scene.hpp"
#include "physics/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace plunge;

namespace {
const std::string kScene = std::string(PLUNGE_SOURCE_DIR) + "/test/data/body_periodic_box.xml";

double norm(const Vec3& v) { return std::sqrt(dot<3>(v, v)); }

// Largest distance of a copy of body 0's particles from X + R offset (and of its velocity from the
// rigid one), over this rank's owned particles and ghosts.
double rigidPlacementError(const Simulation<2>& sim) {
  const auto& b = sim.bodies()[0];
  const auto& ps = sim.particles();
  const Mat3 R = b.rotation();
  double worst = 0.0;
  for (std::size_t k : sim.bodies().members(0)) {
    const Vec3 r = R * b.offset(ps, k);
    const Vec3 u = b.velocityAt({b.X[0] + r[0], b.X[1] + r[1], 0.0});
    for (int d = 0; d < 2; ++d) {
      worst = std::max(worst, std::abs(ps.x(k, d) - b.X[d] - r[d]));
      worst = std::max(worst, std::abs(ps.v(k, d) - u[d]));
    }
  }
  return worst;
}

// Body + fluid linear momentum over every rank of the run.
Vec3 momentum(const Simulation<2>& sim) {
  const auto& b = sim.bodies()[0];
  Vec3 P{b.mass * b.V[0], b.mass * b.V[1], 0.0};
  double fluid[2] = {0.0, 0.0};
  const auto& ps = sim.particles();
  for (std::size_t a = 0; a < ps.nOwned; ++a)
    if (ps.kindOf(a) == ParticleKind::Fluid)
      for (int d = 0; d < 2; ++d) fluid[d] += ps.mass(a) * ps.v(a, d);
  sim.ranks().sum(fluid, 2);
  P[0] += fluid[0];
  P[1] += fluid[1];
  return P;
}
}  // namespace

TEST(DistributedBody, MovesAsOnOneProcess) {
  // Without the added-mass filter, whose lag takes momentum for a while (RigidBody.MomentumIsConserved).
  const auto scene = loadScene(kScene, {"Rigid Bodies/Added Mass Stabilisation=0"});
  Simulation<2> whole(*scene.params, MPI_COMM_SELF);
  Simulation<2> spread(*scene.params);
  const Communicator& ranks = spread.ranks();
  // Every particle of the body is owned by exactly one rank; on several ranks more than one owns some.
  const long long count = static_cast<long long>(spread.bodies()[0].local.size());
  EXPECT_EQ(ranks.sum(static_cast<long long>(spread.bodies().ownedMembers(0))), count);
  const long long owners = ranks.sum(static_cast<long long>(spread.bodies().ownedMembers(0) > 0));
  if (ranks.size() > 1) {
    EXPECT_GE(owners, 2) << "the body does not span the ranks: the test tests nothing";
  }
  const Vec3 P0 = momentum(spread);
  const double tol = scene.params->sublist("Linear Solver").sublist("Solver Parameters").get<double>("Convergence Tolerance");
  while (!whole.finished()) {
    whole.step();
    spread.step();
    EXPECT_LT(rigidPlacementError(spread), 1e-12) << "step " << spread.stepCount();
  }
  ASSERT_EQ(spread.stepCount(), whole.stepCount());
  const auto &a = whole.bodies()[0], &b = spread.bodies()[0];
  // The solve is converged to tol relative to the right-hand side on both: the body's loads and
  // motion agree to that relative to their size (the load's size: the flow it drives).
  const Vec3 dF = {b.force[0] - a.force[0], b.force[1] - a.force[1], 0.0};
  EXPECT_LE(norm(dF), tol * norm(a.force)) << "force " << b.force[0] << ", " << b.force[1];
  EXPECT_LE(std::abs(b.torque[2] - a.torque[2]), tol * std::abs(a.torque[2]));
  const Vec3 dV = {b.V[0] - a.V[0], b.V[1] - a.V[1], 0.0}, dX = {b.X[0] - a.X[0], b.X[1] - a.X[1], 0.0};
  EXPECT_LE(norm(dV), tol * norm(a.V));
  EXPECT_LE(norm(dX), tol * norm(a.V) * whole.time());
  EXPECT_LE(std::abs(b.Omega[2] - a.Omega[2]), tol * std::abs(a.Omega[2]));
  // The reaction of every fluid-body pair reaches the body once: momentum is kept to round-off.
  const Vec3 P = momentum(spread);
  EXPECT_LE(std::hypot(P[0] - P0[0], P[1] - P0[1]), 1e-11 * std::hypot(P0[0], P0[1]));
  // And the body did exchange momentum with the water (the test is not one of free flight).
  EXPECT_LT(b.V[0], 0.9 * spread.bodies()[0].spec.velocity[0]);
}

// The contact patch of a body with a wall is summed over the ranks its particles are on: a ball
// thrown down onto a floor stops its approach there (inelastic contact) as on one process. The
// fluid (a small drop far away) does not reach it, so the two runs differ only by the order of the
// patch sums: to round-off.
TEST(DistributedBody, ContactStopsItAsOnOneProcess) {
  const auto scene = loadScene(std::string(PLUNGE_SOURCE_DIR) + "/test/data/body_drop_on_floor.xml", {});
  Simulation<2> whole(*scene.params, MPI_COMM_SELF);
  Simulation<2> spread(*scene.params);
  const Communicator& ranks = spread.ranks();
  if (ranks.size() > 1) {
    EXPECT_GE(ranks.sum(static_cast<long long>(spread.bodies().ownedMembers(0) > 0)), 2)
        << "the body does not span the ranks: the test tests nothing";
  }
  while (!whole.finished()) {
    whole.step();
    spread.step();
  }
  const auto &a = whole.bodies()[0], &b = spread.bodies()[0];
  // Free flight would end at vy = -3 - 9.81 x 0.1; resting on the floor it is 0 to within the
  // gravity of one step (g dt), and the ball still rolls (it keeps its spin and moves along x).
  EXPECT_GT(a.V[1], -9.81 * 1e-3 * 1.01) << "the ball did not stop at the floor";
  EXPECT_GT(a.V[0], 0.1);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(b.X[d], a.X[d], 1e-12);
    EXPECT_NEAR(b.V[d], a.V[d], 1e-12);
    EXPECT_NEAR(b.Omega[d], a.Omega[d], 1e-11);
  }
}
