// optim::FindMonotoneBound on monotone predicates with known boundaries: x³ ≤ 2 (largest x,
// 2^(1/3)), e^(−x) ≤ 0.1 (smallest x, ln 10), the CSO set-up (steps of 0.1 %, 1e-13); and its
// failure statuses (never holds at the limit or within the bracketing cap, bisection cap, invalid
// input).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "optim/bisection.h"

namespace ew::optim {
namespace {

TEST(Bisection, LargestXWithCubeAtMostTwo) {
  MonotoneBoundOptions o;
  o.limit = 1e-3;
  o.factor = 0.5;
  o.relative_tolerance = 1e-12;
  std::vector<double> tried;
  const auto holds = [&](double x) {
    tried.push_back(x);
    return x * x * x <= 2.0;
  };
  const BisectionResult r = FindMonotoneBound(4.0, o, holds);
  ASSERT_EQ(r.status, BisectionStatus::kConverged) << r.message;
  EXPECT_TRUE(r.found());
  EXPECT_TRUE(r.message.empty());
  const double root = std::cbrt(2.0);
  EXPECT_LE(r.value, root);  // the value returned always holds
  EXPECT_GE(r.failing, root);
  EXPECT_LE(r.failing - r.value, 1e-12 * r.failing);
  EXPECT_NEAR(r.value, root, 2e-12);
  // Bracketing: 4 is not evaluated; 2 fails, 1 holds; then bisection of [1, 2] down to a width of
  // 1e-12·x_fail ≈ 1.26e-12: 2^−40 ≤ 1.26e-12 < 2^−39, so 40 halvings.
  ASSERT_GE(tried.size(), 2u);
  EXPECT_EQ(tried[0], 2.0);
  EXPECT_EQ(tried[1], 1.0);
  EXPECT_EQ(tried[2], 1.5);
  EXPECT_EQ(r.evaluations, 42);
  EXPECT_EQ(static_cast<int>(tried.size()), r.evaluations);
}

TEST(Bisection, SmallestXWithDecayBelowATenth) {
  MonotoneBoundOptions o;
  o.limit = 100.0;
  o.factor = 2.0;  // upwards
  const BisectionResult r = FindMonotoneBound(0.5, o, [](double x) { return std::exp(-x) <= 0.1; });
  ASSERT_EQ(r.status, BisectionStatus::kConverged) << r.message;
  const double root = std::log(10.0);
  EXPECT_GE(r.value, root);
  EXPECT_LE(r.failing, root);
  EXPECT_NEAR(r.value, root, 1e-11);
}

TEST(Bisection, CsoSetUpOneStepBelowASlightlyInfeasibleOptimum) {
  // RestoreFeasibility's options: a start 0.05 % above the boundary is bracketed by the first
  // 0.1 % step and bisected to 1e-13 relative.
  const MonotoneBoundOptions o{.limit = 1e-2, .factor = 0.999, .max_bracket_steps = 60,
                               .relative_tolerance = 1e-13, .max_bisections = 60};
  const double start = 4.2, boundary = start / 1.0005;
  const BisectionResult r = FindMonotoneBound(start, o, [&](double x) { return x <= boundary; });
  ASSERT_EQ(r.status, BisectionStatus::kConverged) << r.message;
  EXPECT_LE(r.value, boundary);
  EXPECT_LE(boundary - r.value, 1e-13 * start);
}

TEST(Bisection, StartBeyondTheLimitMovesToTheLimitFirst) {
  MonotoneBoundOptions o;
  o.limit = 1.0;
  o.factor = 0.5;
  std::vector<double> tried;
  const BisectionResult r = FindMonotoneBound(0.8, o, [&](double x) {
    tried.push_back(x);
    return true;
  });
  EXPECT_TRUE(r.found());
  ASSERT_FALSE(tried.empty());
  EXPECT_EQ(tried[0], 1.0);
}

TEST(Bisection, NeverHoldsAtTheLimit) {
  MonotoneBoundOptions o;
  o.limit = 0.25;
  o.factor = 0.5;
  const BisectionResult r = FindMonotoneBound(2.0, o, [](double) { return false; });
  EXPECT_EQ(r.status, BisectionStatus::kNeverHolds);
  EXPECT_FALSE(r.found());
  EXPECT_TRUE(std::isnan(r.value));
  EXPECT_EQ(r.evaluations, 3);  // 1, 0.5, 0.25
  EXPECT_EQ(r.message, "the predicate does not hold at the limit 0.25 (start 2)");
  EXPECT_STREQ(ToString(r.status), "predicate never holds");
}

TEST(Bisection, NeverHoldsWithinTheBracketingCap) {
  // 60 steps of 0.1 % from 2 reach 2·0.999^60 ≈ 1.88, not the boundary at 1.
  const MonotoneBoundOptions o{.limit = 1e-2, .factor = 0.999, .max_bracket_steps = 60};
  const BisectionResult r = FindMonotoneBound(2.0, o, [](double x) { return x <= 1.0; });
  EXPECT_EQ(r.status, BisectionStatus::kNeverHolds);
  EXPECT_EQ(r.evaluations, 60);
  EXPECT_NEAR(r.failing, 2.0 * std::pow(0.999, 60), 1e-12);
  EXPECT_EQ(r.message.rfind("the predicate does not hold within max_bracket_steps = 60 steps of factor 0.999 from 2", 0), 0u)
      << r.message;
}

TEST(Bisection, BisectionCapReturnsAHoldingValue) {
  MonotoneBoundOptions o;
  o.limit = 1e-3;
  o.factor = 0.5;
  o.max_bisections = 3;
  const BisectionResult r = FindMonotoneBound(4.0, o, [](double x) { return x * x * x <= 2.0; });
  EXPECT_EQ(r.status, BisectionStatus::kIterationLimit);
  EXPECT_TRUE(r.found());
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_EQ(r.value, 1.25);  // [1, 2] → 1.5 fails → 1.25 holds → 1.375 fails
  EXPECT_EQ(r.failing, 1.375);
  EXPECT_EQ(r.message, "max_bisections = 3 reached with the bracket [1.25, 1.375]");
}

TEST(Bisection, InvalidInputNamesTheOption) {
  int calls = 0;
  const auto count = [&](double) { return ++calls > 0; };
  MonotoneBoundOptions o;
  o.limit = 1.0;
  BisectionResult r = FindMonotoneBound(std::nan(""), o, count);
  EXPECT_EQ(r.status, BisectionStatus::kInvalidInput);
  EXPECT_EQ(r.message, "bisection start: expected a finite positive number, got nan");
  r = FindMonotoneBound(-1.0, o, count);
  EXPECT_EQ(r.message, "bisection start: expected a finite positive number, got -1");
  o.factor = 1.0;
  r = FindMonotoneBound(2.0, o, count);
  EXPECT_EQ(r.message, "bisection.factor: expected a finite positive number other than 1, got 1");
  o.factor = 0.5;
  o.limit = INFINITY;
  EXPECT_EQ(o.Validate().value_or(""), "bisection.limit: expected a finite positive number, got inf");
  o.limit = 1.0;
  o.relative_tolerance = std::nan("");
  EXPECT_EQ(o.Validate().value_or(""), "bisection.relative_tolerance: expected a finite number >= 0, got nan");
  o.relative_tolerance = 1e-12;
  o.max_bracket_steps = 0;
  EXPECT_EQ(o.Validate().value_or(""), "bisection.max_bracket_steps: expected a positive integer, got 0");
  EXPECT_EQ(calls, 0);
  // The default limit 0 is not valid: the caller states the admissible range.
  EXPECT_TRUE(MonotoneBoundOptions{}.Validate());
}

}  // namespace
}  // namespace ew::optim
