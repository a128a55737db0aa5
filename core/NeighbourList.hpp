// Compact neighbour lists (CSR) shared by the SPH operators and the pressure-matrix assembly.
// Neighbours of particle a are indices[offsets[a] .. offsets[a+1]), sorted ascending, a
// itself excluded, all b with |r_a - r_b| < radius (nearest periodic image).
#pragma once

#include "core/Types.hpp"

namespace plunge {

struct NeighbourList {
  OffsetView offsets;  // size nRows + 1 (64-bit: the pair count passes 2^31 near 3e7 particles in 3D)
  IntView indices;  // local particle indices (owned or ghost): the first entries of `storage`
  IntView storage;  // kept over rebuilds (firstEntries), so that a step allocates nothing
  double radius = 0.0;

  std::size_t rows() const { return offsets.extent(0) == 0 ? 0 : offsets.extent(0) - 1; }
  int count(std::size_t a) const { return static_cast<int>(offsets(a + 1) - offsets(a)); }
  // True when both lists have the same rows and the same neighbours in each row.
  bool sameStructure(const NeighbourList& other) const;
};

}  // namespace plunge
