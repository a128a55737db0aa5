// Viscous predictor, Morris et al. (1997) Laplacian of velocity:
//   (du/dt)_a = sum_b m_b (mu_a + mu_b) r_ab . grad_a W_ab / (rho_a rho_b (r_ab^2 + eta^2)) u_ab
// evaluated with u^n (ctx.v0) at the predicted positions. Against a wall particle b,
// u_ab = beta u_a with beta = min(beta_max, 1 + d_b / d_a) (Morris' mirror extrapolation, d = the
// distances to the wall face), which puts u = 0 on the wall face itself rather than on the first
// wall layer ("Wall Velocity = Mirror"); "Zero" takes the wall particles' u = 0 as it is.
#include "physics/modules/Modules.hpp"

#include "physics/Operators.hpp"

#include <algorithm>
#include <cmath>

namespace plunge {

template <int Dim>
Viscosity<Dim>::Viscosity(const ModuleSetup& s)
    : walls_(wallBoxes<Dim>(s.scene)),
      mirror_(s.scene.sublist("Physics").sublist("Viscosity").get<std::string>("Wall Velocity") == "Mirror"),
      betaMax_(s.scene.sublist("Physics").sublist("Viscosity").get<double>("Mirror Limit")) {}

template <int Dim>
void Viscosity<Dim>::apply(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const double mu = ctx.mu, dt = ctx.dt;
  const double eta2 = std::pow(kDefaultEtaOverH * ctx.kernel.h(), 2);
  const auto& u = ctx.v0;
  const bool mirror = mirror_ && !walls_.empty();
  if (mirror) {
    // Distance of every particle to the nearest walled face (wall particles: outside, > 0).
    wallDistance_.assign(ps.size(), 1e300);
    for (std::size_t a = 0; a < ps.size(); ++a)
      for (const auto& w : walls_) {
        const double d = w.faceDistance(&ps.x(a, 0));
        wallDistance_[a] = std::min(wallDistance_[a], std::abs(d));
      }
  }
  const double dmin = 0.25 * ctx.dx;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    if (ps.kind(a) != static_cast<int>(ParticleKind::Fluid)) continue;
    Vec<Dim> acc{};
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g) {
      const double w = ps.mass(b) * 2.0 * mu * laplacianWeight<Dim>(rab, r, g, eta2) / (ps.rho(a) * ps.rho(b));
      if (mirror && ps.kind(b) == static_cast<int>(ParticleKind::Wall)) {
        const double beta = std::min(betaMax_, 1.0 + wallDistance_[b] / std::max(wallDistance_[a], dmin));
        for (int d = 0; d < Dim; ++d) acc[d] += w * beta * u(a, d);
        return;
      }
      for (int d = 0; d < Dim; ++d) acc[d] += w * (u(a, d) - u(b, d));
    });
    for (int d = 0; d < Dim; ++d) ps.v(a, d) += dt * acc[d];
  }
}

template class Viscosity<2>;
template class Viscosity<3>;

}  // namespace plunge
