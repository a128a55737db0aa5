#include "physics/PressureSystem.hpp"

#include "physics/Operators.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace plunge {

namespace {
// Row a of the graph: a's sorted neighbours with a inserted at its place; f(k, column) for the k-th.
template <class F>
void forEachRowEntry(const NeighbourList& list, std::size_t a, F&& f) {
  const int* nbr = list.indices.data();
  const int self = static_cast<int>(a);
  std::size_t k = 0;
  bool placed = false;
  for (std::size_t j = list.offsets(a); j < list.offsets(a + 1); ++j) {
    if (!placed && nbr[j] > self) { f(k++, self); placed = true; }
    f(k++, nbr[j]);
  }
  if (!placed) f(k, self);
}

bool graphMatches(const NeighbourList& list, const PressureSystem& sys) {
  const std::size_t n = list.rows();
  if (sys.rows() != n || sys.cols.extent(0) != list.indices.extent(0) + n) return false;
  const std::size_t* ptr = sys.rowPtr.data();
  const int* col = sys.cols.data();
  bool same = true;
#pragma omp parallel for schedule(static) reduction(&& : same)
  for (std::size_t a = 0; a < n; ++a) {
    if (ptr[a + 1] - ptr[a] != static_cast<std::size_t>(list.count(a)) + 1) { same = false; continue; }
    const int* row = col + ptr[a];
    forEachRowEntry(list, a, [&](std::size_t k, int c) { same = same && row[k] == c; });
  }
  return same;
}

std::uint64_t newGraphId() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}
}  // namespace

void buildPressureGraph(const NeighbourList& list, PressureSystem& sys) {
  const std::size_t n = list.rows();
  if (sys.rhs.extent(0) != n) sys.rhs = ScalarView("pressure rhs", n);
  if (graphMatches(list, sys)) return;
  // A new graph: over the current one if no matrix views it (its own views let go first), else in
  // the spare, which is made anew if a matrix views that too.
  sys.rowPtr = OffsetView();
  sys.cols = IntView();
  sys.values = ScalarView();
  if (!sys.current.unused()) {
    if (!sys.spare.unused()) sys.spare = PressureSystem::Storage{};
    std::swap(sys.current, sys.spare);
  }
  PressureSystem::Storage& s = sys.current;
  OffsetView rowPtr = firstEntries(s.rowPtr, n + 1, "pressure rowPtr");
  rowPtr(0) = 0;
  for (std::size_t a = 0; a < n; ++a) rowPtr(a + 1) = rowPtr(a) + list.count(a) + 1;
  IntView cols = firstEntries(s.cols, rowPtr(n), "pressure cols");
  int* col = cols.data();
  const std::size_t* ptr = rowPtr.data();
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) forEachRowEntry(list, a, [&](std::size_t k, int c) { col[ptr[a] + k] = c; });
  sys.rowPtr = rowPtr;
  sys.cols = cols;
  sys.values = firstEntries(s.values, cols.extent(0), "pressure values");
  sys.graphId = newGraphId();
}

template <int Dim>
void assemblePressureMatrix(const Neighbourhood<Dim>& nb, const std::vector<SurfaceRow>& surface,
                            double fullSupportK, PressureSystem& sys, double etaOverH,
                            const std::vector<double>* missing) {
  const auto& ps = nb.particles;
  const std::size_t n = nb.rows();
  if (sys.rows() != n || surface.size() < n)
    throw std::logic_error("pressure system: graph or surface rows do not match the neighbour list");
  const double eta2 = std::pow(etaOverH * nb.kernel.h(), 2);
  const std::size_t* rowPtr = sys.rowPtr.data();
  const int* cols = sys.cols.data();
  double* val = sys.values.data();
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t begin = rowPtr[a], end = rowPtr[a + 1];
    std::size_t diag = begin;
    std::size_t k = begin;
    double diagSum = 0.0;
    const bool dirichlet = surface[a] == SurfaceRow::Dirichlet;
    const bool extrapolated = surface[a] == SurfaceRow::Extrapolated;
    double wsum = 0.0;
    // Row entries are a's sorted neighbours with a inserted: walk both in step.
    nb.forEachNeighbour(a, [&](int b, const Vec<Dim>& rab, double r, const Vec<Dim>& g) {
      if (cols[k] == static_cast<int>(a)) diag = k++;
      // The pair's mean volume keeps A symmetric where volumes differ (a body's conforming layout).
      const double c = 0.5 * (ps.volume(a) + ps.volume(b)) * 4.0 / (ps.rho(a) + ps.rho(b)) *
                       laplacianWeight<Dim>(rab, r, g, eta2);
      // A Dirichlet neighbour has p_b = 0: its column entry is dropped (the term c_ab (p_a - 0)
      // stays on the diagonal), which keeps A symmetric for CG.
      const bool pinned = static_cast<std::size_t>(b) < surface.size() && surface[b] == SurfaceRow::Dirichlet;
      if (extrapolated) {
        const double w = ps.kind(b) == static_cast<int>(ParticleKind::Fluid) ? nb.kernel.W(r) : 0.0;
        val[k++] = -w;
        wsum += w;
        return;
      }
      val[k++] = dirichlet || pinned ? 0.0 : c;
      diagSum -= c;
    });
    if (k < end && cols[k] == static_cast<int>(a)) diag = k;
    switch (surface[a]) {
      case SurfaceRow::Interior: val[diag] = diagSum; break;
      case SurfaceRow::Corrected: val[diag] = -2.0 / ps.rho(a) * fullSupportK; break;
      case SurfaceRow::Dirichlet: val[diag] = 1.0; break;
      case SurfaceRow::Extrapolated:
        for (std::size_t e = begin; e < end; ++e) val[e] = e == diag ? 1.0 : val[e] / wsum;
        break;
      case SurfaceRow::Augmented: val[diag] = diagSum - 2.0 / ps.rho(a) * (missing ? (*missing)[a] : 0.0); break;
    }
  }
}

void setPressureRhs(const ScalarView& divergence, double dt, const std::vector<SurfaceRow>& surface,
                    PressureSystem& sys) {
  const std::size_t n = sys.rows();
  if (sys.rhs.extent(0) != n) sys.rhs = ScalarView("pressure rhs", n);
  for (std::size_t a = 0; a < n; ++a)
    sys.rhs(a) = surface[a] == SurfaceRow::Dirichlet ? 0.0 : -divergence(a) / dt;
}

template void assemblePressureMatrix<2>(const Neighbourhood<2>&, const std::vector<SurfaceRow>&, double,
                                        PressureSystem&, double, const std::vector<double>*);
template void assemblePressureMatrix<3>(const Neighbourhood<3>&, const std::vector<SurfaceRow>&, double,
                                        PressureSystem&, double, const std::vector<double>*);

}  // namespace plunge
