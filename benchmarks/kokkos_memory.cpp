// A Kokkos Tools library that reports where the peak of Kokkos-allocated memory is: the live bytes
// of each View label at the moment their total was largest. plunge's arrays (particles, neighbour
// list, PPE) and Tpetra's/MueLu's (Cvals: a sparse matrix-matrix product, MV::DualView: vectors)
// are Kokkos Views, so this names nearly all of the peak resident memory above the libraries'.
//
//   g++ -O2 -shared -fPIC -o /tmp/libkokkos_memory.so benchmarks/kokkos_memory.cpp
//   KOKKOS_PROFILE_LIBRARY=/tmp/libkokkos_memory.so ./build/plunge run SCENE.xml
// prints "kokkos memory peak: N MB" and one line per label above 0.1 MB to stderr at exit.
// (benchmarks/speed.py --memory does this and keeps the lines in the run's log.)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace {
struct SpaceHandle {
  char name[64];
};
std::unordered_map<const void*, std::pair<std::string, std::uint64_t>> live;
std::map<std::string, std::int64_t> byLabel, atPeak;
std::int64_t total = 0, peak = 0;
}  // namespace

extern "C" void kokkosp_init_library(int, std::uint64_t, std::uint32_t, void*) {}

extern "C" void kokkosp_finalize_library() {
  std::vector<std::pair<std::int64_t, std::string>> sorted;
  for (const auto& [label, bytes] : atPeak) sorted.emplace_back(bytes, label);
  std::sort(sorted.rbegin(), sorted.rend());
  std::fprintf(stderr, "kokkos memory peak: %.1f MB\n", peak / 1e6);
  for (const auto& [bytes, label] : sorted)
    if (bytes > 100000) std::fprintf(stderr, "kokkos memory %10.1f MB  %s\n", bytes / 1e6, label.c_str());
}

extern "C" void kokkosp_allocate_data(SpaceHandle, const char* label, const void* ptr, std::uint64_t size) {
  live[ptr] = {label, size};
  byLabel[label] += size;
  total += size;
  if (total > peak) {
    peak = total;
    atPeak = byLabel;
  }
}

extern "C" void kokkosp_deallocate_data(SpaceHandle, const char*, const void* ptr, std::uint64_t) {
  const auto it = live.find(ptr);
  if (it == live.end()) return;
  byLabel[it->second.first] -= it->second.second;
  total -= it->second.second;
  live.erase(it);
}
