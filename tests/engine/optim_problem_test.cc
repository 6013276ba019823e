// Bad input becomes status "invalid input" with a message naming the field (exact text), the
// derivative checker, central differences and cancel through the progress callback.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "optim/csdp_solver.h"
#include "optim/derivatives.h"
#include "optim/ipopt_solver.h"
#include "optim/nlopt_solver.h"
#include "optim/reference_problems.h"

namespace ew::optim {
namespace {

// Every available backend must reject the same bad input with the same message.
void ExpectInvalidEverywhere(const Problem& p, const Vec& x0, const std::string& message) {
  for (const auto& solver : AllSolvers()) {
    if (!solver->available()) continue;
    const Result r = solver->Solve(p, x0);
    EXPECT_EQ(r.status, SolveStatus::kInvalidInput) << solver->name() << ": " << r.BriefReport();
    EXPECT_EQ(r.backend_message, message) << solver->name();
  }
}

TEST(OptimBadInput, LowerBoundAboveUpperBound) {
  fixtures::Reference ref = fixtures::BoundedRosenbrock();
  ref.problem.SetBounds(1, 2.0, 1.0);
  ExpectInvalidEverywhere(ref.problem, ref.x0,
                          "variables[1] \"y\": expected lower bound <= upper bound, got lower 2 > upper 1");
}

TEST(OptimBadInput, NanStart) {
  const fixtures::Reference ref = fixtures::Hs071();
  Vec x0 = ref.x0;
  x0[2] = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalidEverywhere(ref.problem, x0, "x0[2] \"x3\": expected a finite number, got nan");
}

TEST(OptimBadInput, StartOfWrongSize) {
  const fixtures::Reference ref = fixtures::Hs071();
  ExpectInvalidEverywhere(ref.problem, Vec::Ones(3), "x0: expected 4 values, got 3");
}

TEST(OptimBadInput, JacobianOfWrongSize) {
  fixtures::Reference ref = fixtures::Hs071();
  NonlinearConstraint c = ref.problem.constraints()[0];
  c.name = "short Jacobian";
  c.jacobian = [](const Vec& x, Vec& v) { v = x.head(3); };  // 3 values for 8 declared nonzeros
  ref.problem.AddConstraint(c);
  ExpectInvalidEverywhere(
      ref.problem, ref.x0,
      "constraints[1] \"short Jacobian\" Jacobian: expected 8 values (one per declared nonzero), got 3");
}

TEST(OptimBadInput, JacobianPatternOutOfRange) {
  fixtures::Reference ref = fixtures::Hs071();
  NonlinearConstraint c = ref.problem.constraints()[0];
  c.pattern[7] = {1, 4};
  ref.problem.AddConstraint(c);
  ExpectInvalidEverywhere(ref.problem, ref.x0,
                          "constraints[1] \"product and sphere\" Jacobian pattern[7]: expected row in "
                          "[0,2) and column in [0,4), got (1,4)");
}

TEST(OptimBadInput, LinearConstraintOfWrongWidth) {
  fixtures::Reference ref = fixtures::ConvexQp();
  ref.problem.AddLinearInequality("wide", Mat::Ones(1, 3), Vec::Ones(1));
  ExpectInvalidEverywhere(ref.problem, ref.x0,
                          "linear_constraints[1] \"wide\" A: expected 2 columns, got 3");
}

TEST(OptimBadInput, CostNotFiniteAtStart) {
  Problem p;
  p.AddVariable("x", -1, 1);
  p.AddCost("log", [](const Vec& x) { return std::log(x[0]); });
  ExpectInvalidEverywhere(p, Vec::Constant(1, -0.5), "costs[0] \"log\" at x0: expected a finite value, got nan");
}

TEST(OptimBadInput, CentralDifferenceFallbackIsChecked) {
  Problem p;
  p.AddVariable("x", 0, 1);
  p.AddCost("sqrt", [](const Vec& x) { return std::sqrt(x[0]); });  // no gradient: fallback
  ExpectInvalidEverywhere(p, Vec::Zero(1),
                          "costs[0] \"sqrt\" central-difference gradient at x0: expected finite "
                          "values, got a non-finite entry (x0 too close to the edge of the cost's "
                          "domain?)");
}

TEST(OptimBadInput, UnsymmetricLmi) {
  fixtures::Reference ref = fixtures::LyapunovLmi();
  LinearMatrixInequality lmi = ref.problem.lmis()[0];
  lmi.name = "skew";
  lmi.F[0](0, 1) += 1.0;
  ref.problem.AddLmi(lmi);
  ExpectInvalidEverywhere(ref.problem, ref.x0, "lmis[1] \"skew\" F[0]: expected a symmetric matrix, got an unsymmetric one");
}

TEST(OptimBadInput, LeastSquaresJacobianOfWrongShape) {
  fixtures::Reference ref = fixtures::BoundedRosenbrock();
  ref.problem.AddLeastSquaresCost(
      "wrong shape", 1, [](const Vec& x, Vec& r) { r[0] = x[0]; },
      [](const Vec&, Mat& J) { J = Mat::Ones(2, 2); });
  ExpectInvalidEverywhere(ref.problem, ref.x0,
                          "least_squares[1] \"wrong shape\" Jacobian: expected 1x2 matrix, got 2x2");
}

TEST(OptimBadInput, OptionsNameTheOption) {
  SolveOptions o;
  o.max_iterations = 0;
  const fixtures::Reference ref = fixtures::ConvexQp();
  const Result r = NloptSolver(NloptAlgorithm::kSlsqp).Solve(ref.problem, ref.x0, o);
  EXPECT_EQ(r.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(r.backend_message, "options.max_iterations: expected a positive number, got 0");
}

TEST(OptimBadInput, ThrowingUserFunctionIsASolverErrorNotACrash) {
  Problem p;
  p.AddVariable("x", -1, 1);
  int calls = 0;
  p.AddCost("throws later", [&calls](const Vec& x) {
    if (++calls > 3) throw std::runtime_error("model evaluation failed");
    return x[0] * x[0];
  });
  for (const auto& solver : AllSolvers()) {
    if (!solver->available() || !solver->Supports(p)) continue;
    calls = 0;
    const Result r = solver->Solve(p, Vec::Constant(1, 0.5));
    EXPECT_EQ(r.status, SolveStatus::kSolverError) << solver->name();
    EXPECT_NE(r.backend_message.find("model evaluation failed"), std::string::npos)
        << solver->name() << ": " << r.backend_message;
  }
}

TEST(Derivatives, CheckerAcceptsHs071AndFlagsAWrongGradient) {
  const fixtures::Reference ref = fixtures::Hs071();
  const Vec x = Eigen::Vector4d(1.3, 4.2, 3.7, 1.9);
  const DerivativeCheck good = CheckDerivatives(ref.problem, x);
  EXPECT_TRUE(good.ok) << good.Report();
  EXPECT_LT(good.max_relative_error, 1e-7);

  Problem bad = ref.problem;
  bad.AddCost(
      "x1^2 with a wrong gradient", [](const Vec& x) { return x[0] * x[0]; },
      [](const Vec& x, Vec& g) { g[0] = 3 * x[0]; });
  const DerivativeCheck check = CheckDerivatives(bad, x);
  EXPECT_FALSE(check.ok);
  ASSERT_EQ(check.mismatches.size(), 1u) << check.Report();
  EXPECT_EQ(check.mismatches[0].where, "cost \"x1^2 with a wrong gradient\" gradient[0]");
  EXPECT_NEAR(check.mismatches[0].numeric, 2.6, 1e-8);
}

TEST(Derivatives, CentralDifferenceFallbackSolvesHs071) {
  // HS071 without any analytic derivative: gradient and Jacobian by central differences.
  fixtures::Reference ref = fixtures::Hs071();
  Problem p;
  for (const Variable& v : ref.problem.variables()) p.AddVariable(v.name, v.lower, v.upper);
  p.AddCost("no gradient", ref.problem.costs()[0].value);
  const NonlinearConstraint& c = ref.problem.constraints()[0];
  p.AddConstraint("no Jacobian", c.lower, c.upper, c.values);
  for (const auto& solver : AllSolvers()) {
    if (!solver->available() || !solver->Supports(p)) continue;
    const Result r = solver->Solve(p, ref.x0);
    ASSERT_TRUE(r.ok()) << r.BriefReport();
    // Central differences have error ~ε^(2/3) ≈ 4e-11 relative: the optimum keeps ~7 digits.
    EXPECT_NEAR(r.cost, ref.f_star, 1e-6 * ref.f_star) << r.BriefReport();
  }
}

TEST(Derivatives, CentralDifferenceGradientIsAccurate) {
  const ScalarFn f = [](const Vec& x) { return std::sin(x[0]) * std::exp(x[1]); };
  const Vec x = Eigen::Vector2d(0.7, -0.3);
  const Vec g = CentralDifferenceGradient(f, x);
  EXPECT_NEAR(g[0], std::cos(0.7) * std::exp(-0.3), 1e-9);
  EXPECT_NEAR(g[1], std::sin(0.7) * std::exp(-0.3), 1e-9);
}

// Cancel: the callback asks to stop at iteration 3; every backend must return "cancelled"
// promptly (within a few more iterations or evaluations).
TEST(OptimCancel, CallbackStopsEveryBackend) {
  const fixtures::Reference ref = fixtures::BoundedRosenbrock();
  for (const auto& solver : AllSolvers()) {
    if (!solver->available() || !solver->Supports(ref.problem)) continue;
    int calls = 0, last_iteration = -1;
    SolveOptions o;
    o.progress = [&](const Progress& p) {
      ++calls;
      last_iteration = p.iteration;
      EXPECT_TRUE(std::isfinite(p.cost));
      EXPECT_GE(p.infeasibility, 0.0);
      return p.iteration < 3;
    };
    const Result r = solver->Solve(ref.problem, ref.x0, o);
    EXPECT_EQ(r.status, SolveStatus::kCancelled) << solver->name() << ": " << r.BriefReport();
    EXPECT_EQ(last_iteration, 3) << solver->name() << ": the callback ran after it asked to stop";
    EXPECT_LE(r.function_evaluations, 10) << solver->name();
  }
}

TEST(OptimCancel, CsdpHonoursAStopRequestedAtTheStart) {
  CsdpSolver csdp;
  ASSERT_TRUE(csdp.available()) << "CSDP is compiled into every build (EIGENWORK_HAVE_CSDP)";
  const fixtures::Reference ref = fixtures::LyapunovLmi();
  SolveOptions o;
  o.progress = [](const Progress&) { return false; };
  const Result r = csdp.Solve(ref.problem, ref.x0, o);
  EXPECT_EQ(r.status, SolveStatus::kCancelled) << r.BriefReport();
}

TEST(OptimCancel, CsdpStopsMidSolveThroughUserExit) {
  CsdpSolver csdp;
  ASSERT_TRUE(csdp.available()) << "CSDP is compiled into every build (EIGENWORK_HAVE_CSDP)";
  const fixtures::Reference ref = fixtures::LyapunovLmi();
  int last_iteration = -1;
  SolveOptions o;
  o.progress = [&](const Progress& p) {
    last_iteration = p.iteration;
    return p.iteration < 3;
  };
  const Result r = csdp.Solve(ref.problem, ref.x0, o);
  EXPECT_EQ(r.status, SolveStatus::kCancelled) << r.BriefReport();
  EXPECT_EQ(last_iteration, 3);
  EXPECT_EQ(r.iterations, 3);
}

TEST(OptimProgress, CsdpReportsEveryIteration) {
  CsdpSolver csdp;
  ASSERT_TRUE(csdp.available()) << "CSDP is compiled into every build (EIGENWORK_HAVE_CSDP)";
  const fixtures::Reference ref = fixtures::LyapunovLmi();
  std::vector<Progress> log;
  SolveOptions o;
  o.progress = [&](const Progress& p) {
    log.push_back(p);
    return true;
  };
  const Result r = csdp.Solve(ref.problem, ref.x0, o);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  ASSERT_GT(r.iterations, 3);
  ASSERT_EQ(static_cast<int>(log.size()), r.iterations + 1);  // the start, then each iteration
  for (size_t i = 0; i < log.size(); ++i) EXPECT_EQ(log[i].iteration, static_cast<int>(i));
  EXPECT_NEAR(log.back().cost, ref.f_star, 1e-5 * ref.f_star);
}

TEST(OptimLimits, IterationLimitIsAStatus) {
  const fixtures::Reference ref = fixtures::Hs071();
  for (const auto& solver : AllSolvers()) {
    if (!solver->available() || !solver->Supports(ref.problem)) continue;
    SolveOptions o;
    o.max_iterations = 3;  // Ipopt iterations; NLopt evaluations
    const Result r = solver->Solve(ref.problem, ref.x0, o);
    EXPECT_EQ(r.status, SolveStatus::kIterationLimit) << r.BriefReport();
    EXPECT_EQ(r.x.size(), 4);
    EXPECT_TRUE(std::isfinite(r.cost)) << r.BriefReport();
  }
}

TEST(OptimProgress, IpoptReportsEveryIteration) {
  IpoptSolver ipopt;
  if (!ipopt.available()) GTEST_SKIP();
  const fixtures::Reference ref = fixtures::Hs071();
  std::vector<Progress> log;
  SolveOptions o;
  o.progress = [&](const Progress& p) {
    log.push_back(p);
    return true;
  };
  const Result r = ipopt.Solve(ref.problem, ref.x0, o);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  ASSERT_EQ(static_cast<int>(log.size()), r.iterations + 1);  // iterations 0 … N
  EXPECT_NEAR(log.back().cost, ref.f_star, 1e-6);
  EXPECT_LT(log.back().infeasibility, 1e-6);
}

}  // namespace
}  // namespace ew::optim
