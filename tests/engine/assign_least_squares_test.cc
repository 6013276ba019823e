// The linear least-squares subproblems of thesis B eq. (2.3) (issue 15: "for fixed unknown
// entries y the problem in x is linear least squares"): the active-set solver against an
// independent solution (every active set enumerated: the convex problem's optimum is the best
// feasible equality-constrained solution), the affine forms against the residual from the
// matrices, and the alternating sweeps never raising the cost.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "assign/assignment_problem.h"
#include "assign/bounded_least_squares.h"
#include "assign/homotopy_assign.h"
#include "assign/thesis_b_problems.h"

namespace ew::assign {
namespace {

struct Inequality {
  Vec a;
  double beta;  // aᵀv ≥ β
};

// Independent solution: for every subset of the inequalities taken as equalities, the
// equality-constrained least squares through its KKT system (normal equations, a different
// algorithm than the solver's null-space steps); the best feasible one.
double EnumeratedOptimum(const Mat& A, const Vec& b, const std::vector<Inequality>& rows, Vec* best_v) {
  const int n = static_cast<int>(A.cols()), m = static_cast<int>(rows.size());
  double best = std::numeric_limits<double>::infinity();
  for (int mask = 0; mask < (1 << m); ++mask) {
    std::vector<int> act;
    for (int i = 0; i < m; ++i)
      if (mask & (1 << i)) act.push_back(i);
    const int k = static_cast<int>(act.size());
    if (k > n) continue;
    Mat K = Mat::Zero(n + k, n + k);
    Vec rhs = Vec::Zero(n + k);
    K.topLeftCorner(n, n) = A.transpose() * A;
    rhs.head(n) = -A.transpose() * b;
    for (int i = 0; i < k; ++i) {
      K.block(0, n + i, n, 1) = rows[act[i]].a;
      K.block(n + i, 0, 1, n) = rows[act[i]].a.transpose();
      rhs[n + i] = rows[act[i]].beta;
    }
    Eigen::FullPivLU<Mat> lu(K);
    if (!lu.isInvertible()) continue;
    const Vec v = lu.solve(rhs).head(n);
    bool feasible = true;
    for (const Inequality& r : rows) feasible = feasible && r.a.dot(v) >= r.beta - 1e-9;
    if (!feasible) continue;
    const double c = (A * v + b).squaredNorm();
    if (c < best) {
      best = c;
      if (best_v) *best_v = v;
    }
  }
  return best;
}

TEST(AssignLeastSquares, ActiveSetMatchesEnumeratedActiveSets) {
  // 200 random problems: 4 variables, 6 residuals, box bounds and two general rows (one
  // two-sided), from feasible starts; the cost must equal the enumerated optimum to 1e-9 and
  // the point must be feasible.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  int with_active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4, m = 6;
    Mat A(m, n);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = g(rng);
    Vec b(m);
    for (int i = 0; i < m; ++i) b[i] = 3 * g(rng);
    const Vec lo = Vec::Constant(n, -1.0), hi = Vec::Constant(n, 1.0);
    Mat C(2, n);
    for (int j = 0; j < n; ++j) {
      C(0, j) = 1.0;
      C(1, j) = g(rng);
    }
    Vec clo(2), chi(2);
    clo << -std::numeric_limits<double>::infinity(), -0.5;
    chi << 1.0, 0.5;
    const Vec start = Vec::Zero(n);  // feasible
    const BoundedLeastSquaresResult r = SolveBoundedLeastSquares(A, b, lo, hi, C, clo, chi, start);
    std::vector<Inequality> rows;
    for (int j = 0; j < n; ++j) {
      rows.push_back({Vec::Unit(n, j), lo[j]});
      rows.push_back({-Vec::Unit(n, j), -hi[j]});
    }
    rows.push_back({-C.row(0).transpose(), -chi[0]});
    rows.push_back({C.row(1).transpose(), clo[1]});
    rows.push_back({-C.row(1).transpose(), -chi[1]});
    Vec v_ref;
    const double ref = EnumeratedOptimum(A, b, rows, &v_ref);
    ASSERT_TRUE(r.converged) << trial << ": " << r.message;
    EXPECT_NEAR(r.cost, ref, 1e-9 * std::max(1.0, ref)) << trial;
    EXPECT_LE((r.v - v_ref).lpNorm<Eigen::Infinity>(), 1e-6) << trial;  // A has full column rank
    for (const Inequality& row : rows) EXPECT_GE(row.a.dot(r.v), row.beta - 1e-12) << trial;
    with_active += (A * r.v + b).squaredNorm() > (A * A.colPivHouseholderQr().solve(-b) + b).squaredNorm() + 1e-9;
  }
  EXPECT_GT(with_active, 100);  // most trials have active constraints (the test is not vacuous)
}

TEST(AssignLeastSquares, RankDeficientGivesTheNearestOptimum) {
  // ‖v1 + v2 − 2‖² has the line v1 + v2 = 2 of optima; without active bounds the step of least
  // length from the start (0, 1) ends at (0.5, 1.5). With v2 ≤ 1.2 the optimum is v = (0.8, 1.2).
  Mat A(1, 2);
  A << 1, 1;
  Vec b(1);
  b << -2;
  const Vec inf = Vec::Constant(2, std::numeric_limits<double>::infinity());
  const Mat C0(0, 2);
  const Vec e;
  BoundedLeastSquaresResult r = SolveBoundedLeastSquares(A, b, -inf, inf, C0, e, e, Vec::Unit(2, 1));
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.v[0], 0.5, 1e-12);
  EXPECT_NEAR(r.v[1], 1.5, 1e-12);
  Vec hi = inf;
  hi[1] = 1.2;
  r = SolveBoundedLeastSquares(A, b, -inf, hi, C0, e, e, Vec::Unit(2, 1));
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.cost, 0.0, 1e-20);
  EXPECT_LE(r.v[1], 1.2);
  EXPECT_NEAR(r.v[0] + r.v[1], 2.0, 1e-12);
}

TEST(AssignLeastSquares, ViolatedRowOfAnInfeasibleStartIsNotViolatedMore) {
  // v1 + v2 ≤ 1 violated by the start (2, 2); min ‖v − (3, 3)‖² would go further out. The
  // result keeps v1 + v2 ≤ 4 (the start's value) and reaches it.
  const Mat A = Mat::Identity(2, 2);
  Vec b(2);
  b << -3, -3;
  const Vec lo = Vec::Zero(2), hi = Vec::Constant(2, 10.0);
  Mat C(1, 2);
  C << 1, 1;
  Vec clo(1), chi(1);
  clo << -std::numeric_limits<double>::infinity();
  chi << 1.0;
  const BoundedLeastSquaresResult r = SolveBoundedLeastSquares(A, b, lo, hi, C, clo, chi, Vec::Constant(2, 2.0));
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.v[0] + r.v[1], 4.0, 1e-12);
  EXPECT_NEAR(r.v[0], 2.0, 1e-12);
}

TEST(AssignLeastSquares, BlockSolvesLowerTheCostOfTheThesisProblems) {
  // On each of the four problems from 5 random starts: x | y and y | x never raise the scaled
  // cost (from feasible starts), stay within the bounds, and agree with the residual formed from
  // the matrices; an x | y solve is optimal: no random feasible perturbation of x does better.
  std::vector<AssignmentSpec> specs = {FiveDofPartial(), Feeder(), AuxiliaryExample1(true), AuxiliaryExample2()};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const AssignmentSpec& s : specs) {
    const AssignmentProblem p(s);
    const double rho2 = p.residual_scale() * p.residual_scale();
    const Vec lo = p.base().lower_bounds(), hi = p.base().upper_bounds();
    for (int k = 0; k < 5; ++k) {
      Vec z = p.DefaultStart();
      for (int i = 0; i < z.size(); ++i) z[i] = lo[i] + (hi[i] - lo[i]) * u01(rng);
      if (p.BoundsViolation(z) > 0) z.head(p.nx()) *= 0.0;  // Example 1's total mass: x = 0 is feasible
      ASSERT_LE(p.BoundsViolation(z), 0.0);
      const double c0 = p.ScaledCost(z);
      EXPECT_NEAR(c0 * rho2, p.Residual(z) + p.Penalty(z), 1e-9 * (c0 * rho2));
      const Vec zx = p.SolveXGivenY(z);
      const Vec zy = p.SolveYGivenX(zx);
      EXPECT_LE(p.ScaledCost(zx), c0 * (1 + 1e-12));
      EXPECT_LE(p.ScaledCost(zy), p.ScaledCost(zx) * (1 + 1e-12));
      EXPECT_LE(p.BoundsViolation(zy), 1e-9);
      EXPECT_EQ((zx.tail(p.ny()) - z.tail(p.ny())).norm(), 0.0);  // y held
      for (int t = 0; t < 20; ++t) {
        Vec zp = zx;
        for (int r = 0; r < p.nx(); ++r)
          zp[r] = std::clamp(zx[r] + 0.02 * (hi[r] - lo[r]) * (u01(rng) - 0.5), lo[r], hi[r]);
        if (p.BoundsViolation(zp) > 0) continue;
        EXPECT_GE(p.ScaledCost(zp), p.ScaledCost(zx) * (1 - 1e-9));
      }
      int done = 0;
      const Vec za = p.AlternatingLeastSquares(z, 5, 1e-6, 0.0, &done);
      EXPECT_GE(done, 1);
      EXPECT_LE(p.ScaledCost(za), p.ScaledCost(zy) * (1 + 1e-12));
    }
  }
}

TEST(AssignLeastSquares, AlternatingPolishOnTheExactProblems) {
  // The 5-dof problem from the default start: the SLSQP polish ends at 4.0e-17 N², the
  // alternating sweeps after it at 3.9e-21 N² (rounding of terms of 1e5 N per unit amplitude);
  // the frequencies and bounds stay as asserted in assign_partial_test.cc. Without the sweeps the
  // result is the one before (polish_ls_sweeps = 0).
  const AssignmentSpec s = FiveDofPartial();
  AssignOptions with, without;
  without.polish_ls_sweeps = 0;
  const AssignOutcome a = SolveAssignment(s, with), b = SolveAssignment(s, without);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  std::printf("5-dof default start: residual %.4g N^2 with the alternating polish, %.4g without\n", a.residual,
              b.residual);
  EXPECT_NE(a.message.find("alternating least squares"), std::string::npos) << a.message;
  EXPECT_LE(a.residual, 1e-19);
  EXPECT_LT(a.residual, 1e-2 * b.residual);
  const AssignmentProblem p(s);
  EXPECT_LE(p.BoundsViolation(a.z), 1e-9);
}

}  // namespace
}  // namespace ew::assign
