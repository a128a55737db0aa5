// The shape of a solid in its own frame: centred at the origin, its first semi-axis along x.
// One abstraction for every solid of a scene (a body's box or ellipse/circle, a wall's container;
// sphere and ellipsoid in 3D): the signed distance to its surface (< 0 inside), the outward normal, its
// exact area/volume and second moments (to report how far a particle layout is from them), and
// the two particle layouts a body can be built from:
//   Lattice:    the scene's lattice points inside the shape (a staircase surface);
//   Conforming: layers that follow the surface at the particle spacing (rings of an ellipse at
//               depths (k + 1/2) dx, each particle the area of its band / the ring's count, so
//               the band areas are exact by Steiner's formula; shells of a sphere likewise, golden
//               spiral points one per dx^2), the interior filled from the square lattice. A box's
//               conforming layout is its square lattice fitted to the edges.
#pragma once

#include "core/Geometry.hpp"
#include "core/Lattice.hpp"
#include "core/Types.hpp"

#include <string>
#include <vector>

namespace plunge {

enum class ShapeType { Box, Ellipsoid };
enum class BodyLayout { Lattice, Conforming };

BodyLayout bodyLayoutFromName(const std::string& name);  // "Lattice", "Conforming"

// A point of a layout (body frame) and the volume it carries.
template <int Dim>
struct LayoutPoint {
  Vec<Dim> x;
  double volume;
};

template <int Dim>
struct Shape {
  ShapeType type = ShapeType::Ellipsoid;
  Vec<Dim> half{};  // Box: half the edge lengths; Ellipsoid: the semi-axes
  // Box faces at infinity (a tank's open top): the box extends without bound through them, so the
  // distance and normal see only the closed faces. Containers only (a body is closed).
  BoxFaces<Dim> open{};

  // Signed distance from x (body frame) to the surface: < 0 inside. Exact for boxes, circles,
  // spheres and ellipses (Newton on the foot point); first-order for 3D ellipsoids.
  double signedDistance(const Vec<Dim>& x) const;
  // Unit outward normal at the surface point nearest x (the gradient of the signed distance).
  Vec<Dim> outwardNormal(const Vec<Dim>& x) const;
  // Smallest extent (twice the smallest half size): what the kernel support must fit in.
  double thickness() const;
  // The radius of a ball around the origin that holds the shape.
  double boundingRadius() const;
  // Exact area (2D) or volume (3D).
  double measure() const;
  // Exact second moments J_ij = integral of x_i x_j over the shape (unit density).
  std::array<std::array<double, Dim>, Dim> secondMoments() const;

  // The particles of a body of this shape, in its frame.
  std::vector<LayoutPoint<Dim>> layout(BodyLayout how, const Lattice& lattice, int conformingLayers) const;
  std::vector<LayoutPoint<Dim>> latticeLayout(const Lattice& lattice) const;
  std::vector<LayoutPoint<Dim>> conformingLayout(double dx, int layers) const;
};

}  // namespace plunge
