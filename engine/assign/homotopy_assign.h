// Solving an assignment (thesis B Table 2.1): the convex lifted problem at λ = 0 from a start,
// N_λ warm-started steps of the homotopy map (2.8) up to λ = 1, and the final polish of step 12
// (a local solve of (2.3) over Γ from the last point). kLocal is the plain local solve of (2.3)
// from the same start, the comparison of the thesis's central claim. A problem without bilinear
// terms (the complete assignment of [8, 9], or unknowns no parameter acts on) is linear least
// squares and is solved once. Solver failures are a status with a message, never NaN.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "assign/assignment_problem.h"
#include "assign/assignment_spec.h"
#include "optim/solver.h"

namespace ew::assign {

enum class AssignMethod { kHomotopy, kLocal };

struct AssignOptions {
  AssignMethod method = AssignMethod::kHomotopy;
  int homotopy_steps = 11;  // N_λ (thesis B §2.3.5); the result barely depends on it
  bool polish = true;       // Table 2.1 step 12
  /// After the polish, modifications within snap_fraction of their range from a zero bound are
  /// set to 0 ("a parameter driven to zero removes its element", thesis B §3.4.1) when that
  /// raises the cost by at most snap_cost_increase (relative); 0 disables.
  double snap_fraction = 1e-3;
  double snap_cost_increase = 1e-4;
  /// Number of starts: the default start (no modification, unknowns mid-interval) and
  /// starts − 1 uniform samples in the bounds (seeded, reproducible: optim/multi_start.h); the
  /// lowest final cost wins.
  int starts = 1;
  /// Linear least squares in one block for the other held (AssignmentProblem::
  /// AlternatingLeastSquares): sweeps x | y, y | x applied to each start before its solve
  /// (start_ls_sweeps), and after the last solve, before the snap (polish_ls_sweeps; kept only
  /// when it lowers the cost). 0 disables. Measured over 20 starts of each thesis problem
  /// (bench/assign_cross, docs/validation_notes/assign_success_rate_5dof.md): the polish takes
  /// the exact problems' residuals from ~1e-10 to ~1e-20 N² relative levels and costs
  /// milliseconds, so it is on; the start sweeps help Example 2 (16 → 19 of 20) but send the
  /// default start of the 5-dof problem and of Example 1 to worse points, so they are off.
  int start_ls_sweeps = 0;
  int polish_ls_sweeps = 50;
  /// Optimality tolerance of the homotopy steps λ < 1 (0: solve.tolerance); the polish always
  /// uses solve.tolerance. Measured over 20 starts with the alternating polish (docs/
  /// validation_notes/assign_success_rate_5dof.md): 1e-6 halves the feeder's time per start
  /// (2.4 → 1.2 s) and raises the successes (5-dof 20, feeder 20, Example 1 8, Example 2 17 of
  /// 20; 1e-5: feeder 0.6 s, Example 1 11), but it moves the single-start end points of the
  /// chapter 3 problems to other points: Example 1's default start to 1.481e7 N² with cosine
  /// 0.99964 (the example project checks 0.9999 ± 5e-5), Example 2's (1e-5) to cosine 0.9962 <
  /// the 0.997 its test asserts. So the default keeps the steps at solve.tolerance; a study
  /// of an exactly assignable problem (the feeder) can set it.
  double homotopy_tolerance = 0.0;
  std::uint64_t seed = 1;
  /// "auto" (optim::ChooseSolver: Ipopt natively, NLopt SLSQP in WASM) or a backend's name.
  /// Default SLSQP: on these degenerate zero-residual least squares Ipopt's limited-memory
  /// Hessian needs hundreds of iterations per step (23 s against 0.1 s on the 5-dof problem), and
  /// SLSQP is in every build, so native and WASM results agree.
  std::string solver = "NLopt SLSQP";
  optim::SolveOptions solve;
  /// Called after each homotopy step (λ, scaled cost); return false to cancel.
  std::function<bool(double lambda, double cost)> on_step;
  std::optional<std::string> Validate() const;
};

struct AssignOutcome {
  optim::SolveStatus status = optim::SolveStatus::kSolverError;
  std::string message;
  std::string solver;
  Vec z;                 // the scaled variables of AssignmentProblem
  Vec x, y;              // modifications (SI) and unknown entries
  double residual = 0.0; // Σ α_h ‖r_h‖², N²
  double penalty = 0.0;  // γ Σ (x_r/x_r^U)²
  double cost = 0.0;     // the optimizer's scaled cost (residual + penalty) / ρ²
  int homotopy_steps = 0;  // solves along λ (scheduled and halved), of the best start
  int solves = 0;          // all local solves, all starts
  int best_start = 0;
  std::vector<double> start_costs;  // final scaled cost of each start (kInf: failed)
  double seconds = 0.0;
  bool ok() const { return status == optim::SolveStatus::kSolved; }
};

/// The backend named `name` ("auto": the first that supports `problem`); null with `why`.
std::unique_ptr<optim::Solver> SelectSolver(const std::string& name, const optim::Problem& problem,
                                            std::string* why);

/// Solves from `start` (scaled z of `problem`) with one method.
AssignOutcome SolveFrom(const AssignmentProblem& problem, const Vec& start, const AssignOptions& options);

/// Validates the spec (InputError naming the path), then solves from options.starts starts.
AssignOutcome SolveAssignment(const AssignmentSpec& spec, const AssignOptions& options = {});

}  // namespace ew::assign
