// The pieces of thesis B §7.3 on their own: the active partial assignment (no spill-over, the
// assignment equation, independence of scalings), Algorithm 1's initial R (7.18)-(7.19) and
// Algorithm 2's optimum (the trace of the embedding = twice the nuclear norm), and the 30-dof
// example of §7.4.2 at one N_B.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "hybrid/hybrid_pipelines.h"
#include "hybrid/thesis_b_hybrid.h"

namespace ew::hybrid {
namespace {

TEST(HybridActive, NoSpilloverOnARandomChain) {
  // A 6-dof chain with arbitrary masses, two actuators on dofs 2 and 5, two targets.
  HybridSpec s = ThirtyDof(2);
  const int n = 6;
  s.M = s.M.topLeftCorner(n, n).eval();
  s.K = s.K.topLeftCorner(n, n).eval();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 2);
  B(2, 0) = 1;
  B(5, 1) = 1;
  Eigen::VectorXd u1(n), u2(n);
  u1 << 1, -0.5, 0.3, 0.2, -0.1, 0.4;
  u2 << 0.1, 0.2, 0.3, -1, 0.5, 0.0;
  const ActiveAssignment a = AssignActive(s.M, s.K, B, {{30.0, u1}, {61.0, u2}});
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_LT(a.assignment_residual, 1e-10);
  EXPECT_LT(a.spillover_hz, 1e-8);
  EXPECT_NEAR(a.obtained_hz(0), 30.0, 1e-8);
  EXPECT_NEAR(a.obtained_hz(1), 61.0, 1e-8);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(a.obtained_cosine(j), a.projection_cosine(j), 1e-8);
  // G = M Φ1 Zᵀ: the same gain for a rescaled target (the projection scales with it).
  const ActiveAssignment b = AssignActive(s.M, s.K, B, {{30.0, -7.0 * u1}, {61.0, 0.01 * u2}});
  ASSERT_TRUE(b.ok);
  EXPECT_LT((a.G - b.G).norm(), 1e-9 * a.G.norm());
}

TEST(HybridActive, TargetAtAnOpenLoopFrequencyIsAStatus) {
  const HybridSpec s = FiveDof();
  Eigen::VectorXd hz;
  Eigen::MatrixXd phi;
  UndampedModes(s.M, s.K, hz, phi);
  const ActiveAssignment a = AssignActive(s.M, s.K, s.InputMatrix(), {{hz(1), s.targets[0].u}});
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("singular"), std::string::npos) << a.message;
}

TEST(HybridRank, InitialGuessOneStartsFromTheTruncatedKernel) {
  // With zero iterations allowed, Algorithm 1 returns its start: x = 0 and R⁰ with R⁰R⁰ᵀ = I
  // whose cost is the sum of the N_e smallest squared singular values of X(0) (7.18)-(7.19).
  const HybridSpec s = FiveDof();
  RankMinOptions o;
  o.max_iterations = 1;
  const RankMinResult r = MinimizeRankNonconvex(s, InitialGuess::kZero, o);
  EXPECT_EQ(r.x_start, Eigen::VectorXd::Zero(10));
  const AffineResiduals c = MakeAffineResiduals(s);
  const Eigen::MatrixXd X0 = RankMatrix(s.InputMatrix(), c, ColumnScales(s, c), r.x_start);
  const Eigen::VectorXd sv = X0.jacobiSvd().singularValues();
  const double tail = sv.tail(2).squaredNorm();
  const RankMinResult full = MinimizeRankNonconvex(s, InitialGuess::kZero);
  ASSERT_TRUE(full.ok) << full.status;
  EXPECT_LT(full.cost, tail);  // the optimization improves on the heuristic start
  EXPECT_LT(full.orthogonality, 1e-6);
  EXPECT_GT(tail, 0.0);
}

TEST(HybridRank, TraceHeuristicIsTwiceTheNuclearNorm) {
  const HybridSpec s = FiveDof();
  const RankMinResult r = MinimizeRankTrace(s);
  ASSERT_TRUE(r.ok) << r.status;
  const AffineResiduals c = MakeAffineResiduals(s);
  const Eigen::MatrixXd X = RankMatrix(s.InputMatrix(), c, ColumnScales(s, c), r.x);
  const double nuclear = X.jacobiSvd().singularValues().sum();
  // min tr Y + tr Z over [Y X; Xᵀ Z] ⪰ 0 equals 2 ‖X‖_* (Fazel's embedding); CSDP's gap 1e-9.
  EXPECT_NEAR(r.cost, 2 * nuclear, 1e-6 * nuclear);
  // And x is no worse than no modification or the Algorithm 1 design in that cost.
  const Eigen::MatrixXd X0 = RankMatrix(s.InputMatrix(), c, ColumnScales(s, c), Eigen::VectorXd::Zero(10));
  EXPECT_LT(nuclear, X0.jacobiSvd().singularValues().sum());
}

TEST(HybridRank, OverflowingDataIsAStatusNotABackendCall) {
  // A mass of 1e308 kg is finite, but ω²M u overflows: neither backend may see the NaN (CSDP ends
  // the process on some numerical failures; found by ProjectInput.DamagedExamplesNeverCrash).
  HybridSpec s = FiveDof();
  s.M(0, 0) = 1e308;
  const RankMinResult a2 = MinimizeRankTrace(s);
  EXPECT_FALSE(a2.ok);
  EXPECT_NE(a2.status.find("overflow"), std::string::npos) << a2.status;
  const RankMinResult a1 = MinimizeRankNonconvex(s, InitialGuess::kZero);
  EXPECT_FALSE(a1.ok);
  EXPECT_NE(a1.status.find("overflow"), std::string::npos) << a1.status;
}

TEST(HybridRank, ThirtyDofAtFiveActuators) {
  // §7.4.2 at N_B = 5: both algorithms widen the subspace well beyond the original cosine.
  const SweepResult sw = SweepActuators(ThirtyDof(5), {5});
  ASSERT_EQ(sw.rows.size(), 1u);
  const SweepRow& row = sw.rows[0];
  EXPECT_LT(row.cos_open, 0.6);
  EXPECT_GT(row.cos_alg1, row.cos_open) << row.status_alg1;
  EXPECT_GT(row.cos_alg2, row.cos_open) << row.status_alg2;
  std::printf("N_B = 5: open %.4f, Algorithm 1 %.4f (%.3f s, %s), Algorithm 2 %.4f (%.3f s, %s)\n",
              row.cos_open, row.cos_alg1, row.seconds_alg1, row.status_alg1.c_str(), row.cos_alg2,
              row.seconds_alg2, row.status_alg2.c_str());
}

}  // namespace
}  // namespace ew::hybrid
