// Fixed wall particles (Koshizuka et al. 1998): several layers that take part in the PPE, so
// the wall acts as homogeneous Neumann. They never move (only fluid is predicted and corrected).
// This module keeps fluid particles from passing a wall's surface (optional, "No Penetration") and
// checks after every step that none crossed the first wall layer (physics/Wall.hpp).
#include "physics/modules/Modules.hpp"

#include <sstream>
#include <stdexcept>

namespace plunge {

template <int Dim>
Walls<Dim>::Walls(const ModuleSetup& s)
    : dx_(s.dx),
      noPenetration_(s.scene.sublist("Physics").sublist("Walls").get<bool>("No Penetration")) {}

template <int Dim>
void Walls<Dim>::apply(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  auto isFluidBeside = [&](const Wall<Dim>& w, std::size_t a) {
    // Only beside the wall: splash flying over the top of a wall has not crossed it.
    return ps.kind(a) == static_cast<int>(ParticleKind::Fluid) && w.alongside(&ps.x(a, 0), dx_);
  };
  if (noPenetration_) {
    // Kinematic no-penetration: a fluid particle that moved past the wall's surface (half a spacing
    // from the first wall layer) is put back on it and loses its velocity into the wall.
    for (const auto& w : *ctx.walls)
#pragma omp parallel for schedule(static)
      for (std::size_t a = 0; a < ps.nOwned; ++a) {
        if (!isFluidBeside(w, a)) continue;
        const double d = w.fluidDistance(&ps.x(a, 0));
        if (d >= 0.0) continue;
        const Vec<Dim> n = w.inwardNormal(&ps.x(a, 0));
        double vn = 0.0;
        for (int k = 0; k < Dim; ++k) vn += ps.v(a, k) * n[k];
        for (int k = 0; k < Dim; ++k) {
          ps.x(a, k) -= d * n[k];
          if (vn < 0.0) ps.v(a, k) -= vn * n[k];
        }
      }
  }
  for (const auto& w : *ctx.walls) {
    for (std::size_t a = 0; a < ps.nOwned; ++a) {
      // Beyond the surface by more than half a spacing: inside the first wall layer.
      if (!isFluidBeside(w, a) || w.fluidDistance(&ps.x(a, 0)) >= -0.5 * dx_) continue;
      std::ostringstream msg;
      msg << "fluid particle " << a << " (global id " << ps.gid(a) << ") at (";
      for (int e = 0; e < Dim; ++e) msg << (e ? ", " : "") << ps.x(a, e);
      msg << ") crossed the wall '" << w.name << "' (" << -w.fluidDistance(&ps.x(a, 0)) << " m beyond its surface)";
      throw std::runtime_error(msg.str());
    }
  }
}

template class Walls<2>;
template class Walls<3>;

}  // namespace plunge
