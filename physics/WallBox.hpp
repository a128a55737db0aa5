// The wall blocks of a scene: boxes whose walled faces carry wall-particle layers (Koshizuka et
// al. 1998). Read from the scene once (Simulation) and handed to the modules in StepContext::walls.
#pragma once

#include "core/Geometry.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace plunge {

template <int Dim>
struct WallBox {
  std::string name;
  Vec<Dim> lo, hi;
  BoxFaces<Dim> faces;
  int layers = 0;
  // Distance from x to the nearest walled face: > 0 inside the box, < 0 inside the wall.
  double faceDistance(const double* x) const;
};

// Every Kind = Wall block of the scene, in block order.
template <int Dim>
std::vector<WallBox<Dim>> wallBoxes(const Teuchos::ParameterList& scene);

// "left right bottom" -> walled faces (2D: left/right = x-/x+, bottom/top = y-/y+;
// 3D: front/back = y-/y+, bottom/top = z-/z+). Throws std::invalid_argument on unknown words.
template <int Dim>
BoxFaces<Dim> parseWalledFaces(const std::string& text);

}  // namespace plunge
