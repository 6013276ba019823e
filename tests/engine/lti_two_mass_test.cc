// Thesis A §5-4, Table 5-1 "True model" column: the 2-mass plant of eq. (3-15) at m = 0.8944 kg
// with the controller of eq. (2-1) (Kp = 42.0825, ωc = 9.0586) and Wp of eq. (2-8)
// (ωb = 4.1530, A = 0.001, M = 2). Flexible-mode damping 0.02 (FINDINGS.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "lti/hinf_norm.h"
#include "lti/interconnect.h"
#include "lti/loop.h"
#include "lti/margins.h"
#include "lti/time_response.h"
#include "lti/tunable.h"
#include "lti/two_mass_plant.h"

namespace ew::lti {
namespace {

struct TableColumn {
  StateSpace G = TwoMassPlant(0.8944, 0.02);
  LeadRollOffController C{42.0825, 9.0586};
  PerformanceWeight Wp{4.1530, 0.001, 2.0};
  OneDofLoop loop = MakeOneDofLoop(G, C.ToStateSpace());
};

TEST(TwoMass, PlantMatchesEquation2_11) {
  const double m = 0.8944, zeta = 0.02;
  const double k = TwoMassStiffness(m);
  EXPECT_NEAR(k, 815.0, 0.5);  // eq. (2-15): k_opt ≈ 815 N/m
  const double w1 = std::sqrt(2 * k / m);
  EXPECT_NEAR(w1, 42.7, 0.05);  // eq. (2-15): ω1,opt ≈ 42.7 rad/s
  const double c = zeta * std::sqrt(2 * m * k);  // eq. (2-13)
  StateSpace G = TwoMassPlant(m, zeta);
  for (double w : {0.3, 5.0, 42.0, 42.7, 100.0}) {
    const std::complex<double> s(0, w);
    const std::complex<double> ref =
        1.0 / (2 * m) * (c / k * s + 1.0) / (s * s * ((s / w1) * (s / w1) + 2 * zeta * s / w1 + 1.0));
    EXPECT_NEAR(std::abs(SigmaMax(G, w) - std::abs(ref)), 0.0, 1e-12 * std::abs(ref)) << w;
  }
}

TEST(TwoMass, TableColumnTrueModelMargins) {
  TableColumn t;
  ASSERT_TRUE(t.loop.closed_loop_stable);
  MarginsResult mg = AllMargins(t.loop.L);
  // FINDINGS.md: three gain crossovers (rigid-body crossover near 8 rad/s, two at the resonance).
  EXPECT_EQ(mg.gain_crossovers.size(), 3u) << mg.message;
  EXPECT_TRUE(mg.closed_loop_stable);
  EXPECT_NEAR(mg.pm_deg, 42.9, 0.3);
  EXPECT_NEAR(mg.gm_db, 10.8, 0.2);
  EXPECT_EQ(mg.phase_crossovers.size(), 1u);
  EXPECT_LT(mg.wc_gain, mg.wc_phase);
  std::printf("PM %.4f deg at %.5f rad/s, GM %.4f dB at %.5f rad/s, DM %.5f s\n", mg.pm_deg,
              mg.wc_gain, mg.gm_db, mg.wc_phase, mg.delay_margin);
  for (const auto& c : mg.gain_crossovers)
    std::printf("  gain crossover %.5f rad/s PM %.3f deg\n", c.omega, c.phase_margin_deg);
}

TEST(TwoMass, TableColumnTrueModelWeightedSensitivityIsOne) {
  TableColumn t;
  StateSpace WpS = Series(t.loop.S, t.Wp.ToStateSpace());
  HinfResult h = HinfNorm(WpS);
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  EXPECT_NEAR(h.norm, 1.0, 0.01);
  HinfResult ms = HinfNorm(t.loop.S);
  ASSERT_EQ(ms.status, HinfStatus::kOk) << ms.message;
  EXPECT_LT(ms.norm, 2.0);  // thesis §5-1: Ms < 2 (M = 2)
  std::printf("||Wp S|| = %.6f at %.5f rad/s (%d it), Ms = %.6f at %.5f rad/s\n", h.norm,
              h.peak_frequency, h.iterations, ms.norm, ms.peak_frequency);
}

TEST(TwoMass, LoopAnalysisQuantitiesAndGradientOfWeightedSensitivity) {
  TableColumn t;
  LoopAnalysis a = AnalyzeLoop(t.G, t.C, t.Wp);
  EXPECT_TRUE(a.loop.closed_loop_stable);
  EXPECT_NEAR(a.margins.pm_deg, 42.9, 0.3);
  EXPECT_NEAR(a.margins.gm_db, 10.8, 0.2);
  EXPECT_NEAR(a.margins.ms, HinfNorm(t.loop.S).norm, 1e-12);
  EXPECT_NEAR(a.wps.norm, 1.0, 0.01);
  ASSERT_EQ(a.gradient.size(), 5u);
  // Central differences of the H∞ norm itself (relative step 1e-6; the norm is accurate to
  // ~1e-12, so the difference quotient is good to ~1e-6 relative).
  auto norm_at = [&](std::vector<double> pc, std::vector<double> pw) {
    LeadRollOffController c(pc[0], pc[1]);
    PerformanceWeight w(pw[0], pw[1], pw[2]);
    OneDofLoop lp = MakeOneDofLoop(t.G, c.ToStateSpace());
    return HinfNorm(Series(lp.S, w.ToStateSpace())).norm;
  };
  const std::vector<double> pc = t.C.Parameters(), pw = t.Wp.Parameters();
  for (size_t i = 0; i < 5; ++i) {
    std::vector<double> cp = pc, cm = pc, wpp = pw, wm = pw;
    double h;
    if (i < 2) { h = 1e-6 * pc[i]; cp[i] += h; cm[i] -= h; }
    // ‖Wp S‖∞ barely depends on A (d/dA ≈ −1e-5 at A = 1e-3): the norm's rounding (~1e-14)
    // over a difference step 2h limits the quotient, so A gets a 1e-2 relative step (the
    // dependence on A is smooth there: Aωb = 0.004 rad/s ≪ ω* = 40 rad/s) and a 2e-4 tolerance.
    else { h = (i == 3 ? 1e-2 : 1e-6) * pw[i - 2]; wpp[i - 2] += h; wm[i - 2] -= h; }
    const double fd = (norm_at(cp, wpp) - norm_at(cm, wm)) / (2 * h);
    EXPECT_NEAR(a.gradient[i], fd, (i == 3 ? 2e-4 : 1e-5) * std::fabs(fd)) << a.gradient_names[i];
    std::printf("d||WpS||/d%s = %.8g (central difference %.8g)\n", a.gradient_names[i].c_str(),
                a.gradient[i], fd);
  }
}

TEST(TwoMass, TableBandwidthIsTheLargestFeasibleNearTheThesisController) {
  // Table 5-1 says ωb* = 4.1530 is the largest bandwidth for which some (Kp, ωc) gives
  // ‖Wp S‖∞ < 1. Locally (Kp, ωc within ±2 % of the thesis values, 21 x 21 grid): feasible at
  // 4.1530, infeasible at 4.1600 (a Nelder–Mead probe gave min 0.999978 at 4.1530 and 1.000585 at
  // 4.1600, i.e. ωb* ≈ 4.1533 for this model).
  const StateSpace G = TwoMassPlant(0.8944, 0.02);
  auto min_norm = [&](double wb) {
    double best = 1e9;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        LeadRollOffController C(42.0825 * (1 + 0.002 * i), 9.0586 * (1 + 0.002 * j));
        OneDofLoop lp = MakeOneDofLoop(G, C.ToStateSpace());
        if (!lp.closed_loop_stable) continue;
        HinfResult h = HinfNorm(Series(lp.S, PerformanceWeight(wb).ToStateSpace()));
        if (h.status == HinfStatus::kOk) best = std::min(best, h.norm);
      }
    return best;
  };
  EXPECT_LT(min_norm(4.1530), 1.0);
  EXPECT_GT(min_norm(4.1600), 1.0);
}

TEST(TwoMass, LiteralDampingViolatesTheWeightBound) {
  // FINDINGS.md: with ζ = 0.005 read literally, the thesis controller violates ‖Wp S‖∞ < 1.
  StateSpace G = TwoMassPlant(0.8944, 0.005);
  OneDofLoop loop = MakeOneDofLoop(G, LeadRollOffController(42.0825, 9.0586).ToStateSpace());
  HinfResult h = HinfNorm(Series(loop.S, PerformanceWeight(4.1530).ToStateSpace()));
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  EXPECT_GT(h.norm, 1.01);
}

TEST(TwoMass, OpenLoopHasPolesOnTheAxis) {
  HinfResult h = HinfNorm(TwoMassPlant(0.8944));
  EXPECT_EQ(h.status, HinfStatus::kPoleOnAxis);
  EXPECT_TRUE(std::isinf(h.norm));
}

TEST(TwoMass, BadInputNamesTheArgument) {
  try {
    TwoMassPlant(-1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "m");
  }
  EXPECT_THROW(TwoMassPlant(1.0, std::nan("")), InputError);
}

}  // namespace
}  // namespace ew::lti
