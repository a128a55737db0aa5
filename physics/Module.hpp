// A physics module: one named part of the projection step, composed at run time from the
// scene's "Physics/Modules" list. A module declares the stage it belongs to; the step calls
// only the modules the scene named, so a module that is not named is never constructed and
// costs nothing (no viscous loop without "Viscosity", no correction pass without "Free Surface").
#pragma once

#include "core/Halo.hpp"
#include "physics/FreeSurface.hpp"
#include "physics/Neighbourhood.hpp"
#include "physics/RigidBodies.hpp"
#include "physics/Wall.hpp"

#include <Teuchos_ParameterList.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace plunge {

// Where a module acts in Algorithm 1 (Nair & Tomar 2016, after Lee et al. 2008).
enum class Stage {
  Predictor,         // u* = u^n + dt/rho (div(2 mu D) + f_B): adds to ctx.ps.v (and the
                     // reactions on body particles to ctx.solidForce)
  PressureCondition, // classifies PPE rows (free surface); called by the projection
  Projection,        // solves the PPE and corrects u^{n+1} = u* - dt grad p / rho
  PostStep,          // after r^{n+1}: shifting, boundary checks
};

// Wall seconds of one step by phase: neighbour search, the predictor modules (body force,
// viscosity), the PPE's assembly (right-hand side, surface rows, values), its Tpetra matrix, the
// preconditioner's set-up, the Krylov solve, and the rest (velocity correction, shifting, bodies,
// checks).
struct StepTimings {
  double neighbours = 0, predictor = 0, assembly = 0, matrix = 0, precond = 0, solve = 0, other = 0;
  double total() const { return neighbours + predictor + assembly + matrix + precond + solve + other; }
  StepTimings& operator+=(const StepTimings& t) {
    neighbours += t.neighbours;
    predictor += t.predictor;
    assembly += t.assembly;
    matrix += t.matrix;
    precond += t.precond;
    solve += t.solve;
    other += t.other;
    return *this;
  }
};

// Everything a module sees during one step.
template <int Dim>
struct StepContext {
  ParticleSet<Dim>& ps;
  const Domain<Dim>& domain;
  const Kernel<Dim>& kernel;
  const NeighbourList& list;
  VectorView<Dim> x0, v0;  // r^n and u^n (ps.x holds r*, ps.v holds u* during the predictor)
  double dx = 0, rho0 = 0, mu = 0;
  Vec<Dim> gravity{};
  double time = 0, dt = 0;
  long long step = 0;
  StepTimings timings;
  int ppeIterations = 0;
  double ppeResidual = 0;
  std::string ppeFallback;  // why the PPE's first solver failed this step (On Failure = Fallback)
  // Rigid bodies (Simulation::step moves them): their shapes and viscosity for the modules, and
  // what the modules give back: the force of the fluid on each body particle this step (the
  // reaction of the pair terms of each force the fluid receives from it; zero elsewhere), and the
  // body-force acceleration applied to the fluid this step (Body Force, with its ramp).
  const RigidBodies<Dim>* bodies = nullptr;
  VectorView<Dim> solidForce;
  Vec<Dim> bodyAcceleration{};
  // The scene's wall boxes (read once by the Simulation).
  const std::vector<Wall<Dim>>* walls = nullptr;
  // Distributed runs (core/Halo.hpp): the ghosts' exchange (null on one rank) and the ranks.
  // `ordering` changes whenever the particles' indices may have changed (migration), so that a
  // module keeping per-particle values between steps knows when to compute them anew.
  const Halo<Dim>* halo = nullptr;
  const Communicator* ranks = nullptr;
  std::uint64_t ordering = 0;

  Neighbourhood<Dim> nb() const { return {ps, list, kernel, domain}; }
  // Before a sweep that reads a neighbour's value of an array whose owned entries were written
  // since the last exchange: the ghosts' entries from their owners (`width` values per particle).
  template <class T>
  void refreshGhosts(T* values, int width = 1) const {
    if (halo) halo->refresh(values, width);
  }
  // A number that every rank must agree on (the largest speed for a shift length, ...).
  double maxOverRanks(double x) const { return ranks ? ranks->max(x) : x; }
};

template <int Dim>
class Module {
 public:
  virtual ~Module() = default;
  virtual std::string name() const = 0;
  virtual Stage stage() const = 0;
  virtual void apply(StepContext<Dim>& ctx) = 0;
  // Stage::PressureCondition only: marks rows Corrected/Dirichlet/Augmented; for Augmented rows
  // `missing` gets the sum of V_b F_ab over the missing neighbours (<= 0).
  virtual void classifyRows(const StepContext<Dim>& ctx, std::vector<SurfaceRow>& rows,
                            std::vector<double>& missing) {}
  // Stage::PressureCondition only: the full-support diagonal value K of corrected rows.
  virtual double fullSupportK() const { return 0.0; }
  // Stage::PressureCondition only: whether the condition fixes the pressure level (Dirichlet).
  virtual bool fixesPressureLevel() const { return false; }
  // Particles whose pressure gradient uses the surface form (PressureCondition only).
  virtual void surfaceMask(const std::vector<SurfaceRow>& rows, std::vector<unsigned char>& mask) const {}
};

// Everything a module's constructor may read: the validated scene and the set-up numbers.
struct ModuleSetup {
  const Teuchos::ParameterList& scene;
  double dx;
  double h;
  KernelType kernelType;
  Lattice lattice;  // the lattice the particles started on (Geometry/Lattice)
  double startTime;  // the clock at the first step: -Settling Time when the scene settles first
  const Communicator& ranks;  // the ranks the run is spread over (the pressure solve's)
  // The scene's kernel (Kernel/Type at smoothing length h).
  template <int Dim>
  Kernel<Dim> kernel() const { return Kernel<Dim>(kernelType, h); }
};

}  // namespace plunge
