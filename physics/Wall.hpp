// The wall blocks of a scene: containers whose surface carries layers of wall particles
// (Koshizuka et al. 1998). A wall is a Shape (core/Shape.hpp) placed at its centre with the fluid
// inside: a Box with its walled faces (the others open, at infinity), or an Ellipsoid (a circular
// or elliptic tank) walled all round. Read from the scene once (Simulation) and handed to the
// modules in StepContext::walls; the particle builder, the viscous mirror, the free-surface sums and
// the crossing checks all ask it the same questions.
#pragma once

#include "core/Lattice.hpp"
#include "core/Shape.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace plunge {

template <int Dim>
struct Wall {
  std::string name;
  Shape<Dim> shape;  // the container, in its frame
  Vec<Dim> centre{};
  int layers = 0;
  double depth = 0.0;  // layers * dx: how far the wall particles reach beyond the surface

  // Signed distance from x to the wall's surface: > 0 on the fluid side (inside), < 0 in the wall.
  double fluidDistance(const double* x) const;
  // Unit normal of the surface point nearest x, pointing into the fluid.
  Vec<Dim> inwardNormal(const double* x) const;
  // Inside the container (not beyond its open faces either): the fluid side of a wall particle's
  // support.
  bool holds(const double* x) const;
  // Within margin of the wall's extent (the container and its layers): where a fluid particle
  // beyond the surface has crossed the wall rather than flown over it.
  bool alongside(const double* x, double margin) const;
  // The wall particles: the scene's lattice continued `layers` spacings beyond the walled surface
  // (a box's corners between walled faces filled, nothing beyond an open face).
  std::vector<Vec<Dim>> particles(const Lattice& lattice) const;
};

// Every Kind = Wall block of the scene, in block order. Throws std::invalid_argument naming the block
// on a bad Shape or Walled Faces.
template <int Dim>
std::vector<Wall<Dim>> sceneWalls(const Teuchos::ParameterList& scene);

// "left right bottom" -> walled faces (2D: left/right = x-/x+, bottom/top = y-/y+;
// 3D: front/back = y-/y+, bottom/top = z-/z+). Throws std::invalid_argument on unknown words.
template <int Dim>
BoxFaces<Dim> parseWalledFaces(const std::string& text);

}  // namespace plunge
