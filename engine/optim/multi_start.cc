#include "optim/multi_start.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace ew::optim {

std::optional<std::string> MultiStartOptions::Validate() const {
  if (starts <= 0) return "multi_start.starts: expected a positive number, got " + std::to_string(starts);
  if (!(unbounded_spread > 0) || !std::isfinite(unbounded_spread))
    return "multi_start.unbounded_spread: expected a positive finite number, got " +
           std::to_string(unbounded_spread);
  return std::nullopt;
}

std::vector<Vec> SampleStarts(const Problem& problem, const Vec& x0, const MultiStartOptions& options) {
  std::mt19937_64 rng(options.seed);
  const auto uniform01 = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Vec> starts;
  if (options.include_x0) starts.push_back(x0);
  const int n = problem.num_variables();
  while (static_cast<int>(starts.size()) < options.starts) {
    Vec x(n);
    for (int i = 0; i < n; ++i) {
      const Variable& v = problem.variables()[i];
      double lo = v.lower, hi = v.upper;
      if (!std::isfinite(lo) || !std::isfinite(hi)) {
        const double c = i < x0.size() && std::isfinite(x0[i]) ? x0[i] : 0.0;
        const double w = options.unbounded_spread * std::max(1.0, std::abs(c));
        lo = std::max(lo, c - w);
        hi = std::min(hi, c + w);
        if (lo > hi) std::swap(lo, hi);  // only when x0 lies outside a one-sided bound
      }
      x[i] = lo + (hi - lo) * uniform01();
    }
    starts.push_back(x);
  }
  return starts;
}

MultiStartResult SolveMultiStart(const Solver& solver, const Problem& problem, const Vec& x0,
                                 const MultiStartOptions& options, const SolveOptions& solve_options) {
  MultiStartResult out;
  out.best.solver = solver.name() + " multi-start";
  if (auto bad = options.Validate()) {
    out.best.status = SolveStatus::kInvalidInput;
    out.best.backend_message = *bad;
    return out;
  }
  out.starts = SampleStarts(problem, x0, options);
  const auto better = [](const Result& a, const Result& b) {  // is a better than b?
    if (a.ok() != b.ok()) return a.ok();
    if (a.ok()) return a.cost < b.cost;
    return a.constraint_violation < b.constraint_violation;
  };
  for (size_t k = 0; k < out.starts.size(); ++k) {
    Result r = solver.Solve(problem, out.starts[k], solve_options);
    const bool stop = r.status == SolveStatus::kCancelled || r.status == SolveStatus::kInvalidInput;
    out.runs.push_back(std::move(r));
    if (stop) {
      out.best = out.runs.back();
      out.best_index = static_cast<int>(k);
      return out;
    }
    if (out.best_index < 0 || better(out.runs.back(), out.runs[out.best_index]))
      out.best_index = static_cast<int>(k);
  }
  out.best = out.runs[out.best_index];
  return out;
}

}  // namespace ew::optim
