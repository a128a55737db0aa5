// What every SPH loop reads: the particles, their neighbour lists, the kernel and the domain,
// and the one loop idiom used everywhere:
//
//   nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& gradW) {...});
//
// with rab = r_a - r_b (nearest periodic image), r = |rab| and gradW = grad_a W_ab.
// Loops over a write particle a only (gather), so they need no atomics and give the same
// result for any number of OpenMP threads.
#pragma once

#include "core/Domain.hpp"
#include "core/Kernel.hpp"
#include "core/NeighbourList.hpp"
#include "core/Particles.hpp"

namespace plunge {

template <int Dim>
struct Neighbourhood {
  const ParticleSet<Dim>& particles;
  const NeighbourList& list;
  const Kernel<Dim>& kernel;
  const Domain<Dim>& domain;

  std::size_t rows() const { return list.rows(); }

  template <class F>
  void forEachNeighbour(std::size_t a, F&& f) const {
    const double* x = particles.x.data();
    const int* idx = list.indices.data();
    for (std::size_t k = list.offsets(a), end = list.offsets(a + 1); k < end; ++k) {
      const int b = idx[k];
      const Vec<Dim> rab = domain.separation(x + Dim * a, x + Dim * b);
      const double r = std::sqrt(dot<Dim>(rab, rab));
      f(b, rab, r, kernel.gradW(rab, r));
    }
  }
};

}  // namespace plunge
