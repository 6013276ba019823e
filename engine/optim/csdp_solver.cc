#include "optim/csdp_solver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "optim/backend_common.h"

#if defined(EIGENWORK_HAVE_CSDP)
#define EW_CSDP_ENABLED 1
#include <fcntl.h>
#include <unistd.h>
#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
#endif
extern "C" {
#include <csdp/declarations.h>
}
#endif

#ifdef EW_CSDP_ENABLED
namespace ew::optim::detail {
// The solve in progress on this thread, seen by user_exit below.
struct CsdpMonitor {
  const Problem* problem;
  ProgressGate* gate;
  int iterations = 0;
  std::string error;  // an exception from the callback must not unwind through CSDP's C frames
};
thread_local CsdpMonitor* csdp_monitor = nullptr;
}  // namespace ew::optim::detail

// CSDP calls user_exit once per iteration (libsdp's own definition returns 0); a definition in the
// program takes precedence, which is CSDP's documented way to watch and stop a solve: natively
// through the dynamic symbol table (libsdp.so), in WASM because this object is linked before
// libsdp.a, whose user_exit member is then never pulled in. Returning 1 stops the iteration.
extern "C" int user_exit(int, int k, struct blockmatrix, double*, double dobj, double,
                         double, struct constraintmatrix*, struct blockmatrix, double* y,
                         struct blockmatrix, struct paramstruc) {
  ew::optim::detail::CsdpMonitor* m = ew::optim::detail::csdp_monitor;
  if (m == nullptr) return 0;
  ++m->iterations;
  try {
    const ew::optim::Vec x = Eigen::Map<const ew::optim::Vec>(y + 1, k);
    return m->gate->Report(m->iterations, dobj, m->problem->MaxViolation(x)) ? 0 : 1;
  } catch (...) {
    m->error = ew::optim::detail::CurrentExceptionText();
    return 1;
  }
}
#endif

namespace ew::optim {

#ifndef EW_CSDP_ENABLED

bool CsdpSolver::available() const { return false; }
Support CsdpSolver::Supports(const Problem&) const {
  return {false, "CSDP is not compiled into this build (configured without EIGENWORK_HAVE_CSDP)"};
}
void CsdpSolver::DoSolve(const Problem&, const Vec&, const SolveOptions&, Result& result) const {
  result.status = SolveStatus::kSolverError;
  result.backend_message = "CSDP is not compiled into this build";
}

#else

namespace {

// One CSDP solve at a time in the process. CSDP 6.2 was written for one solve per process (its
// iteration log goes to the process's stdout, which the silencer below redirects process-wide,
// and its optional param.csdp is read from the working directory); two studies on two threads
// (the workbench's job and a sweep's workers) would swap each other's stdout. The lock covers the
// redirection and CSDP's calls from initsoln to free_prob; building the problem runs unlocked.
std::mutex& CsdpMutex() {
  static std::mutex mutex;
  return mutex;
}

// easy_sdp prints its iteration log to stdout (print level comes from an optional param.csdp in
// the working directory). Redirecting standard output is process-wide: callers hold CsdpMutex().
#ifndef __EMSCRIPTEN__
class StdoutSilencer {
 public:
  explicit StdoutSilencer(bool active) {
    if (!active) return;
    std::fflush(stdout);
    const int null = open("/dev/null", O_WRONLY);
    if (null < 0) return;
    saved_ = dup(1);
    if (saved_ >= 0) dup2(null, 1);
    close(null);
  }
  ~StdoutSilencer() {
    if (saved_ < 0) return;
    std::fflush(stdout);
    dup2(saved_, 1);
    close(saved_);
  }

 private:
  int saved_ = -1;
};
#else
// In emscripten, dup() reopens a stream by its path, and node's raw file system (-sNODERAWFS, the
// WASM tests and benchmarks) gives the standard streams no path; dup2() onto fd 1 would even close
// node's own stdout. So the file-system stream behind fd 1 is swapped for one on /dev/null (node's
// or MEMFS's) and put back afterwards. On the main thread: emscripten runs the file system calls
// of every thread there.
class StdoutSilencer {
 public:
  explicit StdoutSilencer(bool active) {
    if (!active) return;
    std::fflush(stdout);
    active_ = MAIN_THREAD_EM_ASM_INT({
      try {
        var quiet = FS.open('/dev/null', 'w');
        FS.streams[quiet.fd] = null;
        quiet.fd = 1;
        Module['ewSavedStdout'] = FS.streams[1];
        FS.streams[1] = quiet;
        return 1;
      } catch (e) {
        return 0;
      }
    }) != 0;
  }
  ~StdoutSilencer() {
    if (!active_) return;
    std::fflush(stdout);
    MAIN_THREAD_EM_ASM({
      FS.close(FS.streams[1]);  // closes /dev/null and empties slot 1
      FS.streams[1] = Module['ewSavedStdout'];
      delete Module['ewSavedStdout'];
    });
  }

 private:
  bool active_ = false;
};
#endif

template <class T>
T* Alloc(size_t count) {  // CSDP frees everything with free(): allocate with calloc
  return static_cast<T*>(std::calloc(count, sizeof(T)));
}

// One scalar inequality aᵀx ≥ β for the diagonal block.
struct ScalarRow {
  Vec a;
  double beta;
};

const char* CsdpCodeName(int code) {
  switch (code) {
    case 0: return "success";
    case 1: return "success: the SDP primal is infeasible (our problem is unbounded below)";
    case 2: return "success: the SDP dual is infeasible (our constraints cannot be met)";
    case 3: return "partial success: full accuracy not reached";
    case 4: return "maximum iterations reached";
    case 5: return "stuck at the edge of primal feasibility";
    case 6: return "stuck at the edge of dual feasibility";
    case 7: return "lack of progress";
    case 8: return "X, Z or O singular";
    case 9: return "NaN or Inf detected";
    default: return "input or internal error";
  }
}

}  // namespace

bool CsdpSolver::available() const { return true; }

Support CsdpSolver::Supports(const Problem& problem) const {
  const ProblemFeatures f = problem.Features();
  if (!problem.costs().empty())
    return {false, "CSDP needs a linear cost; costs[0] \"" + problem.costs()[0].name +
                       "\" is a general smooth cost (use Ipopt or NLopt)"};
  if (!problem.least_squares().empty())
    return {false, "CSDP needs a linear cost; least_squares[0] \"" +
                       problem.least_squares()[0].name + "\" is a least-squares cost"};
  if (f.nonlinear_constraints)
    return {false, "CSDP handles only linear and LMI constraints; constraints[0] \"" +
                       problem.constraints()[0].name + "\" is nonlinear"};
  if (f.linear_equalities)
    return {false, "the CSDP backend does not take linear equalities (eliminate them by "
                   "parameterizing the affine set)"};
  for (const Variable& v : problem.variables())
    if (v.lower == v.upper)
      return {false, "the CSDP backend does not take fixed variables (\"" + v.name +
                     "\" has lower = upper); substitute them"};
  return {};
}

void CsdpSolver::DoSolve(const Problem& problem, const Vec& x0, const SolveOptions& options,
                         Result& result) const {
  const int k = problem.num_variables();
  detail::ProgressGate gate(options.progress);
  if (!gate.Report(0, problem.EvalCost(x0), problem.MaxViolation(x0))) {
    result.status = SolveStatus::kCancelled;
    result.backend_message = "cancelled before CSDP started (it offers no per-iteration hook)";
    return;
  }

  std::vector<ScalarRow> rows;
  for (int i = 0; i < k; ++i) {
    const Variable& v = problem.variables()[i];
    if (std::isfinite(v.lower)) rows.push_back({Vec::Unit(k, i), v.lower});
    if (std::isfinite(v.upper)) rows.push_back({-Vec::Unit(k, i), -v.upper});
  }
  for (const LinearConstraint& c : problem.linear_constraints())
    for (int r = 0; r < c.A.rows(); ++r) {
      if (std::isfinite(c.lower[r])) rows.push_back({c.A.row(r).transpose(), c.lower[r]});
      if (std::isfinite(c.upper[r])) rows.push_back({-c.A.row(r).transpose(), -c.upper[r]});
    }

  // Blocks 1..L: the LMIs; block L+1 (if any scalar rows): diagonal. A_i blocks as dense Mat.
  const int L = static_cast<int>(problem.lmis().size());
  const int nblocks = L + (rows.empty() ? 0 : 1);
  std::vector<Mat> Cb(nblocks);
  std::vector<std::vector<Mat>> Ab(k, std::vector<Mat>(nblocks));
  for (int b = 0; b < L; ++b) {
    const LinearMatrixInequality& lmi = problem.lmis()[b];
    Cb[b] = -lmi.F0;  // Σ x_i F_i − C ⪰ 0 with C = −F0
    for (int i = 0; i < k; ++i) Ab[i][b] = Mat::Zero(lmi.F0.rows(), lmi.F0.rows());
    for (size_t j = 0; j < lmi.vars.size(); ++j) Ab[lmi.vars[j]][b] += lmi.F[j];
  }
  if (!rows.empty()) {
    const int s = static_cast<int>(rows.size());
    Cb[L] = Mat::Zero(s, s);
    for (int i = 0; i < k; ++i) Ab[i][L] = Mat::Zero(s, s);
    for (int r = 0; r < s; ++r) {
      Cb[L](r, r) = rows[r].beta;
      for (int i = 0; i < k; ++i) Ab[i][L](r, r) = rows[r].a[i];
    }
  }
  for (int i = 0; i < k; ++i) {
    bool used = false;
    for (int b = 0; b < nblocks; ++b) used = used || Ab[i][b].cwiseAbs().maxCoeff() > 0;
    if (!used) {
      result.status = SolveStatus::kInvalidInput;
      result.backend_message = "variables[" + std::to_string(i) + "] \"" +
                               problem.variables()[i].name +
                               "\": expected to appear in an LMI, bound or linear constraint, got none";
      return;
    }
  }

  // CSDP data structures, 1-based throughout.
  struct blockmatrix C;
  C.nblocks = nblocks;
  C.blocks = Alloc<blockrec>(nblocks + 1);
  int total = 0;
  for (int b = 0; b < nblocks; ++b) {
    const int s = static_cast<int>(Cb[b].rows());
    total += s;
    blockrec& br = C.blocks[b + 1];
    br.blocksize = s;
    if (b < L) {
      br.blockcategory = MATRIX;
      br.data.mat = Alloc<double>(static_cast<size_t>(s) * s);
      for (int i = 1; i <= s; ++i)
        for (int j = 1; j <= s; ++j) br.data.mat[ijtok(i, j, s)] = Cb[b](i - 1, j - 1);
    } else {
      br.blockcategory = DIAG;
      br.data.vec = Alloc<double>(s + 1);
      for (int i = 1; i <= s; ++i) br.data.vec[i] = Cb[b](i - 1, i - 1);
    }
  }
  double* a = Alloc<double>(k + 1);
  const Vec& c = problem.linear_cost();  // may be shorter than k (trailing zeros)
  for (int i = 0; i < k; ++i) a[i + 1] = i < c.size() ? c[i] : 0.0;

  constraintmatrix* constraints = Alloc<constraintmatrix>(k + 1);
  for (int i = 0; i < k; ++i) {
    sparseblock* head = nullptr;
    for (int b = nblocks - 1; b >= 0; --b) {  // build the list so that it ends up in block order
      const Mat& M = Ab[i][b];
      const int s = static_cast<int>(M.rows());
      std::vector<std::tuple<int, int, double>> entries;  // upper triangle only
      for (int r = 0; r < s; ++r)
        for (int q = r; q < s; ++q)
          if (M(r, q) != 0.0) entries.emplace_back(r + 1, q + 1, M(r, q));
      if (entries.empty()) continue;
      sparseblock* blk = Alloc<sparseblock>(1);
      blk->blocknum = b + 1;
      blk->blocksize = s;
      blk->constraintnum = i + 1;
      blk->numentries = static_cast<int>(entries.size());
      blk->entries = Alloc<double>(entries.size() + 1);
      blk->iindices = Alloc<int>(entries.size() + 1);
      blk->jindices = Alloc<int>(entries.size() + 1);
      for (size_t e = 0; e < entries.size(); ++e) {
        blk->iindices[e + 1] = std::get<0>(entries[e]);
        blk->jindices[e + 1] = std::get<1>(entries[e]);
        blk->entries[e + 1] = std::get<2>(entries[e]);
      }
      blk->next = head;
      head = blk;
    }
    constraints[i + 1].blocks = head;
  }

  struct blockmatrix X, Z;
  double* y = nullptr;
  double pobj = 0, dobj = 0;
  int code;
  detail::CsdpMonitor monitor{&problem, &gate, 0, {}};
  {
    std::lock_guard<std::mutex> one_solve_at_a_time(CsdpMutex());
    {
      StdoutSilencer quiet(!options.verbose);
      initsoln(total, k, C, a, constraints, &X, &y, &Z);  // easy_sdp starts from (X, y, Z)
      detail::csdp_monitor = &monitor;
      code = easy_sdp(total, k, C, a, constraints, problem.constant_cost(), &X, &y, &Z, &pobj,
                      &dobj);
      detail::csdp_monitor = nullptr;
    }
    result.x = Eigen::Map<const Vec>(y + 1, k);
    free_prob(total, k, C, a, constraints, X, y, Z);
  }
  result.iterations = monitor.iterations;
  result.function_evaluations = 0;
  result.backend_code = code;
  result.backend_message = CsdpCodeName(code);

  if (!monitor.error.empty()) {
    result.status = SolveStatus::kSolverError;
    result.backend_message += "; the progress callback threw: " + monitor.error;
    return;
  }
  if (gate.stopped()) {
    result.status = SolveStatus::kCancelled;
    return;
  }
  switch (code) {
    case 0:
    case 3: result.status = SolveStatus::kSolved; break;
    case 2: result.status = SolveStatus::kInfeasible; break;
    case 4: result.status = SolveStatus::kIterationLimit; break;
    default: result.status = SolveStatus::kSolverError;
  }
}

#endif

}  // namespace ew::optim
