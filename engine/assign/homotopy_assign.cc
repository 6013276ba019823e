#include "assign/homotopy_assign.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "optim/homotopy.h"
#include "optim/multi_start.h"

namespace ew::assign {

using optim::Result;
using optim::SolveStatus;

std::optional<std::string> AssignOptions::Validate() const {
  if (homotopy_steps < 2)
    return "homotopy_steps: expected at least 2 (lambda = 0 and 1), got " + std::to_string(homotopy_steps);
  if (starts < 1) return "starts: expected a positive number, got " + std::to_string(starts);
  if (start_ls_sweeps < 0) return "start_ls_sweeps: expected 0 or more, got " + std::to_string(start_ls_sweeps);
  if (polish_ls_sweeps < 0) return "polish_ls_sweeps: expected 0 or more, got " + std::to_string(polish_ls_sweeps);
  if (!(homotopy_tolerance >= 0) || homotopy_tolerance >= 1)
    return "homotopy_tolerance: expected a number in [0, 1), got " + optim::FormatNumber(homotopy_tolerance);
  return solve.Validate();
}

std::unique_ptr<optim::Solver> SelectSolver(const std::string& name, const optim::Problem& problem,
                                            std::string* why) {
  if (name == "auto") return optim::ChooseSolver(problem, why);
  for (auto& s : optim::AllSolvers()) {
    if (s->name() != name) continue;
    if (!s->available()) {
      if (why) *why = name + ": not available in this build";
      return nullptr;
    }
    if (auto support = s->Supports(problem); !support) {
      if (why) *why = name + ": " + support.explanation;
      return nullptr;
    }
    return std::move(s);
  }
  if (why) *why = "solver: no backend named \"" + name + "\"";
  return nullptr;
}

namespace {

void Finish(const AssignmentProblem& p, const Vec& z, AssignOutcome& out) {
  out.z = z;
  out.x = p.X(z);
  out.y = p.Y(z);
  out.residual = p.Residual(z);
  out.penalty = p.Penalty(z);
  out.cost = (out.residual + out.penalty) / (p.residual_scale() * p.residual_scale());
}

// Sets the scaled modifications near a zero bound to 0 if the cost barely changes.
void Snap(const AssignmentProblem& p, const AssignOptions& options, Vec& z, std::string& message) {
  if (!(options.snap_fraction > 0)) return;
  const Vec lo = p.base().lower_bounds(), hi = p.base().upper_bounds();
  // Candidates, smallest relative size first; each is set to 0 only if the cost of all snaps so
  // far stays within snap_cost_increase of the unsnapped cost. One at a time, because a small but
  // needed modification (a light mass that still carries a mode entry) must not block the snap of
  // those that are rounding noise.
  std::vector<std::pair<double, int>> candidates;
  for (int r = 0; r < p.nx(); ++r) {
    const bool zero_bound = lo[r] == 0.0 || hi[r] == 0.0;
    const double size = std::abs(z[r]) / (hi[r] - lo[r]);
    if (zero_bound && z[r] != 0.0 && size <= options.snap_fraction) candidates.push_back({size, r});
  }
  if (candidates.empty()) return;
  std::sort(candidates.begin(), candidates.end());
  const double before = p.Residual(z) + p.Penalty(z);
  const double floor = 1e-20 * p.residual_scale() * p.residual_scale();  // an exact assignment
  // Setting a modification to its zero bound never moves it out of its bounds; it is refused when
  // it would violate the constraints more than the point already does.
  const double allowed = std::max(1e-9, p.BoundsViolation(z));
  Vec snapped = z;
  int count = 0;
  for (const auto& [size, r] : candidates) {
    const double keep = snapped[r];
    snapped[r] = 0.0;
    const double after = p.Residual(snapped) + p.Penalty(snapped);
    if (after <= before * (1 + options.snap_cost_increase) + floor && p.BoundsViolation(snapped) <= allowed) {
      ++count;
    } else {
      snapped[r] = keep;
    }
  }
  if (count == 0) return;
  z = snapped;
  message += "; " + std::to_string(count) + " modification(s) within " + optim::FormatNumber(options.snap_fraction) +
             " of their range from 0 set to 0";
}

// Alternating least squares after the last solve, kept when it lowers the cost by a tenth or more.
void PolishAlternating(const AssignmentProblem& p, const AssignOptions& options, Vec& z, std::string& message) {
  if (options.polish_ls_sweeps <= 0) return;
  int done = 0;
  const Vec als = p.AlternatingLeastSquares(z, options.polish_ls_sweeps, 1e-6, 0.0, &done);
  const double before = p.ScaledCost(z), after = p.ScaledCost(als);
  // Kept only for a real gain (a tenth): on problems with a nonzero optimum the sweeps move
  // within the optimizer's tolerance and would only undo a zero the snap below needs.
  if (after < 0.9 * before && p.BoundsViolation(als) <= std::max(1e-9, p.BoundsViolation(z))) {
    z = als;
    message += "; alternating least squares: " + std::to_string(done) + " sweep(s), cost " +
               optim::FormatNumber(before) + " -> " + optim::FormatNumber(after);
  }
}

}  // namespace

AssignOutcome SolveFrom(const AssignmentProblem& p, const Vec& given_start, const AssignOptions& options) {
  AssignOutcome out;
  const Vec start = options.start_ls_sweeps > 0 ? p.AlternatingLeastSquares(given_start, options.start_ls_sweeps)
                                                : given_start;
  const optim::Problem original = p.Original();
  std::string why;
  auto solver = SelectSolver(options.solver, original, &why);
  if (!solver) {
    out.status = SolveStatus::kInvalidInput;
    out.message = why;
    Finish(p, start, out);
    return out;
  }
  out.solver = solver->name();
  if (p.terms().empty() || options.method == AssignMethod::kLocal) {
    // Linear least squares (no bilinear term), or the plain local solve of (2.3).
    Result r = solver->Solve(original, start, options.solve);
    out.solves = 1;
    out.status = r.status;
    out.message = (p.terms().empty() ? "linear least squares: " : "local solve: ") + r.BriefReport();
    Vec z = r.x.size() == start.size() ? r.x : start;
    // One point of progress per start (λ = 1: there is no path), and the chance to cancel.
    if (r.ok() && options.on_step && !options.on_step(1.0, r.cost)) {
      out.status = SolveStatus::kCancelled;
      Finish(p, z, out);
      return out;
    }
    if (r.ok() && !p.terms().empty()) PolishAlternating(p, options, z, out.message);
    Finish(p, z, out);
    return out;
  }
  const optim::McCormickHomotopy hom = p.Homotopy();
  optim::HomotopyOptions ho;
  ho.steps = options.homotopy_steps;
  optim::SolveOptions so = options.solve;
  if (options.homotopy_tolerance > 0) so.tolerance = options.homotopy_tolerance;
  const optim::ProblemFamily family = hom.Family();
  optim::HomotopyResult h;
  if (options.on_step) {
    // Steps one by one so that progress over λ can be reported (same warm starts as the driver).
    Vec zt = hom.Lift(start);
    h.completed = true;
    for (double lambda : optim::HomotopySchedule(ho)) {
      Result r = solver->Solve(family(lambda), zt, so);
      h.steps.push_back({lambda, r});
      h.final = r;
      if (!r.ok()) {
        h.completed = false;
        break;
      }
      zt = r.x;
      if (!options.on_step(lambda, r.cost)) {
        h.final.status = SolveStatus::kCancelled;
        h.completed = false;
        break;
      }
    }
  } else {
    h = optim::SolveHomotopy(*solver, family, hom.Lift(start), ho, so);
  }
  out.homotopy_steps = static_cast<int>(h.steps.size());
  out.solves = out.homotopy_steps;
  // The last solved point of the path (the start if none was).
  Vec z = start;
  for (auto it = h.steps.rbegin(); it != h.steps.rend(); ++it)
    if (it->result.ok()) {
      z = it->result.x.head(p.nz());
      break;
    }
  out.status = h.completed ? SolveStatus::kSolved : h.final.status;
  out.message = "homotopy (" + std::to_string(out.homotopy_steps) + " solves" +
                (h.completed ? ", reached lambda = 1" : ", stopped: " + h.final.backend_message) + ")";
  if (h.final.status == SolveStatus::kCancelled) {
    Finish(p, z, out);
    return out;
  }
  if (options.polish) {
    Result r = solver->Solve(original, z, options.solve);
    ++out.solves;
    const double before = p.Residual(z) + p.Penalty(z);
    if (r.ok() && p.Residual(r.x) + p.Penalty(r.x) <= before) z = r.x;
    out.message += "; polish: " + r.BriefReport();
    if (!h.completed && r.ok()) out.status = SolveStatus::kSolved;
  }
  PolishAlternating(p, options, z, out.message);
  Snap(p, options, z, out.message);
  Finish(p, z, out);
  return out;
}

AssignOutcome SolveAssignment(const AssignmentSpec& spec, const AssignOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  spec.Validate();
  AssignOutcome best;
  if (auto bad = options.Validate()) {
    best.status = SolveStatus::kInvalidInput;
    best.message = *bad;
    return best;
  }
  const AssignmentProblem p(spec);
  optim::MultiStartOptions mo;
  mo.starts = options.starts;
  mo.seed = options.seed;
  const std::vector<Vec> starts = optim::SampleStarts(p.base(), p.DefaultStart(), mo);
  int solves = 0;
  std::vector<double> costs;
  for (size_t k = 0; k < starts.size(); ++k) {
    AssignOutcome o = SolveFrom(p, starts[k], options);
    solves += o.solves;
    if (o.status == SolveStatus::kCancelled) {
      // A cancelled run is cancelled even when an earlier start had a result.
      best = std::move(o);
      best.best_start = static_cast<int>(k);
      best.message = "cancelled during start " + std::to_string(k + 1) + " of " + std::to_string(starts.size());
      break;
    }
    costs.push_back(o.ok() ? o.cost : optim::kInf);
    const bool better = best.z.size() == 0 || (o.ok() && (!best.ok() || o.cost < best.cost));
    if (better) {
      best = std::move(o);
      best.best_start = static_cast<int>(k);
    }
    if (best.status == SolveStatus::kCancelled || best.status == SolveStatus::kInvalidInput) break;
  }
  best.solves = solves;
  best.start_costs = std::move(costs);
  best.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return best;
}

}  // namespace ew::assign
