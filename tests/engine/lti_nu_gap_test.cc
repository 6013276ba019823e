// ν-gap (thesis A eq. (4-17)): values with closed forms, symmetry, range, winding condition.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/input_error.h"
#include "lti/nu_gap.h"
#include "lti/two_mass_plant.h"

namespace ew::lti {
namespace {

// k / (s − p)
StateSpace FirstOrder(double k, double p) {
  return StateSpace{Eigen::MatrixXd::Constant(1, 1, p), Eigen::MatrixXd::Constant(1, 1, 1.0),
                    Eigen::MatrixXd::Constant(1, 1, k), Eigen::MatrixXd::Zero(1, 1)};
}

TEST(NuGap, UnstableVersusStableFirstOrderMatchesMatlabDocumentation) {
  // MATLAB's gapmetric documents δν(1/(s − 0.001), 1/(s + 0.001)) ≈ 0.0020. Closed form:
  // κ(ω) = 0.002 / (ω² + 1 + 1e-6), maximal at ω = 0.
  NuGapResult r = NuGap(FirstOrder(1, 0.001), FirstOrder(1, -0.001));
  EXPECT_TRUE(r.winding_condition) << r.message;
  EXPECT_EQ(r.index, 0);
  EXPECT_NEAR(r.gap, 0.002 / (1 + 1e-6), 1e-12);
  EXPECT_NEAR(r.peak_frequency, 0.0, 1e-12);
}

TEST(NuGap, WindingConditionViolatedGivesOne) {
  // 0.5/(s + 1) vs 0.5/(s − 1): the chordal distance stays ≤ 0.8 (at ω = 0) but
  // 1 + P2~P1 = ((s + 1)² − 0.25)/(s + 1)² has no RHP zero: index −1, δν = 1.
  NuGapResult r = NuGap(FirstOrder(0.5, -1), FirstOrder(0.5, 1));
  EXPECT_FALSE(r.winding_condition);
  EXPECT_EQ(r.index, -1);
  EXPECT_EQ(r.gap, 1.0);
  NuGapResult s = NuGap(FirstOrder(0.5, 1), FirstOrder(0.5, -1));
  EXPECT_EQ(s.gap, 1.0);
  // 1/(s + 1) vs 1/(s − 1): 1 + P2~P1 vanishes at ω = 0.
  EXPECT_EQ(NuGap(FirstOrder(1, -1), FirstOrder(1, 1)).gap, 1.0);
}

TEST(NuGap, IdenticalSymmetricAndInRange) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double m1 = 0.35 + 1.05 * u(rng), m2 = 0.35 + 1.05 * u(rng);
    StateSpace a = TwoMassPlant(m1, 0.005 + 0.05 * u(rng)), b = TwoMassPlant(m2, 0.02);
    NuGapResult aa = NuGap(a, a);
    EXPECT_TRUE(aa.winding_condition) << aa.message;
    EXPECT_NEAR(aa.gap, 0.0, 1e-12);
    NuGapResult ab = NuGap(a, b), ba = NuGap(b, a);
    EXPECT_TRUE(ab.winding_condition) << ab.message;
    EXPECT_GE(ab.gap, 0.0);
    EXPECT_LE(ab.gap, 1.0);
    EXPECT_NEAR(ab.gap, ba.gap, 1e-9);
  }
  // 1/(s+1) vs 2/(s+1): with r = 1/|jω + 1|, κ² = r² / ((1 + r²)(1 + 4r²)), maximal at r² = 1/2,
  // i.e. ω = 1, where κ = 1/3.
  NuGapResult g = NuGap(FirstOrder(1, -1), FirstOrder(2, -1));
  EXPECT_NEAR(g.gap, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(g.peak_frequency, 1.0, 1e-5);
}

TEST(NuGap, IntegratorsOnTheAxisKeepTheConditionSatisfied) {
  // 1/s vs 1/(s + ε) and the reverse: close in the gap, winding condition holds.
  NuGapResult r = NuGap(FirstOrder(1, 0), FirstOrder(1, -0.01));
  EXPECT_TRUE(r.winding_condition) << r.message;
  EXPECT_LT(r.gap, 0.011);
  NuGapResult q = NuGap(FirstOrder(1, -0.01), FirstOrder(1, 0));
  EXPECT_TRUE(q.winding_condition) << q.message;
  EXPECT_NEAR(q.gap, r.gap, 1e-9);
}

TEST(NuGap, RejectsMimoAndNaN) {
  StateSpace m{Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 2), Eigen::MatrixXd::Ones(1, 1),
               Eigen::MatrixXd::Zero(1, 2)};
  try {
    NuGap(FirstOrder(1, -1), m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "p2");
  }
  EXPECT_THROW(NuGap(FirstOrder(std::nan(""), -1), FirstOrder(1, -1)), InputError);
}

}  // namespace
}  // namespace ew::lti
