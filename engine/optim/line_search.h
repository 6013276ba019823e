// The outer line search of the nested method (thesis A §5-3, figure 5-4): the largest value of
// one scalar x for which an inner problem is feasible, by steps that shrink on failure.
//
//   x(0) = start (must be feasible), s(0) = step0
//   step k: examine x(k) (an inner solve, unless x(k) was examined before or is above `upper`:
//           then it is not solved again, resp. counts as infeasible)
//           stop when the step that led to x(k) was below δ
//           feasible:   x(k+1) = x(k) + s(k),          s(k+1) = s(k)
//           infeasible: s(k+1) = λ·s(k),               x(k+1) = x_f + s(k+1)
//   with x_f the last feasible x; the result is x_f. λ = 0.5 is the dichotomous search, λ = 0.618…
//   the golden one (eq. (5-4)). With start 1, step0 5, λ 0.5, δ 0.1 and feasibility up to 4.21
//   the search ends at 4.203125 after s = 0.078 (Table 5-1's ωb = 4.2031).
//
// Feasibility is assumed monotone (feasible up to some x*, as a bandwidth bound is); the caller's
// evaluate callback solves the inner problem and keeps its solution (a warm start for the next).
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "optim/function_ref.h"

namespace ew::optim {

struct LineSearchOptions {
  double step0 = 5.0;   // s(0)
  double lambda = 0.5;  // step reduction on an infeasible x, in (0, 1)
  double delta = 0.1;   // stop when the step that led to x(k) is below δ
  int max_iterations = 100;  // steps k
  /// x above it is infeasible without an inner solve (the upper bound of x).
  double upper = std::numeric_limits<double>::infinity();
  /// x(k) within reuse_tolerance·|x(k)| of an examined x takes that outcome (figure 5-4's check).
  double reuse_tolerance = 1e-12;
  /// Empty when valid, otherwise "name: expected …, got …".
  std::optional<std::string> Validate() const;
};

/// The outcome of an inner solve at x(k); kStop ends the search (a cancel).
enum class LineVerdict { kFeasible, kInfeasible, kStop };

/// One finished step k, reported after its examination.
struct LinePoint {
  int k = 0;
  double x = 0.0;
  double step = 0.0;  // s(k)
  bool feasible = false;
  bool reused = false;  // not solved: examined before, or above `upper`
};

enum class LineSearchStatus {
  kConverged,        // the step that led to the last x was below δ
  kIterationLimit,   // max_iterations steps with the last step still ≥ δ
  kInfeasibleStart,  // x(0) is infeasible
  kStopped,          // evaluate returned kStop or on_step returned false
  kInvalidInput,     // invalid start or options (message says which)
};
const char* ToString(LineSearchStatus s);

struct LineSearchResult {
  LineSearchStatus status = LineSearchStatus::kInvalidInput;
  std::string message;  // empty when converged or stopped by a callback
  double x = std::numeric_limits<double>::quiet_NaN();  // x_f, the last feasible x (NaN: none)
  double step = 0.0;     // s at the end
  int iterations = 0;    // steps finished: on_step calls, plus an infeasible start
  int evaluations = 0;   // evaluate calls
};

/// `evaluate(k, x)`: the inner problem at a new x (never called twice for the same x). `on_step`
/// after each finished step (not after an infeasible start or a kStop); return false to stop.
LineSearchResult FeasibilityLineSearch(double start, const LineSearchOptions& options,
                                       FunctionRef<LineVerdict(int k, double x)> evaluate,
                                       FunctionRef<bool(const LinePoint& point)> on_step);

}  // namespace ew::optim
