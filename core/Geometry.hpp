// Geometry generators: particles on a Cartesian lattice of spacing dx.
// Lattice points sit at origin + (i + 1/2) dx per axis, so a block [lo, hi] filled with
// spacing dx holds exactly prod((hi - lo)/dx) particles and its faces lie dx/2 beyond them.
#pragma once

#include "core/Types.hpp"

#include <vector>

namespace plunge {

template <int Dim>
std::vector<Vec<Dim>> fillBox(const Vec<Dim>& lo, const Vec<Dim>& hi, double dx);

// Particles inside the ellipse (2D) / ellipsoid (3D) sum ((x - c)_d / a_d)^2 < 1, on a lattice
// aligned with the centre c. A circle or sphere has all semi-axes equal.
template <int Dim>
std::vector<Vec<Dim>> fillEllipsoid(const Vec<Dim>& centre, const Vec<Dim>& semiAxes, double dx);

// Which faces of a box carry walls: walled[d][0] is the low face of axis d, [d][1] the high one.
template <int Dim>
using BoxFaces = std::array<std::array<bool, 2>, Dim>;

// nLayers of wall particles outside the box [lo, hi] on the walled faces, on the same lattice
// as fillBox(lo, hi, dx). Corners between two walled faces are filled; nothing is put beyond an
// open face, so the walls of an open-top tank end level with its top.
template <int Dim>
std::vector<Vec<Dim>> wallLayers(const Vec<Dim>& lo, const Vec<Dim>& hi, double dx, int nLayers,
                                 const BoxFaces<Dim>& walled);

}  // namespace plunge
