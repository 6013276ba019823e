// optim::FeasibilityLineSearch (thesis A §5-3, figure 5-4) where feasibility is a threshold or the
// sub-level set of a unimodal function, so that the boundary x* is known: the exact sequence of
// Table 5-1's dichotomous search (ending at 4.203125), the accuracy bound
// 0 ≤ x* − x_f < δ·max(1, 1/λ − 1) for λ = 0.5 and golden over many x*, the upper bound, and the
// failure statuses (infeasible start, iteration limit, stop, invalid input).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "optim/line_search.h"

namespace ew::optim {
namespace {

constexpr double kGolden = 0.6180339887498949;

struct Trace {
  std::vector<double> evaluated;
  std::vector<LinePoint> steps;
};

LineSearchResult Search(double start, const LineSearchOptions& o, Trace& trace, auto feasible) {
  return FeasibilityLineSearch(
      start, o,
      [&](int, double x) {
        trace.evaluated.push_back(x);
        return feasible(x) ? LineVerdict::kFeasible : LineVerdict::kInfeasible;
      },
      [&](const LinePoint& p) {
        trace.steps.push_back(p);
        return true;
      });
}

TEST(LineSearch, Table5_1DichotomousSequence) {
  // Start 1, s(0) = 5, λ = 0.5, δ = 0.1, feasible up to 4.21 (the thesis's ωb* ≈ 4.2).
  LineSearchOptions o;
  Trace t;
  const LineSearchResult r = Search(1.0, o, t, [](double x) { return x <= 4.21; });
  ASSERT_EQ(r.status, LineSearchStatus::kConverged) << r.message;
  EXPECT_EQ(r.x, 4.203125);
  EXPECT_EQ(r.step, 0.078125);
  EXPECT_EQ(r.iterations, 10);
  EXPECT_EQ(r.evaluations, 8);
  const std::vector<double> xs = {1, 6, 3.5, 6, 4.75, 4.125, 4.75, 4.4375, 4.28125, 4.203125};
  const std::vector<double> ss = {5, 5, 2.5, 2.5, 1.25, 0.625, 0.625, 0.3125, 0.15625, 0.078125};
  const std::vector<bool> reused = {false, false, false, true, false, false, true, false, false, false};
  ASSERT_EQ(t.steps.size(), xs.size());
  for (size_t k = 0; k < xs.size(); ++k) {
    EXPECT_EQ(t.steps[k].k, static_cast<int>(k));
    EXPECT_EQ(t.steps[k].x, xs[k]) << k;
    EXPECT_EQ(t.steps[k].step, ss[k]) << k;
    EXPECT_EQ(t.steps[k].reused, reused[k]) << k;
    EXPECT_EQ(t.steps[k].feasible, xs[k] <= 4.21) << k;
  }
  // Never evaluated twice at the same x.
  std::vector<double> e = t.evaluated;
  std::sort(e.begin(), e.end());
  EXPECT_EQ(std::adjacent_find(e.begin(), e.end()), e.end());
}

TEST(LineSearch, UnimodalSublevelSetBoundaryWithinTheStatedBound) {
  // f(x) = (x − c)² is unimodal; {f ≤ r²} = [c − r, c + r] and the search from c finds c + r.
  // When it stops, the step s < δ that led to the last x was either refused (x* < x_f + s) or
  // taken after x_f − s + s/λ was refused: x* − x_f < δ·max(1, 1/λ − 1).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> radius(0.05, 40.0);
  for (const double lambda : {0.5, kGolden}) {
    for (int trial = 0; trial < 200; ++trial) {
      const double c = 2.0, r = radius(rng), x_star = c + r;
      LineSearchOptions o;
      o.lambda = lambda;
      o.delta = 0.01;
      o.max_iterations = 1000;
      Trace t;
      const LineSearchResult res = Search(c, o, t, [&](double x) { return (x - c) * (x - c) <= r * r; });
      ASSERT_EQ(res.status, LineSearchStatus::kConverged) << res.message;
      EXPECT_LE(res.x, x_star);
      EXPECT_LT(x_star - res.x, o.delta * std::max(1.0, 1.0 / lambda - 1.0)) << "λ " << lambda << ", r " << r;
    }
  }
}

TEST(LineSearch, UpperBoundIsInfeasibleWithoutEvaluation) {
  LineSearchOptions o;
  o.upper = 5.0;
  o.delta = 0.01;
  Trace t;
  const LineSearchResult r = Search(1.0, o, t, [](double) { return true; });
  ASSERT_EQ(r.status, LineSearchStatus::kConverged);
  for (double x : t.evaluated) EXPECT_LE(x, 5.0);
  EXPECT_LE(r.x, 5.0);
  EXPECT_LT(5.0 - r.x, o.delta);
  EXPECT_TRUE(t.steps[1].reused);  // 6 > upper
  EXPECT_FALSE(t.steps[1].feasible);
}

TEST(LineSearch, InfeasibleStart) {
  Trace t;
  const LineSearchResult r = Search(1.0, {}, t, [](double) { return false; });
  EXPECT_EQ(r.status, LineSearchStatus::kInfeasibleStart);
  EXPECT_EQ(r.message, "the start 1 is infeasible");
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_TRUE(t.steps.empty());  // on_step is not called for it
  EXPECT_TRUE(std::isnan(r.x));
}

TEST(LineSearch, IterationLimit) {
  LineSearchOptions o;
  o.max_iterations = 3;
  Trace t;
  const LineSearchResult r = Search(1.0, o, t, [](double x) { return x <= 4.21; });
  EXPECT_EQ(r.status, LineSearchStatus::kIterationLimit);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_EQ(r.x, 3.5);  // 1, 6 (refused), 3.5
  EXPECT_EQ(r.step, 2.5);
  EXPECT_EQ(r.message, "max_iterations = 3 reached with step 2.5");
  EXPECT_STREQ(ToString(r.status), "iteration limit");
}

TEST(LineSearch, StopFromEitherCallback) {
  LineSearchOptions o;
  // evaluate stops at k = 2: steps 0 and 1 finished.
  LineSearchResult r = FeasibilityLineSearch(
      1.0, o, [](int k, double x) { return k == 2 ? LineVerdict::kStop : x <= 4.21 ? LineVerdict::kFeasible : LineVerdict::kInfeasible; },
      [](const LinePoint&) { return true; });
  EXPECT_EQ(r.status, LineSearchStatus::kStopped);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.x, 1.0);
  // on_step stops after step 1: two steps finished.
  int calls = 0;
  r = FeasibilityLineSearch(
      1.0, o, [](int, double x) { return x <= 4.21 ? LineVerdict::kFeasible : LineVerdict::kInfeasible; },
      [&](const LinePoint& p) {
        ++calls;
        return p.k < 1;
      });
  EXPECT_EQ(r.status, LineSearchStatus::kStopped);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(calls, 2);
  EXPECT_TRUE(r.message.empty());
}

TEST(LineSearch, InvalidInputNamesTheOption) {
  int calls = 0;
  const auto evaluate = [&](int, double) {
    ++calls;
    return LineVerdict::kFeasible;
  };
  const auto on_step = [](const LinePoint&) { return true; };
  LineSearchOptions o;
  LineSearchResult r = FeasibilityLineSearch(std::nan(""), o, evaluate, on_step);
  EXPECT_EQ(r.status, LineSearchStatus::kInvalidInput);
  EXPECT_EQ(r.message, "line_search start: expected a finite number <= upper = inf, got nan");
  o.upper = 2.0;
  r = FeasibilityLineSearch(3.0, o, evaluate, on_step);
  EXPECT_EQ(r.message, "line_search start: expected a finite number <= upper = 2, got 3");
  o = {};
  o.lambda = 1.0;
  r = FeasibilityLineSearch(1.0, o, evaluate, on_step);
  EXPECT_EQ(r.message, "line_search.lambda: expected a number in (0, 1), got 1");
  o = {};
  o.step0 = INFINITY;
  EXPECT_EQ(o.Validate().value_or(""), "line_search.step0: expected a finite positive number, got inf");
  o = {};
  o.delta = std::nan("");
  EXPECT_EQ(o.Validate().value_or(""), "line_search.delta: expected a finite positive number, got nan");
  o = {};
  o.max_iterations = 0;
  EXPECT_EQ(o.Validate().value_or(""), "line_search.max_iterations: expected a positive integer, got 0");
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(LineSearchOptions{}.Validate());
}

}  // namespace
}  // namespace ew::optim
