#include "optim/bisection.h"

#include <algorithm>
#include <cmath>

#include "optim/problem.h"

namespace ew::optim {

namespace {
std::string Num(double v) { return FormatNumber(v); }
}  // namespace

const char* ToString(BisectionStatus s) {
  switch (s) {
    case BisectionStatus::kConverged: return "converged";
    case BisectionStatus::kIterationLimit: return "iteration limit";
    case BisectionStatus::kNeverHolds: return "predicate never holds";
    case BisectionStatus::kInvalidInput: return "invalid input";
  }
  return "invalid input";
}

std::optional<std::string> MonotoneBoundOptions::Validate() const {
  if (!std::isfinite(limit) || !(limit > 0))
    return "bisection.limit: expected a finite positive number, got " + Num(limit);
  if (!std::isfinite(factor) || !(factor > 0) || factor == 1.0)
    return "bisection.factor: expected a finite positive number other than 1, got " + Num(factor);
  if (max_bracket_steps < 1)
    return "bisection.max_bracket_steps: expected a positive integer, got " + std::to_string(max_bracket_steps);
  if (!std::isfinite(relative_tolerance) || relative_tolerance < 0)
    return "bisection.relative_tolerance: expected a finite number >= 0, got " + Num(relative_tolerance);
  if (max_bisections < 0)
    return "bisection.max_bisections: expected an integer >= 0, got " + std::to_string(max_bisections);
  return std::nullopt;
}

BisectionResult FindMonotoneBound(double start, const MonotoneBoundOptions& o,
                                  FunctionRef<bool(double x)> holds) {
  BisectionResult out;
  if (auto bad = o.Validate()) {
    out.message = *bad;
    return out;
  }
  if (!std::isfinite(start) || !(start > 0)) {
    out.message = "bisection start: expected a finite positive number, got " + Num(start);
    return out;
  }
  const bool down = o.factor < 1.0;
  const auto step = [&](double x) {
    return down ? std::max(o.limit, x * o.factor) : std::min(o.limit, x * o.factor);
  };
  double fail = start, hold = start;
  bool found = false;
  for (int j = 0; j < o.max_bracket_steps && !found; ++j) {
    fail = hold;
    hold = step(hold);
    found = holds(hold);
    ++out.evaluations;
    if (!found && hold == o.limit) {
      out.status = BisectionStatus::kNeverHolds;
      out.failing = hold;
      out.message = "the predicate does not hold at the limit " + Num(o.limit) + " (start " + Num(start) + ")";
      return out;
    }
  }
  if (!found) {
    out.status = BisectionStatus::kNeverHolds;
    out.failing = hold;
    out.message = "the predicate does not hold within max_bracket_steps = " +
                  std::to_string(o.max_bracket_steps) + " steps of factor " + Num(o.factor) +
                  " from " + Num(start) + " (last tried " + Num(hold) + ")";
    return out;
  }
  const auto open = [&] { return std::abs(fail - hold) > o.relative_tolerance * std::abs(fail); };
  for (int j = 0; j < o.max_bisections && open(); ++j) {
    const double mid = 0.5 * (hold + fail);
    (holds(mid) ? hold : fail) = mid;
    ++out.evaluations;
  }
  out.value = hold;
  out.failing = fail;
  if (open()) {
    out.status = BisectionStatus::kIterationLimit;
    out.message = "max_bisections = " + std::to_string(o.max_bisections) + " reached with the bracket [" +
                  Num(std::min(hold, fail)) + ", " + Num(std::max(hold, fail)) + "]";
  } else {
    out.status = BisectionStatus::kConverged;
  }
  return out;
}

}  // namespace ew::optim
