#include "optim/homotopy.h"

#include <cmath>

namespace ew::optim {

std::optional<std::string> HomotopyOptions::Validate() const {
  if (schedule.empty()) {
    if (steps < 2) return "homotopy.steps: expected at least 2, got " + std::to_string(steps);
  } else {
    for (size_t i = 0; i < schedule.size(); ++i) {
      const std::string path = "homotopy.schedule[" + std::to_string(i) + "]";
      if (!(schedule[i] >= 0 && schedule[i] <= 1))
        return path + ": expected a value in [0, 1], got " + std::to_string(schedule[i]);
      if (i > 0 && !(schedule[i] > schedule[i - 1]))
        return path + ": expected a value greater than the previous one, got " +
               std::to_string(schedule[i]);
    }
    if (schedule.back() != 1.0)
      return "homotopy.schedule: expected to end at 1, got " + std::to_string(schedule.back());
  }
  if (max_solves < 1)
    return "homotopy.max_solves: expected a positive number, got " + std::to_string(max_solves);
  if (max_halvings < 0)
    return "homotopy.max_halvings: expected a non-negative number, got " + std::to_string(max_halvings);
  return std::nullopt;
}

std::vector<double> HomotopySchedule(const HomotopyOptions& options) {
  if (!options.schedule.empty()) return options.schedule;
  std::vector<double> s(options.steps);
  for (int i = 0; i < options.steps; ++i) s[i] = static_cast<double>(i) / (options.steps - 1);
  s.back() = 1.0;
  return s;
}

HomotopyResult SolveHomotopy(const Solver& solver, const ProblemFamily& family, const Vec& x0,
                             const HomotopyOptions& options, const SolveOptions& solve_options) {
  HomotopyResult out;
  out.final.solver = solver.name() + " homotopy";
  if (auto bad = options.Validate()) {
    out.final.status = SolveStatus::kInvalidInput;
    out.final.backend_message = *bad;
    return out;
  }
  const std::vector<double> schedule = HomotopySchedule(options);
  Vec x = x0;
  bool have_solution = false;
  double last_lambda = 0.0;
  int solves = 0;
  for (double target : schedule) {
    double lambda = target;
    int failures = 0;  // consecutive failed attempts towards `target`
    while (true) {
      if (solves++ >= options.max_solves) {
        out.final = out.steps.back().result;
        out.final.status = SolveStatus::kIterationLimit;
        out.final.backend_message = "homotopy: max_solves (" + std::to_string(options.max_solves) +
                                    ") reached before lambda = " + std::to_string(target);
        return out;
      }
      Result r = solver.Solve(family(lambda), x, solve_options);
      out.steps.push_back({lambda, r});
      if (r.ok()) {
        x = r.x;  // warm start for the next λ
        have_solution = true;
        last_lambda = lambda;
        failures = 0;
        if (lambda == target) break;
        lambda = target;  // the intermediate step worked: try the scheduled one again
        continue;
      }
      const bool retry = have_solution && ++failures <= options.max_halvings &&
                         r.status != SolveStatus::kCancelled && r.status != SolveStatus::kInvalidInput;
      if (!retry) {
        out.final = r;
        return out;
      }
      lambda = 0.5 * (last_lambda + lambda);
    }
  }
  out.final = out.steps.back().result;
  out.completed = true;
  return out;
}

}  // namespace ew::optim
