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
    nCells_[d] = std::max(1, static_cast<int>(L / (radius / kReach)));
    if (domain.periodic[d] && nCells_[d] < 2 * kReach + 1) {
      std::ostringstream msg;
      msg << "periodic axis " << d << " is " << L << " long, shorter than " << 0.5 * (2 * kReach + 1)
          << " kernel supports (" << (2 * kReach + 1) * radius / kReach
          << "): the nearest-image neighbour search needs at least " << 2 * kReach + 1 << " cells";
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

  // Positions in cell order: the candidates in a row of cells along x are one contiguous range.
  cellX_.resize(Dim * n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k)
    for (int d = 0; d < Dim; ++d) cellX_[Dim * k + d] = x[Dim * cellParticles_[k] + d];

  // 2. For each owned particle, visit the (2 kReach + 1)^Dim surrounding cells (each once, periodic
  // wrap) as (2 kReach + 1)^(Dim - 1) ranges of cells along x.
  const double r2max = radius_ * radius_;
  const double* cx = cellX_.data();
  const bool periodic =
      std::find(domain_.periodic.begin(), domain_.periodic.end(), true) != domain_.periodic.end();
  const int* cellStart = cellStart_.data();
  const int* cellParticles = cellParticles_.data();
  auto forEachNeighbour = [&](std::size_t a, auto&& visit) {
    const double* xa = x + Dim * a;
    auto scan = [&](int firstCell, int lastCell) {  // cells firstCell..lastCell, consecutive in x
      const int end = cellStart[lastCell + 1];
      for (int k = cellStart[firstCell]; k < end; ++k) {
        double r2 = 0.0;
        if (periodic) {
          const Vec<Dim> r = domain_.separation(xa, cx + Dim * k);
          r2 = dot<Dim>(r, r);
        } else {
          for (int d = 0; d < Dim; ++d) r2 += (xa[d] - cx[Dim * k + d]) * (xa[d] - cx[Dim * k + d]);
        }
        const int b = cellParticles[k];
        if (r2 < r2max && static_cast<std::size_t>(b) != a) visit(b);
      }
    };
    std::array<int, Dim> ca;
    int rem = particleCell_[a];
    for (int d = 0; d < Dim; ++d) { ca[d] = rem % nCells_[d]; rem /= nCells_[d]; }
    const int nx = nCells_[0];
    std::array<int, Dim> off;  // off[0] unused: x is the range
    off.fill(-kReach);
    while (true) {
      int row = 0;  // the cell index of x = 0 in this row of cells
      bool valid = true;
      for (int d = Dim - 1; d >= 1; --d) {
        int c = ca[d] + off[d];
        if (c < 0 || c >= nCells_[d]) {
          if (!domain_.periodic[d]) { valid = false; break; }
          c = (c + nCells_[d]) % nCells_[d];
        }
        row = row * nCells_[d] + c;
      }
      row *= nx;
      if (valid) {
        const int lo = ca[0] - kReach, hi = ca[0] + kReach;
        if (!domain_.periodic[0]) {
          scan(row + std::max(lo, 0), row + std::min(hi, nx - 1));
        } else if (lo < 0) {  // wraps: nx >= 2 kReach + 1, so the two ranges do not overlap
          scan(row, row + hi);
          scan(row + lo + nx, row + nx - 1);
        } else if (hi >= nx) {
          scan(row + lo, row + nx - 1);
          scan(row, row + hi - nx);
        } else {
          scan(row + lo, row + hi);
        }
      }
      int d = 1;
      while (d < Dim && off[d] == kReach) off[d++] = -kReach;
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
