// Fixed wall particles (Koshizuka et al. 1998): several layers that take part in the PPE, so
// the wall acts as homogeneous Neumann. They never move (only fluid is predicted and corrected).
// This module keeps fluid particles from passing the wall faces (optional, "No Penetration") and
// checks after every step that none crossed the first wall layer.
#include "physics/modules/Modules.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace plunge {

template <int Dim>
double WallBox<Dim>::faceDistance(const double* x) const {
  double d = 1e300;
  for (int k = 0; k < Dim; ++k) {
    if (faces[k][0]) d = std::min(d, x[k] - lo[k]);
    if (faces[k][1]) d = std::min(d, hi[k] - x[k]);
  }
  return d;
}

template <int Dim>
std::vector<WallBox<Dim>> wallBoxes(const Teuchos::ParameterList& scene) {
  std::vector<WallBox<Dim>> boxes;
  const auto& blocks = scene.sublist("Geometry").sublist("Blocks");
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const auto& b = blocks.sublist(blocks.name(it));
    if (b.get<std::string>("Kind") != "Wall") continue;
    WallBox<Dim> box;
    box.name = blocks.name(it);
    const auto& lo = b.get<Teuchos::Array<double>>("Lower Corner");
    const auto& hi = b.get<Teuchos::Array<double>>("Upper Corner");
    for (int d = 0; d < Dim; ++d) {
      box.lo[d] = lo[d];
      box.hi[d] = hi[d];
    }
    box.faces = parseWalledFaces<Dim>(b.get<std::string>("Walled Faces"));
    box.layers = b.get<int>("Layers");
    boxes.push_back(box);
  }
  return boxes;
}

template <int Dim>
Walls<Dim>::Walls(const ModuleSetup& s)
    : dx_(s.dx),
      noPenetration_(s.scene.sublist("Physics").sublist("Walls").get<bool>("No Penetration")) {}

template <int Dim>
void Walls<Dim>::apply(StepContext<Dim>& ctx) {
  auto& ps = ctx.ps;
  if (noPenetration_) {
    // Kinematic no-penetration: a fluid particle that moved past a walled face (half a spacing
    // from the first wall layer) is put back on it and loses its velocity into the wall.
    for (const auto& box : *ctx.walls)
#pragma omp parallel for schedule(static)
      for (std::size_t a = 0; a < ps.nOwned; ++a) {
        if (ps.kind(a) != static_cast<int>(ParticleKind::Fluid) || !alongside(box, &ps.x(a, 0))) continue;
        for (int d = 0; d < Dim; ++d) {
          if (box.faces[d][0] && ps.x(a, d) < box.lo[d]) {
            ps.x(a, d) = box.lo[d];
            ps.v(a, d) = std::max(ps.v(a, d), 0.0);
          }
          if (box.faces[d][1] && ps.x(a, d) > box.hi[d]) {
            ps.x(a, d) = box.hi[d];
            ps.v(a, d) = std::min(ps.v(a, d), 0.0);
          }
        }
      }
  }
  for (const auto& box : *ctx.walls) {
    for (std::size_t a = 0; a < ps.nOwned; ++a) {
      // Only beside the wall: splash flying over the top of a wall has not crossed it.
      if (ps.kind(a) != static_cast<int>(ParticleKind::Fluid) || !alongside(box, &ps.x(a, 0))) continue;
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

template <int Dim>
bool Walls<Dim>::alongside(const WallBox<Dim>& box, const double* x) const {
  // Within the box's extent on every axis, walls included (open faces end at the box).
  for (int d = 0; d < Dim; ++d) {
    const double lo = box.lo[d] - (box.faces[d][0] ? box.layers * dx_ : 0.0);
    const double hi = box.hi[d] + (box.faces[d][1] ? box.layers * dx_ : 0.0);
    if (x[d] < lo - dx_ || x[d] > hi + dx_) return false;
  }
  return true;
}

template struct WallBox<2>;
template struct WallBox<3>;
template std::vector<WallBox<2>> wallBoxes<2>(const Teuchos::ParameterList&);
template std::vector<WallBox<3>> wallBoxes<3>(const Teuchos::ParameterList&);
template class Walls<2>;
template class Walls<3>;

}  // namespace plunge
