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

TEST(PressureSystem, SymmetricWithEveryFreeSurfaceVariantAndConsistentRows) {
  const double dx = 0.05;
  ParticleBuilder<2> b;
  b.add(fillEllipsoid<2>({0.0, 0.0}, {1.0, 1.0}, dx), ParticleKind::Fluid, 1000.0, dx);
  auto ps = b.build();
  Domain<2> dom;
  dom.lo = {-1.2, -1.2};
  dom.hi = {1.2, 1.2};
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
