// Frequency response and the "bode" study on models with known closed-form responses.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "io/project.h"
#include "lti/frequency_response.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

// Lightly damped oscillator G(s) = ωn² / (s² + 2ζωn s + ωn²): peak 1/(2ζ√(1−ζ²)) at ωn√(1−2ζ²).
lti::StateSpace Oscillator(double wn, double zeta) {
  lti::StateSpace s;
  s.A = (Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * zeta * wn).finished();
  s.B = (Eigen::MatrixXd(2, 1) << 0, wn * wn).finished();
  s.C = (Eigen::MatrixXd(1, 2) << 1, 0).finished();
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

TEST(FrequencyResponse, MatchesClosedFormOnRandomFrequencies) {
  const double wn = 42.7, zeta = 0.005;
  lti::StateSpace s = Oscillator(wn, zeta);
  lti::FrequencyResponseEvaluator eval(s);
  for (double w : {0.0, 1.0, 30.0, 42.6, 42.7, 55.0, 1e4}) {
    std::complex<double> jw(0, w);
    std::complex<double> exact = wn * wn / (jw * jw + 2 * zeta * wn * jw + wn * wn);
    std::complex<double> got = eval.Evaluate(w)(0, 0);
    EXPECT_NEAR(std::abs(got - exact), 0.0, 1e-12 * std::max(1.0, std::abs(exact))) << "w=" << w;
  }
}

// A random stable-ish MIMO model (std::rand seeded) and its response by a dense complex solve.
lti::StateSpace RandomMimo(unsigned seed, int n, int p, int m, double shift) {
  std::srand(seed);
  lti::StateSpace s;
  s.A = Eigen::MatrixXd::Random(n, n) - shift * Eigen::MatrixXd::Identity(n, n);
  s.B = Eigen::MatrixXd::Random(n, m);
  s.C = Eigen::MatrixXd::Random(p, n);
  s.D = Eigen::MatrixXd::Random(p, m);
  return s;
}
Eigen::MatrixXcd DenseResponse(const lti::StateSpace& s, double w) {
  using C = std::complex<double>;
  const Eigen::MatrixXcd M = C(0, w) * Eigen::MatrixXcd::Identity(s.states(), s.states()) - s.A.cast<C>();
  return s.C.cast<C>() * M.partialPivLu().solve(s.B.cast<C>()) + s.D.cast<C>();
}

TEST(FrequencyResponse, HessenbergSolveMatchesDenseSolveOnMimoModel) {
  const lti::StateSpace s = RandomMimo(7, 9, 3, 2, 3.0);
  lti::FrequencyResponseEvaluator eval(s);
  for (double w : {0.1, 2.0, 17.0}) {
    const Eigen::MatrixXcd dense = DenseResponse(s, w);
    EXPECT_LT((eval.Evaluate(w) - dense).norm(), 1e-11 * dense.norm());
  }
}

TEST(FrequencyResponse, EntryMatchesTheDenseSolveOnEveryChannel) {
  const lti::StateSpace s = RandomMimo(11, 7, 2, 3, 2.0);
  lti::FrequencyResponseEvaluator eval(s);
  for (double w : {0.0, 0.3, 5.0, 1e3}) {
    const Eigen::MatrixXcd g = DenseResponse(s, w);
    for (long i = 0; i < 2; ++i)
      for (long j = 0; j < 3; ++j)
        EXPECT_LE(std::abs(eval.EvaluateEntry(w, i, j) - g(i, j)), 1e-11 * std::max(1.0, g.norm()))
            << "w=" << w << " channel " << i << "," << j;
  }
  // At a pole on the axis the entry is infinite as well.
  EXPECT_TRUE(std::isinf(std::abs(lti::FrequencyResponseEvaluator(Oscillator(5.0, 0.0)).EvaluateEntry(5.0, 0, 0))));
}

TEST(FrequencyResponse, PeakOfLightlyDampedOscillatorIsResolved) {
  const double wn = 42.7, zeta = 0.005;
  lti::StateSpace s = Oscillator(wn, zeta);
  auto grid = lti::AdaptiveFrequencyGrid(s, 1.0, 1000.0, 200);
  auto [peak, w_peak] = lti::PeakGain(s, 0, 0, grid);
  const double exact_peak = 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta));
  const double exact_w = wn * std::sqrt(1 - 2 * zeta * zeta);
  EXPECT_NEAR(peak / exact_peak, 1.0, 1e-9);
  EXPECT_NEAR(w_peak / exact_w, 1.0, 1e-6);
}

TEST(FrequencyResponse, PhaseIsUnwrappedThroughTwoResonances) {
  // Two oscillators in series: phase goes 0 -> -360 deg without jumps.
  lti::StateSpace a = Oscillator(10.0, 0.01), b = Oscillator(100.0, 0.01);
  lti::StateSpace s;
  s.A = Eigen::MatrixXd::Zero(4, 4);
  s.A.topLeftCorner(2, 2) = a.A;
  s.A.bottomRightCorner(2, 2) = b.A;
  s.A.bottomLeftCorner(2, 2) = b.B * a.C;
  s.B = Eigen::MatrixXd::Zero(4, 1);
  s.B.topRows(2) = a.B;
  s.C = Eigen::MatrixXd::Zero(1, 4);
  s.C.rightCols(2) = b.C;
  s.D = Eigen::MatrixXd::Zero(1, 1);
  auto d = lti::Bode(s, 0, 0, lti::AdaptiveFrequencyGrid(s, 0.1, 1e4, 300));
  EXPECT_NEAR(d.phase_deg.front(), 0.0, 0.5);
  EXPECT_NEAR(d.phase_deg.back(), -360.0, 0.5);
  for (size_t i = 1; i < d.phase_deg.size(); ++i)
    EXPECT_LT(std::fabs(d.phase_deg[i] - d.phase_deg[i - 1]), 90.0) << "i=" << i;
}

TEST(FrequencyResponse, PoleOnImaginaryAxisGivesInfiniteGain) {
  lti::StateSpace s = Oscillator(5.0, 0.0);
  EXPECT_TRUE(std::isinf(std::abs(lti::FrequencyResponseEvaluator(s).Evaluate(5.0)(0, 0))));
}

TEST(BodeStudy, ExampleProjectReportsThePeak) {
  io::Project p = ew::LoadProjectFile(ew_test::SourcePath("/assets/examples/statespace_bode.json"));
  const StudySpec* spec = p.FindStudy("bode");
  ASSERT_NE(spec, nullptr);
  StudyResult r = RunStudy(p, *spec, {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const double* peak_db = r.Find("peak_gain_db");
  const double* w_peak = r.Find("peak_frequency_rad_s");
  ASSERT_TRUE(peak_db && w_peak);
  // Independent check: dense complex solves on a fine grid around the first mode (ωn = 42.7,
  // ζ = 0.02); the adaptive grid plus golden-section refinement must find the same peak.
  const lti::StateSpace& s = p.model.state_space;
  double best = 0, w_best = 0;
  for (int i = 0; i <= 20000; ++i) {
    double w = 40.0 + 5.0 * i / 20000.0;
    Eigen::MatrixXcd M = std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(4, 4) -
                         s.A.cast<std::complex<double>>();
    double g = std::abs((s.C.cast<std::complex<double>>() *
                         M.partialPivLu().solve(s.B.cast<std::complex<double>>()))(0, 0));
    if (g > best) { best = g; w_best = w; }
  }
  EXPECT_NEAR(*peak_db, 20 * std::log10(best), 1e-6);
  EXPECT_NEAR(*w_peak, w_best, 5e-4);  // fine-grid spacing 2.5e-4 rad/s
  ASSERT_NE(r.FindFigure("bode"), nullptr);
  EXPECT_EQ(r.FindFigure("bode")->panels.size(), 2u);
}

}  // namespace
}  // namespace ew

namespace ew {
namespace {

TEST(BodeStudy, PoleZeroMapHoldsThePolesAndTheTransmissionZeros) {
  io::Project p = ew::LoadProjectFile(ew_test::SourcePath("/assets/examples/statespace_bode.json"));
  StudyResult r = RunStudy(p, *p.FindStudy("bode"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* f = r.FindFigure("pzmap");
  ASSERT_NE(f, nullptr);
  const Series& poles = f->panels[0].series[0];
  const Series& zeros = f->panels[0].series[1];
  EXPECT_EQ(poles.x.size(), 4u);
  // G = 1823.29/(s² + 1.708 s + 1823.29) − 3240/(s² + 1.8 s + 32400): numerator of degree 2.
  ASSERT_EQ(zeros.x.size(), 2u);
  const lti::StateSpace& s = p.model.System();
  for (size_t i = 0; i < zeros.x.size(); ++i) {
    std::complex<double> z(zeros.x[i], zeros.y[i]);
    Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(4, 4) - s.A.cast<std::complex<double>>();
    std::complex<double> g = (s.C.cast<std::complex<double>>() * M.partialPivLu().solve(s.B.cast<std::complex<double>>()))(0, 0);
    EXPECT_LT(std::abs(g), 1e-9) << "G(z) at zero " << z;  // |G| ~ 1 away from the zeros
  }
}

}  // namespace
}  // namespace ew
