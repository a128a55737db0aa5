// The simulation box [lo, hi] with optional periodic axes. Every particle must stay inside it.
#pragma once

#include "core/Types.hpp"

#include <cmath>

namespace plunge {

template <int Dim>
struct Domain {
  Vec<Dim> lo{};
  Vec<Dim> hi{};
  std::array<bool, Dim> periodic{};

  double length(int d) const { return hi[d] - lo[d]; }

  // r_a - r_b, taking the nearest periodic image on periodic axes.
  Vec<Dim> separation(const double* xa, const double* xb) const {
    Vec<Dim> r;
    for (int d = 0; d < Dim; ++d) {
      r[d] = xa[d] - xb[d];
      if (periodic[d]) {
        const double L = length(d);
        r[d] -= L * std::nearbyint(r[d] / L);
      }
    }
    return r;
  }

  bool contains(const double* x) const {
    for (int d = 0; d < Dim; ++d)
      if (!(x[d] >= lo[d] && x[d] <= hi[d])) return false;  // NaN is outside
    return true;
  }
};

}  // namespace plunge
