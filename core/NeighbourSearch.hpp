// Cell-linked-list neighbour search (Monaghan & Lattanzio 1985; cells of size >= radius).
// Builds the CSR list for the owned particles over all particles (owned + ghosts).
#pragma once

#include "core/Domain.hpp"
#include "core/NeighbourList.hpp"
#include "core/Particles.hpp"

#include <vector>

namespace plunge {

template <int Dim>
class NeighbourSearch {
 public:
  NeighbourSearch(const Domain<Dim>& domain, double radius);

  // Throws std::runtime_error naming the first particle outside the domain (or NaN).
  void build(const ParticleSet<Dim>& particles, NeighbourList& list);

  // O(N^2) reference used by the tests.
  static NeighbourList bruteForce(const ParticleSet<Dim>& particles, const Domain<Dim>& domain,
                                  double radius);

 private:
  int cellCoordinate(double x, int d) const;

  Domain<Dim> domain_;
  double radius_;
  std::array<int, Dim> nCells_;
  std::array<double, Dim> cellSize_;
  std::vector<int> cellStart_, cellParticles_, particleCell_;
};

}  // namespace plunge
