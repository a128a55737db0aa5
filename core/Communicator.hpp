// The MPI ranks of a run (MPI_COMM_WORLD) and the few collective operations the domain
// decomposition needs: reductions, and an exchange of byte buffers between ranks. One process
// without mpirun is one rank: every call then works on its own data.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <vector>

namespace plunge {

class Communicator {
 public:
  // MPI_COMM_WORLD by default (MPI_COMM_SELF: this process alone); MPI must be initialised
  // (Tpetra::ScopeGuard in main and the tests).
  explicit Communicator(MPI_Comm comm = MPI_COMM_WORLD);

  int rank() const { return rank_; }
  int size() const { return size_; }
  MPI_Comm comm() const { return comm_; }
  bool root() const { return rank_ == 0; }

  double sum(double x) const;
  double max(double x) const;
  long long sum(long long x) const;
  long long max(long long x) const;
  // In place over n values.
  void sum(double* values, int n) const;
  void sum(long long* values, int n) const;
  void max(double* values, int n) const;
  void max(unsigned char* values, long n) const;

  // Sends out[r] to rank r (out has size() buffers; out[rank()] is delivered to itself) and
  // returns the buffer each rank sent here, by rank.
  std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& out) const;

  void barrier() const;

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
};

}  // namespace plunge
