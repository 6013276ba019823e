#include "optim/ipopt_solver.h"

#include "optim/backend_common.h"

#ifdef EIGENWORK_HAVE_IPOPT
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <exception>
#endif

namespace ew::optim {

#ifndef EIGENWORK_HAVE_IPOPT

bool IpoptSolver::available() const { return false; }
std::string IpoptSolver::unavailable_reason() const {
  return "Ipopt is not in this build: its linear solver MUMPS (the only one Debian's Ipopt 3.11 "
         "can use; HSL MA27/MA57, Pardiso and WSMP are not in Debian) is Fortran 90, and "
         "Emscripten has no Fortran compiler";
}
Support IpoptSolver::Supports(const Problem&) const {
  return {false, "Ipopt is not compiled into this build (it needs a Fortran linear solver, absent "
                 "from the WASM build)"};
}
void IpoptSolver::DoSolve(const Problem&, const Vec&, const SolveOptions&, Result& result) const {
  result.status = SolveStatus::kSolverError;
  result.backend_message = "Ipopt is not compiled into this build";
}

#else

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The problem as Ipopt's TNLP. User functions that throw end the solve as a solver error.
class Adapter final : public Ipopt::TNLP {
 public:
  Adapter(const Problem& p, const Vec& x0, const SolveOptions& o, Result& r)
      : p_(p), x0_(x0), result_(r), gate_(o.progress), pattern_(p.ConstraintJacobianPattern()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& style) override {
    n = p_.num_variables();
    m = p_.num_constraint_rows();
    nnz_jac_g = static_cast<Index>(pattern_.size());
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    // Ipopt reads |bound| ≥ 1e19 as infinite (nlp_lower/upper_bound_inf).
    const auto clip = [](double v) { return v < -1e19 ? -1e19 : (v > 1e19 ? 1e19 : v); };
    for (Index i = 0; i < n; ++i) {
      xl[i] = clip(p_.variables()[i].lower);
      xu[i] = clip(p_.variables()[i].upper);
    }
    Vec lo, hi;
    p_.ConstraintBounds(lo, hi);
    for (Index j = 0; j < m; ++j) {
      gl[j] = clip(lo[j]);
      gu[j] = clip(hi[j]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) Eigen::Map<Vec>(x, n) = x0_;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    return Guard([&] {
      ++result_.function_evaluations;
      f = p_.EvalCost(Eigen::Map<const Vec>(x, n));
    });
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    return Guard([&] {
      Vec g;
      p_.EvalCost(Eigen::Map<const Vec>(x, n), &g);
      Eigen::Map<Vec>(grad, n) = g;
    });
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return Guard([&] {
      Vec v;
      p_.EvalConstraints(Eigen::Map<const Vec>(x, n), v);
      Eigen::Map<Vec>(g, m) = v;
    });
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < nele; ++k) {
        rows[k] = pattern_[k].first;
        cols[k] = pattern_[k].second;
      }
      return true;
    }
    return Guard([&] {
      Vec v;
      p_.EvalConstraintJacobian(Eigen::Map<const Vec>(x, n), v);
      if (v.size() != nele) throw std::runtime_error("Jacobian changed size during the solve");
      Eigen::Map<Vec>(values, nele) = v;
    });
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr, Number,
                             Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.iterations = iter;
    return gate_.Report(iter, obj, inf_pr);
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.x = Eigen::Map<const Vec>(x, n);
  }

  const std::string& error() const { return error_; }
  bool cancelled() const { return gate_.stopped(); }

 private:
  template <class F>
  bool Guard(F&& f) {
    try {
      f();
      return true;
    } catch (...) {
      if (error_.empty()) error_ = detail::CurrentExceptionText();
      return false;
    }
  }

  const Problem& p_;
  const Vec& x0_;
  Result& result_;
  detail::ProgressGate gate_;
  std::vector<std::pair<int, int>> pattern_;
  std::string error_;
};

const char* StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt internal error";
  }
}

}  // namespace

bool IpoptSolver::available() const { return true; }
std::string IpoptSolver::unavailable_reason() const { return ""; }

Support IpoptSolver::Supports(const Problem& problem) const {
  return detail::NlpSupport(problem, name());
}

void IpoptSolver::DoSolve(const Problem& problem, const Vec& x0, const SolveOptions& options,
                          Result& result) const {
  Ipopt::SmartPtr<Adapter> nlp = new Adapter(problem, x0, options, result);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", options.verbose ? 5 : 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = SolveStatus::kSolverError;
    result.backend_message = "Ipopt failed to initialize";
    return;
  }
  const Ipopt::ApplicationReturnStatus s = app->OptimizeTNLP(nlp);
  result.backend_code = static_cast<int>(s);
  result.backend_message = StatusName(s);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    result.iterations = stats->IterationCount();
  if (!nlp->error().empty()) {
    result.status = SolveStatus::kSolverError;
    result.backend_message += "; a problem function threw: " + nlp->error();
    return;
  }
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      result.status = SolveStatus::kSolved;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      result.status = SolveStatus::kInfeasible;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      result.status = SolveStatus::kIterationLimit;
      break;
    case Ipopt::User_Requested_Stop:
      result.status = nlp->cancelled() ? SolveStatus::kCancelled : SolveStatus::kSolverError;
      break;
    default:
      result.status = SolveStatus::kSolverError;
  }
}

#endif

}  // namespace ew::optim
