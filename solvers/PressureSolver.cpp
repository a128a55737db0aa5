// The only translation unit that includes Tpetra, Belos, Ifpack2 and MueLu.
#include "solvers/PressureSolver.hpp"

#include "io/ParameterTools.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Teuchos_ParameterListExceptions.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <sstream>

namespace plunge {

namespace {
using SC = double;
using LO = int;
using GO = GlobalId;
using NO = Tpetra::Map<>::node_type;
using Map = Tpetra::Map<LO, GO, NO>;
using Matrix = Tpetra::CrsMatrix<SC, LO, GO, NO>;
using RowMatrix = Tpetra::RowMatrix<SC, LO, GO, NO>;
using MV = Tpetra::MultiVector<SC, LO, GO, NO>;
using Import = Tpetra::Import<LO, GO, NO>;
using OP = Tpetra::Operator<SC, LO, GO, NO>;
using Ifpack2Prec = Ifpack2::Preconditioner<SC, LO, GO, NO>;
using MueLuPrec = MueLu::TpetraOperator<SC, LO, GO, NO>;
using BelosFactory = Belos::SolverFactory<SC, MV, OP>;

using Teuchos::ParameterList;
using Teuchos::RCP;
using Teuchos::rcp;

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Belos' exceptions carry the file, line and test before their message: keep the message.
std::string lastLine(const std::string& text) {
  std::string last, line;
  std::istringstream in(text);
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  return last;
}

// "Error, the parameter {...}\nin the parameter (sub)list ...\nwas not found ..." on one line.
std::string firstParagraph(const std::string& text) {
  std::string paragraph, line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) {
      if (!paragraph.empty()) break;
      continue;
    }
    paragraph += (paragraph.empty() ? "" : " ") + line;
  }
  return paragraph;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Ifpack2 names that this installation supports (for error messages; Ifpack2 has no list API).
std::vector<std::string> ifpack2Names() {
  const char* candidates[] = {"ILUT", "RILUK", "RBILUK", "RELAXATION", "CHEBYSHEV", "DIAGONAL",
                              "SCHWARZ", "BLOCK_RELAXATION", "DENSE", "LAPACK", "AMESOS2",
                              "FAST_ILU", "FAST_IC", "IDENTITY"};
  std::vector<std::string> names;
  for (const char* c : candidates)
    if (Ifpack2::Factory::isSupported<RowMatrix>(c)) names.emplace_back(c);
  return names;
}
}  // namespace

RCP<const ParameterList> linearSolverValidParameters() {
  static RCP<const ParameterList> valid = [] {
    auto pl = rcp(new ParameterList("Linear Solver"));
    pl->set("Solver Type", "BiCGStab",
            "Belos solver name, e.g. BiCGStab, GMRES, CG, TFQMR, MINRES (any name "
            "Belos::SolverFactory supports)");
    ParameterList& sp = pl->sublist("Solver Parameters", false,
                                    "Passed to the Belos solver as is (Belos' own parameter names)");
    sp.set("Convergence Tolerance", 1e-8, "Relative residual ||b - A x|| / ||b|| to reach");
    sp.set("Maximum Iterations", 1000, "Iteration limit of the Krylov solver");
    sp.disableRecursiveValidation();
    pl->set("Preconditioner Package", "Ifpack2", "Where the preconditioner comes from",
            rcp(new Teuchos::StringValidator(Teuchos::tuple<std::string>("Ifpack2", "MueLu", "None"))));
    pl->set("Preconditioner Type", "ILUT",
            "Ifpack2 preconditioner name (ILUT, RILUK, RELAXATION, CHEBYSHEV, ...); ignored for MueLu");
    ParameterList& pp = pl->sublist(
        "Preconditioner Parameters", false,
        "Passed to Ifpack2 or MueLu as is (their own parameter names, e.g. 'fact: ilut level-of-fill')");
    pp.disableRecursiveValidation();
    pl->set("Preconditioner Reuse", 1,
            "Set the preconditioner up at every N-th solve and apply it unchanged to the solves in between "
            "(the PPE changes little from one step to the next; 1: set up at every solve)",
            rcp(new Teuchos::EnhancedNumberValidator<int>(1, 1000000, 1)));
    pl->set("On Failure", "Error",
            "What a solve that misses the tolerance or breaks down does: stop the run (Error), print a warning and "
            "go on (Warn), or solve that step again with the 'Fallback' solver and report it (Fallback)",
            rcp(new Teuchos::StringValidator(Teuchos::tuple<std::string>("Error", "Warn", "Fallback"))));
    pl->sublist("Fallback", false,
                "With On Failure = Fallback: the solver for a step the first one fails, a Linear Solver list of its "
                "own (e.g. Include = gmres-riluk.xml)")
        .disableRecursiveValidation();
    return RCP<const ParameterList>(pl);
  }();
  return valid;
}

ParameterList fallbackParameters(const ParameterList& ls, const std::string& source) {
  ParameterList fallback = ls.sublist("Fallback");
  if (!fallback.isParameter("Solver Type"))
    throw InputError(source + ": 'Linear Solver/On Failure' = Fallback needs the solver in a 'Linear Solver/Fallback' "
                     "sublist with its 'Solver Type' (e.g. <Parameter name=\"Include\" type=\"string\" "
                     "value=\"gmres-riluk.xml\"/> in it)");
  validateAndFillDefaults(fallback, *linearSolverValidParameters(), source + " (Linear Solver/Fallback)");
  if (fallback.get<std::string>("On Failure") == "Fallback")
    throw InputError(source + ": 'Linear Solver/Fallback/On Failure' = Fallback: the fallback solver has no fallback "
                     "of its own (use Error or Warn)");
  return fallback;
}

void checkLinearSolverNames(const ParameterList& ls, const std::string& source) {
  const std::string solver = ls.get<std::string>("Solver Type");
  BelosFactory factory;
  if (!factory.isSupported(solver)) {
    std::vector<std::string> names;
    for (const auto& n : factory.supportedSolverNames()) names.push_back(n);
    throw InputError(source + ": parameter 'Linear Solver/Solver Type' = " + solver +
                     ": Belos does not know this solver. Allowed: " + joined(names));
  }
  // Every key of "Solver Parameters" must be one the chosen Belos solver accepts.
  RCP<Belos::SolverManager<SC, MV, OP>> mgr = factory.create(solver, rcp(new ParameterList));
  RCP<const ParameterList> belosValid = mgr->getValidParameters();
  const ParameterList& sp = ls.sublist("Solver Parameters");
  for (auto it = sp.begin(); it != sp.end(); ++it) {
    const std::string& key = sp.name(it);
    if (!belosValid->isParameter(key)) {
      std::vector<std::string> names;
      for (auto v = belosValid->begin(); v != belosValid->end(); ++v) names.push_back(belosValid->name(v));
      std::sort(names.begin(), names.end());
      throw InputError(source + ": unknown parameter 'Linear Solver/Solver Parameters/" + key +
                       "' for Belos solver " + solver + ". Allowed: " + joined(names));
    }
  }
  if (ls.get<std::string>("Preconditioner Package") == "Ifpack2") {
    const std::string prec = ls.get<std::string>("Preconditioner Type");
    if (!Ifpack2::Factory::isSupported<RowMatrix>(prec))
      throw InputError(source + ": parameter 'Linear Solver/Preconditioner Type' = " + prec +
                       ": Ifpack2 does not know this preconditioner. Allowed: " + joined(ifpack2Names()));
  }
  // MueLu's own reuse keeps products of the old matrix's graph (Tpetra's matrix-matrix reuse), which
  // fails once particles move (measured: at step 2 of the dam break with tP and RP).
  const ParameterList& pp = ls.sublist("Preconditioner Parameters");
  if (ls.get<std::string>("Preconditioner Package") == "MueLu" && pp.isType<std::string>("reuse: type") &&
      pp.get<std::string>("reuse: type") != "none")
    throw InputError(source + ": 'Linear Solver/Preconditioner Parameters/reuse: type' = " +
                     pp.get<std::string>("reuse: type") +
                     ": MueLu's reuse needs the matrix graph of its set-up, and the PPE's changes as the particles "
                     "move. Allowed: none (use 'Linear Solver/Preconditioner Reuse' to set MueLu up less often)");
  if (ls.get<std::string>("On Failure") == "Fallback")
    checkLinearSolverNames(fallbackParameters(ls, source), source + " (Linear Solver/Fallback)");
}

struct PressureSolver::Impl {
  ParameterList params;
  RCP<const Teuchos::Comm<int>> comm;
  const double* coordinates = nullptr;  // setCoordinates
  int coordinateDim = 0;
  // The maps are built for one set of global ids (rows: owned, columns: owned then ghosts) and
  // kept while it is unchanged (particles added, removed or reordered build new ones).
  std::vector<GO> mapGids;
  RCP<const Map> rowMap, colMap;
  RCP<const Import> importer;
  // The matrix views the PressureSystem's arrays (no copy): a new graph is a new matrix on the same
  // maps, values assembled into an unchanged graph are already the matrix's. Between solves it is
  // let go where no preconditioner needs it (releaseMatrix), so that the next changed graph can be
  // written over its arrays.
  RCP<Matrix> A;
  std::uint64_t graphId = 0;  // the PressureSystem graph of the last solve
  RCP<Ifpack2Prec> ifpack2;
  RCP<MueLuPrec> muelu;  // its hierarchy is set up anew on each new matrix (the parameters read once)
  bool mueluRepartitions = false;  // then a new hierarchy at every set-up (preconditioner())
  // Preconditioner Reuse: the last one set up and the matrix it was set up on.
  RCP<OP> lastPrec;
  RCP<Matrix> precMatrix;
  long long lastSetup = 0;  // the solve index of the last set-up
  RCP<BelosFactory> factory = rcp(new BelosFactory);
  RCP<Belos::SolverManager<SC, MV, OP>> belos;
  std::unique_ptr<PressureSolver> fallback;  // On Failure = Fallback

  std::string name() const {
    std::string prec = params.get<std::string>("Preconditioner Package");
    if (prec == "Ifpack2") prec += " " + params.get<std::string>("Preconditioner Type");
    return "Belos " + params.get<std::string>("Solver Type") + " + " + prec;
  }

  // Whether `local` holds on every rank: the decisions that lead to collective calls (new maps, a new
  // matrix or new values) are taken alike by all.
  bool everywhere(bool local) const {
    int mine = local ? 1 : 0, all = 0;
    Teuchos::reduceAll<int, int>(*comm, Teuchos::REDUCE_MIN, mine, Teuchos::outArg(all));
    return all == 1;
  }

  // True when the maps were rebuilt.
  bool updateMaps(const GlobalIdView& gid, std::size_t nRows, std::size_t nCols) {
    if (everywhere(!rowMap.is_null() && rowMap->getNodeNumElements() == nRows && mapGids.size() == nCols &&
                   std::memcmp(mapGids.data(), gid.data(), nCols * sizeof(GO)) == 0))
      return false;
    mapGids.assign(gid.data(), gid.data() + nCols);
    const GO invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
    rowMap = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(mapGids.data(), nRows), 0, comm));
    if (nCols == nRows) {
      colMap = rowMap;
      importer = Teuchos::null;
    } else {
      colMap = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(mapGids.data(), nCols), 0, comm));
      importer = rcp(new Import(rowMap, colMap));
    }
    A = Teuchos::null;
    ifpack2 = Teuchos::null;
    muelu = Teuchos::null;
    lastPrec = Teuchos::null;
    precMatrix = Teuchos::null;
    return true;
  }

  // After a solve: keep the matrix only where a preconditioner holds it anyway (it was set up on it,
  // or Ifpack2's symbolic set-up is kept for the graph); MueLu between set-ups needs only its own.
  void releaseMatrix(Belos::LinearProblem<SC, MV, OP>& problem) {
    if (precMatrix.get() == A.get() || !ifpack2.is_null()) return;
    problem.setOperator(Teuchos::null);  // the Belos solver keeps the problem
    A = Teuchos::null;
  }

  void buildMatrix(const PressureSystem& sys) {
    using Local = Matrix::local_matrix_device_type;
    const Local local("PPE", static_cast<LO>(sys.rows()), static_cast<LO>(colMap->getNodeNumElements()),
                      sys.cols.extent(0), sys.values, sys.rowPtr, sys.cols);
    A = rcp(new Matrix(local, rowMap, colMap, rowMap, rowMap, importer, Teuchos::null));
  }

  // Same graph: the values are the system's already, unless Tpetra made its own copy.
  void refillValues(const PressureSystem& sys) {
    A->resumeFill();
    auto values = A->getLocalValuesView();
    if (values.data() != sys.values.data()) Kokkos::deep_copy(values, sys.values);
    A->fillComplete(rowMap, rowMap);
  }

  RCP<OP> preconditioner(bool sameMatrix) {
    const std::string package = params.get<std::string>("Preconditioner Package");
    ParameterList& pp = params.sublist("Preconditioner Parameters");
    if (package == "Ifpack2") {
      if (!sameMatrix || ifpack2.is_null()) {
        ifpack2 = Ifpack2::Factory::create<RowMatrix>(params.get<std::string>("Preconditioner Type"), A);
        ifpack2->setParameters(pp);
        ifpack2->initialize();  // symbolic set-up, once per graph
      }
      ifpack2->compute();  // numeric set-up, every solve
      return ifpack2;
    }
    if (package == "MueLu") {
      // A hierarchy that repartitions is made anew at every set-up, from the rows' current positions.
      // Set up again on a kept one (ReuseTpetraPreconditioner), MueLu 13.2 deadlocked on 2 ranks
      // (ar15.xml at D/40, step 96, every time: one rank had left the set-up while the other waited in
      // a broadcast of a repartitioned level's map), and Zoltan2 kept the positions of the first.
      if (muelu.is_null() || mueluRepartitions) {
        ParameterList copy = pp;
        if (!copy.isParameter("verbosity")) copy.set("verbosity", "none");  // MueLu prints a lot
        if (coordinates) {
          using Coordinates = Tpetra::MultiVector<double, LO, GO, NO>;
          RCP<Coordinates> xyz = rcp(new Coordinates(A->getRowMap(), coordinateDim));
          for (int d = 0; d < coordinateDim; ++d) {
            auto column = xyz->getDataNonConst(d);
            for (LO i = 0; i < static_cast<LO>(column.size()); ++i) column[i] = coordinates[i * coordinateDim + d];
          }
          copy.sublist("user data").set("Coordinates", xyz);
        } else if (copy.isType<bool>("repartition: enable") && copy.get<bool>("repartition: enable")) {
          // Repartitioning needs the coordinates; on one rank it has nothing to do anyway.
          if (comm->getSize() > 1)
            throw std::logic_error("PressureSolver: MueLu repartitioning on several ranks needs setCoordinates()");
          copy.set("repartition: enable", false);
        }
        mueluRepartitions = comm->getSize() > 1 && copy.isType<bool>("repartition: enable") &&
                            copy.get<bool>("repartition: enable");
        RCP<OP> Aop = A;
        muelu = MueLu::CreateTpetraPreconditioner<SC, LO, GO, NO>(Aop, copy);
      } else {
        // The hierarchy's factories were made from the parameters once; set them up on this matrix.
        MueLu::ReuseTpetraPreconditioner<SC, LO, GO, NO>(A, *muelu);
      }
      return muelu;
    }
    return Teuchos::null;
  }

  // One solve with this solver's settings: the report says whether it converged; a Krylov
  // breakdown throws.
  SolveReport attempt(const PressureSystem& sys, const GlobalIdView& gid, ScalarView p, long long solveIndex) {
    SolveReport report;
    const std::size_t n = sys.rows();
    auto t0 = std::chrono::steady_clock::now();
    const bool newMaps = updateMaps(gid, n, gid.extent(0));
    report.graphReused = !newMaps && everywhere(graphId == sys.graphId);
    if (report.graphReused && !A.is_null())
      refillValues(sys);
    else
      buildMatrix(sys);
    graphId = sys.graphId;
    report.tMatrix = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    // Between set-ups (Preconditioner Reuse) the last one is applied as it is, also to a matrix
    // with another graph on the same maps; otherwise it is set up on this matrix. New maps (a
    // distributed run's migration) force a set-up; the next scheduled one then waits until the
    // forced one is N solves old (on one rank every set-up is scheduled: the schedule is the step's).
    RCP<OP> M;
    const int reuse = params.get<int>("Preconditioner Reuse");
    if (!newMaps && !lastPrec.is_null() && (solveIndex % reuse != 0 || solveIndex - lastSetup < reuse)) {
      M = lastPrec;
      report.preconditionerReused = true;
    } else {
      M = preconditioner(precMatrix.get() == A.get());
      lastPrec = M;
      precMatrix = A;
      lastSetup = solveIndex;
    }
    report.tPrecond = seconds(t0);

    auto map = A->getRowMap();
    auto X = rcp(new MV(map, 1));
    auto B = rcp(new MV(map, 1));
    {
      auto x = X->getDataNonConst(0);
      auto b = B->getDataNonConst(0);
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = p(i);
        b[i] = sys.rhs(i);
      }
    }
    auto problem = rcp(new Belos::LinearProblem<SC, MV, OP>(A, X, B));
    if (!M.is_null()) problem->setRightPrec(M);
    report.tolerance = params.sublist("Solver Parameters").get<double>("Convergence Tolerance");

    // Belos tests its implicit (recursively updated) residual, which can drift from the true one;
    // when they disagree by more than 10x, solve once more from the current iterate.
    MV R(map, 1);
    Teuchos::Array<double> rn(1), bn(1);
    B->norm2(bn());
    t0 = std::chrono::steady_clock::now();
    for (int attempt = 0; attempt < 2; ++attempt) {
      problem->setProblem();
      belos->setProblem(problem);
      const Belos::ReturnType belosResult = belos->solve();
      report.iterations += belos->getNumIters();
      A->apply(*X, R);
      R.update(1.0, *B, -1.0);
      R.norm2(rn());
      report.relativeResidual = bn[0] > 0.0 ? rn[0] / bn[0] : rn[0];
      // The true residual decides: Belos may report a loss of accuracy (Unconverged) when its implicit
      // residual stalls at round-off, e.g. a fluid at rest whose right-hand side is tiny, while the
      // true one is far below the tolerance.
      report.converged = report.relativeResidual <= report.tolerance ||
                         (belosResult == Belos::Converged && report.relativeResidual <= 10.0 * report.tolerance);
      if (report.converged || belosResult != Belos::Converged) break;
    }
    report.tSolve = seconds(t0);
    auto x = X->getData(0);
    for (std::size_t i = 0; i < n; ++i) p(i) = x[i];
    releaseMatrix(*problem);
    return report;
  }
};

namespace {
// On several ranks MueLu hands its coarsest matrix, distributed as it is, to the coarse solver; a
// serial direct solver (KLU2, MueLu's default here) then factors each rank's block alone and the
// V-cycle is no longer the right preconditioner. It is fine once the coarse levels are repartitioned
// onto one rank, or with a coarse solver that runs distributed (Ifpack2's).
void checkMueLuOnRanks(const ParameterList& ls, int ranks) {
  if (ranks == 1 || ls.get<std::string>("Preconditioner Package") != "MueLu") return;
  const ParameterList& pp = ls.sublist("Preconditioner Parameters");
  const bool repartition = pp.isType<bool>("repartition: enable") && pp.get<bool>("repartition: enable");
  const std::string coarse = pp.isType<std::string>("coarse: type") ? pp.get<std::string>("coarse: type") : "KLU2";
  const std::vector<std::string> distributed = {"RELAXATION", "CHEBYSHEV", "ILUT", "RILUK", "SCHWARZ", "BLOCK RELAXATION"};
  if (repartition || std::find(distributed.begin(), distributed.end(), coarse) != distributed.end()) return;
  throw InputError("'Linear Solver/Preconditioner Parameters': on " + std::to_string(ranks) +
                   " ranks MueLu's coarse solver '" + coarse +
                   "' is serial and would factor each rank's block of the coarse matrix alone. Set 'repartition: enable' = "
                   "true (the coarse levels onto one rank, as parameter-lists/cg-muelu.xml does) or a 'coarse: type' "
                   "that runs distributed: " + joined(distributed));
}
}  // namespace

PressureSolver::PressureSolver(const ParameterList& params, const Communicator& ranks) : impl_(new Impl) {
  checkMueLuOnRanks(params, ranks.size());
  impl_->params = params;
  impl_->comm = rcp(new Teuchos::MpiComm<int>(Teuchos::opaqueWrapper(ranks.comm())));
  RCP<ParameterList> sp = rcp(new ParameterList(params.sublist("Solver Parameters")));
  impl_->belos = impl_->factory->create(params.get<std::string>("Solver Type"), sp);
  if (params.get<std::string>("On Failure") == "Fallback")
    impl_->fallback = std::make_unique<PressureSolver>(fallbackParameters(params, "Linear Solver"), ranks);
}

PressureSolver::~PressureSolver() = default;

void PressureSolver::setCoordinates(const double* x, int dim) {
  impl_->coordinates = x;
  impl_->coordinateDim = dim;
  if (impl_->fallback) impl_->fallback->setCoordinates(x, dim);
}

std::string PressureSolver::description() const {
  return impl_->fallback ? impl_->name() + " (fallback: " + impl_->fallback->description() + ")" : impl_->name();
}

SolveReport PressureSolver::solve(const PressureSystem& sys, const GlobalIdView& gid, ScalarView p, long long solveIndex) {
  Impl& m = *impl_;
  const std::string onFailure = m.params.get<std::string>("On Failure");
  std::vector<double> guess;
  if (m.fallback) guess.assign(p.data(), p.data() + sys.rows());
  std::string failure;
  SolveReport report;
  try {
    report = m.attempt(sys, gid, p, solveIndex);
    if (report.converged) return report;
    std::ostringstream msg;
    msg << "pressure solve did not converge (" << m.name() << "): " << report.iterations
        << " iterations, relative residual " << report.relativeResidual << " > tolerance " << report.tolerance;
    failure = msg.str();
  } catch (const Teuchos::Exceptions::InvalidParameter& e) {
    // Ifpack2 or MueLu rejected a parameter at set-up: bad input, not a step to solve otherwise.
    throw InputError("'Linear Solver/Preconditioner Parameters' (" + m.name() + "): " + firstParagraph(e.what()));
  } catch (const std::exception& e) {  // a Krylov breakdown (e.g. CG's non-positive p^T A p)
    if (!m.fallback) throw;
    failure = "pressure solve failed (" + m.name() + "): " + lastLine(e.what());
  }
  if (onFailure == "Error") throw std::runtime_error(failure);
  if (onFailure == "Warn") {
    std::cerr << "warning: " << failure << "\n";
    return report;
  }
  // Fallback: this step again from the same initial guess with the second solver.
  std::copy(guess.begin(), guess.end(), p.data());
  SolveReport second = m.fallback->solve(sys, gid, p, solveIndex);
  second.fallback = failure;
  second.tMatrix += report.tMatrix;
  second.tPrecond += report.tPrecond;
  second.tSolve += report.tSolve;
  second.iterations += report.iterations;
  return second;
}

}  // namespace plunge
