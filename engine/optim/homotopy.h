// Continuation (homotopy) over a scalar λ ∈ [0, 1]: solve the problem at λ_0 = 0, then at each
// next λ from the previous solution (warm start), ending with λ = 1 (thesis B §2.3.1, §2.3.5).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optim/solver.h"

namespace ew::optim {

/// The problem at a given λ; all members of the family have the same variables.
using ProblemFamily = std::function<Problem(double lambda)>;

struct HomotopyOptions {
  /// N_λ uniformly spaced values 0, Δλ, …, 1 with Δλ = 1/(N_λ − 1) (thesis B §2.3.5).
  int steps = 11;
  /// Explicit increasing schedule in [0, 1] ending at 1; overrides `steps` when not empty.
  std::vector<double> schedule;
  /// When a step fails, retry at the midpoint between the last solved λ and the failed one, at
  /// most this many times in a row, before giving up.
  int max_halvings = 4;
  /// Cap on the total number of solves (scheduled steps plus retries).
  int max_solves = 200;
  std::optional<std::string> Validate() const;
};

struct HomotopyStep {
  double lambda = 0.0;
  Result result;
};

struct HomotopyResult {
  Result final;  // the solve at λ = 1 (or the step that ended the path)
  std::vector<HomotopyStep> steps;
  bool completed = false;  // reached λ = 1 with a solved step
};

std::vector<double> HomotopySchedule(const HomotopyOptions& options);

HomotopyResult SolveHomotopy(const Solver& solver, const ProblemFamily& family, const Vec& x0,
                             const HomotopyOptions& options = {},
                             const SolveOptions& solve_options = {});

}  // namespace ew::optim
