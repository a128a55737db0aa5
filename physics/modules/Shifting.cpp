// Particle shifting, Lind et al. (2012): dr_a = -D grad C_a with
//   grad C_a = sum_b V_b (1 + R (W_ab / W(dx))^n) grad_a W_ab,  R = 0.2, n = 4,
//   D = A h |u|max dt.
// Near the free surface (Shepard sum below "Surface Threshold") the component along the surface
// normal n = -grad C / |grad C| is removed, so shifting never moves particles off the surface.
// Shifts are capped at "Maximum Shift" * dx. Fluid particles only.
// "Correct Velocity": the velocity is carried to the new position by its Taylor expansion,
// u_a <- u_a + (dr_a . grad) u_a (Lind et al. 2012), with the renormalised gradient
// (exact for linear u), so a shift does not change the velocity field it samples.
#include "physics/modules/Modules.hpp"

#include "physics/Operators.hpp"

#include <algorithm>
#include <cmath>

namespace plunge {

template <int Dim>
Shifting<Dim>::Shifting(const ModuleSetup& s) : dx_(s.dx) {
  const auto& p = s.scene.sublist("Physics").sublist("Shifting");
  A_ = p.get<double>("Coefficient");
  surfaceThreshold_ = p.get<double>("Surface Threshold");
  maxShift_ = p.get<double>("Maximum Shift");
  correctVelocity_ = p.get<bool>("Correct Velocity");
}

template <int Dim>
void Shifting<Dim>::apply(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const std::size_t n = ps.nOwned;
  const double D = A_ * ctx.kernel.h() * ctx.maxOverRanks(ps.fastest().second) * ctx.dt;
  const double wdx = ctx.kernel.W(dx_);
  if (shift_.extent(0) != n) shift_ = VectorView<Dim>("shift", n);
  const double w0 = ctx.kernel.W(0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    Vec<Dim> gradC{};
    double shepard = ps.volume(a) * w0;
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>&, double r, const Vec<Dim>& g) {
      const double w = ctx.kernel.W(r);
      const double q = w / wdx;
      const double f = ps.volume(b) * (1.0 + 0.2 * q * q * q * q);
      for (int d = 0; d < Dim; ++d) gradC[d] += f * g[d];
      shepard += ps.volume(b) * w;
    });
    Vec<Dim> dr;
    for (int d = 0; d < Dim; ++d) dr[d] = -D * gradC[d];
    if (shepard < surfaceThreshold_) {
      const double norm = std::sqrt(dot<Dim>(gradC, gradC));
      if (norm > 0.0) {
        Vec<Dim> nrm;
        for (int d = 0; d < Dim; ++d) nrm[d] = -gradC[d] / norm;
        const double dn = dot<Dim>(dr, nrm);
        for (int d = 0; d < Dim; ++d) dr[d] -= dn * nrm[d];
      }
    }
    const double len = std::sqrt(dot<Dim>(dr, dr)), cap = maxShift_ * dx_;
    if (len > cap)
      for (int d = 0; d < Dim; ++d) dr[d] *= cap / len;
    for (int d = 0; d < Dim; ++d) shift_(a, d) = dr[d];
  }
  if (correctVelocity_) carryVelocity(ctx);
  for (std::size_t a = 0; a < n; ++a)
    if (ps.kind(a) == static_cast<int>(ParticleKind::Fluid))
      for (int d = 0; d < Dim; ++d) ps.x(a, d) += shift_(a, d);
}

template <int Dim>
void Shifting<Dim>::carryVelocity(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const std::size_t n = ps.nOwned;
  if (L_.extent(0) != n) {
    L_ = TensorView<Dim>("shifting renormalisation", n);
    gradU_ = TensorView<Dim>("shifting velocity gradient", n);
  }
  renormalisation<Dim>(nb, L_);
  velocityGradient<Dim>(nb, ps.v, L_, gradU_);
  for (std::size_t a = 0; a < n; ++a)
    if (ps.kind(a) == static_cast<int>(ParticleKind::Fluid))
      for (int i = 0; i < Dim; ++i)
        for (int j = 0; j < Dim; ++j) ps.v(a, i) += gradU_(a, i, j) * shift_(a, j);
}

template class Shifting<2>;
template class Shifting<3>;

}  // namespace plunge
