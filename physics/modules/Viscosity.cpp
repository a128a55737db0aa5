// Viscous predictor, Morris et al. (1997) Laplacian of velocity:
//   (du/dt)_a = sum_b m_b (mu_a + mu_b) r_ab . grad_a W_ab / (rho_a rho_b (r_ab^2 + eta^2)) (u_a - u_b)
// evaluated with u^n (ctx.v0) at the predicted positions. Wall particles (u = 0) make the walls
// no-slip.
#include "physics/modules/Modules.hpp"

#include "physics/Operators.hpp"

#include <cmath>

namespace plunge {

template <int Dim>
void Viscosity<Dim>::apply(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  const auto nb = ctx.nb();
  const double mu = ctx.mu, dt = ctx.dt;
  const double eta2 = std::pow(kDefaultEtaOverH * ctx.kernel.h(), 2);
  const auto& u = ctx.v0;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    if (ps.kind(a) != static_cast<int>(ParticleKind::Fluid)) continue;
    Vec<Dim> acc{};
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g) {
      const double w = ps.mass(b) * 2.0 * mu * laplacianWeight<Dim>(rab, r, g, eta2) / (ps.rho(a) * ps.rho(b));
      for (int d = 0; d < Dim; ++d) acc[d] += w * (u(a, d) - u(b, d));
    });
    for (int d = 0; d < Dim; ++d) ps.v(a, d) += dt * acc[d];
  }
}

template class Viscosity<2>;
template class Viscosity<3>;

}  // namespace plunge
