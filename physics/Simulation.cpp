#include "physics/Simulation.hpp"

#include "core/Geometry.hpp"
#include "physics/ModuleRegistry.hpp"
#include "physics/SceneValues.hpp"
#include "physics/modules/Modules.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <unordered_map>
#include <stdexcept>

namespace plunge {

using Teuchos::Array;
using Teuchos::ParameterList;

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <int Dim>
bool isFluid(const ParticleSet<Dim>& ps, std::size_t a) {
  return ps.kind(a) == static_cast<int>(ParticleKind::Fluid);
}
}  // namespace

const ParameterList* latticeFitBox(const ParameterList& scene) {
  const auto& blocks = scene.sublist("Geometry").sublist("Blocks");
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const auto& b = blocks.sublist(blocks.name(it));
    if (b.get<std::string>("Kind") == "Fluid" && b.get<std::string>("Shape") == "Box") return &b;
  }
  return nullptr;
}

Lattice sceneLattice(const ParameterList& scene, const std::array<bool, 3>& periodic) {
  const auto& geo = scene.sublist("Geometry");
  const double dx = geo.get<double>("Particle Spacing");
  const LatticeType type = latticeTypeFromName(geo.get<std::string>("Lattice"));
  if (type == LatticeType::Square) return Lattice::square(dx);
  std::array<double, 3> fit{};  // 0: not fitted
  if (const ParameterList* box = latticeFitBox(scene)) {
    const auto& lo = box->get<Array<double>>("Lower Corner");
    const auto& hi = box->get<Array<double>>("Upper Corner");
    for (int d = 0; d < lo.size() && d < 3; ++d) fit[d] = hi[d] - lo[d];
  }
  if (type == LatticeType::Hexagonal) return Lattice::hexagonal(dx, fit[0], fit[1]);
  if (type == LatticeType::ClosePackedLayers) return Lattice::closePackedLayers(dx, fit, periodic);
  if (type == LatticeType::BodyCentredTetragonal)
    return Lattice::bodyCentredTetragonal(dx, geo.get<double>("Axial Ratio"), fit, periodic);
  return Lattice::faceCentredCubic(dx, fit, periodic);
}

template <int Dim>
ParticleSet<Dim> buildSceneParticles(const ParameterList& scene, const Lattice& lattice) {
  return buildSceneParticles<Dim>(scene, lattice, sceneWalls<Dim>(scene), bodySpecs<Dim>(scene));
}

template <int Dim>
ParticleSet<Dim> buildSceneParticles(const ParameterList& scene, const Lattice& lattice,
                                     const std::vector<Wall<Dim>>& walls, const std::vector<BodySpec<Dim>>& bodies) {
  const double volume = lattice.cellVolume<Dim>();
  const double rho = scene.sublist("Fluid").get<double>("Density");
  const auto& blocks = scene.sublist("Geometry").sublist("Blocks");
  ParticleBuilder<Dim> builder;
  std::size_t nextWall = 0;  // walls are in block order
  // The fluid fills its block where it is inside a wall's container (if the scene has walls), not in
  // another wall's layers, and not inside a body's shape.
  auto solidFree = [&](std::vector<Vec<Dim>> pts) {
    std::vector<Vec<Dim>> kept;
    for (const auto& x : pts) {
      auto beyond = [&](const Wall<Dim>& w) { return w.fluidDistance(x.data()) < 0.0; };
      auto inLayers = [&](const Wall<Dim>& w) { return beyond(w) && w.alongside(x.data(), 0.0); };
      const bool contained = walls.empty() || !std::all_of(walls.begin(), walls.end(), beyond);
      if (contained && std::none_of(walls.begin(), walls.end(), inLayers) &&
          std::none_of(bodies.begin(), bodies.end(), [&](const auto& b) { return b.signedDistance(x) < 0.0; }))
        kept.push_back(x);
    }
    return kept;
  };
  // Initial velocity per block: u = U + rate * (x - centre), applied after building.
  struct Motion { std::size_t begin, end; Vec<Dim> u, rate, centre, lo; double width; bool taylorGreen; };
  std::vector<Motion> motions;
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const std::string name = blocks.name(it);
    const auto& b = blocks.sublist(name);
    const bool box = b.get<std::string>("Shape") == "Box";
    const Vec<Dim> lo = vecOf<Dim>(b, "Lower Corner"), hi = vecOf<Dim>(b, "Upper Corner");
    try {
      if (b.get<std::string>("Kind") == "Body") continue;  // below, after the fluid and walls
      if (b.get<std::string>("Kind") == "Wall") {  // the lattice continued beyond the walled surface
        builder.addWithVolume(walls[nextWall++].particles(lattice), ParticleKind::Wall, rho, volume);
        continue;
      }
      Motion m;
      m.begin = builder.size();
      Vec<Dim> centre = vecOf<Dim>(b, "Centre");
      if (box) {
        builder.addWithVolume(solidFree(fillBox<Dim>(lo, hi, lattice)), ParticleKind::Fluid, rho, volume);
        for (int d = 0; d < Dim; ++d) centre[d] = 0.5 * (lo[d] + hi[d]);
      } else {
        builder.addWithVolume(solidFree(fillEllipsoid<Dim>(centre, vecOf<Dim>(b, "Semi-Axes"), lattice)),
                              ParticleKind::Fluid, rho, volume);
      }
      m.end = builder.size();
      m.u = vecOf<Dim>(b, "Initial Velocity");
      m.rate = vecOf<Dim>(b, "Initial Strain Rate");
      m.centre = centre;
      m.lo = lo;
      m.width = hi[0] - lo[0];
      m.taylorGreen = b.get<std::string>("Velocity Field") == "Taylor-Green";
      if (m.taylorGreen && !box) throw std::invalid_argument("Velocity Field = Taylor-Green needs Shape = Box");
      motions.push_back(m);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("Geometry/Blocks/" + name + ": " + e.what());
    }
  }
  // Body particles carry the fluid's density when they are solid particles of the PPE, like walls,
  // and the body's own with the Passive Fluid coupling (physics/RigidBodies.hpp); the body's mass
  // is its density times the particles' volume either way.
  const bool passive = passiveBodyCoupling(scene);
  const auto& k = scene.sublist("Kernel");
  const double dx = scene.sublist("Geometry").get<double>("Particle Spacing");
  const double support =
      Kernel<Dim>(kernelTypeFromName(k.get<std::string>("Type")), k.get<double>("Smoothing Length Factor") * dx)
          .supportRadius();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const auto& b = bodies[i];
    const int layers = b.conformingLayers > 0 ? b.conformingLayers : static_cast<int>(std::ceil(support / dx)) + 1;
    std::vector<LayoutPoint<Dim>> pts;
    try {
      pts = b.shape.layout(b.layout, lattice, layers);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("Geometry/Blocks/" + b.name + ": " + e.what());
    }
    const Mat3 R = b.orientation.matrix();
    for (const auto& p : pts) {
      const Vec3 r = R * to3<Dim>(p.x);
      Vec<Dim> x;
      for (int d = 0; d < Dim; ++d) x[d] = b.centre[d] + r[d];
      builder.addWithVolume({x}, ParticleKind::Body, passive ? b.density : rho, p.volume, static_cast<int>(i));
    }
  }
  ParticleSet<Dim> ps = builder.build();
  for (const auto& m : motions)
    for (std::size_t a = m.begin; a < m.end; ++a) {
      if (m.taylorGreen) {
        // Taylor-Green vortex (2D; in 3D the same field in x-y, w = 0).
        const double k = 2.0 * M_PI / m.width, X = ps.x(a, 0) - m.lo[0], Y = ps.x(a, 1) - m.lo[1];
        ps.v(a, 0) = -m.u[0] * std::cos(k * X) * std::sin(k * Y);
        ps.v(a, 1) = m.u[0] * std::sin(k * X) * std::cos(k * Y);
        continue;
      }
      for (int d = 0; d < Dim; ++d) ps.v(a, d) = m.u[d] + m.rate[d] * (ps.x(a, d) - m.centre[d]);
    }
  return ps;
}

template <int Dim>
Simulation<Dim>::Simulation(const ParameterList& scene, MPI_Comm comm) : scene_(scene), comm_(comm) {
  const auto& dom = scene.sublist("Domain");
  domain_.lo = vecOf<Dim>(dom, "Lower Corner");
  domain_.hi = vecOf<Dim>(dom, "Upper Corner");
  {
    std::stringstream ss(dom.get<std::string>("Periodic"));
    std::string axis;
    while (ss >> axis) {
      const auto d = std::string("xyz").find(axis);
      if (axis.size() != 1 || d == std::string::npos || int(d) >= Dim)
        throw std::invalid_argument("Domain/Periodic: unknown axis '" + axis + "'");
      domain_.periodic[d] = true;
    }
  }
  dx_ = scene.sublist("Geometry").get<double>("Particle Spacing");
  rho0_ = scene.sublist("Fluid").get<double>("Density");
  mu_ = scene.sublist("Fluid").get<double>("Viscosity");
  gravity_ = vecOf<Dim>(scene.sublist("Fluid"), "Gravity");
  const auto& ts = scene.sublist("Time Stepping");
  endTime_ = ts.get<double>("End Time");
  maxSteps_ = ts.get<int>("Maximum Steps");
  startTime_ = time_ = -ts.get<double>("Settling Time");
  settlingDamping_ = ts.get<double>("Settling Damping Time");

  const auto& k = scene.sublist("Kernel");
  const double h = k.get<double>("Smoothing Length Factor") * dx_;
  kernel_ = std::make_unique<Kernel<Dim>>(kernelTypeFromName(k.get<std::string>("Type")), h);
  search_ = std::make_unique<NeighbourSearch<Dim>>(domain_, kernel_->supportRadius());
  std::array<bool, 3> periodic{};
  std::copy(domain_.periodic.begin(), domain_.periodic.end(), periodic.begin());
  lattice_ = sceneLattice(scene, periodic);
  walls_ = sceneWalls<Dim>(scene);
  std::vector<BodySpec<Dim>> specs = bodySpecs<Dim>(scene);
  ps_ = buildSceneParticles<Dim>(scene, lattice_, walls_, specs);
  if (ps_.count(ParticleKind::Fluid) == 0) throw std::invalid_argument("the scene has no fluid particles");
  bodies_ = RigidBodies<Dim>(std::move(specs), ps_, dx_, gravity_, &comm_);
  const auto& rb = scene.sublist("Rigid Bodies");
  bodies_.setContact(rb.get<double>("Contact Distance") * dx_, rb.get<double>("Contact Restitution"));
  passiveBodies_ = passiveBodyCoupling(scene);
  bodyNoPenetration_ = rb.get<bool>("No Penetration");
  bodies_.setAddedMassStabilisation(rb.get<double>("Added Mass Stabilisation"), rho0_);
  checkBodies();
  if (settling()) bodies_.startSettling();
  bodies_.place(ps_);
  try {
    search_->build(ps_, list_);  // fails now, not at step 1, if the scene puts particles outside
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("initial particles: ") + e.what() +
                                " (enlarge Domain or move the block)");
  }
  if (distributed()) {
    rebalanceAbove_ = scene.sublist("Parallel").get<double>("Rebalance Imbalance");
    solidWork_ = scene.sublist("Parallel").get<double>("Solid Work");
    preconditionerReuse_ = scene.sublist("Linear Solver").get<int>("Preconditioner Reuse");
    // Cells of kHaloReach supports: a particle may move half a support or more from where the halo
    // was made before it could miss a neighbour (Partition::allowance, checkHaloReach).
    partition_ = std::make_unique<Partition<Dim>>(domain_, kHaloReach * kernel_->supportRadius(), comm_);
    halo_ = std::make_unique<Halo<Dim>>(comm_);
    partition_->balance(ps_, solidWork_);  // every rank holds the whole set: the same cuts everywhere
    halo_->distribute(ps_, *partition_);
    reordered();
  }

  // Compose the modules the scene names, in step order; only those are constructed.
  const ModuleSetup setup{scene, dx_, h, kernel_->type(), lattice_, startTime_, comm_};
  auto& registry = ModuleRegistry<Dim>::instance();
  std::vector<std::string> names = splitModuleList(scene.sublist("Physics").get<std::string>("Modules"));
  std::vector<Module<Dim>*> conditions;
  bool projection = false;
  for (const auto& n : names) {
    if (n == "Pressure Projection") { projection = true; continue; }
    modules_.push_back(registry.create(n, setup));
    if (modules_.back()->stage() == Stage::PressureCondition) conditions.push_back(modules_.back().get());
  }
  if (projection) modules_.push_back(std::make_unique<PressureProjection<Dim>>(setup, conditions));
  std::stable_sort(modules_.begin(), modules_.end(),
                   [](const auto& a, const auto& b) { return a->stage() < b->stage(); });
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
double Simulation<Dim>::imbalance() const {
  double n = 0.0;  // this rank's work (Parallel/Solid Work)
  for (std::size_t a = 0; a < ps_.nOwned; ++a) n += ps_.solid(a) ? solidWork_ : 1.0;
  const double mean = comm_.sum(n) / comm_.size();
  return mean > 0.0 ? comm_.max(n) / mean : 1.0;
}

template <int Dim>
long long Simulation<Dim>::count(ParticleKind kind) const {
  long long c = 0;
  for (std::size_t a = 0; a < ps_.nOwned; ++a) c += ps_.kindOf(a) == kind;
  return comm_.sum(c);
}

template <int Dim>
long long Simulation<Dim>::count() const {
  return comm_.sum(static_cast<long long>(ps_.nOwned));
}

template <int Dim>
void Simulation<Dim>::adopt(ParticleSet<Dim> all) {
  if (!distributed()) throw std::logic_error("Simulation::adopt: for distributed runs");
  ps_ = std::move(all);
  partition_->balance(ps_, solidWork_);
  halo_->distribute(ps_, *partition_);
  exchangeDue_ = true;
  reordered();
}

template <int Dim>
void Simulation<Dim>::reordered() {
  ++ordering_;
  bodies_.index(ps_);
}

template <int Dim>
void Simulation<Dim>::exchange() {
  halo_->update(ps_, *partition_);
  if (imbalance() > rebalanceAbove_) {
    partition_->balance(ps_, solidWork_);
    halo_->update(ps_, *partition_);
    ++rebalances_;
  }
  reordered();
  ++exchanges_;
}

template <int Dim>
std::vector<std::string> Simulation<Dim>::composedModules() const {
  std::vector<std::string> n;
  for (const auto& m : modules_) n.push_back(m->name());
  return n;
}

template <int Dim>
std::string Simulation<Dim>::solverDescription() const {
  for (const auto& m : modules_)
    if (auto p = dynamic_cast<const PressureProjection<Dim>*>(m.get())) return p->solverDescription();
  return "none";
}

template <int Dim>
bool Simulation<Dim>::finished() const {
  return time_ >= endTime_ * (1.0 - 1e-12) || (maxSteps_ > 0 && step_ >= maxSteps_);
}

template <int Dim>
double Simulation<Dim>::chooseTimeStep() const {
  const auto& ts = scene_.sublist("Time Stepping");
  double dt = ts.get<double>("Time Step");
  if (ts.get<std::string>("Mode") == "Adaptive") {
    const double h = kernel_->h(), umax = comm_.max(ps_.fastest().second);
    dt = ts.get<double>("Maximum Time Step");
    if (umax > 0.0) dt = std::min(dt, ts.get<double>("CFL Factor") * h / umax);
    if (mu_ > 0.0) dt = std::min(dt, ts.get<double>("Viscous Factor") * h * h * rho0_ / mu_);
    const double g = std::sqrt(dot<Dim>(gravity_, gravity_));
    if (g > 0.0) dt = std::min(dt, ts.get<double>("Force Factor") * std::sqrt(h / g));
  }
  // Land exactly on t = 0 (the end of settling) and on the end time.
  const double left = (settling() ? 0.0 : endTime_) - time_;
  if (left > 0.0 && dt > left * (1.0 - 1e-9)) return left;
  if (dt < ts.get<double>("Minimum Time Step")) {  // every rank here: dt is reduced over them
    const auto [fastest, u] = ps_.fastest();
    const double umax = comm_.max(u);
    const double gid = comm_.max(ps_.nOwned > 0 && u == umax ? double(ps_.gid(fastest)) : -1.0);
    std::ostringstream msg;
    msg << "step " << step_ + 1 << " (t = " << time_ << " s): the time step collapsed to " << dt
        << " s, below Time Stepping/Minimum Time Step; the fastest particle (global id "
        << static_cast<long long>(gid) << ") moves at " << umax << " m/s: the run has gone unstable";
    throw CollectiveFailure(msg.str());
  }
  return dt;
}

template <int Dim>
void Simulation<Dim>::wrapPeriodic() {
  for (int d = 0; d < Dim; ++d) {
    if (!domain_.periodic[d]) continue;
    const double lo = domain_.lo[d], L = domain_.length(d);
    for (std::size_t a = 0; a < ps_.nOwned; ++a) {
      double& x = ps_.x(a, d);
      if (x < lo || x >= lo + L) x -= L * std::floor((x - lo) / L);
    }
  }
}

template <int Dim>
void Simulation<Dim>::checkFinite() const {
  for (std::size_t a = 0; a < ps_.nOwned; ++a) {
    bool ok = std::isfinite(ps_.p(a));
    for (int d = 0; d < Dim; ++d) ok = ok && std::isfinite(ps_.x(a, d)) && std::isfinite(ps_.v(a, d));
    if (!ok) {
      std::ostringstream msg;
      msg << "particle " << a << " (global id " << ps_.gid(a) << ", " << toString(ps_.kindOf(a))
          << ") has a non-finite position, velocity or pressure";
      throw std::runtime_error(msg.str());
    }
  }
}

// Set-up checks of the bodies, each naming its block: it must hold the kernel support, stay inside
// the domain and not overlap a wall or another body.
template <int Dim>
void Simulation<Dim>::checkBodies() const {
  const double support = kernel_->supportRadius();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const auto& b = bodies_[i];
    const std::string where = "Geometry/Blocks/" + b.spec.name + ": ";
    if (b.spec.shape.thickness() < support) {
      std::ostringstream msg;
      msg << where << "the body is " << b.spec.shape.thickness() << " m thick, thinner than the kernel support "
          << support << " m (make it thicker or the spacing finer)";
      throw std::invalid_argument(msg.str());
    }
    for (std::size_t k : bodies_.members(i))
      if (!domain_.contains(&ps_.x(k, 0)))
        throw std::invalid_argument(where + "the body reaches outside the Domain (enlarge Domain or move the body)");
    for (std::size_t c = 0; c < ps_.size(); ++c) {
      const bool otherSolid = ps_.kindOf(c) == ParticleKind::Wall ||
                              (ps_.kindOf(c) == ParticleKind::Body && ps_.body(c) != static_cast<int>(i));
      if (!otherSolid || b.signedDistance(&ps_.x(c, 0)) >= 0.0) continue;
      throw std::invalid_argument(where + "the body overlaps " +
                                  (ps_.kindOf(c) == ParticleKind::Wall ? std::string("a wall")
                                                                       : "the body '" + bodies_[ps_.body(c)].spec.name + "'"));
    }
  }
}

// Settling (t < 0): u <- u exp(-dt / tau) on the fluid, and u = 0 once the step reaches t = 0.
template <int Dim>
void Simulation<Dim>::settle(double dt, bool atRest) {
  const double f = atRest ? 0.0 : std::exp(-dt / settlingDamping_);
  for (std::size_t a = 0; a < ps_.nOwned; ++a)
    if (isFluid(ps_, a))
      for (int d = 0; d < Dim; ++d) ps_.v(a, d) *= f;
  bodies_.settle(ps_, f, atRest);
}

template <int Dim>
void Simulation<Dim>::step() {
  if (!distributed()) {
    advance();
    return;
  }
  // One rank's failure cannot be met by the others mid-step (they wait in a collective): it ends the job.
  try {
    advance();
  } catch (const CollectiveFailure& e) {
    if (comm_.rank() == 0) {
      std::fprintf(stderr, "plunge: %s\n", e.what());
      std::fflush(stderr);
    } else {
      MPI_Barrier(comm_.comm());  // until rank 0, having reported, ends the job
    }
    MPI_Abort(comm_.comm(), 1);
  } catch (const std::exception& e) {
    // The C stream: the run's std::cerr reaches nothing on the ranks other than 0 (io/Run.cpp).
    std::fprintf(stderr, "plunge: rank %d of %d: %s\n", comm_.rank(), comm_.size(), e.what());
    std::fflush(stderr);
    MPI_Abort(comm_.comm(), 1);
  }
}

template <int Dim>
void Simulation<Dim>::advance() {
  auto tExchange = std::chrono::steady_clock::now();
  if (distributed()) {
    if (exchangeDue_) {
      exchange();
      xExchanged_ = VectorView<Dim>("x at the exchange", ps_.nOwned);
      Kokkos::deep_copy(xExchanged_, Kokkos::subview(ps_.x, std::make_pair(std::size_t{0}, ps_.nOwned), Kokkos::ALL));
      haloAllowances();
      exchangeDue_ = false;
    } else {  // the ghosts as their owners ended the last step
      halo_->refreshPositions(ps_);
      halo_->refreshState(ps_);
    }
  }
  const double exchangeTime = since(tExchange);
  const std::size_t n = ps_.nOwned;
  if (x0_.extent(0) != ps_.size()) {
    x0_ = VectorView<Dim>("x0", ps_.size());
    v0_ = VectorView<Dim>("v0", ps_.size());
    if (!bodies_.empty()) solidForce_ = VectorView<Dim>("force on solid particles", ps_.size());
  }
  Kokkos::deep_copy(x0_, ps_.x);
  Kokkos::deep_copy(v0_, ps_.v);
  const double dt = chooseTimeStep();
  const bool hasBodies = !bodies_.empty();
  StepContext<Dim> ctx{ps_, domain_, *kernel_, list_, x0_, v0_, dx_, rho0_, mu_, gravity_, time_, dt, step_,
                       StepTimings{}, 0, 0.0, std::string(), hasBodies ? &bodies_ : nullptr, solidForce_, Vec<Dim>{}, &walls_};
  ctx.halo = halo_.get();
  ctx.ranks = distributed() ? &comm_ : nullptr;
  ctx.ordering = ordering_;
  ctx.timings.neighbours += exchangeTime;
  const bool settlingStep = settling();  // bodies with Settling = Held wait at rest until t = 0
  if (hasBodies) Kokkos::deep_copy(solidForce_, 0.0);
  try {
    auto t0 = std::chrono::steady_clock::now();
    // r* = r^n + dt u^n (fluid; walls are fixed; bodies move rigidly to R* = R^n + dt V^n).
    for (std::size_t a = 0; a < n; ++a)
      if (isFluid(ps_, a))
        for (int d = 0; d < Dim; ++d) ps_.x(a, d) = x0_(a, d) + dt * v0_(a, d);
    bodies_.predict(ps_, v0_, dt, settlingStep);
    wrapPeriodic();
    ctx.timings.other += since(t0);

    t0 = std::chrono::steady_clock::now();
    ctx.refreshGhosts(ps_.x.data(), Dim);  // r* of the ghosts
    search_->build(ps_, list_);
    ctx.timings.neighbours += since(t0);

    t0 = std::chrono::steady_clock::now();
    for (auto& m : modules_)
      if (m->stage() == Stage::Predictor) m->apply(ctx);
    ctx.timings.predictor += since(t0);
    if (passiveBodies_) bodies_.predictVelocity(ps_, ctx.bodyAcceleration, dt, settlingStep);
    for (auto& m : modules_)
      if (m->stage() == Stage::Projection) m->apply(ctx);
    // V^{n+1}, R^{n+1}: the bodies' corrector with the whole fluid force (and contacts).
    t0 = std::chrono::steady_clock::now();
    bodies_.correct(ps_, ctx.nb(), solidForce_, ctx.bodyAcceleration, dt, settlingStep);

    // r^{n+1} = r^n + dt/2 (u^n + u^{n+1}).
    for (std::size_t a = 0; a < n; ++a)
      if (isFluid(ps_, a))
        for (int d = 0; d < Dim; ++d) ps_.x(a, d) = x0_(a, d) + 0.5 * dt * (v0_(a, d) + ps_.v(a, d));
    wrapPeriodic();
    if (distributed()) {  // the post-step modules (shifting) read the neighbours' r^{n+1} and u^{n+1}
      ctx.refreshGhosts(ps_.x.data(), Dim);
      ctx.refreshGhosts(ps_.v.data(), Dim);
    }
    for (auto& m : modules_)
      if (m->stage() == Stage::PostStep) m->apply(ctx);
    wrapPeriodic();
    checkFinite();
    if (distributed()) checkHaloReach();
    for (std::size_t a = 0; a < n; ++a)
      if (!domain_.contains(&ps_.x(a, 0))) search_->build(ps_, list_);  // throws, naming it
    if (bodyNoPenetration_) bodies_.keepFluidOutside(ps_);
    bodies_.checkNoFluidInside(ps_);
    bodies_.measureProbes(ps_, *kernel_);
    if (settling()) settle(dt, time_ + dt >= 0.0);
    ctx.timings.other += since(t0);
  } catch (const std::exception& e) {
    Kokkos::deep_copy(ps_.x, x0_);
    Kokkos::deep_copy(ps_.v, v0_);
    bodies_.restore(ps_);
    std::ostringstream msg;
    msg << "step " << step_ + 1 << " (t = " << time_ << " s -> " << time_ + dt << " s): " << e.what();
    throw std::runtime_error(msg.str());
  }
  time_ += dt;
  ++step_;
  lastDt_ = dt;
  lastTimings_ = ctx.timings;
  lastIterations_ = ctx.ppeIterations;
  lastResidual_ = ctx.ppeResidual;
  lastFallback_ = ctx.ppeFallback;
}

// The halo holds the particles in the cells (kHaloReach supports wide) next to this rank's as they
// were at the last exchange; each particle may move its Partition::allowance from there (half a
// support, or two and a half deep inside a rank's part of space) before a neighbour could be missed
// (checked). A new halo means new PPE maps and so a preconditioner set-up: the next step starts with
// an exchange when it sets the preconditioner up anyway (Linear Solver/Preconditioner Reuse) and a
// particle has moved a quarter of its allowance, or at any step once one is within two of this
// step's largest moves of its allowance.
template <int Dim>
void Simulation<Dim>::haloAllowances() {
  const double R = kernel_->supportRadius();
  allowance_.resize(ps_.nOwned);
  std::unordered_map<std::uint64_t, double> byCell;  // the allowance is the same across a cell
  for (std::size_t a = 0; a < ps_.nOwned; ++a) {
    const double* x = &ps_.x(a, 0);
    const std::uint64_t cell = partition_->key(x);
    auto it = byCell.find(cell);
    if (it == byCell.end()) it = byCell.emplace(cell, partition_->allowance(x, R)).first;
    allowance_[a] = it->second;
  }
}

template <int Dim>
void Simulation<Dim>::checkHaloReach() {
  // This step's largest move over all ranks, then of the owned particles: the largest move since the
  // exchange as a fraction of its allowance, and the largest of (that move + two such steps) likewise.
  double step2 = 0.0;
  for (std::size_t a = 0; a < ps_.nOwned; ++a) {
    const Vec<Dim> inStep = domain_.separation(&ps_.x(a, 0), &x0_(a, 0));
    step2 = std::max(step2, dot<Dim>(inStep, inStep));
  }
  const double largestStep = comm_.max(std::sqrt(step2));
  double worst = 0.0, nearing = 0.0;
  std::size_t farthest = 0;
  for (std::size_t a = 0; a < ps_.nOwned; ++a) {
    const Vec<Dim> moved = domain_.separation(&ps_.x(a, 0), &xExchanged_(a, 0));
    const double m = std::sqrt(dot<Dim>(moved, moved)) / allowance_[a];
    if (m > worst) {
      worst = m;
      farthest = a;
    }
    nearing = std::max(nearing, m + 2.0 * largestStep / allowance_[a]);
  }
  if (worst > 1.0) {
    std::ostringstream msg;
    msg << "particle " << farthest << " (global id " << ps_.gid(farthest) << ") moved " << worst * allowance_[farthest]
        << " m since the last exchange of ghosts, more than the halo allows (" << allowance_[farthest]
        << " m): lower Time Stepping/CFL Factor or the time step";
    throw std::runtime_error(msg.str());
  }
  double due[2] = {worst, nearing};  // over the ranks
  comm_.max(due, 2);
  const bool setUpNext = preconditionerReuse_ <= 1 || (step_ + 1) % preconditionerReuse_ == 0;  // next solve index
  exchangeDue_ = due[1] > 1.0 || (setUpNext && due[0] > 0.25);
}

template <int Dim>
StepDiagnostics Simulation<Dim>::diagnostics() const {
  StepDiagnostics d;
  d.step = step_;
  d.time = time_;
  d.dt = lastDt_;
  d.ppeIterations = lastIterations_;
  d.ppeResidual = lastResidual_;
  d.ppeFallback = lastFallback_;
  d.timings = lastTimings_;
  for (std::size_t a = 0; a < ps_.nOwned; ++a) {
    double u2 = 0.0, gx = 0.0;
    for (int k = 0; k < Dim; ++k) {
      u2 += ps_.v(a, k) * ps_.v(a, k);
      gx += gravity_[k] * ps_.x(a, k);
    }
    d.maxSpeed = std::max(d.maxSpeed, std::sqrt(u2));
    if (!isFluid(ps_, a)) continue;
    d.fluidKE += 0.5 * ps_.mass(a) * u2;
    d.fluidPE -= ps_.mass(a) * gx;
    d.volume += ps_.volume(a);
  }
  d.bodyKE = bodies_.kineticEnergy();
  d.bodyPE = bodies_.potentialEnergy();
  if (distributed()) {
    double sums[3] = {d.fluidKE, d.fluidPE, d.volume};
    comm_.sum(sums, 3);
    d.fluidKE = sums[0];
    d.fluidPE = sums[1];
    d.volume = sums[2];
    StepTimings& t = d.timings;
    double maxima[8] = {d.maxSpeed, t.neighbours, t.predictor, t.assembly, t.matrix, t.precond, t.solve, t.other};
    comm_.max(maxima, 8);
    d.maxSpeed = maxima[0];
    t = StepTimings{maxima[1], maxima[2], maxima[3], maxima[4], maxima[5], maxima[6], maxima[7]};
  }
  return d;
}

template class Simulation<2>;
template class Simulation<3>;
template ParticleSet<2> buildSceneParticles<2>(const ParameterList&, const Lattice&);
template ParticleSet<3> buildSceneParticles<3>(const ParameterList&, const Lattice&);
template ParticleSet<2> buildSceneParticles<2>(const ParameterList&, const Lattice&, const std::vector<Wall<2>>&,
                                               const std::vector<BodySpec<2>>&);
template ParticleSet<3> buildSceneParticles<3>(const ParameterList&, const Lattice&, const std::vector<Wall<3>>&,
                                               const std::vector<BodySpec<3>>&);

}  // namespace plunge
