#include "optim/line_search.h"

#include <cmath>
#include <utility>
#include <vector>

#include "optim/problem.h"

namespace ew::optim {

namespace {
std::string Num(double v) { return FormatNumber(v); }
}  // namespace

const char* ToString(LineSearchStatus s) {
  switch (s) {
    case LineSearchStatus::kConverged: return "converged";
    case LineSearchStatus::kIterationLimit: return "iteration limit";
    case LineSearchStatus::kInfeasibleStart: return "infeasible start";
    case LineSearchStatus::kStopped: return "stopped";
    case LineSearchStatus::kInvalidInput: return "invalid input";
  }
  return "invalid input";
}

std::optional<std::string> LineSearchOptions::Validate() const {
  if (!std::isfinite(step0) || !(step0 > 0))
    return "line_search.step0: expected a finite positive number, got " + Num(step0);
  if (!std::isfinite(lambda) || !(lambda > 0 && lambda < 1))
    return "line_search.lambda: expected a number in (0, 1), got " + Num(lambda);
  if (!std::isfinite(delta) || !(delta > 0))
    return "line_search.delta: expected a finite positive number, got " + Num(delta);
  if (max_iterations < 1)
    return "line_search.max_iterations: expected a positive integer, got " + std::to_string(max_iterations);
  if (std::isnan(upper)) return "line_search.upper: expected a number or inf, got nan";
  if (!std::isfinite(reuse_tolerance) || reuse_tolerance < 0)
    return "line_search.reuse_tolerance: expected a finite number >= 0, got " + Num(reuse_tolerance);
  return std::nullopt;
}

LineSearchResult FeasibilityLineSearch(double start, const LineSearchOptions& o,
                                       FunctionRef<LineVerdict(int k, double x)> evaluate,
                                       FunctionRef<bool(const LinePoint& point)> on_step) {
  LineSearchResult out;
  if (auto bad = o.Validate()) {
    out.message = *bad;
    return out;
  }
  if (!std::isfinite(start) || !(start <= o.upper)) {
    out.message = "line_search start: expected a finite number <= upper = " + Num(o.upper) + ", got " +
                  Num(start);
    return out;
  }
  double x = start, s = o.step0, step_used = kInf;
  double x_feasible = 0.0;
  bool have = false, ended = false;
  std::vector<std::pair<double, bool>> examined;  // x(k) and its outcome
  for (int k = 0; k < o.max_iterations; ++k) {
    LinePoint pt;
    pt.k = k;
    pt.x = x;
    pt.step = s;
    for (const auto& [w, f] : examined)
      if (std::abs(w - x) <= o.reuse_tolerance * std::abs(x)) {
        pt.reused = true;
        pt.feasible = f;
      }
    if (x > o.upper) {
      pt.reused = true;
      pt.feasible = false;
    }
    if (!pt.reused) {
      const LineVerdict v = evaluate(k, x);
      ++out.evaluations;
      if (v == LineVerdict::kStop) {
        out.status = LineSearchStatus::kStopped;
        out.iterations = k;
        ended = true;
        break;
      }
      pt.feasible = v == LineVerdict::kFeasible;
      examined.emplace_back(x, pt.feasible);
      if (pt.feasible) {
        have = true;
        x_feasible = x;
      } else if (!have) {
        out.status = LineSearchStatus::kInfeasibleStart;
        out.message = "the start " + Num(x) + " is infeasible";
        out.iterations = k + 1;
        ended = true;
        break;
      }
    }
    out.iterations = k + 1;
    if (!on_step(pt)) {
      out.status = LineSearchStatus::kStopped;
      ended = true;
      break;
    }
    if (step_used < o.delta) {
      out.status = LineSearchStatus::kConverged;
      ended = true;
      break;
    }
    if (pt.feasible) {
      x = x + s;
    } else {
      s *= o.lambda;
      x = x_feasible + s;
    }
    step_used = s;
  }
  out.step = s;
  if (have) out.x = x_feasible;
  // Out of steps: a last step below δ counts as converged, as at the break above (the point it
  // leads to is not examined).
  if (!ended) {
    if (step_used >= o.delta) {
      out.status = LineSearchStatus::kIterationLimit;
      out.message = "max_iterations = " + std::to_string(o.max_iterations) + " reached with step " + Num(s);
    } else {
      out.status = LineSearchStatus::kConverged;
    }
  }
  return out;
}

}  // namespace ew::optim
