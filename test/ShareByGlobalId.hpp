// Test helper of the distributed tests: each rank's share of a particle set that every rank holds
// whole, by global id (gid % size == rank), a share that ignores space, as before balancing.
#pragma once

#include "core/Communicator.hpp"
#include "core/Particles.hpp"

#include <vector>

namespace plunge::test {

template <int Dim>
ParticleSet<Dim> share(const ParticleSet<Dim>& all, const Communicator& comm) {
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all.gid(i) % comm.size() == comm.rank()) mine.push_back(i);
  ParticleSet<Dim> ps;
  ps.allocate(mine.size());
  for (std::size_t j = 0; j < mine.size(); ++j) {
    const std::size_t i = mine[j];
    for (int d = 0; d < Dim; ++d) {
      ps.x(j, d) = all.x(i, d);
      ps.v(j, d) = all.v(i, d);
    }
    ps.mass(j) = all.mass(i);
    ps.rho(j) = all.rho(i);
    ps.p(j) = all.p(i);
    ps.kind(j) = all.kind(i);
    ps.body(j) = all.body(i);
    ps.gid(j) = all.gid(i);
  }
  return ps;
}

}  // namespace plunge::test
