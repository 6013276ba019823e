// Gain/phase/delay margins against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "lti/hinf_norm.h"
#include "lti/interconnect.h"
#include "lti/loop.h"
#include "lti/margins.h"

namespace ew::lti {
namespace {

// L = K / (s (s + 1)(s + 2)) = K / (s³ + 3s² + 2s): phase −180° at ω = √2 where |L| = K/6.
StateSpace ThirdOrder(double K) {
  return StateSpace{(Eigen::MatrixXd(3, 3) << 0, 1, 0, 0, 0, 1, 0, -2, -3).finished(),
                    (Eigen::MatrixXd(3, 1) << 0, 0, 1).finished(),
                    (Eigen::MatrixXd(1, 3) << K, 0, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
}

TEST(Margins, ThirdOrderLoopClosedForm) {
  const double K = 2.0;
  MarginsResult m = AllMargins(ThirdOrder(K));
  ASSERT_EQ(m.phase_crossovers.size(), 1u);
  EXPECT_NEAR(m.wc_phase, std::sqrt(2.0), 1e-10);
  EXPECT_NEAR(m.gm_db, 20 * std::log10(6.0 / K), 1e-9);
  ASSERT_EQ(m.gain_crossovers.size(), 1u);
  // |L(jω)| = 1: ω² (ω² + 1)(ω² + 4) = K²; solve the cubic in x = ω² by Newton.
  double x = 0.5;
  for (int i = 0; i < 50; ++i) x -= (x * (x + 1) * (x + 4) - K * K) / (3 * x * x + 10 * x + 4);
  const double wc = std::sqrt(x);
  EXPECT_NEAR(m.wc_gain, wc, 1e-10);
  const double pm = 180.0 - 90.0 - (std::atan(wc) + std::atan(wc / 2)) * 180 / M_PI;
  EXPECT_NEAR(m.pm_deg, pm, 1e-8);
  EXPECT_NEAR(m.delay_margin, pm * M_PI / 180 / wc, 1e-10);
}

TEST(Margins, MsIsTheSensitivityPeak) {
  // Ms = ‖S‖∞ for L = 2/(s(s+1)(s+2)): compare with a direct sweep of |1/(1 + L)|.
  OneDofLoop lp = MakeOneDofLoop(ThirdOrder(2.0), StaticGain(Eigen::MatrixXd::Ones(1, 1)));
  ASSERT_TRUE(lp.closed_loop_stable);
  HinfResult ms = HinfNorm(lp.S);
  ASSERT_EQ(ms.status, HinfStatus::kOk);
  double best = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double w = 1e-2 * std::pow(1e4, i / 200000.0);
    const std::complex<double> s(0, w);
    best = std::max(best, std::abs(1.0 / (1.0 + 2.0 / (s * (s + 1.0) * (s + 2.0)))));
  }
  EXPECT_NEAR(ms.norm, best, 1e-8 * best);
  EXPECT_GE(ms.norm, best);
}

TEST(Margins, NoCrossoverGivesInfinity) {
  // L = 0.1/(s + 1): |L| < 1 everywhere, phase never reaches −180°.
  StateSpace l{Eigen::MatrixXd::Constant(1, 1, -1), Eigen::MatrixXd::Ones(1, 1),
               Eigen::MatrixXd::Constant(1, 1, 0.1), Eigen::MatrixXd::Zero(1, 1)};
  MarginsResult m = AllMargins(l);
  EXPECT_TRUE(m.gain_crossovers.empty());
  EXPECT_TRUE(m.phase_crossovers.empty());
  EXPECT_TRUE(std::isinf(m.pm_deg) && std::isinf(m.gm_db) && std::isinf(m.delay_margin));
}

TEST(Margins, ResonancePokingThroughBetweenGridPointsIsFound) {
  // K ωn²/(s² + 2ζωn s + ωn²) scaled so that the peak exceeds 1 by 5e-6 only: at ω = ωn (a grid
  // point of the adaptive grid) |L| = 1 + 5e-6 − ζ²/2 < 1, so only the extremum refinement sees
  // the two crossings.
  const double wn = 42.7, z = 0.005, K = 2 * z * std::sqrt(1 - z * z) * (1 + 5e-6);
  StateSpace l{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * z * wn).finished(),
               (Eigen::MatrixXd(2, 1) << 0, K * wn * wn).finished(),
               (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  MarginsResult m = AllMargins(l);
  ASSERT_EQ(m.gain_crossovers.size(), 2u) << m.message;
  const double wpeak = wn * std::sqrt(1 - 2 * z * z);
  EXPECT_LT(m.gain_crossovers[0].omega, wpeak);
  EXPECT_GT(m.gain_crossovers[1].omega, wpeak);
  for (const auto& c : m.gain_crossovers) {
    const std::complex<double> s(0, c.omega);
    EXPECT_NEAR(std::abs(K * wn * wn / (s * s + 2 * z * wn * s + wn * wn)), 1.0, 1e-12);
  }
}

TEST(Margins, BadInput) {
  MarginsOptions o;
  o.grid_points = 3;
  try {
    AllMargins(ThirdOrder(1.0), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "options.grid_points: expected at least 10, got 3");
  }
  StateSpace mimo{Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 2), Eigen::MatrixXd::Ones(1, 1),
                  Eigen::MatrixXd::Zero(1, 2)};
  EXPECT_THROW(AllMargins(mimo), InputError);
}

}  // namespace
}  // namespace ew::lti
