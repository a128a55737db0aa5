// All Kokkos View aliases of plunge live here (HostSpace; threads come from OpenMP).
// Index vectors as x(i, d). Inside OpenMP regions use raw pointers or Unmanaged views:
// copying a managed View there updates its reference count atomically.
#pragma once

#include <Kokkos_Core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <utility>

namespace plunge {

using GlobalId = long long;  // matches Tpetra's global ordinal in Debian's Trilinos 13.2

template <class T>
using HostView = Kokkos::View<T, Kokkos::LayoutRight, Kokkos::HostSpace>;

using ScalarView = HostView<double*>;
using IntView = HostView<int*>;
using OffsetView = HostView<std::size_t*>;  // CSR row offsets
using GlobalIdView = HostView<GlobalId*>;
template <int Dim>
using VectorView = HostView<double* [Dim]>;
template <int Dim>
using TensorView = HostView<double* [Dim][Dim]>;

template <int Dim>
using Vec = std::array<double, Dim>;

// The first n entries of `storage`, which is kept from step to step and grows (by 2 %: a step
// changes the pair count by less) only when n outgrows it: arrays rebuilt every step (neighbour
// lists, the PPE graph) then reuse memory that is already paged in instead of faulting in fresh
// pages (glibc maps allocations above 32 MB anew each time). Entries are not initialised.
template <class T>
HostView<T*> firstEntries(HostView<T*>& storage, std::size_t n, const char* label) {
  if (storage.extent(0) < n)
    storage = HostView<T*>(Kokkos::view_alloc(std::string(label), Kokkos::WithoutInitializing), n + n / 50 + 16);
  return Kokkos::subview(storage, std::make_pair(std::size_t{0}, n));
}

template <int Dim>
inline double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
  double s = 0.0;
  for (int d = 0; d < Dim; ++d) s += a[d] * b[d];
  return s;
}

}  // namespace plunge
