// One ISPH simulation: the particles of a scene and the step of Algorithm 1 (Nair & Tomar 2016,
// the predictor-corrector of Lee et al. 2008):
//   r* = r^n + dt u^n
//   u* = u^n + dt/rho (div(2 mu D) + f_B)          Predictor modules
//   div(grad p / rho) = div u* / dt                Projection (with PressureCondition modules)
//   u^{n+1} = u* - dt grad p / rho
//   r^{n+1} = r^n + dt/2 (u^n + u^{n+1})
// with the rigid bodies moved alongside (physics/RigidBodies.hpp): R* before the neighbour
// search, V* after the predictor, V^{n+1} and R^{n+1} from the fluid's force after the projection.
//   shifting, wall checks                          PostStep modules
//
// On several MPI ranks (mpirun) each rank owns the particles of its part of space (core/Partition.hpp)
// and holds ghosts around it (core/Halo.hpp): a step starts with migration and a new halo once the
// particles have moved far enough (exchange), and the ghosts' positions, velocities and pressures are
// refreshed before the sweeps that read them. The
// step's numbers (time step, diagnostics) are reduced over the ranks, so every rank takes the same
// step; the pressure system is one distributed matrix.
#pragma once

#include "core/Halo.hpp"
#include "core/NeighbourSearch.hpp"
#include "physics/Module.hpp"

#include <Teuchos_ParameterList.hpp>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace plunge {

struct StepDiagnostics {
  long long step = 0;
  double time = 0, dt = 0;
  int ppeIterations = 0;
  double ppeResidual = 0, maxSpeed = 0, fluidKE = 0, fluidPE = 0, volume = 0;
  double bodyKE = 0, bodyPE = 0;  // all rigid bodies: translation + rotation, -M g . R
  StepTimings timings;  // each phase's largest time over the ranks
  std::string ppeFallback;  // non-empty: the PPE's first solver failed and the fallback solved it
};

// A failure that every rank meets in the same step, from values reduced over the ranks (the time
// step collapsing): reported once, by rank 0.
struct CollectiveFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <int Dim>
class Simulation {
 public:
  // `scene`: a validated scene (loadScene). Builds the particles and composes the modules, and
  // spreads them over the ranks of `comm` (MPI_COMM_SELF: this process runs the whole scene).
  explicit Simulation(const Teuchos::ParameterList& scene, MPI_Comm comm = MPI_COMM_WORLD);
  ~Simulation();
  // Its parts hold references to its own members (the ranks): it stays where it was made.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Advances one step. On failure (NaN, particle out of the domain, solver failure, wall
  // crossing) throws std::runtime_error naming the step, the time and the first offending
  // particle, and leaves the particles at the last good state (the start of the step).
  // On several ranks a failure ends the job (MPI_Abort) after the failing rank says why; a failure
  // every rank finds together (CollectiveFailure) is said by rank 0 alone.
  void step();

  double time() const { return time_; }
  long long stepCount() const { return step_; }
  double endTime() const { return endTime_; }
  // Where the clock starts: -Time Stepping/Settling Time (0 without settling).
  double startTime() const { return startTime_; }
  bool finished() const;
  // Before t = 0: the damped settling phase (Time Stepping/Settling Time).
  bool settling() const { return time_ < 0.0; }
  void setClock(double time, long long step) { time_ = time; step_ = step; }
  // Distributed runs: every rank passes the same whole set (a checkpoint's, in global-id order) and
  // keeps its share of it (collective).
  void adopt(ParticleSet<Dim> all);

  // This rank's particles: owned [0, nOwned), then ghosts.
  ParticleSet<Dim>& particles() { return ps_; }
  const ParticleSet<Dim>& particles() const { return ps_; }
  const Communicator& ranks() const { return comm_; }
  bool distributed() const { return comm_.size() > 1; }
  // The largest rank's work over the mean (1: balanced; Parallel/Solid Work).
  double imbalance() const;
  // Distributed runs: how many times the ghosts were exchanged anew (with migration), and of these
  // how many also cut space anew.
  long long exchanges() const { return exchanges_; }
  long long rebalances() const { return rebalances_; }
  // Owned particles of a kind (or all) over the ranks.
  long long count(ParticleKind kind) const;
  long long count() const;
  const Domain<Dim>& domain() const { return domain_; }
  const RigidBodies<Dim>& bodies() const { return bodies_; }
  RigidBodies<Dim>& bodies() { return bodies_; }
  double spacing() const { return dx_; }
  // The lattice the particles started on (Geometry/Lattice, fitted to the scene).
  const Lattice& lattice() const { return lattice_; }

  std::vector<std::string> composedModules() const;
  std::string solverDescription() const;
  // Diagnostics of the current state and the last step's solver numbers and timings.
  StepDiagnostics diagnostics() const;

 private:
  double chooseTimeStep() const;
  void wrapPeriodic();
  void checkFinite() const;
  void settle(double dt, bool atRest);
  void checkBodies() const;
  void advance();  // the step; step() adds what a failure on one of several ranks needs
  void checkHaloReach();  // and whether the next step starts with an exchange
  VectorView<Dim> xExchanged_;  // owned positions at the last exchange
  // How far each owned particle may move from there (haloAllowances(), checkHaloReach).
  std::vector<double> allowance_;
  void haloAllowances();
  bool exchangeDue_ = true;
  long long exchanges_ = 0, rebalances_ = 0;
  static constexpr double kHaloReach = 2.0;  // partition cells in kernel supports (3.0: 50 exchanges instead of 88 in 300 steps of the dam break at L/80, 70 % more ghosts, the same wall time)

  const Teuchos::ParameterList scene_;
  ParticleSet<Dim> ps_;
  Domain<Dim> domain_;
  Lattice lattice_;
  std::unique_ptr<Kernel<Dim>> kernel_;
  std::unique_ptr<NeighbourSearch<Dim>> search_;
  NeighbourList list_;
  VectorView<Dim> x0_, v0_;
  double dx_, rho0_, mu_;
  Communicator comm_;
  std::unique_ptr<Partition<Dim>> partition_;  // distributed runs only
  std::unique_ptr<Halo<Dim>> halo_;
  double rebalanceAbove_ = 1.1;  // Parallel/Rebalance Imbalance
  double solidWork_ = 1.0;       // Parallel/Solid Work
  int preconditionerReuse_ = 1;  // Linear Solver/Preconditioner Reuse: new halos are made at its set-ups
  std::uint64_t ordering_ = 0;  // StepContext::ordering
  // Migration and a new halo (and a new balance when it is lost): at the first step and whenever a
  // particle has moved far enough since the last (checkHaloReach); in between the ghosts' values are
  // refreshed, the particle order and so the PPE's maps stay, and the preconditioner is reused.
  void exchange();
  // After the particles were reordered (distributed, exchanged): new ordering, the bodies re-indexed.
  void reordered();
  Vec<Dim> gravity_{};
  double time_ = 0.0, startTime_, endTime_, lastDt_ = 0.0, settlingDamping_;
  long long step_ = 0, maxSteps_;
  std::vector<Wall<Dim>> walls_;  // the Kind = Wall blocks
  RigidBodies<Dim> bodies_;
  VectorView<Dim> solidForce_;  // the fluid's force on each body particle this step
  bool passiveBodies_ = false;  // Rigid Bodies/Pressure Coupling = Passive Fluid
  bool bodyNoPenetration_ = true;  // Rigid Bodies/No Penetration
  std::vector<std::unique_ptr<Module<Dim>>> modules_;  // in step order
  StepTimings lastTimings_;
  int lastIterations_ = 0;
  double lastResidual_ = 0.0;
  std::string lastFallback_;
};

// The block a staggered lattice (Hexagonal, Face Centred Cubic) is fitted to: the first Fluid block
// of Shape Box, or null.
const Teuchos::ParameterList* latticeFitBox(const Teuchos::ParameterList& scene);
// The scene's lattice (Geometry/Lattice), staggered ones fitted to latticeFitBox, an even number of
// steps along the periodic axes.
Lattice sceneLattice(const Teuchos::ParameterList& scene, const std::array<bool, 3>& periodic);

// Builds the particles of the scene's Geometry/Blocks on its lattice (exposed for tests and tools).
template <int Dim>
ParticleSet<Dim> buildSceneParticles(const Teuchos::ParameterList& scene, const Lattice& lattice);
// The same with the scene's walls (sceneWalls) and bodies (bodySpecs) already read: the fluid is
// clipped to the walls' containers and left out of the bodies; the bodies' particles follow the fluid
// and walls, body index = position in `bodies`.
template <int Dim>
ParticleSet<Dim> buildSceneParticles(const Teuchos::ParameterList& scene, const Lattice& lattice,
                                     const std::vector<Wall<Dim>>& walls, const std::vector<BodySpec<Dim>>& bodies);

}  // namespace plunge
