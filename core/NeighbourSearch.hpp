// Cell-linked-list neighbour search (Monaghan & Lattanzio 1985) with cells of at least half the
// radius: the 5^Dim cells around a particle span 2.5 radii a side instead of the 3 of radius-sized
// cells, so 42 % fewer candidates are tested in 3D (31 % in 2D).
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

  static constexpr int kReach = 2;  // cells of radius / kReach: a neighbour is within kReach cells

  Domain<Dim> domain_;
  double radius_;
  std::array<int, Dim> nCells_;
  std::array<double, Dim> cellSize_;
  std::vector<int> cellStart_, cellParticles_, particleCell_;
  std::vector<double> cellX_;  // positions in cellParticles_ order
};

}  // namespace plunge
