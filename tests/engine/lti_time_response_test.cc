// ZOH step responses and step characteristics.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "lti/loop.h"
#include "lti/time_response.h"
#include "lti/tunable.h"
#include "lti/two_mass_plant.h"

namespace ew::lti {
namespace {

TEST(TimeResponse, FirstOrderStepMatchesClosedForm) {
  // G = K/(τ s + 1): y(t) = K (1 − e^{−t/τ}); ZOH is exact at the samples for a step.
  const double K = 2.5, tau = 0.7;
  StateSpace g{Eigen::MatrixXd::Constant(1, 1, -1 / tau), Eigen::MatrixXd::Constant(1, 1, 1),
               Eigen::MatrixXd::Constant(1, 1, K / tau), Eigen::MatrixXd::Zero(1, 1)};
  TimeResponse r = StepResponse(g, 10.0, 1000);
  ASSERT_EQ(r.t.size(), 1001u);
  for (size_t k = 0; k < r.t.size(); ++k)
    EXPECT_NEAR(r.y[k], K * (1 - std::exp(-r.t[k] / tau)), 1e-13) << r.t[k];
  StepInfo s = ComputeStepInfo(r, DcGain(g));
  EXPECT_NEAR(s.final_value, K, 1e-14);
  EXPECT_NEAR(s.rise_time, tau * std::log(9.0), 1e-4);    // interpolation error O(h²)
  EXPECT_NEAR(s.settling_time, tau * std::log(50.0), 1e-4);
  EXPECT_NEAR(s.overshoot_percent, 0.0, 1e-12);
  EXPECT_TRUE(s.settled);
}

TEST(TimeResponse, SecondOrderOvershootClosedForm) {
  // ωn²/(s² + 2ζωn s + ωn²): overshoot 100 exp(−πζ/√(1−ζ²)), peak time π/(ωn√(1−ζ²)).
  const double wn = 3.0, z = 0.3;
  StateSpace g{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * z * wn).finished(),
               (Eigen::MatrixXd(2, 1) << 0, wn * wn).finished(),
               (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  TimeResponse r = StepResponse(g, 20.0, 20000);
  StepInfo s = ComputeStepInfo(r, DcGain(g));
  EXPECT_NEAR(s.overshoot_percent, 100 * std::exp(-M_PI * z / std::sqrt(1 - z * z)), 1e-3);
  EXPECT_NEAR(s.peak_time, M_PI / (wn * std::sqrt(1 - z * z)), 1e-3);
}

TEST(TimeResponse, BadlyScaledRealizationGivesTheClosedForm) {
  // The block with a hole's closed loop mixes ω² ~ 1e8 with gains ~1e-10 (thesis A §6-5), and
  // the matrix exponential of such an unbalanced model was wrong by 10 % of the step
  // (overshoot 50.6 % instead of 39.3 % at the Pareto optimum). Here: ωn = 2e4 rad/s, ζ = 0.05,
  // in the state basis x' = diag(1e-9, 1e5) x, against y(t) = 1 − e^{−ζωn t}(cos ωd t + ζ/√(1−ζ²) sin ωd t).
  const double wn = 2e4, z = 0.05, wd = wn * std::sqrt(1 - z * z);
  const Eigen::Vector2d t(1e-9, 1e5);
  StateSpace g{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * z * wn).finished(),
               (Eigen::MatrixXd(2, 1) << 0, wn * wn).finished(),
               (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  g.A = t.asDiagonal().inverse() * g.A * t.asDiagonal();
  g.B = t.asDiagonal().inverse() * g.B;
  g.C = g.C * t.asDiagonal();
  TimeResponse r = StepResponse(g, 40.0 / wn, 4000);
  double worst = 0.0;
  for (size_t k = 0; k < r.t.size(); ++k) {
    const double x = r.t[k];
    const double exact = 1 - std::exp(-z * wn * x) * (std::cos(wd * x) + z / std::sqrt(1 - z * z) * std::sin(wd * x));
    worst = std::max(worst, std::fabs(r.y[k] - exact));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(TimeResponse, TwoMassLoopStepAndDisturbanceSettle) {
  // Thesis A figure 5-8 setting (true model, Table 5-1 column 1 controller). The thesis gives no
  // step-response numbers, so only the final values (closed forms) and settling are asserted.
  OneDofLoop lp = MakeOneDofLoop(TwoMassPlant(0.8944, 0.02),
                                 LeadRollOffController(42.0825, 9.0586).ToStateSpace());
  TimeResponse r = StepResponse(lp.T, 5.0, 5000);
  StepInfo s = ComputeStepInfo(r, DcGain(lp.T));
  EXPECT_NEAR(s.final_value, 1.0, 1e-12);
  EXPECT_TRUE(s.settled);
  EXPECT_GT(s.overshoot_percent, 0.0);
  std::printf("2-mass step: rise %.4f s, overshoot %.2f %%, settling %.4f s; ", s.rise_time,
              s.overshoot_percent, s.settling_time);
  TimeResponse d = StepResponse(lp.SG, 5.0, 5000);
  StepInfo sd = ComputeStepInfo(d, DcGain(lp.SG));
  // SG = G/(1 + GC) at s = 0: G ~ 1/(2m s²) dominates, so SG(0) = 1/C(0) = 1/Kp.
  EXPECT_NEAR(sd.final_value, 1.0 / 42.0825, 1e-12);
  std::printf("disturbance: peak %.5f, settling %.4f s\n", sd.peak, sd.settling_time);
}

TEST(TimeResponse, BadInput) {
  StateSpace g{Eigen::MatrixXd::Constant(1, 1, -1), Eigen::MatrixXd::Ones(1, 1),
               Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  try {
    StepResponse(g, -1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "t_final");
  }
  EXPECT_THROW(DiscretizeZoh(g, 0.0), InputError);
  EXPECT_THROW(StepResponse(g, 1.0, 10, 1, 0), InputError);
}

}  // namespace
}  // namespace ew::lti
