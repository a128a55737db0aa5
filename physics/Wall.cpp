#include "physics/Wall.hpp"

#include "core/Geometry.hpp"
#include "physics/SceneValues.hpp"

#include <sstream>
#include <stdexcept>

namespace plunge {

namespace {
template <int Dim>
Vec<Dim> relative(const Vec<Dim>& centre, const double* x) {
  Vec<Dim> r;
  for (int d = 0; d < Dim; ++d) r[d] = x[d] - centre[d];
  return r;
}
}  // namespace

template <int Dim>
double Wall<Dim>::fluidDistance(const double* x) const {
  return -shape.signedDistance(relative<Dim>(centre, x));
}

template <int Dim>
Vec<Dim> Wall<Dim>::inwardNormal(const double* x) const {
  Vec<Dim> n = shape.outwardNormal(relative<Dim>(centre, x));
  for (int d = 0; d < Dim; ++d) n[d] = -n[d];
  return n;
}

template <int Dim>
bool Wall<Dim>::holds(const double* x) const {
  const Vec<Dim> r = relative<Dim>(centre, x);
  if (shape.type == ShapeType::Ellipsoid) return shape.signedDistance(r) < 0.0;
  for (int d = 0; d < Dim; ++d)
    if (!(std::abs(r[d]) < shape.half[d])) return false;
  return true;
}

template <int Dim>
bool Wall<Dim>::alongside(const double* x, double margin) const {
  const Vec<Dim> r = relative<Dim>(centre, x);
  if (shape.type == ShapeType::Ellipsoid) return shape.signedDistance(r) < depth + margin;
  for (int d = 0; d < Dim; ++d) {
    const double reach = shape.half[d] + (shape.open[d][r[d] > 0.0] ? 0.0 : depth) + margin;
    if (std::abs(r[d]) > reach) return false;
  }
  return true;
}

template <int Dim>
std::vector<Vec<Dim>> Wall<Dim>::particles(const Lattice& lattice) const {
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = centre[d] - shape.half[d];
    hi[d] = centre[d] + shape.half[d];
  }
  if (shape.type == ShapeType::Box) {
    BoxFaces<Dim> walled;
    for (int d = 0; d < Dim; ++d) walled[d] = {!shape.open[d][0], !shape.open[d][1]};
    return wallLayers<Dim>(lo, hi, lattice, layers, walled);
  }
  if (layers < 1) throw std::invalid_argument("the number of wall layers must be at least 1");
  // The lattice of the container's bounding box, kept in the band 0 <= d < depth outside the surface
  // (the complement of fillEllipsoid's s < 1).
  Vec<Dim> outerLo = lo, outerHi = hi;
  for (int d = 0; d < Dim; ++d) {
    outerLo[d] -= depth;
    outerHi[d] += depth;
  }
  std::vector<Vec<Dim>> pts;
  lattice.forEachPointIn<Dim>(lo, outerLo, outerHi, [&](const Vec<Dim>& p) {
    const double sd = shape.signedDistance(relative<Dim>(centre, p.data()));
    if (sd >= 0.0 && sd < depth) pts.push_back(p);
  });
  return pts;
}

template <int Dim>
std::vector<Wall<Dim>> sceneWalls(const Teuchos::ParameterList& scene) {
  std::vector<Wall<Dim>> walls;
  const double dx = scene.sublist("Geometry").get<double>("Particle Spacing");
  const auto& blocks = scene.sublist("Geometry").sublist("Blocks");
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const auto& b = blocks.sublist(blocks.name(it));
    if (b.get<std::string>("Kind") != "Wall") continue;
    Wall<Dim> w;
    w.name = blocks.name(it);
    try {
      w.layers = b.get<int>("Layers");
      w.depth = w.layers * dx;
      if (b.get<std::string>("Shape") == "Box") {
        const Vec<Dim> lo = vecOf<Dim>(b, "Lower Corner"), hi = vecOf<Dim>(b, "Upper Corner");
        w.shape.type = ShapeType::Box;
        for (int d = 0; d < Dim; ++d) {
          if (!(hi[d] > lo[d])) throw std::invalid_argument("Upper Corner must exceed Lower Corner on every axis");
          w.centre[d] = 0.5 * (lo[d] + hi[d]);
          w.shape.half[d] = 0.5 * (hi[d] - lo[d]);
        }
        const BoxFaces<Dim> walled = parseWalledFaces<Dim>(b.get<std::string>("Walled Faces"));
        for (int d = 0; d < Dim; ++d) w.shape.open[d] = {!walled[d][0], !walled[d][1]};
      } else {
        w.shape.type = ShapeType::Ellipsoid;
        w.centre = vecOf<Dim>(b, "Centre");
        w.shape.half = vecOf<Dim>(b, "Semi-Axes");
        for (int d = 0; d < Dim; ++d)
          if (!(w.shape.half[d] > 0.0)) throw std::invalid_argument("Semi-Axes must be positive");
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("Geometry/Blocks/" + w.name + ": " + e.what());
    }
    walls.push_back(w);
  }
  return walls;
}

template <int Dim>
BoxFaces<Dim> parseWalledFaces(const std::string& text) {
  BoxFaces<Dim> faces{};
  std::stringstream ss(text);
  std::string w;
  const int vertical = Dim - 1;
  while (ss >> w) {
    if (w == "left") faces[0][0] = true;
    else if (w == "right") faces[0][1] = true;
    else if (w == "bottom") faces[vertical][0] = true;
    else if (w == "top") faces[vertical][1] = true;
    else if (Dim == 3 && w == "front") faces[1][0] = true;
    else if (Dim == 3 && w == "back") faces[1][1] = true;
    else
      throw std::invalid_argument("unknown wall face '" + w + "'; allowed: left right bottom top" +
                                  std::string(Dim == 3 ? " front back" : ""));
  }
  return faces;
}

template struct Wall<2>;
template struct Wall<3>;
template std::vector<Wall<2>> sceneWalls<2>(const Teuchos::ParameterList&);
template std::vector<Wall<3>> sceneWalls<3>(const Teuchos::ParameterList&);
template BoxFaces<2> parseWalledFaces<2>(const std::string&);
template BoxFaces<3> parseWalledFaces<3>(const std::string&);

}  // namespace plunge
