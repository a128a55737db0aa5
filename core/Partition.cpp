#include "core/Partition.hpp"

#include <algorithm>
#include <stdexcept>

namespace plunge {

template <int Dim>
Partition<Dim>::Partition(const Domain<Dim>& domain, double support, const Communicator& comm)
    : domain_(domain), comm_(comm) {
  if (!(support > 0.0)) throw std::invalid_argument("Partition: the support radius must be positive");
  int largest = 1;
  for (int d = 0; d < Dim; ++d) {
    nCells_[d] = std::max(1, static_cast<int>(domain.length(d) / support));
    cellSize_[d] = domain.length(d) / nCells_[d];
    largest = std::max(largest, nCells_[d]);
  }
  while ((1 << bits_) < largest) ++bits_;
  if (bits_ * Dim > 62) throw std::invalid_argument("Partition: more than 2^62 cells");
  cuts_.assign(comm.size() + 1, std::uint64_t{1} << (bits_ * Dim));
  cuts_[0] = 0;  // rank 0 owns every key until balanced
}

template <int Dim>
int Partition<Dim>::cellCoordinate(double x, int d) const {
  const int c = static_cast<int>((x - domain_.lo[d]) / cellSize_[d]);
  return std::clamp(c, 0, nCells_[d] - 1);
}

template <int Dim>
std::uint64_t Partition<Dim>::keyOfCell(const std::array<int, Dim>& c) const {
  std::uint64_t k = 0;  // bit b of axis d goes to bit b * Dim + d
  for (int b = 0; b < bits_; ++b)
    for (int d = 0; d < Dim; ++d) k |= static_cast<std::uint64_t>((c[d] >> b) & 1) << (b * Dim + d);
  return k;
}

template <int Dim>
std::uint64_t Partition<Dim>::key(const double* x) const {
  std::array<int, Dim> c;
  for (int d = 0; d < Dim; ++d) c[d] = cellCoordinate(x[d], d);
  return keyOfCell(c);
}

template <int Dim>
int Partition<Dim>::ownerOfKey(std::uint64_t k) const {
  // The last rank whose range starts at or before k (empty ranges are skipped).
  return static_cast<int>(std::upper_bound(cuts_.begin() + 1, cuts_.end() - 1, k) - (cuts_.begin() + 1));
}

template <int Dim>
int Partition<Dim>::owner(const double* x) const {
  return ownerOfKey(key(x));
}

template <int Dim>
void Partition<Dim>::neighbourRanks(const double* x, int self, std::vector<int>& ranks, int reach) const {
  ranks.clear();
  std::array<int, Dim> c0;
  for (int d = 0; d < Dim; ++d) c0[d] = cellCoordinate(x[d], d);
  const int side = 2 * reach + 1;
  int total = 1;
  for (int d = 0; d < Dim; ++d) total *= side;
  for (int m = 0; m < total; ++m) {
    std::array<int, Dim> c;
    bool inside = true;
    for (int d = 0, r = m; d < Dim; ++d, r /= side) {
      c[d] = c0[d] + r % side - reach;
      if (c[d] < 0 || c[d] >= nCells_[d]) {
        if (!domain_.periodic[d]) { inside = false; break; }
        c[d] = (c[d] + nCells_[d]) % nCells_[d];
      }
    }
    if (!inside) continue;
    const int r = ownerOfKey(keyOfCell(c));
    if (r != self && std::find(ranks.begin(), ranks.end(), r) == ranks.end()) ranks.push_back(r);
  }
}

template <int Dim>
double Partition<Dim>::allowance(const double* x, double radius) const {
  double c = cellSize_[0];
  for (int d = 1; d < Dim; ++d) c = std::min(c, cellSize_[d]);
  if (!(radius > 0.0 && radius <= c)) throw std::invalid_argument("Partition::allowance: radius must be in (0, cell]");
  std::vector<int> others;
  neighbourRanks(x, owner(x), others, 2);
  return others.empty() ? 0.5 * (3.0 * c - radius) : 0.5 * (c - radius);
}

template <int Dim>
void Partition<Dim>::balance(const ParticleSet<Dim>& ps, double solidWeight) {
  const int nRanks = comm_.size();
  const std::uint64_t end = std::uint64_t{1} << (bits_ * Dim);
  if (nRanks == 1) {
    cuts_ = {0, end};
    return;
  }
  // The owned particles' keys in curve order and the work before each.
  std::vector<std::pair<std::uint64_t, double>> keyed(ps.nOwned);
  for (std::size_t i = 0; i < ps.nOwned; ++i) keyed[i] = {key(&ps.x(i, 0)), ps.solid(i) ? solidWeight : 1.0};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint64_t> keys(keyed.size());
  std::vector<double> workBefore(keyed.size() + 1, 0.0);
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    keys[i] = keyed[i].first;
    workBefore[i + 1] = workBefore[i] + keyed[i].second;
  }
  const double total = comm_.sum(workBefore.back());
  // Cut k (1 .. nRanks-1) is the smallest key with at least k/nRanks of the work before it:
  // all cuts bisected together, [lo, hi) narrowing by half per reduction.
  std::vector<std::uint64_t> lo(nRanks - 1, 0), hi(nRanks - 1, end);
  std::vector<double> below(nRanks - 1);
  for (int iteration = 0; iteration < 64; ++iteration) {
    bool open = false;
    for (int k = 0; k < nRanks - 1; ++k) {
      const std::uint64_t mid = lo[k] + (hi[k] - lo[k]) / 2;
      below[k] = workBefore[std::lower_bound(keys.begin(), keys.end(), mid) - keys.begin()];
      open = open || hi[k] - lo[k] > 1;
    }
    if (!open) break;
    comm_.sum(below.data(), nRanks - 1);
    for (int k = 0; k < nRanks - 1; ++k) {
      if (hi[k] - lo[k] <= 1) continue;
      const std::uint64_t mid = lo[k] + (hi[k] - lo[k]) / 2;
      const double target = total * (k + 1) / nRanks;
      if (below[k] >= target) hi[k] = mid; else lo[k] = mid;
    }
  }
  cuts_.assign(nRanks + 1, end);
  cuts_[0] = 0;
  // Cut k at hi: the first key at which the count before it reaches the target.
  for (int k = 0; k < nRanks - 1; ++k) cuts_[k + 1] = std::max(hi[k], cuts_[k]);
}

template class Partition<2>;
template class Partition<3>;

}  // namespace plunge
