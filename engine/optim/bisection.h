// The boundary of a monotone predicate on a positive scalar x (a bandwidth, a gain, a frequency):
//
//   largest x with holds(x), when holds is true for x ≤ x* and false above   (factor < 1)
//   smallest x with holds(x), when holds is true for x ≥ x* and false below  (factor > 1)
//
// From a start x0 at which the predicate is known to fail (it is not evaluated there), a bracket
// is found by geometric steps x_{j+1} = x_j·factor, clamped at `limit`, until the predicate holds;
// the bracket [holding, failing] is then bisected at its midpoint until
// |x_fail − x_hold| ≤ relative_tolerance·|x_fail|. The value returned is always one at which the
// predicate was evaluated true. A factor close to 1 suits a start just beyond the boundary (an
// optimum that is slightly infeasible); a factor of 0.5 or 2 a boundary of unknown scale.
//
// Use in cso/cso_problem.cc: ‖Wp S‖∞ grows monotonically with ωb at fixed plant and controller,
// so the largest ωb at which ‖Wp S‖∞ ≤ 1 restores exact feasibility of an optimum.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "optim/function_ref.h"

namespace ew::optim {

struct MonotoneBoundOptions {
  /// The end of the admissible range in the direction of the search (> 0): the lower bound of x
  /// when factor < 1, the upper bound when factor > 1. A start beyond it is first moved to it.
  double limit = 0.0;
  /// Bracketing step: < 1 searches downwards for the largest x, > 1 upwards for the smallest.
  double factor = 0.5;
  int max_bracket_steps = 60;  // predicate evaluations while bracketing, at most
  double relative_tolerance = 1e-12;
  int max_bisections = 100;    // predicate evaluations while bisecting, at most
  /// Empty when valid, otherwise "name: expected …, got …".
  std::optional<std::string> Validate() const;
};

enum class BisectionStatus {
  kConverged,       // bracket within relative_tolerance
  kIterationLimit,  // max_bisections made: `value` holds, the bracket is wider than the tolerance
  kNeverHolds,      // the predicate was false at every bracketing step (up to limit or the cap)
  kInvalidInput,    // invalid start or options (message says which)
};
const char* ToString(BisectionStatus s);

struct BisectionResult {
  BisectionStatus status = BisectionStatus::kInvalidInput;
  std::string message;  // empty when converged
  /// The holding end of the bracket (NaN when none was found) and the failing end.
  double value = std::numeric_limits<double>::quiet_NaN();
  double failing = std::numeric_limits<double>::quiet_NaN();
  int evaluations = 0;  // predicate calls
  /// A value at which the predicate holds was found (kConverged or kIterationLimit).
  bool found() const {
    return status == BisectionStatus::kConverged || status == BisectionStatus::kIterationLimit;
  }
};

/// See the top of this file. `start` is finite and positive; the predicate is false there.
BisectionResult FindMonotoneBound(double start, const MonotoneBoundOptions& options,
                                  FunctionRef<bool(double x)> holds);

}  // namespace ew::optim
