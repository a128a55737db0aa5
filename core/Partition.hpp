// Which rank owns which part of space: the domain cut into cells at least one kernel support wide,
// the cells ordered along a Morton (Z-order) space-filling curve, and the curve cut into one
// contiguous range per rank holding equal numbers of particles. A particle belongs to the rank of
// its cell; every particle within a support of it lies in its cell or the 3^Dim - 1 around it,
// so a rank's ghosts are the other ranks' particles in the cells next to its own (core/Halo.hpp).
// The cuts are found by bisection on the curve with one reduction per bisection step (a few tens
// of small reductions, independent of the particle count), so no rank needs all positions.
#pragma once

#include "core/Communicator.hpp"
#include "core/Domain.hpp"
#include "core/Particles.hpp"

#include <cstdint>
#include <vector>

namespace plunge {

template <int Dim>
class Partition {
 public:
  // One rank owns everything until balance() is called.
  Partition(const Domain<Dim>& domain, double support, const Communicator& comm);

  // Collective: cuts the curve so that the owned particles of all ranks (their current positions)
  // fall in equal shares of work, to within one cell's particles: a fluid particle counts 1, a
  // solid one (wall, body) `solidWeight` (no predictor, correction or shifting of its own).
  void balance(const ParticleSet<Dim>& ps, double solidWeight = 1.0);

  // The rank owning position x (inside the domain).
  int owner(const double* x) const;
  // The ranks other than `self` owning a cell within `reach` cells of x's cell (periodic axes
  // wrap), each once.
  void neighbourRanks(const double* x, int self, std::vector<int>& ranks, int reach = 1) const;

  // How far a particle at x may move from there before a halo made with the particles where they
  // are now (core/Halo.hpp: the other ranks' particles in the cells next to a rank's own) could miss
  // a neighbour within `radius` (at most a cell, c), as long as every particle keeps within its own
  // allowance. A neighbour is missed only across the cell between a rank's cells and those its halo
  // leaves out: two particles moving towards each other may close c - radius, (c - radius) / 2 each.
  // A particle whose cells within 2 are all its owner's is 2 cells from any other rank's particle
  // that is not its owner's ghost and from any rank that does not hold it as a ghost: (3c - radius) / 2.
  double allowance(const double* x, double radius) const;

  // The key of x's cell along the curve.
  std::uint64_t key(const double* x) const;
  const std::vector<std::uint64_t>& cuts() const { return cuts_; }  // rank r owns [cuts[r], cuts[r+1])
  int cells(int d) const { return nCells_[d]; }

 private:
  int cellCoordinate(double x, int d) const;
  std::uint64_t keyOfCell(const std::array<int, Dim>& c) const;
  int ownerOfKey(std::uint64_t k) const;

  Domain<Dim> domain_;
  const Communicator& comm_;
  std::array<int, Dim> nCells_{};
  std::array<double, Dim> cellSize_{};
  int bits_ = 1;  // per axis
  std::vector<std::uint64_t> cuts_;
};

}  // namespace plunge
