#include "core/Communicator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace plunge {

namespace {
void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}
}  // namespace

Communicator::Communicator(MPI_Comm comm) : comm_(comm) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) throw std::logic_error("Communicator: MPI is not initialised");
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

double Communicator::sum(double x) const {
  check(MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_SUM, comm_), "Allreduce");
  return x;
}
double Communicator::max(double x) const {
  check(MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_MAX, comm_), "Allreduce");
  return x;
}
long long Communicator::sum(long long x) const {
  check(MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_LONG_LONG, MPI_SUM, comm_), "Allreduce");
  return x;
}
long long Communicator::max(long long x) const {
  check(MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_LONG_LONG, MPI_MAX, comm_), "Allreduce");
  return x;
}
void Communicator::sum(double* values, int n) const {
  check(MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, comm_), "Allreduce");
}
void Communicator::sum(long long* values, int n) const {
  check(MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_LONG_LONG, MPI_SUM, comm_), "Allreduce");
}
void Communicator::max(double* values, int n) const {
  check(MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX, comm_), "Allreduce");
}
void Communicator::max(unsigned char* values, long n) const {
  constexpr long kChunk = 1L << 30;  // MPI counts are ints
  for (long at = 0; at < n; at += kChunk)
    check(MPI_Allreduce(MPI_IN_PLACE, values + at, static_cast<int>(std::min(kChunk, n - at)), MPI_UNSIGNED_CHAR,
                        MPI_MAX, comm_),
          "Allreduce");
}


std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& out) const {
  if (static_cast<int>(out.size()) != size_) throw std::logic_error("Communicator::exchange: one buffer per rank");
  std::vector<int> sendCount(size_), recvCount(size_), sendAt(size_ + 1, 0), recvAt(size_ + 1, 0);
  for (int r = 0; r < size_; ++r) {
    if (out[r].size() > static_cast<std::size_t>(1) << 30)
      throw std::runtime_error("Communicator::exchange: more than 1 GiB for one rank");
    sendCount[r] = static_cast<int>(out[r].size());
  }
  check(MPI_Alltoall(sendCount.data(), 1, MPI_INT, recvCount.data(), 1, MPI_INT, comm_), "Alltoall");
  std::vector<char> send, recv;
  for (int r = 0; r < size_; ++r) {
    sendAt[r + 1] = sendAt[r] + sendCount[r];
    recvAt[r + 1] = recvAt[r] + recvCount[r];
  }
  send.reserve(sendAt[size_]);
  for (const auto& b : out) send.insert(send.end(), b.begin(), b.end());
  recv.resize(recvAt[size_]);
  check(MPI_Alltoallv(send.data(), sendCount.data(), sendAt.data(), MPI_BYTE, recv.data(), recvCount.data(),
                      recvAt.data(), MPI_BYTE, comm_),
        "Alltoallv");
  std::vector<std::vector<char>> in(size_);
  for (int r = 0; r < size_; ++r) in[r].assign(recv.begin() + recvAt[r], recv.begin() + recvAt[r + 1]);
  return in;
}


void Communicator::barrier() const { check(MPI_Barrier(comm_), "Barrier"); }

}  // namespace plunge
