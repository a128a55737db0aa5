// Pressure projection (Cummins & Rudman 1999): solve div(grad p / rho) = div u* / dt on all
// particles (fluid, walls, bodies), then u^{n+1} = u* - dt grad p / rho on fluid particles.
// The PPE graph and preconditioner structure are reused while the neighbour lists keep their
// structure (PressureSolver).
#include "physics/modules/Modules.hpp"

#include "physics/FreeSurface.hpp"

#include <algorithm>
#include <chrono>

namespace plunge {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

template <int Dim>
PressureProjection<Dim>::PressureProjection(const ModuleSetup& s,
                                            std::vector<Module<Dim>*> conditions)
    : conditions_(std::move(conditions)),
      solver_(s.scene.sublist("Linear Solver"), s.ranks),
      etaOverH_(s.scene.sublist("Pressure").get<double>("Laplacian Eta")) {
  const auto& p = s.scene.sublist("Pressure");
  divergence_ = divergenceFormFromName(p.get<std::string>("Divergence Form"));
  bulkGradient_ = gradientFormFromName(p.get<std::string>("Gradient Form"));
  surfaceGradient_ = gradientFormFromName(p.get<std::string>("Surface Gradient Form"));
  const std::string wd = p.get<std::string>("Wall Divergence");
  wallDivergence_ = wd == "Zero" ? WallDivergence::Zero
                    : wd == "Non-Conservative" ? WallDivergence::NonConservative
                                               : WallDivergence::SameAsFluid;
  clampWallSuction_ = p.get<bool>("Clamp Wall Suction");
  clampFluidSuction_ = p.get<bool>("Clamp Fluid Suction");
  extrapolateWalls_ = p.get<std::string>("Wall Pressure") == "Extrapolated";
  dryWallsAreAir_ = p.get<std::string>("Dry Wall Gradient") == "Air";
  passiveBodies_ = passiveBodyCoupling(s.scene);
  densityRelaxation_ = p.get<double>("Density Relaxation");
  if (densityRelaxation_ > 0.0) shepard0_ = latticeShepardSum<Dim>(s.kernel<Dim>(), s.lattice);
  needsL_ = divergence_ == DivergenceForm::Corrected || bulkGradient_ == GradientForm::Corrected ||
            surfaceGradient_ == GradientForm::Corrected;
}

template <int Dim>
std::string PressureProjection<Dim>::solverDescription() const {
  return solver_.description();
}

template <int Dim>
void PressureProjection<Dim>::apply(StepContext<Dim>& ctx) {
  auto t0 = std::chrono::steady_clock::now();
  ctx.refreshGhosts(ctx.ps.v.data(), Dim);  // u* of the ghosts (the predictor wrote the owned ones)
  rightHandSide(ctx);
  const double K = classifyRows(ctx);
  if (densityRelaxation_ > 0.0) relaxDensity(ctx);
  buildPressureGraph(ctx.list, system_);
  assemblePressureMatrix<Dim>(ctx.nb(), rows_, K, system_, etaOverH_, &missing_);
  setPressureRhs(div_, ctx.dt, rows_, system_);
  for (std::size_t a = 0; a < ctx.ps.nOwned; ++a)
    if (rows_[a] == SurfaceRow::Extrapolated) system_.rhs(a) = wallRhs_[a];
  ctx.timings.assembly += since(t0);

  solver_.setCoordinates(ctx.ps.x.data(), Dim);  // MueLu's repartitioning of the coarse levels
  const SolveReport report = solver_.solve(system_, ctx.ps.gid, ctx.ps.p, ctx.step);
  ctx.timings.matrix += report.tMatrix;
  ctx.timings.precond += report.tPrecond;
  ctx.timings.solve += report.tSolve;
  ctx.ppeIterations = report.iterations;
  ctx.ppeResidual = report.relativeResidual;
  ctx.ppeFallback = report.fallback;

  t0 = std::chrono::steady_clock::now();
  correctVelocity(ctx);
  ctx.timings.other += since(t0);
}

template <int Dim>
void PressureProjection<Dim>::extrapolatedWalls(StepContext<Dim>& ctx) {
  // Adami et al. (2012): a solid particle s (wall, or body with the Solid coupling) takes the
  // Shepard average over its fluid neighbours f of p_f + rho_f (a_f - a_s).(x_s - x_f), a_f =
  // (u*_f - u^n_f)/dt the fluid's predictor acceleration (gravity, viscosity) and a_s the solid's
  // own: 0 for a wall, the centripetal Omega x (Omega x r) for a body. A free body's translational
  // and angular acceleration are left out: they come from the force this pressure gives, and fed
  // back they made a floating cylinder settling with the pool unstable (its kinetic energy grew
  // 1e6-fold in 19 steps at D/dx = 10). In the divergence the solid moves with its own velocity
  // plus the fluid's average predictor increment, so the body force is not counted twice (once in
  // the solid's pressure, once as a velocity jump).
  auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const std::size_t n = ps.nOwned;
  wallRhs_.assign(n, 0.0);
  wallWet_.assign(n, 0);
  if (solidV_.extent(0) != n) solidV_ = VectorView<Dim>("solid velocity", n);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    if (!solidInPpe(ps.kindOf(a), passiveBodies_)) continue;
    Vec3 as{};
    if (ps.kindOf(a) == ParticleKind::Body) {
      const auto& body = (*ctx.bodies)[ps.body(a)];
      Vec3 r{};
      for (int d = 0; d < Dim; ++d) r[d] = ps.x(a, d) - body.X[d];
      as = cross(body.Omega, cross(body.Omega, r));
    }
    double w = 0.0, s = 0.0;
    Vec<Dim> du{};
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>&) {
      if (ps.kind(b) != static_cast<int>(ParticleKind::Fluid)) return;  // fluid b: read only
      const double wab = ctx.kernel.W(r);
      double acc = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double inc = ps.v(b, d) - ctx.v0(b, d);
        du[d] += wab * inc;
        acc += (inc / ctx.dt - as[d]) * rab[d];
      }
      w += wab;
      s += wab * ps.rho(b) * acc;
    });
    wallWet_[a] = w > 0.0;
    wallRhs_[a] = w > 0.0 ? s / w : 0.0;
    for (int d = 0; d < Dim; ++d) {
      solidV_(a, d) = ps.v(a, d);
      ps.v(a, d) += w > 0.0 ? du[d] / w : 0.0;
    }
  }
}

template <int Dim>
void PressureProjection<Dim>::rightHandSide(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const std::size_t n = ps.nOwned;
  if (needsL_) {
    // The reaction on a body particle reads its ghost fluid neighbours' L (correctVelocity).
    const std::size_t rowsL = ctx.bodies && !ctx.bodies->empty() ? ps.size() : n;
    if (L_.extent(0) != rowsL) L_ = TensorView<Dim>("renormalisation", rowsL);
    renormalisation<Dim>(nb, L_);
    if (rowsL > n) ctx.refreshGhosts(L_.data(), Dim * Dim);
  }
  if (div_.extent(0) != n) div_ = ScalarView("div u*", n);
  if (extrapolateWalls_) {
    extrapolatedWalls(ctx);
    ctx.refreshGhosts(ps.v.data(), Dim);  // the solids' divergence velocity
  }
  // Laplacian solid rows (walls and bodies): the one-sided support of the outer layers makes the
  // renormalised divergence meaningless there, so solids take the plain form with their own
  // (zero or rigid) velocity (or none: no divergence inside a solid). Each row is computed once,
  // in its own form.
  const bool solidForm = !extrapolateWalls_ && wallDivergence_ != WallDivergence::SameAsFluid;
  if (solidForm) {
    solidRow_.resize(n);
    for (std::size_t a = 0; a < n; ++a) solidRow_[a] = solidInPpe(ps.kindOf(a), passiveBodies_);
  }
  divergence<Dim>(nb, ps.v, divergence_, L_, div_, solidForm ? &solidRow_ : nullptr, 0);
  if (extrapolateWalls_)  // solids keep their own velocity (walls at rest, bodies rigid)
    for (std::size_t a = 0; a < n; ++a)
      if (solidInPpe(ps.kindOf(a), passiveBodies_))
        for (int d = 0; d < Dim; ++d) ps.v(a, d) = solidV_(a, d);
  if (solidForm) {
    if (wallDivergence_ == WallDivergence::NonConservative)
      divergence<Dim>(nb, ps.v, DivergenceForm::NonConservative, L_, div_, &solidRow_, 1);
    else
      for (std::size_t a = 0; a < n; ++a)
        if (solidRow_[a]) div_(a) = 0.0;
  }
}

template <int Dim>
double PressureProjection<Dim>::classifyRows(const StepContext<Dim>& ctx) {
  const auto& ps = ctx.ps;
  const std::size_t n = ps.nOwned;
  // Interior unless a pressure condition (the free surface) says otherwise.
  rows_.assign(n, SurfaceRow::Interior);
  missing_.assign(n, 0.0);
  mask_.clear();
  double K = 0.0;
  freeSurface_ = false;
  for (Module<Dim>* c : conditions_) {
    c->classifyRows(ctx, rows_, missing_);
    c->surfaceMask(rows_, mask_);
    K = c->fullSupportK();
    freeSurface_ = freeSurface_ || c->fixesPressureLevel();
  }
  // Extrapolated solids: wet ones follow the fluid, dry ones are at ambient pressure.
  if (extrapolateWalls_)
    for (std::size_t a = 0; a < n; ++a)
      if (solidInPpe(ps.kindOf(a), passiveBodies_))
        rows_[a] = wallWet_[a] ? SurfaceRow::Extrapolated : SurfaceRow::Dirichlet;
  // Without a free surface (closed or periodic boxes) the PPE fixes p only up to a constant:
  // pin the fluid particle of the smallest global id (over all ranks) to p = 0.
  if (!freeSurface_) {
    double first = 1e300;
    for (std::size_t a = 0; a < n; ++a)
      if (ps.kind(a) == static_cast<int>(ParticleKind::Fluid)) first = std::min(first, double(ps.gid(a)));
    first = -ctx.maxOverRanks(-first);
    for (std::size_t a = 0; a < n; ++a)
      if (double(ps.gid(a)) == first) rows_[a] = SurfaceRow::Dirichlet;
  }
  // The ghosts' rows too: a Dirichlet ghost's column is dropped from the matrix (and relaxDensity
  // reads the neighbours' rows).
  rows_.resize(ps.size(), SurfaceRow::Interior);
  ctx.refreshGhosts(rows_.data());
  if (!mask_.empty()) {  // the gradient form of ghost fluid, for the reaction on body particles
    mask_.resize(ps.size(), 0);
    ctx.refreshGhosts(mask_.data());
  }
  return K;
}

template <int Dim>
void PressureProjection<Dim>::relaxDensity(const StepContext<Dim>& ctx) {
  // div u^{n+1} = -alpha/dt (1 - S_a/S0): the PPE sees div u* + alpha/dt (1 - S_a/S0) as its source.
  // Only where the whole support is fluid or wall: a support cut by the free surface lowers S by
  // truncation, not by expansion.
  const auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const std::size_t n = ps.nOwned;
  if (shepard_.extent(0) != n) shepard_ = ScalarView("Shepard sum", n);
  shepardSum<Dim>(nb, shepard_);
  const double rate = densityRelaxation_ / ctx.dt;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    if (ps.kind(a) != static_cast<int>(ParticleKind::Fluid) || rows_[a] != SurfaceRow::Interior) continue;
    bool full = true;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>&, double, const Vec<Dim>&) {
      full = full && (ps.kind(b) != static_cast<int>(ParticleKind::Fluid) || rows_[b] == SurfaceRow::Interior);
    });
    if (full) div_(a) += rate * (1.0 - shepard_(a) / shepard0_);
  }
}

template <int Dim>
void PressureProjection<Dim>::correctVelocity(StepContext<Dim>& ctx) {
  // u^{n+1} = u* - dt grad p / rho on fluid particles (walls stay at rest, bodies move rigidly).
  auto& ps = ctx.ps;
  const std::size_t n = ps.nOwned;
  if (gradP_.extent(0) != n) gradP_ = VectorView<Dim>("grad p", n);
  // A solid cannot pull the fluid: negative wall and body pressure (the fluid leaving the solid) is
  // clipped; with Clamp Fluid Suction the fluid's own tension is clipped too (tensile instability).
  for (std::size_t a = 0; a < n; ++a)
    if ((clampWallSuction_ && solidInPpe(ps.kindOf(a), passiveBodies_)) || (clampFluidSuction_ && !ps.solid(a))) ps.p(a) = std::max(0.0, ps.p(a));
  ctx.refreshGhosts(ps.p.data());  // the gradient reads the neighbours' pressure
  const bool dryAir = dryWallsAreAir_ && freeSurface_;
  gradient<Dim>(ctx.nb(), ps.p, bulkGradient_, surfaceGradient_, mask_, L_, gradP_, dryAir, passiveBodies_);
  // What the fluid receives from a body, the body receives back (Eq. 16 from the fluid side).
  if (ctx.bodies && !ctx.bodies->empty() && ctx.solidForce.extent(0) >= n)
    pressureForceOnBodies<Dim>(ctx.nb(), ps.p, bulkGradient_, surfaceGradient_, mask_, L_, ctx.solidForce, dryAir,
                               passiveBodies_);
  const double dt = ctx.dt;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a)
    if (ps.kind(a) == static_cast<int>(ParticleKind::Fluid))
      for (int d = 0; d < Dim; ++d) ps.v(a, d) -= dt * gradP_(a, d) / ps.rho(a);
}

template class PressureProjection<2>;
template class PressureProjection<3>;

}  // namespace plunge
