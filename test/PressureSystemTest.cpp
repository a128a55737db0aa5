// The assembled PPE matrix: symmetric (for CG) with every free-surface variant, zero row sums
// (Laplacian of a constant) on interior rows, and the Nair-Tomar diagonal on corrected rows.
#include "core/Geometry.hpp"
#include "core/NeighbourSearch.hpp"
#include "physics/FreeSurface.hpp"
#include "physics/Operators.hpp"
#include "physics/PressureSystem.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace plunge;

namespace {
// Water filling the unit disc on the square lattice of spacing dx.
ParticleSet<2> unitDisc(double dx) {
  ParticleBuilder<2> b;
  b.add(fillEllipsoid<2>({0.0, 0.0}, {1.0, 1.0}, dx), ParticleKind::Fluid, 1000.0, dx);
  return b.build();
}

// The square [-half, half]^2, not periodic.
Domain<2> centredSquare(double half) {
  Domain<2> dom;
  dom.lo = {-half, -half};
  dom.hi = {half, half};
  return dom;
}
}  // namespace

TEST(PressureSystem, SymmetricWithEveryFreeSurfaceVariantAndConsistentRows) {
  const double dx = 0.05;
  auto ps = unitDisc(dx);
  const Domain<2> dom = centredSquare(1.2);
  Kernel<2> k(KernelType::WendlandC2, 1.5 * dx);
  NeighbourList list;
  NeighbourSearch<2>(dom, k.supportRadius()).build(ps, list);
  Neighbourhood<2> nb{ps, list, k, dom};
  for (const auto& method : freeSurfaceMethodNames()) {
    SCOPED_TRACE(method);
    FreeSurfaceSettings s;
    s.method = freeSurfaceMethodFromName(method);
    FreeSurfaceCondition<2> fsc(s, k, Lattice::square(dx));
    std::vector<SurfaceRow> rows;
    fsc.classify(nb, 1000.0, rows);
    PressureSystem sys;
    buildPressureGraph(list, sys);
    assemblePressureMatrix<2>(nb, rows, fsc.fullSupportK(), sys);
    std::map<std::pair<int, int>, double> entries;
    for (std::size_t a = 0; a < sys.rows(); ++a)
      for (std::size_t e = sys.rowPtr(a); e < sys.rowPtr(a + 1); ++e) entries[{int(a), sys.cols(e)}] = sys.values(e);
    int corrected = 0, dirichlet = 0;
    for (std::size_t a = 0; a < sys.rows(); ++a) {
      double rowSum = 0.0, diag = 0.0;
      for (std::size_t e = sys.rowPtr(a); e < sys.rowPtr(a + 1); ++e) {
        const int c = sys.cols(e);
        rowSum += sys.values(e);
        const double transposed = entries[{c, int(a)}];
        if (c == int(a)) {
          diag = sys.values(e);
        } else {
          EXPECT_DOUBLE_EQ(sys.values(e), transposed) << a << "," << c;
        }
      }
      if (rows[a] == SurfaceRow::Corrected) {
        ++corrected;
        EXPECT_NEAR(diag, -2.0 / 1000.0 * fsc.fullSupportK(), 1e-12);
      } else if (rows[a] == SurfaceRow::Dirichlet) {
        ++dirichlet;
        EXPECT_EQ(diag, 1.0);
      } else {
        bool touchesDirichlet = false;
        for (std::size_t e = list.offsets(a); e < list.offsets(a + 1); ++e)
          touchesDirichlet |= rows[list.indices(e)] == SurfaceRow::Dirichlet;
        if (!touchesDirichlet) {
          EXPECT_NEAR(rowSum, 0.0, 1e-9 * std::abs(diag)) << a;
        }
        EXPECT_GT(diag, 0.0);
      }
    }
    if (s.method == FreeSurfaceMethod::NairTomar) {
      EXPECT_GT(corrected, 0);
    } else if (s.method != FreeSurfaceMethod::None) {
      EXPECT_GT(dirichlet, 0);
    }
  }
}

// A second-row particle whose Shepard sum drifts across the Nair-Tomar threshold (its top
// neighbours lifted in small steps): with a sharp switch its PPE diagonal jumps to the
// full-support value at the crossing; with a transition width it moves there continuously.
TEST(PressureSystem, NairTomarTransitionWidthMakesTheDiagonalContinuous) {
  const double dx = 0.05;
  Domain<2> dom;
  dom.lo = {-0.5, -0.5};
  dom.hi = {1.5, 1.5};
  Kernel<2> k(KernelType::WendlandC2, 1.5 * dx);
  auto scan = [&](double width, double& largestStep, double& shepardLow, double& diagLow, double& K) {
    FreeSurfaceSettings s;
    s.transitionWidth = width;
    FreeSurfaceCondition<2> fsc(s, k, Lattice::square(dx));
    K = -2.0 / 1000.0 * fsc.fullSupportK();
    double previous = 0.0;
    largestStep = 0.0;
    for (int i = 0; i <= 120; ++i) {
      ParticleBuilder<2> b;
      b.add(fillBox<2>({0.0, 0.0}, {1.0, 0.5}, dx), ParticleKind::Fluid, 1000.0, dx);
      auto ps = b.build();
      std::size_t probe = 0;
      for (std::size_t a = 0; a < ps.size(); ++a) {
        if (ps.x(a, 1) > 0.47) ps.x(a, 1) += i * 0.005 * dx;  // lift the top row by up to 0.6 dx
        if (std::abs(ps.x(a, 0) - 0.525) < 1e-9 && std::abs(ps.x(a, 1) - 0.425) < 1e-9) probe = a;
      }
      NeighbourList list;
      NeighbourSearch<2>(dom, k.supportRadius()).build(ps, list);
      Neighbourhood<2> nb{ps, list, k, dom};
      std::vector<SurfaceRow> rows;
      std::vector<double> missing(ps.size(), 0.0);
      fsc.classify(nb, 1000.0, rows, &missing);
      PressureSystem sys;
      buildPressureGraph(list, sys);
      assemblePressureMatrix<2>(nb, rows, fsc.fullSupportK(), sys, kDefaultEtaOverH, &missing);
      double diag = 0.0;
      for (std::size_t e = sys.rowPtr(probe); e < sys.rowPtr(probe + 1); ++e)
        if (sys.cols(e) == int(probe)) diag = sys.values(e);
      if (i > 0) largestStep = std::max(largestStep, std::abs(diag - previous) / K);
      previous = diag;
      ScalarView shepard("shepard", ps.size());
      shepardSum<2>(nb, shepard);
      shepardLow = shepard(probe);
      diagLow = diag;
    }
  };
  double sharpStep, smoothStep, shepardLow, diagLow, K;
  scan(0.0, sharpStep, shepardLow, diagLow, K);
  scan(0.05, smoothStep, shepardLow, diagLow, K);
  std::cout << "largest diagonal change per 0.005 dx lift / K: sharp " << sharpStep << ", width 0.05 " << smoothStep
            << "; probe Shepard sum at the highest lift " << shepardLow << "\n";
  ASSERT_LT(shepardLow, 0.95 - 0.05);  // the scan crosses the whole band
  EXPECT_NEAR(diagLow, K, 1e-12 * K);  // below the band: the full-support value
  EXPECT_GT(sharpStep, 0.1);
  EXPECT_LT(smoothStep, 0.2 * sharpStep);
}

// The graph's storage: an unchanged graph keeps its arrays and id; a changed one gets a new id and
// goes where no matrix views the arrays: into the spare while a view (a matrix, e.g. the
// preconditioner's) holds the current arrays, which keep the old graph, and over the current
// arrays once nothing views them. So the PPE is held at most twice, whatever the step count.
TEST(PressureSystem, AChangedGraphIsWrittenWhereNoMatrixViewsIt) {
  const double dx = 0.1;
  auto ps = unitDisc(dx);
  NeighbourSearch<2> search(centredSquare(1.5), 3.0 * dx);
  NeighbourList list;
  search.build(ps, list);
  PressureSystem sys;
  buildPressureGraph(list, sys);
  const auto firstId = sys.graphId;
  const int* firstCols = sys.cols.data();
  buildPressureGraph(list, sys);  // unchanged
  EXPECT_EQ(sys.graphId, firstId);
  EXPECT_EQ(sys.cols.data(), firstCols);

  auto moveAndRebuild = [&](double shift) {
    for (std::size_t a = 0; a < ps.size(); ++a) ps.x(a, 0) += shift * std::sin(37.0 * a);
    search.build(ps, list);
    buildPressureGraph(list, sys);
  };
  IntView held = sys.cols;  // a matrix on the first graph
  const std::vector<int> heldCopy(held.data(), held.data() + held.extent(0));
  moveAndRebuild(0.03 * dx);
  EXPECT_NE(sys.graphId, firstId);
  EXPECT_NE(sys.cols.data(), firstCols);  // the spare
  EXPECT_TRUE(std::equal(heldCopy.begin(), heldCopy.end(), held.data()));  // the old graph is intact
  const int* secondCols = sys.cols.data();
  held = IntView();  // the matrix let go
  const auto secondId = sys.graphId;
  // Spread the particles by 2 %: fewer pairs, so the graph fits in the current arrays.
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (int d = 0; d < 2; ++d) ps.x(a, d) *= 1.02;
  const std::size_t secondEntries = sys.cols.extent(0);
  search.build(ps, list);
  buildPressureGraph(list, sys);
  EXPECT_LT(sys.cols.extent(0), secondEntries);
  EXPECT_NE(sys.graphId, secondId);
  EXPECT_EQ(sys.cols.data(), secondCols);  // over the current arrays
  // Whatever storage it lands in, the graph is the list with the diagonal.
  for (std::size_t a = 0; a < sys.rows(); ++a) {
    ASSERT_EQ(sys.rowPtr(a + 1) - sys.rowPtr(a), static_cast<std::size_t>(list.count(a)) + 1);
    std::vector<int> row(sys.cols.data() + sys.rowPtr(a), sys.cols.data() + sys.rowPtr(a + 1));
    std::vector<int> expected(list.indices.data() + list.offsets(a), list.indices.data() + list.offsets(a + 1));
    expected.push_back(static_cast<int>(a));
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(row, expected) << "row " << a;
  }
}
