// All Kokkos View aliases of plunge live here (HostSpace; threads come from OpenMP).
// Index vectors as x(i, d). Inside OpenMP regions use raw pointers or Unmanaged views:
// copying a managed View there updates its reference count atomically.
#pragma once

#include <Kokkos_Core.hpp>

#include <array>
#include <cstdint>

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

template <int Dim>
inline double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
  double s = 0.0;
  for (int d = 0; d < Dim; ++d) s += a[d] * b[d];
  return s;
}

}  // namespace plunge
