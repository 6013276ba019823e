// Drivers: McCormick envelopes (thesis B eq. 2.6), the bilinear homotopy (eq. 2.8) reaching the
// global minimum where a plain local solve from a bad start does not, seeded multi-start, and
// the homotopy step schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "optim/derivatives.h"
#include "optim/homotopy.h"
#include "optim/mccormick.h"
#include "optim/multi_start.h"
#include "optim/reference_problems.h"

namespace ew::optim {
namespace {

std::vector<std::unique_ptr<Solver>> LocalNlpSolvers() {
  std::vector<std::unique_ptr<Solver>> out;
  const Problem probe = fixtures::BilinearLeastSquares().Original();
  for (auto& s : AllSolvers())
    if (s->available() && s->Supports(probe)) out.push_back(std::move(s));
  return out;
}

TEST(McCormick, EnvelopesMatchEq2_6AndContainTheProduct) {
  Problem p;
  p.AddVariable("x", -1.0, 2.0);
  p.AddVariable("y", 0.5, 3.0);
  std::string error;
  const auto t = AddMcCormickEnvelopes(p, {{0, 1}}, "mccormick", &error);
  ASSERT_TRUE(t) << error;
  ASSERT_EQ(t->size(), 1u);
  EXPECT_EQ((*t)[0], 2);
  // t bounds: min and max of the corner products {−0.5, −3, 1, 6}.
  EXPECT_EQ(p.variables()[2].lower, -3.0);
  EXPECT_EQ(p.variables()[2].upper, 6.0);
  const LinearConstraint& c = p.linear_constraints().at(0);
  ASSERT_EQ(c.A.rows(), 4);
  // Direct evaluation of eq. (2.6) for x^L = −1, x^U = 2, y^L = 0.5, y^U = 3.
  const double xL = -1, xU = 2, yL = 0.5, yU = 3;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(xL, xU), uy(yL, yU), ut(-3, 6);
  for (int k = 0; k < 200; ++k) {
    const double x = ux(rng), y = uy(rng), tt = ut(rng);
    const bool eq26 = tt >= xL * y + yL * x - xL * yL - 1e-12 && tt >= xU * y + yU * x - xU * yU - 1e-12 &&
                      tt <= xU * y + yL * x - xU * yL + 1e-12 && tt <= xL * y + yU * x - xL * yU + 1e-12;
    const Vec z = Eigen::Vector3d(x, y, tt);
    EXPECT_EQ(eq26, p.MaxViolation(z) <= 1e-12) << x << " " << y << " " << tt;
    // The true product always lies inside the envelope (Γ ⊂ projection of Γ').
    EXPECT_LE(p.MaxViolation(Eigen::Vector3d(x, y, x * y)), 1e-12);
  }
  // Tight at the corners: t = x·y is the only feasible value there.
  const Vec corner_low = Eigen::Vector3d(xL, yU, xL * yU - 1e-3);
  EXPECT_GT(p.MaxViolation(corner_low), 1e-4);
}

TEST(McCormick, NeedsFiniteBounds) {
  Problem p;
  p.AddVariable("x", -1.0, 1.0);
  p.AddVariable("y");
  std::string error;
  EXPECT_FALSE(AddMcCormickEnvelopes(p, {{0, 1}}, "mccormick", &error));
  EXPECT_EQ(error, "mccormick[0]: expected finite bounds on \"y\", got [-inf, inf]");
}

TEST(McCormick, UnboundedTermMakesEverySolveInvalidInput) {
  Problem base;
  base.AddVariable("x", -1.0, 1.0);
  base.AddVariable("y", 0.0, kInf);
  BilinearResidual r;
  r.residuals = 1;
  r.value = [](const Vec&, const Vec& w, Vec& out) { out[0] = w[0] - 1.0; };
  const McCormickHomotopy h(base, {{0, 1}}, r);
  ASSERT_TRUE(h.error());
  const std::string message = "mccormick[0]: expected finite bounds on \"y\", got [0, inf]";
  EXPECT_EQ(*h.error(), message);
  auto solver = ChooseSolver(fixtures::Hs071().problem);
  ASSERT_NE(solver, nullptr);
  for (const Problem& p : {h.Lifted(0.0), h.Lifted(1.0)}) {
    const Result res = solver->Solve(p, Vec::Zero(p.num_variables()));
    EXPECT_EQ(res.status, SolveStatus::kInvalidInput);
    EXPECT_EQ(res.backend_message, message);
  }
  const HomotopyResult hr = SolveHomotopy(*solver, h.Family(), Vec::Zero(2));
  EXPECT_EQ(hr.final.status, SolveStatus::kInvalidInput);
}

TEST(McCormick, LiftedDerivativesAreCorrect) {
  const McCormickHomotopy h = fixtures::BilinearLeastSquares();
  ASSERT_FALSE(h.error()) << *h.error();
  for (double lambda : {0.0, 0.4, 1.0}) {
    const Problem p = h.Lifted(lambda);
    const DerivativeCheck check = CheckDerivatives(p, Eigen::Vector3d(-1.3, 0.7, 0.4));
    EXPECT_TRUE(check.ok) << "lambda " << lambda << ": " << check.Report();
  }
  const DerivativeCheck check = CheckDerivatives(h.Original(), Eigen::Vector2d(-1.3, 0.7));
  EXPECT_TRUE(check.ok) << check.Report();
}

TEST(McCormick, HomotopyMapEndsAtTheOriginalCost) {
  // f_h(z, t, λ = 1) = f(z) for any t (eq. 2.8), and f_h(z, z_x z_y, λ) = f(z) for every λ.
  const McCormickHomotopy h = fixtures::BilinearLeastSquares();
  const Vec z = Eigen::Vector2d(0.3, -1.7);
  const double f = h.Original().EvalCost(z);
  EXPECT_NEAR(h.Lifted(1.0).EvalCost(Eigen::Vector3d(z[0], z[1], 5.0)), f, 1e-14);
  for (double lambda : {0.0, 0.5}) EXPECT_NEAR(h.Lifted(lambda).EvalCost(h.Lift(z)), f, 1e-14);
}

TEST(McCormick, LiftedProblemCarriesTheBaseTerms) {
  // Base terms (a cost without gradient, a linear row, a nonlinear row without Jacobian) see only
  // the original variables; in the lifted problem they are padded for t.
  Problem base;
  base.AddVariable("x", -3.0, 3.0);
  base.AddVariable("y", -3.0, 3.0);
  base.AddCost("x^4", [](const Vec& z) { return std::pow(z[0], 4); });
  base.AddLinearInequality("x + y <= 2.5", Eigen::RowVector2d(1, 1), Vec::Constant(1, 2.5));
  base.AddConstraint("x^2 <= 4", Vec::Constant(1, -kInf), Vec::Constant(1, 4.0),
                     [](const Vec& z, Vec& g) { g[0] = z[0] * z[0]; });
  BilinearResidual r;
  r.residuals = 1;
  r.value = [](const Vec&, const Vec& w, Vec& out) { out[0] = w[0] - 1.0; };
  const McCormickHomotopy h(base, {{0, 1}}, r);
  ASSERT_FALSE(h.error()) << *h.error();
  const Vec z = Eigen::Vector2d(1.5, 0.5);
  const Problem lifted = h.Lifted(0.5);
  ASSERT_EQ(lifted.num_variables(), 3);
  EXPECT_FALSE(lifted.Validate(h.Lift(z))) << *lifted.Validate(h.Lift(z));
  EXPECT_NEAR(lifted.EvalCost(h.Lift(z)), std::pow(1.5, 4) + std::pow(0.75 - 1.0, 2), 1e-14);
  EXPECT_LE(lifted.MaxViolation(h.Lift(z)), 0.0);
  EXPECT_NEAR(lifted.MaxViolation(h.Lift(Eigen::Vector2d(2.5, 0.5))), 2.25, 1e-12);  // x² ≤ 4
  const DerivativeCheck check = CheckDerivatives(lifted, h.Lift(z));
  EXPECT_TRUE(check.ok) << check.Report();
  Vec grad;
  lifted.EvalCost(h.Lift(z), &grad);
  // d/dx [x⁴ + ((1−λ)t + λxy − 1)²] = 4x³ + 2(r)(λy), r = −0.25, λ = 0.5, y = 0.5.
  EXPECT_NEAR(grad[0], 4 * std::pow(1.5, 3) + 2 * (-0.25) * 0.25, 1e-6);
}

// The fixture's point: from the bad start a plain local solve ends in the negative-quadrant
// local minimum, while McCormick relaxation (λ = 0, convex) + homotopy reaches (2, 1), f = 0.
TEST(BilinearLeastSquares, LocalSolveStallsHomotopyReachesGlobal) {
  const McCormickHomotopy h = fixtures::BilinearLeastSquares();
  ASSERT_FALSE(h.error()) << *h.error();
  const Problem original = h.Original();
  auto solvers = LocalNlpSolvers();
  ASSERT_FALSE(solvers.empty());
  for (const auto& solver : solvers) {
    SCOPED_TRACE(solver->name());
    SolveOptions o;
    o.max_iterations = 20000;
    const Result local = solver->Solve(original, fixtures::BilinearBadStart(), o);
    ASSERT_TRUE(local.ok()) << local.BriefReport();
    std::printf("  local from bad start: %s at (%.4f, %.4f)\n", local.BriefReport().c_str(),
                local.x[0], local.x[1]);
    EXPECT_GT(local.cost, 1.0) << "expected the local minimum, got " << local.BriefReport();
    EXPECT_LT(local.x[0], 0.0);
    EXPECT_LT(local.x[1], 0.0);

    HomotopyOptions ho;
    ho.steps = 11;  // Δλ = 0.1
    const HomotopyResult hr = SolveHomotopy(*solver, h.Family(), h.Lift(fixtures::BilinearBadStart()), ho, o);
    ASSERT_TRUE(hr.completed) << hr.final.BriefReport();
    ASSERT_EQ(hr.steps.size(), 11u);
    EXPECT_EQ(hr.steps.front().lambda, 0.0);
    EXPECT_EQ(hr.steps.back().lambda, 1.0);
    const Vec z = hr.final.x.head(2);
    std::printf("  homotopy (%zu steps):  %s at (%.4f, %.4f)\n", hr.steps.size(),
                hr.final.BriefReport().c_str(), z[0], z[1]);
    EXPECT_LT((z - fixtures::BilinearGlobal()).norm(), 1e-3) << hr.final.BriefReport();
    EXPECT_LT(original.EvalCost(z), 1e-8);
    EXPECT_LT(original.EvalCost(z), local.cost);
  }
}

TEST(MultiStart, SameSeedSameStartsAndInsideBounds) {
  const Problem p = fixtures::BilinearLeastSquares().Original();
  MultiStartOptions o;
  o.starts = 6;
  o.seed = 42;
  const auto a = SampleStarts(p, fixtures::BilinearBadStart(), o);
  const auto b = SampleStarts(p, fixtures::BilinearBadStart(), o);
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a[0], fixtures::BilinearBadStart());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], b[k]);
    EXPECT_TRUE((a[k].array() >= -3.0).all() && (a[k].array() <= 3.0).all());
  }
  o.seed = 43;
  const auto c = SampleStarts(p, fixtures::BilinearBadStart(), o);
  EXPECT_NE(a[1], c[1]);
  // The mapping of mt19937_64 to [0, 1) is our own: the first sample is the same everywhere.
  std::mt19937_64 rng(42);
  EXPECT_DOUBLE_EQ(a[1][0], -3.0 + 6.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53));
}

TEST(MultiStart, FindsTheGlobalMinimumOfTheBilinearProblem) {
  const Problem p = fixtures::BilinearLeastSquares().Original();
  for (const auto& solver : LocalNlpSolvers()) {
    MultiStartOptions o;
    o.starts = 8;
    o.seed = 3;
    SolveOptions so;
    so.max_iterations = 20000;
    const MultiStartResult r = SolveMultiStart(*solver, p, fixtures::BilinearBadStart(), o, so);
    ASSERT_TRUE(r.best.ok()) << r.best.BriefReport();
    EXPECT_EQ(r.runs.size(), 8u);
    EXPECT_LT(r.best.cost, 1e-8) << solver->name();
    EXPECT_GT(r.runs[0].cost, 1.0) << "run 0 starts at the bad start";
    // Reproducible: the same seed gives the same best run.
    const MultiStartResult again = SolveMultiStart(*solver, p, fixtures::BilinearBadStart(), o, so);
    EXPECT_EQ(again.best_index, r.best_index);
    EXPECT_EQ(again.best.x, r.best.x);
  }
}

TEST(MultiStart, CancelStopsTheDriver) {
  const fixtures::Reference ref = fixtures::BoundedRosenbrock();
  const auto solvers = LocalNlpSolvers();
  ASSERT_FALSE(solvers.empty());
  SolveOptions so;
  so.progress = [](const Progress& p) { return p.iteration < 2; };
  const MultiStartResult r = SolveMultiStart(*solvers[0], ref.problem, ref.x0, {}, so);
  EXPECT_EQ(r.best.status, SolveStatus::kCancelled);
  EXPECT_EQ(r.runs.size(), 1u);
}

TEST(Homotopy, ScheduleAndValidation) {
  HomotopyOptions o;
  o.steps = 5;
  EXPECT_EQ(HomotopySchedule(o), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  o.schedule = {0.0, 0.5, 0.4, 1.0};
  EXPECT_EQ(*o.Validate(), "homotopy.schedule[2]: expected a value greater than the previous one, got 0.400000");
  o.schedule = {0.0, 0.5};
  EXPECT_EQ(*o.Validate(), "homotopy.schedule: expected to end at 1, got 0.500000");
  o.schedule.clear();
  o.steps = 1;
  EXPECT_EQ(*o.Validate(), "homotopy.steps: expected at least 2, got 1");
}

// A stand-in backend that solves min (x − λ)² only from a warm start within 0.3 of λ, to check
// that a failed step is retried at the midpoint and the path still reaches λ = 1.
class ShortReachSolver final : public Solver {
 public:
  std::string name() const override { return "short reach"; }
  bool available() const override { return true; }
  Support Supports(const Problem&) const override { return {}; }

 private:
  void DoSolve(const Problem& p, const Vec& x0, const SolveOptions&, Result& r) const override {
    const double lambda = std::sqrt(p.EvalCost(Vec::Zero(1)));
    if (std::abs(x0[0] - lambda) > 0.3) {
      r.status = SolveStatus::kSolverError;
      r.backend_message = "too far";
      return;
    }
    r.status = SolveStatus::kSolved;
    r.x = Vec::Constant(1, lambda);
  }
};

TEST(Homotopy, HalvesFailedStepsAndWarmStarts) {
  const ProblemFamily family = [](double lambda) {
    Problem p;
    p.AddVariable("x", -1, 2);
    p.AddCost("(x - lambda)^2", [lambda](const Vec& x) { return (x[0] - lambda) * (x[0] - lambda); });
    return p;
  };
  HomotopyOptions o;
  o.schedule = {0.0, 1.0};
  const HomotopyResult r = SolveHomotopy(ShortReachSolver(), family, Vec::Zero(1), o);
  ASSERT_TRUE(r.completed) << r.final.BriefReport();
  EXPECT_NEAR(r.final.x[0], 1.0, 1e-12);
  double last = 0.0;
  bool saw_failure = false;
  for (const HomotopyStep& s : r.steps) {
    if (!s.result.ok()) {
      saw_failure = true;
      continue;
    }
    EXPECT_LE(s.lambda - last, 0.3 + 1e-12);
    last = s.lambda;
  }
  EXPECT_TRUE(saw_failure);
  // Without retries the same path stops at the first failed step.
  o.max_halvings = 0;
  const HomotopyResult stopped = SolveHomotopy(ShortReachSolver(), family, Vec::Zero(1), o);
  EXPECT_FALSE(stopped.completed);
  EXPECT_EQ(stopped.final.status, SolveStatus::kSolverError);
}

}  // namespace
}  // namespace ew::optim
