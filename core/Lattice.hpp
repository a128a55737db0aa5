// The lattice the scene's particles start on (Geometry/Lattice); each particle carries the volume
// of one lattice cell.
// All three are points origin + (i + 1/2) step on a grid (per axis); the staggered ones keep only the
// points whose index sum i + j (+ k) is even, so that each particle sits in the hollow of the layer
// below it, which makes the layers stiff against sliding past each other under pressure
// (examples/hydrostatic_tank/README.md).
//   Square:             step dx on every axis; cell volume dx^Dim.
//   Hexagonal:          2D only: the equilateral triangle lattice, columns a = dx (4/3)^(1/4) apart
//                       in a row (step a/2), rows c = dx (3/4)^(1/4) apart (a c = dx^2), stretched by
//                       under 1 % so that a box holds a whole number of rows and, on average, of
//                       columns; cell volume a c.
//   Face Centred Cubic: 3D only: the close-packed FCC lattice in its cube axes, step s = dx / 2^(1/3)
//                       (cell volume 2 s^3 = dx^3), stretched per axis by at most s / (2 L) (4 % at
//                       a box edge L of 10 dx) so that a box holds a whole number of steps;
//                       12 nearest neighbours at sqrt(2) s = 1.12 dx, layers s = 0.79 dx apart.
//   Body Centred Tetragonal: 3D only: the Face Centred Cubic construction with the vertical step
//                       q s instead of s, q = (c/a) / sqrt(2): square layers of edge a = sqrt(2) s,
//                       each particle over the hollow of four in the layer below, layers q s = c/2
//                       apart; s = dx / (2 q)^(1/3) (cell volume 2 q s^3 = dx^3), fitted likewise.
//                       c/a = sqrt(2) is the face-centred cubic lattice, 1 the body-centred cubic one.
//                       Its layers are mirror-symmetric in x and in y, which Close Packed Layers are
//                       not (examples/hydrostatic_tank/README.md, "In 3D").
//   Close Packed Layers: 3D only: the same lattice turned so that its close-packed (111) planes are
//                       horizontal (normal to z): triangle-lattice layers of edge a = 2^(1/6) dx, rows
//                       c = a sqrt(3)/2 apart, layers a sqrt(2/3) = 0.92 dx apart, stacked A B C (each
//                       layer over the hollows of the one below, shifted by (a/2, c/3)). A grid of
//                       steps (a/2, c/3, a sqrt(2/3)) keeps the points whose y index j is the layer
//                       index k mod 3 (mod 3) and whose x index i has i + (j - k mod 3)/3 + [k mod 3
//                       = 1] even: one in six, cell volume 6 steps = dx^3. Fitted to a box: an even
//                       number of x steps and a multiple of 3 y steps (6 along a periodic axis), both
//                       stretched alike so that the layers stay equilateral (the counts whose
//                       stretches differ least), whole layers (3 along a periodic z).
#pragma once

#include "core/Types.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace plunge {

enum class LatticeType { Square, Hexagonal, FaceCentredCubic, BodyCentredTetragonal, ClosePackedLayers };

// "Square", "Hexagonal", "Face Centred Cubic", "Body Centred Tetragonal", "Close Packed Layers"
LatticeType latticeTypeFromName(const std::string& name);
std::vector<std::string> latticeNames();

struct Lattice {
  LatticeType type = LatticeType::Square;
  double dx = 0.0;
  std::array<double, 3> step{};  // the grid's spacing per axis

  static Lattice square(double dx);
  // Fitted to a box of width W and height H (<= 0: not fitted): c = H / round(H / c0), a = W / (m +
  // 1/2) with m = round(W / a0 - 1/2), so the box holds whole rows of m + 1 and m points alternately,
  // area W H in all (to half a particle when the number of rows is odd). 2D only: the generators
  // throw in 3D.
  static Lattice hexagonal(double dx, double fitWidth = 0.0, double fitHeight = 0.0);
  // Fitted to a box of edges `fit` (an entry <= 0: that axis not fitted): step_d = fit_d / round(fit_d
  // / s), so the box holds its volume to half a particle; an even number of steps on the axes marked
  // `even` (a periodic axis: the pattern repeats after an even count). 3D only: the generators throw
  // in 2D.
  static Lattice faceCentredCubic(double dx, const std::array<double, 3>& fit = {0.0, 0.0, 0.0},
                                  const std::array<bool, 3>& even = {false, false, false});
  // The same construction with the vertical step stretched to give the axial ratio c/a (sqrt(2):
  // faceCentredCubic), fitted likewise. Throws std::invalid_argument unless c/a > 0.
  static Lattice bodyCentredTetragonal(double dx, double axialRatio, const std::array<double, 3>& fit = {0.0, 0.0, 0.0},
                                       const std::array<bool, 3>& even = {false, false, false});
  // Fitted as faceCentredCubic, with the step counts above (`periodic`: the pattern repeats across
  // the box along that axis).
  static Lattice closePackedLayers(double dx, const std::array<double, 3>& fit = {0.0, 0.0, 0.0},
                                   const std::array<bool, 3>& periodic = {false, false, false});

  // Whether only some grid points are lattice points (all but Square).
  bool staggered() const { return type != LatticeType::Square; }
  // The volume each particle carries: the grid cell times the grid points per lattice point.
  template <int Dim>
  double cellVolume() const;
  // Whether the grid point of index i is a lattice point.
  template <int Dim>
  bool keeps(const std::array<long, Dim>& i) const;

  // Calls f(point) for every lattice point with origin `origin` inside [lo, hi) (per axis).
  template <int Dim, class F>
  void forEachPointIn(const Vec<Dim>& origin, const Vec<Dim>& lo, const Vec<Dim>& hi, F&& f) const;

  // Calls f(offset, r) for every lattice point at distance 0 < r = |offset| < R from a lattice
  // point (the same set around every point: on the hexagonal lattice it is symmetric in x).
  template <int Dim, class F>
  void forEachNeighbourOffset(double R, F&& f) const;
  // The same, f(r) only.
  template <int Dim, class F>
  void forEachNeighbour(double R, F&& f) const {
    forEachNeighbourOffset<Dim>(R, [&](const Vec<Dim>&, double r) { f(r); });
  }

 private:
  // Coordinate of lattice index i (per axis) relative to the origin.
  template <int Dim>
  Vec<Dim> offset(const std::array<long, Dim>& i) const;
  template <int Dim>
  void requireDimension() const;
};

template <int Dim>
inline void Lattice::requireDimension() const {
  if (Dim != 2 && type == LatticeType::Hexagonal)
    throw std::invalid_argument("Geometry/Lattice = Hexagonal is implemented in 2D only; use Face Centred Cubic in 3D");
  if (Dim != 3 && type == LatticeType::FaceCentredCubic)
    throw std::invalid_argument("Geometry/Lattice = Face Centred Cubic is implemented in 3D only; use Hexagonal in 2D");
  if (Dim != 3 && type == LatticeType::BodyCentredTetragonal)
    throw std::invalid_argument("Geometry/Lattice = Body Centred Tetragonal is implemented in 3D only; use Hexagonal in 2D");
  if (Dim != 3 && type == LatticeType::ClosePackedLayers)
    throw std::invalid_argument("Geometry/Lattice = Close Packed Layers is implemented in 3D only; use Hexagonal in 2D");
}

template <int Dim>
inline double Lattice::cellVolume() const {
  double v = type == LatticeType::Square ? 1.0 : type == LatticeType::ClosePackedLayers ? 6.0 : 2.0;
  for (int d = 0; d < Dim; ++d) v *= step[d];
  return v;
}

template <int Dim>
inline bool Lattice::keeps(const std::array<long, Dim>& i) const {
  auto mod = [](long v, long m) { return ((v % m) + m) % m; };
  if (type == LatticeType::Square) return true;
  if (type == LatticeType::ClosePackedLayers && Dim == 3) {
    const long layer = mod(i[Dim - 1], 3);  // A, B, C
    if (mod(i[1] - layer, 3) != 0) return false;
    const long row = (i[1] - layer) / 3;  // exact: i[1] - layer is a multiple of 3
    return mod(i[0] + row + (layer == 1), 2) == 0;
  }
  long sum = 0;
  for (int d = 0; d < Dim; ++d) sum += i[d];
  return mod(sum, 2) == 0;
}

template <int Dim>
inline Vec<Dim> Lattice::offset(const std::array<long, Dim>& i) const {
  Vec<Dim> p{};
  for (int d = 0; d < Dim; ++d) p[d] = (static_cast<double>(i[d]) + 0.5) * step[d];
  return p;
}

template <int Dim, class F>
void Lattice::forEachPointIn(const Vec<Dim>& origin, const Vec<Dim>& lo, const Vec<Dim>& hi, F&& f) const {
  requireDimension<Dim>();
  std::array<long, Dim> first, last, i;
  for (int d = 0; d < Dim; ++d) {
    first[d] = static_cast<long>(std::floor((lo[d] - origin[d]) / step[d])) - 2;
    last[d] = static_cast<long>(std::ceil((hi[d] - origin[d]) / step[d])) + 1;
    if (last[d] < first[d]) return;
  }
  i = first;
  while (true) {
    if (keeps<Dim>(i)) {
      const Vec<Dim> o = offset<Dim>(i);
      Vec<Dim> p;
      bool inside = true;
      for (int d = 0; d < Dim; ++d) {
        p[d] = origin[d] + o[d];
        inside = inside && p[d] >= lo[d] && p[d] < hi[d];
      }
      if (inside) f(p);
    }
    int d = 0;
    while (d < Dim && i[d] == last[d]) { i[d] = first[d]; ++d; }
    if (d == Dim) return;
    ++i[d];
  }
}

template <int Dim, class F>
void Lattice::forEachNeighbourOffset(double R, F&& f) const {
  if (type == LatticeType::Square) {
    const int m = static_cast<int>(std::ceil(R / dx));
    std::array<int, Dim> i;
    i.fill(-m);
    while (true) {
      Vec<Dim> off;
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        off[d] = i[d] * dx;
        r2 += off[d] * off[d];
      }
      if (r2 > 0.0 && r2 < R * R) f(off, std::sqrt(r2));
      int d = 0;
      while (d < Dim && i[d] == m) i[d++] = -m;
      if (d == Dim) return;
      ++i[d];
    }
  }
  Vec<Dim> origin{}, lo, hi;
  std::array<long, Dim> zero{};
  const Vec<Dim> centre = offset<Dim>(zero);
  for (int d = 0; d < Dim; ++d) {
    lo[d] = centre[d] - R;
    hi[d] = centre[d] + R;
  }
  forEachPointIn<Dim>(origin, lo, hi, [&](const Vec<Dim>& p) {
    Vec<Dim> off;
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      off[d] = p[d] - centre[d];
      r2 += off[d] * off[d];
    }
    if (r2 > 1e-24 * dx * dx && r2 < R * R) f(off, std::sqrt(r2));
  });
}

}  // namespace plunge
