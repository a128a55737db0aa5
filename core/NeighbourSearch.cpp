#include "core/NeighbourSearch.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace plunge {

bool NeighbourList::sameStructure(const NeighbourList& other) const {
  if (offsets.extent(0) != other.offsets.extent(0)) return false;
  if (indices.extent(0) != other.indices.extent(0)) return false;
  return std::memcmp(offsets.data(), other.offsets.data(), offsets.extent(0) * sizeof(std::size_t)) == 0 &&
         std::memcmp(indices.data(), other.indices.data(), indices.extent(0) * sizeof(int)) == 0;
}

template <int Dim>
NeighbourSearch<Dim>::NeighbourSearch(const Domain<Dim>& domain, double radius)
    : domain_(domain), radius_(radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("neighbour search radius must be positive");
  for (int d = 0; d < Dim; ++d) {
    const double L = domain.length(d);
    if (!(L > 0.0)) throw std::invalid_argument("domain has zero or negative extent");
    nCells_[d] = std::max(1, static_cast<int>(L / radius));
    if (domain.periodic[d] && nCells_[d] < 3) {
      std::ostringstream msg;
      msg << "periodic axis " << d << " is " << L << " long, shorter than 3 kernel supports ("
          << 3 * radius << "): the nearest-image neighbour search needs at least 3 cells";
      throw std::invalid_argument(msg.str());
    }
    cellSize_[d] = L / nCells_[d];
  }
}

template <int Dim>
int NeighbourSearch<Dim>::cellCoordinate(double x, int d) const {
  int c = static_cast<int>((x - domain_.lo[d]) / cellSize_[d]);
  // x == hi lands one past the last cell: it belongs to the last (or, periodic, the first).
  if (c >= nCells_[d]) c = domain_.periodic[d] ? 0 : nCells_[d] - 1;
  return std::max(c, 0);
}

template <int Dim>
void NeighbourSearch<Dim>::build(const ParticleSet<Dim>& ps, NeighbourList& list) {
  const std::size_t n = ps.size();
  const std::size_t nRows = ps.nOwned;
  const double* x = ps.x.data();

  // 1. Bin particles into cells (counting sort).
  int nCellsTotal = 1;
  for (int d = 0; d < Dim; ++d) nCellsTotal *= nCells_[d];
  particleCell_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!domain_.contains(x + Dim * i)) {
      std::ostringstream msg;
      msg << "particle " << i << " (global id " << ps.gid(i) << ", "
          << toString(ps.kindOf(i)) << ") at (";
      for (int d = 0; d < Dim; ++d) msg << (d ? ", " : "") << x[Dim * i + d];
      msg << ") is outside the domain [";
      for (int d = 0; d < Dim; ++d) msg << (d ? ", " : "") << domain_.lo[d];
      msg << "] - [";
      for (int d = 0; d < Dim; ++d) msg << (d ? ", " : "") << domain_.hi[d];
      msg << "]";
      throw std::runtime_error(msg.str());
    }
    int cell = 0;
    for (int d = Dim - 1; d >= 0; --d) cell = cell * nCells_[d] + cellCoordinate(x[Dim * i + d], d);
    particleCell_[i] = cell;
  }
  cellStart_.assign(nCellsTotal + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cellStart_[particleCell_[i] + 1];
  for (int c = 0; c < nCellsTotal; ++c) cellStart_[c + 1] += cellStart_[c];
  cellParticles_.resize(n);
  {
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cellParticles_[fill[particleCell_[i]]++] = static_cast<int>(i);
  }

  // 2. For each owned particle, visit the 3^Dim surrounding cells (each once, periodic wrap).
  const double r2max = radius_ * radius_;
  auto forEachNeighbour = [&](std::size_t a, auto&& visit) {
    std::array<int, Dim> ca;
    int rem = particleCell_[a];
    for (int d = 0; d < Dim; ++d) { ca[d] = rem % nCells_[d]; rem /= nCells_[d]; }
    std::array<int, Dim> off;
    off.fill(-1);
    while (true) {
      int cell = 0;
      bool valid = true;
      for (int d = Dim - 1; d >= 0; --d) {
        int c = ca[d] + off[d];
        if (c < 0 || c >= nCells_[d]) {
          if (!domain_.periodic[d]) { valid = false; break; }
          c = (c + nCells_[d]) % nCells_[d];
        }
        cell = cell * nCells_[d] + c;
      }
      if (valid) {
        for (int k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
          const int b = cellParticles_[k];
          if (static_cast<std::size_t>(b) == a) continue;
          const Vec<Dim> r = domain_.separation(x + Dim * a, x + Dim * b);
          if (dot<Dim>(r, r) < r2max) visit(b);
        }
      }
      int d = 0;
      while (d < Dim && off[d] == 1) off[d++] = -1;
      if (d == Dim) break;
      ++off[d];
    }
  };

  list.radius = radius_;
  if (list.offsets.extent(0) != nRows + 1) list.offsets = OffsetView("neighbour offsets", nRows + 1);
  std::size_t* offsets = list.offsets.data();
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nRows; ++a) {
    int c = 0;
    forEachNeighbour(a, [&](int) { ++c; });
    offsets[a + 1] = c;
  }
  offsets[0] = 0;
  for (std::size_t a = 0; a < nRows; ++a) offsets[a + 1] += offsets[a];
  list.indices = firstEntries(list.storage, offsets[nRows], "neighbour indices");
  int* idx = list.indices.data();
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < nRows; ++a) {
    std::size_t k = offsets[a];
    forEachNeighbour(a, [&](int b) { idx[k++] = b; });
    std::sort(idx + offsets[a], idx + offsets[a + 1]);
  }
}

template <int Dim>
NeighbourList NeighbourSearch<Dim>::bruteForce(const ParticleSet<Dim>& ps, const Domain<Dim>& domain,
                                               double radius) {
  NeighbourList list;
  list.radius = radius;
  std::vector<std::size_t> offsets{0};
  std::vector<int> indices;
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    for (std::size_t b = 0; b < ps.size(); ++b) {
      if (a == b) continue;
      const Vec<Dim> r = domain.separation(&ps.x(a, 0), &ps.x(b, 0));
      if (dot<Dim>(r, r) < radius * radius) indices.push_back(static_cast<int>(b));
    }
    offsets.push_back(indices.size());
  }
  list.offsets = OffsetView("offsets", offsets.size());
  list.indices = IntView("indices", indices.size());
  std::copy(offsets.begin(), offsets.end(), list.offsets.data());
  std::copy(indices.begin(), indices.end(), list.indices.data());
  return list;
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

}  // namespace plunge
