// The owned/ghost split of a distributed run (core/Particles.hpp): each rank owns the particles in
// its cells of the Partition and holds, after them, ghosts: copies of the other ranks' particles in
// the cells next to its own, i.e. every particle within a kernel support of an owned one.
//
//   update()   migration and a new halo (collective; at the start of a step, after the move):
//              owned particles whose cell another rank owns go to that rank, the owned particles
//              are put in global-id order, and the ghosts are fetched anew, ordered by the rank
//              they come from and, within it, by global id.
//   refresh()  new values of the ghosts' entries of any per-particle array from their owners,
//              along the lists of the last update (collective; before each sweep that reads a
//              neighbour's value written since the last update or refresh).
// On one rank there are no ghosts and update() only puts the particles in global-id order.
#pragma once

#include "core/Partition.hpp"

#include <mpi.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace plunge {

template <int Dim>
class Halo {
 public:
  explicit Halo(const Communicator& comm) : comm_(comm) {}

  struct Counts {
    std::size_t migratedOut = 0, migratedIn = 0, ghosts = 0;
  };
  Counts update(ParticleSet<Dim>& ps, const Partition<Dim>& partition);
  // Every rank holds the same whole set (as built from the scene): each keeps the particles it
  // owns, then the halo is made (collective).
  Counts distribute(ParticleSet<Dim>& ps, const Partition<Dim>& partition);

  // Sets entries [nOwned, size) of `values` (`width` values per particle, particle-major) from
  // their owners' entries.
  template <class T>
  void refresh(T* values, int width = 1) const;
  // Velocities, pressures and densities of the ghosts (positions: refreshPositions).
  void refreshState(ParticleSet<Dim>& ps) const;
  void refreshPositions(ParticleSet<Dim>& ps) const { refresh(ps.x.data(), Dim); }

  std::size_t ghosts() const { return recvAt_.empty() ? 0 : recvAt_.back(); }

 private:
  const Communicator& comm_;
  std::vector<int> neighbours_;
  std::vector<std::vector<int>> send_;  // owned indices sent to neighbours_[k], ascending
  std::vector<std::size_t> recvAt_;     // ghosts from neighbours_[k]: nOwned + [recvAt_[k], recvAt_[k+1])
  std::size_t nOwned_ = 0;
};

template <int Dim>
template <class T>
void Halo<Dim>::refresh(T* values, int width) const {
  const int nNeighbours = static_cast<int>(neighbours_.size());
  if (nNeighbours == 0) return;
  std::vector<std::vector<T>> out(nNeighbours);
  std::vector<MPI_Request> requests(2 * nNeighbours);
  const std::size_t w = static_cast<std::size_t>(width);
  for (int k = 0; k < nNeighbours; ++k) {
    const std::size_t count = (recvAt_[k + 1] - recvAt_[k]) * w * sizeof(T);
    MPI_Irecv(values + (nOwned_ + recvAt_[k]) * w, static_cast<int>(count), MPI_BYTE, neighbours_[k], 7,
              comm_.comm(), &requests[k]);
  }
  for (int k = 0; k < nNeighbours; ++k) {
    out[k].resize(send_[k].size() * w);
    for (std::size_t j = 0; j < send_[k].size(); ++j)
      std::memcpy(&out[k][j * w], values + send_[k][j] * w, w * sizeof(T));
    MPI_Isend(out[k].data(), static_cast<int>(out[k].size() * sizeof(T)), MPI_BYTE, neighbours_[k], 7, comm_.comm(),
              &requests[nNeighbours + k]);
  }
  if (MPI_Waitall(2 * nNeighbours, requests.data(), MPI_STATUSES_IGNORE) != MPI_SUCCESS)
    throw std::runtime_error("Halo::refresh: MPI_Waitall failed");
}

}  // namespace plunge
