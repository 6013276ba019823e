#include "optim/nlopt_solver.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>

#include "optim/backend_common.h"

namespace ew::optim {

namespace {

// Stacked constraint rows split into NLopt's forms: inequalities c(x) ≤ 0 and equalities
// h(x) = 0. Row r with bounds [lo, hi] gives h = g_r − lo when lo = hi, else g_r − hi ≤ 0
// (finite hi) and lo − g_r ≤ 0 (finite lo).
struct Row {
  int index;
  double sign;    // +1: g − bound, −1: bound − g
  double bound;
};

struct Context {
  const Problem* problem;
  nlopt_opt opt = nullptr;
  std::vector<Row> inequalities, equalities;
  std::vector<std::pair<int, int>> pattern;
  detail::ProgressGate* gate;
  Result* result;
  std::string error;
  bool want_infeasibility = false;
};

void Fail(Context& c) {  // call inside a catch block
  if (c.error.empty()) c.error = detail::CurrentExceptionText();
  nlopt_force_stop(c.opt);
}

double Objective(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  try {
    const Eigen::Map<const Vec> xv(x, n);
    ++c.result->function_evaluations;
    double f;
    if (grad) {
      Vec g;
      f = c.problem->EvalCost(xv, &g);
      Eigen::Map<Vec>(grad, n) = g;
    } else {
      f = c.problem->EvalCost(xv);
    }
    c.result->iterations = c.result->function_evaluations;
    const double infeasibility = c.want_infeasibility ? c.problem->MaxViolation(xv) : 0.0;
    if (!c.gate->Report(c.result->iterations, f, infeasibility)) nlopt_force_stop(c.opt);
    return f;
  } catch (...) {
    Fail(c);
    return HUGE_VAL;
  }
}

template <bool kEquality>
void Constraints(unsigned m, double* out, unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  const std::vector<Row>& rows = kEquality ? c.equalities : c.inequalities;
  try {
    const Eigen::Map<const Vec> xv(x, n);
    Vec g;
    c.problem->EvalConstraints(xv, g);
    for (unsigned k = 0; k < m; ++k) out[k] = rows[k].sign * (g[rows[k].index] - rows[k].bound);
    if (!grad) return;
    Vec values;
    c.problem->EvalConstraintJacobian(xv, values);
    Mat J = Mat::Zero(g.size(), n);
    for (size_t e = 0; e < c.pattern.size(); ++e) J(c.pattern[e].first, c.pattern[e].second) += values[e];
    for (unsigned k = 0; k < m; ++k)  // NLopt wants ∂c_k/∂x_j at grad[k·n + j]
      for (unsigned j = 0; j < n; ++j) grad[k * n + j] = rows[k].sign * J(rows[k].index, j);
  } catch (...) {
    for (unsigned k = 0; k < m; ++k) out[k] = HUGE_VAL;
    Fail(c);
  }
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using OptPtr = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

}  // namespace

std::string NloptSolver::name() const {
  switch (algorithm_) {
    case NloptAlgorithm::kSlsqp: return "NLopt SLSQP";
    case NloptAlgorithm::kCobyla: return "NLopt COBYLA";
    case NloptAlgorithm::kAugLag: return "NLopt AUGLAG+LBFGS";
  }
  return "NLopt";
}

Support NloptSolver::Supports(const Problem& problem) const {
  return detail::NlpSupport(problem, name());
}

void NloptSolver::DoSolve(const Problem& problem, const Vec& x0, const SolveOptions& options,
                          Result& result) const {
  const unsigned n = static_cast<unsigned>(problem.num_variables());
  OptPtr opt, local;
  switch (algorithm_) {
    case NloptAlgorithm::kSlsqp: opt.reset(nlopt_create(NLOPT_LD_SLSQP, n)); break;
    case NloptAlgorithm::kCobyla: opt.reset(nlopt_create(NLOPT_LN_COBYLA, n)); break;
    case NloptAlgorithm::kAugLag:
      opt.reset(nlopt_create(NLOPT_AUGLAG, n));
      local.reset(nlopt_create(NLOPT_LD_LBFGS, n));
      nlopt_set_ftol_rel(local.get(), options.tolerance);
      nlopt_set_xtol_rel(local.get(), options.tolerance);
      nlopt_set_local_optimizer(opt.get(), local.get());  // copies `local`
      break;
  }
  if (!opt) {
    result.status = SolveStatus::kSolverError;
    result.backend_message = "nlopt_create failed";
    return;
  }
  detail::ProgressGate gate(options.progress);
  Context ctx{&problem, opt.get(), {}, {}, problem.ConstraintJacobianPattern(), &gate, &result, {},
              static_cast<bool>(options.progress)};
  Vec lo, hi;
  problem.ConstraintBounds(lo, hi);
  for (int r = 0; r < lo.size(); ++r) {
    if (lo[r] == hi[r]) {
      ctx.equalities.push_back({r, 1.0, lo[r]});
      continue;
    }
    if (std::isfinite(hi[r])) ctx.inequalities.push_back({r, 1.0, hi[r]});
    if (std::isfinite(lo[r])) ctx.inequalities.push_back({r, -1.0, lo[r]});
  }
  // NLopt's constraint tolerances are absolute, like options.constraint_tolerance, but tighter so
  // that the final check against constraint_tolerance has margin.
  const double ctol = 0.1 * options.constraint_tolerance;
  const Vec lb = problem.lower_bounds(), ub = problem.upper_bounds();
  nlopt_set_lower_bounds(opt.get(), lb.data());
  nlopt_set_upper_bounds(opt.get(), ub.data());
  nlopt_set_min_objective(opt.get(), Objective, &ctx);
  if (!ctx.inequalities.empty()) {
    const std::vector<double> tol(ctx.inequalities.size(), ctol);
    nlopt_add_inequality_mconstraint(opt.get(), static_cast<unsigned>(tol.size()),
                                     Constraints<false>, &ctx, tol.data());
  }
  if (!ctx.equalities.empty()) {
    const std::vector<double> tol(ctx.equalities.size(), ctol);
    nlopt_add_equality_mconstraint(opt.get(), static_cast<unsigned>(tol.size()), Constraints<true>,
                                   &ctx, tol.data());
  }
  nlopt_set_maxeval(opt.get(), options.max_iterations);
  nlopt_set_ftol_rel(opt.get(), options.tolerance);
  // COBYLA's x tolerance (its final trust radius, relative) is floored at kCobylaMinXtol: with
  // 1e-8 it was seen on HS071 in the WASM build (rounding differs slightly from native) to keep
  // shrinking its trust region until the evaluation budget ran out, at the right cost. x to 1e-6
  // still gives the cost to ~1e-6 at an active bound and ~1e-12 at an interior minimum.
  constexpr double kCobylaMinXtol = 1e-6;
  nlopt_set_xtol_rel(opt.get(), algorithm_ == NloptAlgorithm::kCobyla
                                    ? std::max(options.tolerance, kCobylaMinXtol)
                                    : options.tolerance);

  // NLopt keeps x inside the bounds only if it starts there.
  Vec x = x0.cwiseMax(lb).cwiseMin(ub);
  double f = 0.0;
  const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);
  result.x = x;
  result.backend_code = static_cast<int>(code);
  result.backend_message = nlopt_result_to_string(code);
  if (!ctx.error.empty()) {
    result.status = SolveStatus::kSolverError;
    result.backend_message += "; a problem function threw: " + ctx.error;
    return;
  }
  if (gate.stopped()) {
    result.status = SolveStatus::kCancelled;
    return;
  }
  switch (code) {
    case NLOPT_INVALID_ARGS:
    case NLOPT_OUT_OF_MEMORY:
    case NLOPT_FORCED_STOP:
      result.status = SolveStatus::kSolverError;
      return;
    case NLOPT_MAXEVAL_REACHED:
    case NLOPT_MAXTIME_REACHED:
      result.status = SolveStatus::kIterationLimit;
      break;
    default:  // success codes, NLOPT_ROUNDOFF_LIMITED and NLOPT_FAILURE: judged by the point
      result.status = code > 0 || code == NLOPT_ROUNDOFF_LIMITED ? SolveStatus::kSolved
                                                                  : SolveStatus::kSolverError;
  }
  // A local method cannot prove infeasibility; ending at a point that violates the constraints is
  // the closest it comes, and is reported so (Solver::Solve repeats the check for every backend).
  if ((result.status == SolveStatus::kSolved || result.status == SolveStatus::kSolverError) &&
      problem.MaxViolation(x) > options.constraint_tolerance) {
    result.status = SolveStatus::kInfeasible;
    result.backend_message += " (no feasible point found; a local method cannot prove infeasibility)";
  }
}

}  // namespace ew::optim
