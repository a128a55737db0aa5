// The free-surface condition as a module: the "Free Surface" sublist picks Nair-Tomar or a
// detection criterion (physics/FreeSurface.hpp). Without this module the PPE has no free surface.
#include "physics/modules/Modules.hpp"

#include <algorithm>
#include <cmath>

namespace plunge {

namespace {
FreeSurfaceSettings settingsFrom(const Teuchos::ParameterList& scene) {
  const auto& fs = scene.sublist("Free Surface");
  FreeSurfaceSettings s;
  s.method = freeSurfaceMethodFromName(fs.get<std::string>("Method"));
  s.supportThreshold = fs.get<double>("Support Threshold");
  s.fullSupport = fullSupportValueFromName(fs.get<std::string>("Full Support Value"));
  s.detectionThreshold = fs.get<double>("Detection Threshold");
  s.etaOverH = scene.sublist("Pressure").get<double>("Laplacian Eta");
  s.transitionWidth = fs.get<double>("Transition Width");
  return s;
}
}  // namespace

template <int Dim>
FreeSurfaceModule<Dim>::FreeSurfaceModule(const ModuleSetup& s)
    : condition_(settingsFrom(s.scene), s.kernel<Dim>(), s.lattice),
      lattice_(s.lattice),
      wallCorrection_(s.scene.sublist("Free Surface").get<bool>("Wall Correction")),
      etaOverH_(s.scene.sublist("Pressure").get<double>("Laplacian Eta")),
      passiveBodies_(passiveBodyCoupling(s.scene)) {}

template <int Dim>
void FreeSurfaceModule<Dim>::computeWallFluidSide(const StepContext<Dim>& ctx) {
  // Sums of V W and V F over the lattice points around each solid particle that lie on its fluid
  // side if the fluid filled it: inside a wall box for a wall particle, outside the body's shape
  // for a body particle. A body's sums are taken in its own frame, once: they do not change
  // under its rigid motion.
  const auto& ps = ctx.ps;
  const double R = ctx.kernel.supportRadius(), eta2 = std::pow(etaOverH_ * ctx.kernel.h(), 2);
  const double vol = lattice_.cellVolume<Dim>();
  wallSideW_.assign(ps.nOwned, 0.0);
  wallSideF_.assign(ps.nOwned, 0.0);
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    const ParticleKind kind = ps.kindOf(a);
    if (!solidInPpe(kind, passiveBodies_)) continue;
    const bool body = kind == ParticleKind::Body;
    const Shape<Dim>* shape = body ? &(*ctx.bodies)[ps.body(a)].spec.shape : nullptr;
    Vec<Dim> centre;
    for (int d = 0; d < Dim; ++d) centre[d] = ps.x(a, d);
    if (body) centre = ctx.bodies->shapeFramePosition(a, ps);
    lattice_.forEachNeighbourOffset<Dim>(R, [&](const Vec<Dim>& off, double r) {
      Vec<Dim> q;
      for (int d = 0; d < Dim; ++d) q[d] = centre[d] + off[d];
      bool fluidSide = false;
      if (body) {
        fluidSide = shape->signedDistance(q) > 0.0;
      } else {
        for (const auto& w : *ctx.walls) fluidSide = fluidSide || w.holds(q.data());
      }
      if (!fluidSide) return;
      wallSideW_[a] += vol * ctx.kernel.W(r);
      wallSideF_[a] += vol * laplacianWeight<Dim>(off, r, ctx.kernel.gradW(off, r), eta2);
    });
  }
}

template <int Dim>
void FreeSurfaceModule<Dim>::classifyRows(const StepContext<Dim>& ctx, std::vector<SurfaceRow>& rows,
                                          std::vector<double>& missing) {
  condition_.classify(ctx.nb(), ctx.rho0, rows, &missing, passiveBodies_);
  const bool solids = !ctx.walls->empty() || (ctx.bodies && !ctx.bodies->empty());
  if (!wallCorrection_ || !solids || condition_.settings().method != FreeSurfaceMethod::NairTomar) return;
  // Solids above the water (walls, bodies leaving it): the fluid side of their support is air. The
  // missing fluid neighbours are taken at p = 0, as for fluid particles, so their pressure there is
  // ambient.
  if (wallSideW_.size() != ctx.ps.nOwned || wallSideOrdering_ != ctx.ordering) {
    computeWallFluidSide(ctx);
    wallSideOrdering_ = ctx.ordering;
  }
  const auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const double eta2 = std::pow(etaOverH_ * ctx.kernel.h(), 2);
  const double threshold = condition_.settings().supportThreshold;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    if (!solidInPpe(ps.kindOf(a), passiveBodies_) || wallSideW_[a] <= 0.0) continue;
    double w = 0.0, f = 0.0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g) {
      if (ps.kind(b) != static_cast<int>(ParticleKind::Fluid)) return;
      w += ps.volume(b) * ctx.kernel.W(r);
      f += ps.volume(b) * laplacianWeight<Dim>(rab, r, g, eta2);
    });
    if (w < threshold * wallSideW_[a]) {
      rows[a] = SurfaceRow::Augmented;
      missing[a] = std::min(0.0, wallSideF_[a] - f);
    }
  }
}

template <int Dim>
void FreeSurfaceModule<Dim>::surfaceMask(const std::vector<SurfaceRow>& rows,
                                         std::vector<unsigned char>& mask) const {
  mask.resize(rows.size());
  for (std::size_t a = 0; a < rows.size(); ++a) mask[a] = rows[a] != SurfaceRow::Interior;
}

template class FreeSurfaceModule<2>;
template class FreeSurfaceModule<3>;

}  // namespace plunge
