// The pressure Poisson equation div(grad p / rho) = div u* / dt as a sparse system A p = b in
// CSR form, assembled straight from the neighbour lists. plunge assembles the *negated*
// Cummins-Rudman Laplacian (Eq. 9) with the pair's mean volume in place of V_b (the same where
// volumes are equal), which makes it symmetric positive (semi-)definite, so CG applies:
//   A_aa = -sum_b c_ab,  A_ab = c_ab,  c_ab = (V_a + V_b)/2 4/(rho_a + rho_b) F_ab  (< 0),
//   b_a  = -(div u*)_a / dt.
// Rows: every owned particle (fluid, wall and body, Koshizuka-style walls). Columns: local
// particle indices (owned then ghost), so a Tpetra column map is the particles' global ids.
#pragma once

#include "physics/FreeSurface.hpp"
#include "physics/Neighbourhood.hpp"

#include <cstdint>
#include <vector>

namespace plunge {

struct PressureSystem {
  OffsetView rowPtr;   // nRows + 1 (64-bit: the entry count passes 2^31 near 2e7 rows in 3D)
  IntView cols;        // sorted per row, the diagonal included
  ScalarView values;
  ScalarView rhs;
  // Names the graph: a new number (unique in the process) whenever rowPtr/cols change, so that a
  // solver knows an unchanged graph (and its matrix) although the arrays' memory is reused.
  std::uint64_t graphId = 0;

  // Where the graph's arrays live (rowPtr, cols and values are their first entries). A changed graph
  // is written over the current one when no matrix views it any more, else into the spare (a
  // matrix that views the current storage, e.g. the preconditioner's, keeps it): the PPE is held
  // at most twice, and a step allocates only when both are viewed.
  struct Storage {
    OffsetView rowPtr;
    IntView cols;
    ScalarView values;
    bool unused() const { return rowPtr.use_count() <= 1 && cols.use_count() <= 1 && values.use_count() <= 1; }
  };
  Storage current, spare;

  std::size_t rows() const { return rowPtr.extent(0) == 0 ? 0 : rowPtr.extent(0) - 1; }
};

// Graph: row a holds a and its neighbours, sorted. An unchanged graph keeps its views and id, so the
// values assembled into them are the values of a matrix built on them; a changed one gets a new id
// and storage that no matrix views (PressureSystem::Storage).
void buildPressureGraph(const NeighbourList& list, PressureSystem& sys);

// Values of A from the current positions. `surface` comes from FreeSurfaceCondition::classify:
// Corrected rows get the diagonal -(2/rho_a) K (K = fullSupportK, the missing neighbours at
// p = 0); Augmented rows add -(2/rho_a) missing[a] to the assembled diagonal; Dirichlet rows
// become identity rows and their columns are dropped from the other rows (p = 0 there), so A
// stays symmetric. The graph must match `nb.list`. `surface` has the owned rows and, in a distributed
// run, the ghosts' after them (Halo::refresh), so that a Dirichlet ghost's column is dropped too.
template <int Dim>
void assemblePressureMatrix(const Neighbourhood<Dim>& nb, const std::vector<SurfaceRow>& surface,
                            double fullSupportK, PressureSystem& sys,
                            double etaOverH = kDefaultEtaOverH, const std::vector<double>* missing = nullptr);

// Sets b = -div / dt, and b = 0 on Dirichlet rows.
void setPressureRhs(const ScalarView& divergence, double dt, const std::vector<SurfaceRow>& surface,
                    PressureSystem& sys);

}  // namespace plunge
