// The backend interface, solve options and the result every backend returns. Numerical outcomes
// (not converged, infeasible, cancelled) and bad input are statuses, never exceptions.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "optim/problem.h"

namespace ew::optim {

enum class SolveStatus {
  kSolved,
  kInfeasible,
  kIterationLimit,
  kInvalidInput,
  kSolverError,
  kCancelled,
};
const char* ToString(SolveStatus status);

/// Reported once per backend iteration (NLopt has no iterations: once per cost evaluation).
struct Progress {
  int iteration = 0;
  double cost = 0.0;
  double infeasibility = 0.0;
};
/// Return false to request a stop; the solve then ends promptly with status kCancelled.
using ProgressCallback = std::function<bool(const Progress&)>;

struct SolveOptions {
  int max_iterations = 3000;
  /// Optimality tolerance handed to the backend (Ipopt tol, NLopt ftol_rel/xtol_rel, CSDP objtol).
  double tolerance = 1e-8;
  /// A returned point counts as feasible when MaxViolation ≤ this.
  double constraint_tolerance = 1e-6;
  /// Let the backend print its own log (CSDP prints to stdout; off by default).
  bool verbose = false;
  ProgressCallback progress;

  /// Empty when valid; otherwise names the option and the violated constraint.
  std::optional<std::string> Validate() const;
};

struct Result {
  SolveStatus status = SolveStatus::kSolverError;
  std::string solver;  // backend name
  Vec x;
  double cost = kInf;
  double constraint_violation = kInf;
  int iterations = 0;
  int function_evaluations = 0;  // cost evaluations requested by the backend
  double wall_seconds = 0.0;
  int backend_code = 0;          // the backend's own return code
  std::string backend_message;   // its name for that code, or our explanation
  bool ok() const { return status == SolveStatus::kSolved; }
  /// One line: `Ipopt: solved, cost 17.0140173, violation 1e-10, 8 iterations, 9 evaluations, 3.1 ms`.
  std::string BriefReport() const;
};

struct Support {
  bool supported = true;
  std::string explanation;  // why not (empty when supported)
  explicit operator bool() const { return supported; }
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  /// False for a stub of a backend compiled out of this build.
  virtual bool available() const = 0;
  /// Why this backend is missing from this build ("" when available): what a stub says to a
  /// user who asked for it by name.
  virtual std::string unavailable_reason() const;
  /// Whether this backend accepts the problem's features; explains the first one it does not.
  virtual Support Supports(const Problem& problem) const = 0;
  /// Validates options, problem and x0 (→ kInvalidInput naming the field), checks support, then
  /// solves. Never throws for numerical outcomes or for exceptions thrown by user functions.
  Result Solve(const Problem& problem, const Vec& x0, const SolveOptions& options = {}) const;

 protected:
  /// Called with valid, supported input. Fills status, x, iterations, evaluations, backend code.
  virtual void DoSolve(const Problem& problem, const Vec& x0, const SolveOptions& options,
                       Result& result) const = 0;
};

/// Every backend of this build, stubs included, in order of preference.
std::vector<std::unique_ptr<Solver>> AllSolvers();
/// The backend named `name` (as Solver::name() spells it; a stub if compiled out), null for a
/// name no backend has.
std::unique_ptr<Solver> FindSolver(const std::string& name);
/// The first available backend that supports the problem; null (with `why` filled with each
/// backend's explanation) when none does.
std::unique_ptr<Solver> ChooseSolver(const Problem& problem, std::string* why = nullptr);

}  // namespace ew::optim
