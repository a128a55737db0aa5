#include "core/Halo.hpp"

#include <algorithm>
#include <type_traits>

namespace plunge {

namespace {
// Everything a particle carries (core/Particles.hpp), as it travels between ranks.
template <int Dim>
struct Record {
  double x[Dim], v[Dim], mass, rho, p;
  int kind, body;
  GlobalId gid;
};

template <int Dim>
Record<Dim> recordOf(const ParticleSet<Dim>& ps, std::size_t i) {
  Record<Dim> r;
  for (int d = 0; d < Dim; ++d) {
    r.x[d] = ps.x(i, d);
    r.v[d] = ps.v(i, d);
  }
  r.mass = ps.mass(i);
  r.rho = ps.rho(i);
  r.p = ps.p(i);
  r.kind = ps.kind(i);
  r.body = ps.body(i);
  r.gid = ps.gid(i);
  return r;
}

template <int Dim>
void store(ParticleSet<Dim>& ps, std::size_t i, const Record<Dim>& r) {
  for (int d = 0; d < Dim; ++d) {
    ps.x(i, d) = r.x[d];
    ps.v(i, d) = r.v[d];
  }
  ps.mass(i) = r.mass;
  ps.rho(i) = r.rho;
  ps.p(i) = r.p;
  ps.kind(i) = r.kind;
  ps.body(i) = r.body;
  ps.gid(i) = r.gid;
}

template <int Dim>
void append(std::vector<char>& buffer, const Record<Dim>& r) {
  static_assert(std::is_trivially_copyable_v<Record<Dim>>);
  const char* bytes = reinterpret_cast<const char*>(&r);
  buffer.insert(buffer.end(), bytes, bytes + sizeof r);
}

template <int Dim>
void unpack(const std::vector<char>& buffer, std::vector<Record<Dim>>& to) {
  const std::size_t n = buffer.size() / sizeof(Record<Dim>);
  const std::size_t at = to.size();
  to.resize(at + n);
  std::memcpy(static_cast<void*>(to.data() + at), buffer.data(), n * sizeof(Record<Dim>));
}
}  // namespace

template <int Dim>
typename Halo<Dim>::Counts Halo<Dim>::update(ParticleSet<Dim>& ps, const Partition<Dim>& partition) {
  const int self = comm_.rank(), nRanks = comm_.size();
  Counts counts;
  // 1. Migration: the owned particles this rank keeps, and those that arrive.
  std::vector<Record<Dim>> owned;
  owned.reserve(ps.nOwned);
  std::vector<std::vector<char>> out(nRanks);
  for (std::size_t i = 0; i < ps.nOwned; ++i) {
    const int r = nRanks == 1 ? 0 : partition.owner(&ps.x(i, 0));
    if (r == self) {
      owned.push_back(recordOf(ps, i));
    } else {
      append(out[r], recordOf(ps, i));
      ++counts.migratedOut;
    }
  }
  if (nRanks > 1) {
    const std::size_t kept = owned.size();
    for (const auto& in : comm_.exchange(out)) unpack(in, owned);
    counts.migratedIn = owned.size() - kept;
  }
  std::sort(owned.begin(), owned.end(), [](const auto& a, const auto& b) { return a.gid < b.gid; });

  // 2. The halo: each owned particle goes, as a ghost, to every other rank owning a cell next to its own.
  std::vector<std::vector<int>> sendTo(nRanks);
  std::vector<Record<Dim>> ghosts;
  neighbours_.clear();
  send_.clear();
  recvAt_.assign(1, 0);
  if (nRanks > 1) {
    std::vector<int> ranks;
    for (auto& b : out) b.clear();
    for (std::size_t i = 0; i < owned.size(); ++i) {
      partition.neighbourRanks(owned[i].x, self, ranks);
      for (int r : ranks) {
        sendTo[r].push_back(static_cast<int>(i));
        append(out[r], owned[i]);
      }
    }
    const auto in = comm_.exchange(out);
    for (int r = 0; r < nRanks; ++r) {
      if (sendTo[r].empty() && in[r].empty()) continue;
      neighbours_.push_back(r);
      send_.push_back(std::move(sendTo[r]));
      unpack(in[r], ghosts);
      recvAt_.push_back(ghosts.size());
    }
  }
  counts.ghosts = ghosts.size();

  ps.allocate(owned.size() + ghosts.size());
  for (std::size_t i = 0; i < owned.size(); ++i) store(ps, i, owned[i]);
  for (std::size_t i = 0; i < ghosts.size(); ++i) store(ps, owned.size() + i, ghosts[i]);
  ps.nOwned = nOwned_ = owned.size();
  return counts;
}

template <int Dim>
typename Halo<Dim>::Counts Halo<Dim>::distribute(ParticleSet<Dim>& ps, const Partition<Dim>& partition) {
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < ps.nOwned; ++i)
    if (partition.owner(&ps.x(i, 0)) == comm_.rank()) mine.push_back(i);
  ParticleSet<Dim> kept;
  kept.allocate(mine.size());
  for (std::size_t j = 0; j < mine.size(); ++j) store(kept, j, recordOf(ps, mine[j]));
  ps = kept;
  return update(ps, partition);  // nothing migrates: the halo only
}

template <int Dim>
void Halo<Dim>::refreshState(ParticleSet<Dim>& ps) const {
  refresh(ps.v.data(), Dim);
  refresh(ps.p.data());
  refresh(ps.rho.data());
}

template class Halo<2>;
template class Halo<3>;

}  // namespace plunge
