// Rigid bodies made of SPH particles, moved as a whole (Nair & Tomar 2016, section 3.2).
//
// A body's particles take part in the PPE like wall particles (never free-surface corrected,
// present support for the Nair-Tomar condition); their velocity is the rigid one,
// u_k = V + Omega x (r_k - R) (Eq. 15), so the divergence rows see the body's motion.
// The fluid's force on the body is summed from the fluid side of every fluid-body pair (the
// reaction of the pair terms of the pressure gradient and the viscous force, Eqs. 12-14, 16):
// what the fluid receives is exactly the opposite, so body + fluid momentum is conserved.
// Then M dV/dt = F + M g and d(I Omega)/dt = tau, integrated with the fluid's predictor-
// corrector inside the step (Simulation::step):
//   predict:    R* = R^n + dt V^n, q* = rot(dt Omega^n) q^n; particles placed rigidly with u^n
//   correct:    V^{n+1} = V^n + dt (g + A), A = F / M filtered for light bodies (added mass, in
//               correct()), F = F_visc + F_p                             (after the projection)
//               R^{n+1} = R^n + dt/2 (V^n + V^{n+1}), q^{n+1} = rot(dt/2 (Omega^n + Omega^{n+1})) q^n
// The projection sees the body at u^n (not at u^n + dt g, as the fluid's u*): the fluid's pressure
// then carries exactly the load of the body's acceleration, so a body in equilibrium (floating)
// stays there; with g in the body's predicted velocity the PPE added an impulsive (added-mass)
// pressure m_a g that kicked a released floating cylinder upwards at 0.6 g dt (measured).
// Orientation is a quaternion and inertia a tensor (core/RigidMotion.hpp): a 2D body is the z
// rotation of the same code. Contact with walls and other bodies: an inelastic impulse (below).
//
// On several MPI ranks a body's particles are spread over them: each rank holds the copies it owns
// and its ghosts (members(), rebuilt by index() after every exchange) and finds a particle's
// body-frame offset by its global id. Every rank holds the whole body state; the loads, contact
// patches and probe sums each rank gets from its owned particles are summed over the ranks before
// they are used, so every rank moves every body identically.
#pragma once

#include "core/Communicator.hpp"
#include "core/Lattice.hpp"
#include "core/Particles.hpp"
#include "core/RigidMotion.hpp"
#include "core/Shape.hpp"
#include "physics/Neighbourhood.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace plunge {

enum class BodyMotion { Free, Prescribed };

// A Kind = Body block as the scene gives it.
template <int Dim>
struct BodySpec {
  std::string name;
  Shape<Dim> shape;
  BodyLayout layout = BodyLayout::Lattice;
  int conformingLayers = 0;  // 0: as many as the kernel support reaches, plus one
  Vec<Dim> centre{};         // the shape's centre [m]
  Quaternion orientation;    // body frame -> world
  double density = 1000.0;
  double viscosityFactor = 1.0;  // body particles' viscosity in the viscous term / the fluid's
  BodyMotion motion = BodyMotion::Free;
  bool settlesWithPool = false;  // Settling = Free: it moves (damped) while the scene settles
  std::array<bool, 6> fixed{};  // velocity components held: x y z, rotation about x y z
  Vec3 velocity{}, angularVelocity{};
  double equivalentSpeed = 0.0;  // > 0: |velocity| set from the kinetic energy 1/2 M U^2 (RigidBodies)
  std::vector<Vec<Dim>> probes;  // body frame, about the shape's centre; the first is the lowest point

  // Signed distance of a world point to the body's surface where the scene places it (< 0 inside).
  double signedDistance(const Vec<Dim>& x) const;
};

// Rigid Bodies/Pressure Coupling: how body particles take part in the PPE.
//   Solid (the paper): like wall particles, with the rigid velocity u^n; never free-surface corrected.
//   Passive Fluid (Koshizuka et al. 1998, "passively moving solid"): as fluid of the body's density
//   with u* = u^n + dt g, classified by the free-surface condition like fluid. The PPE then solves
//   for the body's and the water's acceleration together (the added mass is implicit), which keeps
//   light bodies stable; Solid is explicit and oscillates once the added mass exceeds the body's.
bool passiveBodyCoupling(const Teuchos::ParameterList& scene);

// Every Kind = Body block of the scene, in block order (body index = position). Throws
// std::invalid_argument naming the block for a bad value.
template <int Dim>
std::vector<BodySpec<Dim>> bodySpecs(const Teuchos::ParameterList& scene);

template <int Dim>
struct RigidBody {
  BodySpec<Dim> spec;
  GlobalId firstGid = 0;           // its particles are the global ids firstGid + [0, local.size())
  std::vector<Vec3> local;         // body-frame offsets of its particles from the centre of mass, by id
  Vec3 shapeFromCom{};             // the centre of mass in the shape's frame (0 for symmetric layouts)
  double mass = 0.0;               // from the particles: density x their volume
  Mat3 inertia{};                  // body frame, about the centre of mass (2D: only zz)
  // State: centre of mass, velocity, angular velocity (world), orientation.
  Vec3 X{}, V{}, Omega{};
  Quaternion q;
  Vec3 A{}, Alpha{};  // the fluid's part of the acceleration, F/M and I^-1 tau, stabilised (correct())
  // The last step's loads from the fluid (pressure + viscous; torque about X) and the probes.
  Vec3 force{}, torque{};
  std::vector<double> probePressure;

  Mat3 rotation() const { return q.matrix(); }
  // Body-frame offset from the centre of mass of the body particle k of `ps`.
  const Vec3& offset(const ParticleSet<Dim>& ps, std::size_t k) const { return local[ps.gid(k) - firstGid]; }
  Mat3 inertiaWorld() const;
  Vec3 velocityAt(const Vec3& x) const;
  // A world point in the shape's frame (about the shape's centre).
  Vec3 shapeFrame(const double* x) const;
  // Signed distance of a world point to the body's surface (< 0 inside).
  double signedDistance(const double* x) const;
  // Radius about X of a ball that holds the body (a cheap test before a signed distance).
  double reach() const;
  // A world point of the body's frame (offset from the shape's centre, as probes are given).
  Vec3 worldPoint(const Vec<Dim>& shapePoint) const;
  double translationalEnergy() const;
  double rotationalEnergy() const;
  double potentialEnergy(const Vec<Dim>& gravity) const;  // -M g . R
};

// One line on how the body's particles represent its shape: count, layout, mass, centre of mass and
// moment(s) of inertia against the exact shape's values.
template <int Dim>
std::string describe(const RigidBody<Dim>& body);

template <int Dim>
class RigidBodies {
 public:
  RigidBodies() = default;
  // `ps` holds all the bodies' particles (kind Body, body index = spec index), as buildSceneParticles
  // made them, each body's with consecutive global ids. Mass properties come from the particles
  // (mass = body density x volume). `ranks`: the ranks the particles will be spread over (null: one).
  RigidBodies(std::vector<BodySpec<Dim>> specs, const ParticleSet<Dim>& ps, double dx,
              const Vec<Dim>& gravity, const Communicator* ranks = nullptr);

  // This rank's copies of body i's particles: the owned ones first (ownedMembers(i) of them), then
  // its ghosts. index() finds them again after `ps` was reordered (an exchange of ghosts).
  void index(const ParticleSet<Dim>& ps);
  const std::vector<std::size_t>& members(std::size_t i) const { return members_[i]; }
  std::size_t ownedMembers(std::size_t i) const { return ownedMembers_[i]; }

  bool empty() const { return bodies_.empty(); }
  std::size_t size() const { return bodies_.size(); }
  const RigidBody<Dim>& operator[](std::size_t i) const { return bodies_[i]; }
  RigidBody<Dim>& operator[](std::size_t i) { return bodies_[i]; }

  // The body-frame position of body particle k (offset from the shape's centre).
  Vec<Dim> shapeFramePosition(std::size_t k, const ParticleSet<Dim>& ps) const;
  // Viscosity factor of particle b's body (1 for a non-body particle).
  double viscosityFactor(const ParticleSet<Dim>& ps, int b) const;

  // The stages of the step. `settling`: while the scene settles (t < 0) a body with Settling =
  // Held stays where it is, at rest; one with Settling = Free moves with the pool, damped by
  // settle(). `x0`/`v0` are r^n, u^n of the step; predict writes the bodies' particles into
  // ps.x/ps.v and v0 (their rigid u^n at the predicted positions, as the viscous term reads it).
  void predict(ParticleSet<Dim>& ps, VectorView<Dim> v0, double dt, bool settling);
  // Passive Fluid coupling: the body particles' u* = u^n + dt f_B, as the fluid's (after the predictor).
  void predictVelocity(ParticleSet<Dim>& ps, const Vec<Dim>& bodyAcceleration, double dt, bool settling) const;
  void correct(ParticleSet<Dim>& ps, const Neighbourhood<Dim>& nb, const VectorView<Dim>& solidForce,
               const Vec<Dim>& bodyAcceleration, double dt, bool settling);
  // Settling = Free bodies while the scene settles: at rest when it starts, V and Omega times `factor`
  // after each step (the fluid's damping), and their Initial Velocity and spin at t = 0 (`atRest`).
  void startSettling();
  void settle(ParticleSet<Dim>& ps, double factor, bool atRest);
  // Puts every body's particles at its pose with its rigid velocity.
  void place(ParticleSet<Dim>& ps) const {
    for (std::size_t i = 0; i < bodies_.size(); ++i) place(ps, i, bodies_[i], nullptr);
  }
  // Back to the state at the start of the step (a failed step), particles included.
  void restore(ParticleSet<Dim>& ps);
  // Kinematic no-penetration (Rigid Bodies/No Penetration): a fluid particle that moved inside a
  // body's surface is put back on it and loses its velocity into the body (relative to the body's
  // surface velocity there), as Physics/Walls/No Penetration does at the walls.
  void keepFluidOutside(ParticleSet<Dim>& ps) const;
  // Throws naming the particle and the body when a fluid particle is inside a body by more than
  // half a spacing (it crossed the first body layer).
  void checkNoFluidInside(const ParticleSet<Dim>& ps) const;
  // Fluid pressure at every probe (Shepard interpolation over the fluid within the kernel support).
  void measureProbes(const ParticleSet<Dim>& ps, const Kernel<Dim>& kernel);
  // Kinetic and potential energy of all bodies (-M g . X, g = Fluid/Gravity).
  double kineticEnergy() const;
  double potentialEnergy() const;
  const Vec<Dim>& gravity() const { return gravity_; }

  // The contact rule: a body particle closer than `contactDistance` (dx) to a wall particle or to
  // another body's particle is in contact; if the bodies approach at the mean contact point along
  // the mean contact normal, an impulse removes (1 + e) of that approach speed (e = 0: inelastic).
  double contactDistance() const { return contactDistance_; }
  void setContact(double distance, double restitution) {
    contactDistance_ = distance;
    restitution_ = restitution;
  }
  // Rigid Bodies/Added Mass Stabilisation c and the fluid's density (see correct()).
  void setAddedMassStabilisation(double c, double fluidDensity) {
    addedMassFactor_ = c;
    fluidDensity_ = fluidDensity;
  }

 private:
  void place(ParticleSet<Dim>& ps, std::size_t i, const RigidBody<Dim>& b, const VectorView<Dim>* v0) const;
  // In place over n values: their sums over the ranks.
  void sumOverRanks(double* values, std::size_t n) const {
    if (ranks_ && ranks_->size() > 1 && n > 0) ranks_->sum(values, static_cast<int>(n));
  }
  static bool held(const RigidBody<Dim>& b, bool settling) { return settling && !b.spec.settlesWithPool; }
  double rotationalAddedInertia(const RigidBody<Dim>& b) const;
  void contact(const ParticleSet<Dim>& ps, const Neighbourhood<Dim>& nb, bool settling);
  // Every body's force and torque (about X) from the fluid force on its particles, over the ranks.
  void sumLoads(const ParticleSet<Dim>& ps, const VectorView<Dim>& solidForce);
  // V += dt accel, Omega += dt angularAccel on the components that are free.
  void advance(RigidBody<Dim>& b, const Vec3& accel, const Vec3& angularAccel, double dt) const;

  std::vector<RigidBody<Dim>> bodies_;
  std::vector<std::vector<std::size_t>> members_;
  std::vector<std::size_t> ownedMembers_;
  const Communicator* ranks_ = nullptr;
  std::vector<RigidBody<Dim>> saved_;  // the state at the start of the step
  double contactDistance_ = 0.0, restitution_ = 0.0, addedMassFactor_ = 0.0, fluidDensity_ = 1000.0;
  Vec<Dim> gravity_{};
};

}  // namespace plunge
