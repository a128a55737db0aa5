// Fixed wall particles (Koshizuka et al. 1998): several layers that take part in the PPE, so
// the wall acts as homogeneous Neumann. They never move (only fluid is predicted and corrected),
// and this module checks after every step that no fluid particle crossed the first wall layer.
#include "physics/modules/Modules.hpp"

#include <Teuchos_Array.hpp>

#include <sstream>
#include <stdexcept>

namespace plunge {

template <int Dim>
Walls<Dim>::Walls(const ModuleSetup& s) : dx_(s.dx) {
  const auto& blocks = s.scene.sublist("Geometry").sublist("Blocks");
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const auto& b = blocks.sublist(blocks.name(it));
    if (b.get<std::string>("Kind") != "Wall") continue;
    WallBox box;
    box.name = blocks.name(it);
    const auto& lo = b.get<Teuchos::Array<double>>("Lower Corner");
    const auto& hi = b.get<Teuchos::Array<double>>("Upper Corner");
    for (int d = 0; d < Dim; ++d) {
      box.lo[d] = lo[d];
      box.hi[d] = hi[d];
    }
    box.faces = parseWalledFaces<Dim>(b.get<std::string>("Walled Faces"));
    boxes_.push_back(box);
  }
}

template <int Dim>
void Walls<Dim>::apply(StepContext<Dim>& ctx) {
  const auto& ps = ctx.ps;
  for (const auto& box : boxes_) {
    for (std::size_t a = 0; a < ps.nOwned; ++a) {
      if (ps.kind(a) != static_cast<int>(ParticleKind::Fluid)) continue;
      for (int d = 0; d < Dim; ++d) {
        // Beyond a walled face by more than half a spacing: inside the first wall layer.
        const bool crossed = (box.faces[d][0] && ps.x(a, d) < box.lo[d] - 0.5 * dx_) ||
                             (box.faces[d][1] && ps.x(a, d) > box.hi[d] + 0.5 * dx_);
        if (!crossed) continue;
        std::ostringstream msg;
        msg << "fluid particle " << a << " (global id " << ps.gid(a) << ") at (";
        for (int e = 0; e < Dim; ++e) msg << (e ? ", " : "") << ps.x(a, e);
        msg << ") crossed the wall '" << box.name << "' (axis " << "xyz"[d] << ")";
        throw std::runtime_error(msg.str());
      }
    }
  }
}

template class Walls<2>;
template class Walls<3>;

}  // namespace plunge
