// The pressure system of a distributed run: the free-surface Poisson problem of the foundation
// tests (-lap p = Dim in the unit disc / ball, p = 0 on the free surface, test/PoissonProblem.hpp)
// assembled by each rank on its owned particles with ghosts (core/Halo.hpp) and solved as one
// distributed Tpetra matrix, against the same system solved by one process alone (MPI_COMM_SELF,
// every rank holds the whole set for this). ctest runs it on 1, 2 and 3 ranks.
#include "core/Geometry.hpp"
#include "core/Halo.hpp"
#include "core/NeighbourSearch.hpp"
#include "physics/FreeSurface.hpp"
#include "physics/PressureSystem.hpp"
#include "io/ParameterTools.hpp"
#include "solvers/PressureSolver.hpp"
#include "ShareByGlobalId.hpp"

#include <Teuchos_XMLParameterListHelpers.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace plunge;

namespace {
struct Solution {
  std::vector<double> p;  // by global id (the whole set; zero where another rank owns it)
  SolveReport report;
  std::size_t owned = 0, ghosts = 0;
};

// Assembles and solves the disc / ball problem on `comm`'s ranks; each rank starts from the
// particles with gid % size == rank.
template <int Dim>
Solution solve(double dx, const Teuchos::ParameterList& solverParams, const Communicator& comm) {
  Vec<Dim> centre{}, axes;
  axes.fill(1.0);
  ParticleBuilder<Dim> builder;
  builder.add(fillEllipsoid<Dim>(centre, axes, dx), ParticleKind::Fluid, 1.0, dx);
  const ParticleSet<Dim> all = builder.build();
  ParticleSet<Dim> ps = test::share(all, comm);

  Domain<Dim> domain;
  domain.lo.fill(-1.2);
  domain.hi.fill(1.2);
  Kernel<Dim> kernel(KernelType::WendlandC2, 1.5 * dx);
  Partition<Dim> partition(domain, kernel.supportRadius(), comm);
  partition.balance(ps);
  Halo<Dim> halo(comm);
  halo.update(ps, partition);
  NeighbourSearch<Dim> search(domain, kernel.supportRadius());
  NeighbourList list;
  search.build(ps, list);
  Neighbourhood<Dim> nb{ps, list, kernel, domain};

  FreeSurfaceCondition<Dim> condition(FreeSurfaceSettings{}, kernel, Lattice::square(dx));
  std::vector<SurfaceRow> rows;
  std::vector<double> missing(ps.size(), 0.0);
  condition.classify(nb, 1.0, rows, &missing);
  rows.resize(ps.size());
  halo.refresh(rows.data());  // the ghosts' rows: their Dirichlet columns are dropped too
  PressureSystem sys;
  buildPressureGraph(list, sys);
  assemblePressureMatrix<Dim>(nb, rows, condition.fullSupportK(), sys, kDefaultEtaOverH, &missing);
  for (std::size_t a = 0; a < ps.nOwned; ++a) sys.rhs(a) = rows[a] == SurfaceRow::Dirichlet ? 0.0 : double(Dim);

  PressureSolver solver(solverParams, comm);
  Solution s;
  solver.setCoordinates(ps.x.data(), Dim);
  s.report = solver.solve(sys, ps.gid, ps.p);
  s.p.assign(all.size(), 0.0);
  for (std::size_t a = 0; a < ps.nOwned; ++a) s.p[ps.gid(a)] = ps.p(a);
  comm.sum(s.p.data(), static_cast<int>(s.p.size()));
  s.owned = ps.nOwned;
  s.ghosts = halo.ghosts();
  return s;
}

// A preset of parameter-lists/ as a run reads it (over the defaults), solved to `tol`.
Teuchos::ParameterList preset(const std::string& file, double tol) {
  Teuchos::ParameterList p = *linearSolverValidParameters();
  p.setParameters(*Teuchos::getParametersFromXmlFile(std::string(PLUNGE_SOURCE_DIR) + "/parameter-lists/" + file));
  p.set("On Failure", "Error");
  p.remove("Fallback", false);
  p.set("Preconditioner Reuse", 1);
  p.sublist("Solver Parameters").set("Convergence Tolerance", tol);
  p.sublist("Solver Parameters").set("Maximum Iterations", 5000);
  return p;
}

// The distributed solution is the one-process solution of the same system to within what the
// tolerance allows: |dp| / |p| <= kappa * tol, kappa the condition number of the Laplacian on
// n = 2 / dx particles across, about (2 n / pi)^2. MueLu's iteration count stays within 20 % of
// the one-process count (issue 15); Ifpack2's ILUT acts per rank (block Jacobi), so its count may
// grow with the ranks: printed, not bounded.
template <int Dim>
void expectSameAsOneProcess(double dx, const std::string& file) {
  const Communicator world, self(MPI_COMM_SELF);
  const double tol = 1e-12;
  const auto params = preset(file, tol);
  const bool muelu = params.get<std::string>("Preconditioner Package") == "MueLu";
  const Solution one = solve<Dim>(dx, params, self);
  const Solution many = solve<Dim>(dx, params, world);
  ASSERT_TRUE(one.report.converged);
  ASSERT_TRUE(many.report.converged);
  double diff = 0.0, norm = 0.0, maxErr = 0.0, oneMaxErr = 0.0;
  Vec<Dim> centre{}, axes;
  axes.fill(1.0);
  const auto pts = fillEllipsoid<Dim>(centre, axes, dx);
  for (std::size_t g = 0; g < one.p.size(); ++g) {
    diff += std::pow(many.p[g] - one.p[g], 2);
    norm += one.p[g] * one.p[g];
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) r2 += pts[g][d] * pts[g][d];
    maxErr = std::max(maxErr, std::abs(many.p[g] - 0.5 * (1.0 - r2)));
    oneMaxErr = std::max(oneMaxErr, std::abs(one.p[g] - 0.5 * (1.0 - r2)));
  }
  const double kappa = std::pow(2.0 * (2.0 / dx) / M_PI, 2);
  const double rel = std::sqrt(diff / norm);
  if (world.root())
    std::cout << Dim << "D " << file << " on " << world.size() << " ranks: " << one.p.size()
              << " particles, rank 0 owns " << many.owned << " with " << many.ghosts << " ghosts; iterations "
              << many.report.iterations << " (one process " << one.report.iterations << "), |dp|/|p| " << rel
              << " (bound " << kappa * tol << "), max error against the exact solution " << maxErr << "\n";
  EXPECT_LE(rel, kappa * tol);
  EXPECT_NEAR(maxErr, oneMaxErr, kappa * tol);  // the method's error is the one process's (bounded in test_poisson)
  if (muelu) {
    EXPECT_LE(many.report.iterations, 1.2 * one.report.iterations);
  }
}
}  // namespace

TEST(DistributedPressureSystem, CgMueLuDisc) { expectSameAsOneProcess<2>(0.025, "cg-muelu.xml"); }
TEST(DistributedPressureSystem, CgMueLuChebyshevDisc) { expectSameAsOneProcess<2>(0.025, "cg-muelu-chebyshev.xml"); }
TEST(DistributedPressureSystem, BiCGStabIlutDisc) { expectSameAsOneProcess<2>(0.025, "bicgstab-ilut.xml"); }
TEST(DistributedPressureSystem, CgMueLuChebyshevBall) { expectSameAsOneProcess<3>(0.1, "cg-muelu-chebyshev.xml"); }

// Without repartitioning, MueLu's serial coarse solver would see only each rank's block: refused on
// several ranks, naming the parameter.
TEST(DistributedPressureSystem, SerialCoarseSolverRefusedOnSeveralRanks) {
  const Communicator world;
  auto params = preset("cg-muelu.xml", 1e-8);
  params.sublist("Preconditioner Parameters").set("repartition: enable", false);
  if (world.size() == 1) {
    EXPECT_NO_THROW(PressureSolver solver(params, world));
  } else {
    EXPECT_THROW(
        {
          try {
            PressureSolver solver(params, world);
          } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("repartition: enable"), std::string::npos) << e.what();
            throw;
          }
        },
        InputError);
  }
}
