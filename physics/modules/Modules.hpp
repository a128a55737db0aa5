// The built-in physics modules. Each is a few dozen lines in its own file; the parameters each
// reads are declared in moduleValidParameters() (ModuleRegistry.cpp).
#pragma once

#include "core/Geometry.hpp"
#include "physics/Module.hpp"
#include "physics/Operators.hpp"
#include "physics/PressureSystem.hpp"
#include "solvers/PressureSolver.hpp"

namespace plunge {

// "Body Force": u* += dt g (ramped). Reads Fluid/Gravity, Physics/Body Force/Ramp Time.
template <int Dim>
class BodyForce : public Module<Dim> {
 public:
  explicit BodyForce(const ModuleSetup& s);
  std::string name() const override { return "Body Force"; }
  Stage stage() const override { return Stage::Predictor; }
  void apply(StepContext<Dim>& ctx) override;
  double rampFactor(double t) const;

 private:
  double rampTime_, startTime_;
};

// "Viscosity": Morris (1997) viscous term. Reads Fluid/Viscosity and Physics/Viscosity.
template <int Dim>
class Viscosity : public Module<Dim> {
 public:
  explicit Viscosity(const ModuleSetup& s);
  std::string name() const override { return "Viscosity"; }
  Stage stage() const override { return Stage::Predictor; }
  void apply(StepContext<Dim>& ctx) override;

 private:
  bool mirror_, bodyMirror_;
  double betaMax_;
  std::vector<double> wallDistance_;  // per particle, distance to the nearest walled face
  std::vector<double> bodyDistance_;  // per particle, distance to the nearest body's surface
};

// "Free Surface": Nair-Tomar or a detection criterion. Reads the "Free Surface" sublist.
template <int Dim>
class FreeSurfaceModule : public Module<Dim> {
 public:
  explicit FreeSurfaceModule(const ModuleSetup& s);
  std::string name() const override { return "Free Surface"; }
  Stage stage() const override { return Stage::PressureCondition; }
  void apply(StepContext<Dim>&) override {}
  void classifyRows(const StepContext<Dim>& ctx, std::vector<SurfaceRow>& rows,
                    std::vector<double>& missing) override;
  double fullSupportK() const override { return condition_.fullSupportK(); }
  bool fixesPressureLevel() const override { return condition_.settings().method != FreeSurfaceMethod::None; }
  void surfaceMask(const std::vector<SurfaceRow>& rows, std::vector<unsigned char>& mask) const override;

 private:
  // Wall particles: the kernel sums W and F over a full lattice on the fluid side of the walls
  // (inside their containers), computed once (walls do not move).
  void computeWallFluidSide(const StepContext<Dim>& ctx);

  FreeSurfaceCondition<Dim> condition_;
  Lattice lattice_;
  bool wallCorrection_;
  double etaOverH_;
  std::vector<double> wallSideW_, wallSideF_;
  std::uint64_t wallSideOrdering_ = 0;  // StepContext::ordering the sums were computed for
  bool passiveBodies_;  // body particles are classified like fluid (Rigid Bodies/Pressure Coupling)
};

// "Pressure Projection": PPE + velocity correction. Reads "Pressure" and "Linear Solver".
template <int Dim>
class PressureProjection : public Module<Dim> {
 public:
  PressureProjection(const ModuleSetup& s, std::vector<Module<Dim>*> conditions);
  std::string name() const override { return "Pressure Projection"; }
  Stage stage() const override { return Stage::Projection; }
  void apply(StepContext<Dim>& ctx) override;
  std::string solverDescription() const;

 private:
  void rightHandSide(StepContext<Dim>& ctx);         // div u* (and extrapolated wall states)
  void extrapolatedWalls(StepContext<Dim>& ctx);   // wall states of Wall Pressure = Extrapolated
  double classifyRows(const StepContext<Dim>& ctx);  // returns the full-support K
  void relaxDensity(const StepContext<Dim>& ctx);    // the Density Relaxation source on div_
  void correctVelocity(StepContext<Dim>& ctx);

  std::vector<Module<Dim>*> conditions_;
  PressureSolver solver_;
  double etaOverH_;
  DivergenceForm divergence_;
  GradientForm bulkGradient_, surfaceGradient_;
  enum class WallDivergence { NonConservative, Zero, SameAsFluid } wallDivergence_;
  bool clampWallSuction_ = true, clampFluidSuction_ = false;
  bool extrapolateWalls_ = false;
  bool dryWallsAreAir_ = true;  // "Dry Wall Gradient = Air"
  bool freeSurface_ = false;    // a pressure condition fixes p = 0 at a free surface
  bool passiveBodies_ = false;  // Rigid Bodies/Pressure Coupling = Passive Fluid
  double densityRelaxation_ = 0.0, shepard0_ = 1.0;
  ScalarView shepard_;
  std::vector<double> wallRhs_;
  VectorView<Dim> solidV_;  // the solids' own velocity while the extrapolated divergence moves them
  std::vector<unsigned char> wallWet_;
  bool needsL_ = false;
  TensorView<Dim> L_;
  ScalarView div_;
  std::vector<unsigned char> solidRow_;  // solid PPE rows, whose divergence takes the Wall Divergence form
  VectorView<Dim> gradP_;
  std::vector<SurfaceRow> rows_;
  std::vector<unsigned char> mask_;
  std::vector<double> missing_;
  PressureSystem system_;
};

// "Walls": checks that no fluid particle crosses a wall block (StepContext::walls).
template <int Dim>
class Walls : public Module<Dim> {
 public:
  explicit Walls(const ModuleSetup& s);
  std::string name() const override { return "Walls"; }
  Stage stage() const override { return Stage::PostStep; }
  void apply(StepContext<Dim>& ctx) override;

 private:
  double dx_;
  bool noPenetration_;
};

// "Shifting": Lind et al. (2012) particle shifting. Reads Physics/Shifting.
template <int Dim>
class Shifting : public Module<Dim> {
 public:
  explicit Shifting(const ModuleSetup& s);
  std::string name() const override { return "Shifting"; }
  Stage stage() const override { return Stage::PostStep; }
  void apply(StepContext<Dim>& ctx) override;

 private:
  void carryVelocity(StepContext<Dim>& ctx);
  double dx_, A_, surfaceThreshold_, maxShift_;
  bool correctVelocity_;
  VectorView<Dim> shift_;
  TensorView<Dim> L_, gradU_;
};

}  // namespace plunge
