// Solves the assembled pressure system with Belos and an Ifpack2 or MueLu preconditioner, all
// chosen in the scene's "Linear Solver" sublist. This header keeps Trilinos' solver headers out
// of the rest of plunge: only PressureSolver.cpp includes Tpetra/Belos/Ifpack2/MueLu.
//
// The Tpetra maps are built once per set of global ids; the matrix views the assembled CSR
// arrays (no copy), a new one per changed graph on the same maps. Ifpack2's symbolic set-up
// (initialize()) is reused while the graph is unchanged; MueLu's hierarchy is made from its
// parameters once and set up anew on each matrix. With "Preconditioner Reuse" = N the whole
// preconditioner is set up at every N-th solve only and applied unchanged in between, also across
// graph changes.
#pragma once

#include "core/Communicator.hpp"
#include "core/Types.hpp"
#include "physics/PressureSystem.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>

namespace plunge {

struct SolveReport {
  int iterations = 0;
  double relativeResidual = 0.0;  // ||b - A x|| / ||b||, computed after the solve
  double tolerance = 0.0;
  bool converged = false;
  bool graphReused = false;
  bool preconditionerReused = false;  // applied unchanged from an earlier solve (Preconditioner Reuse)
  double tMatrix = 0.0;           // wall seconds: the Tpetra matrix on the assembled arrays
  double tPrecond = 0.0;          // wall seconds: preconditioner set-up
  double tSolve = 0.0;            // wall seconds: Krylov iterations
  std::string fallback;           // On Failure = Fallback: why the first solver failed (empty: it did not)
};

// The valid "Linear Solver" sublist (defaults, docs and validators).
Teuchos::RCP<const Teuchos::ParameterList> linearSolverValidParameters();

// Checks what the generic validation cannot: the Belos solver name, the Ifpack2 preconditioner
// name and the keys of the pass-through "Solver Parameters" sublist. Throws InputError naming
// `source`, the parameter path and the allowed values.
void checkLinearSolverNames(const Teuchos::ParameterList& linearSolver, const std::string& source);

// The validated "Fallback" sublist of a Linear Solver list with On Failure = Fallback (InputError
// naming `source` when it is missing, invalid or falls back again).
Teuchos::ParameterList fallbackParameters(const Teuchos::ParameterList& linearSolver, const std::string& source);

class PressureSolver {
 public:
  // `params`: a validated "Linear Solver" sublist. The matrix is distributed over `ranks`: each
  // rank's rows are its owned particles.
  explicit PressureSolver(const Teuchos::ParameterList& params, const Communicator& ranks = Communicator());
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  // Solves sys for p (in: initial guess, out: solution) of the first sys.rows() entries of the
  // particle set whose global ids are `gid` (owned first, then ghosts referenced by sys.cols).
  // Collective over the ranks; the ghosts' entries of p are left as they are (Halo::refresh).
  // A solve that does not converge or breaks down throws std::runtime_error with the iterations
  // and residual, unless "On Failure" is "Warn" (a warning, the report returned) or "Fallback"
  // (the step solved again by the Fallback solver from the same initial guess; report.fallback
  // says why, the times and iterations are both solvers').
  // `solveIndex` (the step count): with Preconditioner Reuse = N the preconditioner is set up at
  // the solves whose index is a multiple of N (and whenever there is none for these maps), so the
  // schedule follows the step count and a restart at a multiple of N continues it exactly.
  SolveReport solve(const PressureSystem& sys, const GlobalIdView& gid, ScalarView p, long long solveIndex = 0);

  std::string description() const;

  // The owned rows' positions (dim per row, row-major; kept by the caller until the next solve) for
  // MueLu: its repartitioning of the coarse levels (Zoltan2 on coordinates) needs them. Read when a
  // hierarchy is created: on new maps, and at every set-up where MueLu repartitions.
  void setCoordinates(const double* x, int dim);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plunge
