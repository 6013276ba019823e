#include "optim/solver.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "core/fault_injection.h"
#include "optim/backend_common.h"
#include "optim/csdp_solver.h"
#include "optim/ipopt_solver.h"
#include "optim/nlopt_solver.h"

namespace ew::optim {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved: return "solved";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kIterationLimit: return "iteration limit";
    case SolveStatus::kInvalidInput: return "invalid input";
    case SolveStatus::kSolverError: return "solver error";
    case SolveStatus::kCancelled: return "cancelled";
  }
  return "unknown";
}

std::optional<std::string> SolveOptions::Validate() const {
  if (max_iterations <= 0)
    return "options.max_iterations: expected a positive number, got " + std::to_string(max_iterations);
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    return "options.tolerance: expected a positive finite number, got " + std::to_string(tolerance);
  if (!(constraint_tolerance > 0) || !std::isfinite(constraint_tolerance))
    return "options.constraint_tolerance: expected a positive finite number, got " +
           std::to_string(constraint_tolerance);
  return std::nullopt;
}

std::string Result::BriefReport() const {
  std::ostringstream os;
  os.precision(9);
  os << solver << ": " << ToString(status);
  if (std::isfinite(cost)) os << ", cost " << cost;
  if (std::isfinite(constraint_violation)) os << ", violation " << constraint_violation;
  os << ", " << iterations << " iterations, " << function_evaluations << " evaluations, ";
  os.precision(3);
  os << wall_seconds * 1e3 << " ms";
  if (!backend_message.empty()) os << " [" << backend_code << ": " << backend_message << "]";
  return os.str();
}

Result Solver::Solve(const Problem& problem, const Vec& x0, const SolveOptions& options) const {
  const auto start = std::chrono::steady_clock::now();
  Result result;
  result.solver = name();
  const auto finish = [&]() -> Result {
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  const auto reject = [&](SolveStatus status, std::string message) {
    result.status = status;
    result.backend_message = std::move(message);
    return finish();
  };
  if (auto bad = options.Validate()) return reject(SolveStatus::kInvalidInput, *bad);
  try {
    if (auto bad = problem.Validate(x0)) return reject(SolveStatus::kInvalidInput, *bad);
  } catch (...) {
    return reject(SolveStatus::kInvalidInput, "evaluating at x0 threw: " + detail::CurrentExceptionText());
  }
  if (!available()) return reject(SolveStatus::kSolverError, name() + " is not compiled into this build");
  if (Support s = Supports(problem); !s) return reject(SolveStatus::kInvalidInput, s.explanation);

  result.x = x0;
  try {
    DoSolve(problem, x0, options, result);
    switch (fault::At(fault::Site::kOptimSolve)) {  // tests only (core/fault_injection.h)
      case fault::Kind::kIterationLimit:
        result.status = SolveStatus::kIterationLimit;
        result.backend_message = "iteration limit reached (injected fault)";
        break;
      case fault::Kind::kNoConvergence:
        result.status = SolveStatus::kSolverError;
        result.backend_message = "did not converge (injected fault)";
        break;
      default: break;
    }
  } catch (...) {
    result.status = SolveStatus::kSolverError;
    result.backend_message = "exception during solve: " + detail::CurrentExceptionText();
  }
  if (result.x.size() == problem.num_variables() && result.x.allFinite()) {
    try {
      result.cost = problem.EvalCost(result.x);
      result.constraint_violation = problem.MaxViolation(result.x);
    } catch (...) {
      result.status = SolveStatus::kSolverError;
      result.backend_message = "evaluating the result threw: " + detail::CurrentExceptionText();
    }
    // A cost that is NaN or infinite at the returned point (a callback that failed there) is
    // no solution, whatever the backend said.
    if (result.status == SolveStatus::kSolved && !std::isfinite(result.cost)) {
      result.status = SolveStatus::kSolverError;
      result.backend_message += " (the cost is not finite at the returned point)";
    }
    // A local method that "converges" to an infeasible point has not solved the problem.
    if (result.status == SolveStatus::kSolved &&
        !(result.constraint_violation <= options.constraint_tolerance)) {
      result.status = SolveStatus::kInfeasible;
      result.backend_message += " (returned point violates the constraints by " +
                                std::to_string(result.constraint_violation) + ")";
    }
  } else {
    // A backend fed NaN by a callback may hand back a NaN point (NLopt SLSQP does): no solution,
    // and no NaN for the caller's tables either; x is the start point again.
    if (result.status == SolveStatus::kSolved) result.status = SolveStatus::kSolverError;
    result.backend_message += " (returned a non-finite point; x is the start point)";
    result.x = x0;
  }
  return finish();
}

std::string Solver::unavailable_reason() const {
  return available() ? "" : name() + " is not compiled into this build";
}

std::unique_ptr<Solver> FindSolver(const std::string& name) {
  for (auto& s : AllSolvers())
    if (s->name() == name) return std::move(s);
  return nullptr;
}

std::vector<std::unique_ptr<Solver>> AllSolvers() {
  std::vector<std::unique_ptr<Solver>> all;
  all.push_back(std::make_unique<CsdpSolver>());
  all.push_back(std::make_unique<IpoptSolver>());
  all.push_back(std::make_unique<NloptSolver>(NloptAlgorithm::kSlsqp));
  all.push_back(std::make_unique<NloptSolver>(NloptAlgorithm::kAugLag));
  all.push_back(std::make_unique<NloptSolver>(NloptAlgorithm::kCobyla));
  return all;
}

std::unique_ptr<Solver> ChooseSolver(const Problem& problem, std::string* why) {
  std::string reasons;
  for (auto& s : AllSolvers()) {
    if (!s->available()) {
      reasons += s->name() + ": not compiled into this build\n";
      continue;
    }
    Support support = s->Supports(problem);
    if (support) return std::move(s);
    reasons += s->name() + ": " + support.explanation + "\n";
  }
  if (why) *why = reasons;
  return nullptr;
}

}  // namespace ew::optim
