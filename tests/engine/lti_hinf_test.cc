// H∞ norm (Bruinsma–Steinbuch two-step) against an independent dense-grid + golden-section
// evaluation on seeded random stable systems, including ζ = 0.005 resonances and near-cancelled
// pole/zero pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <unsupported/Eigen/KroneckerProduct>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/hinf_norm.h"
#include "lti/interconnect.h"

namespace ew::lti {
namespace {

// Random stable model of order n (n even gets only oscillatory modes; odd adds one real pole),
// p outputs, m inputs, in a random well-conditioned basis. Every third mode has ζ = 0.005; if
// `cancel`, a real pole/zero pair (s + a(1 + 1e-6)) / (s + a) is put in series.
StateSpace RandomStable(std::mt19937& rng, int n, int p, int m, bool with_d, bool cancel) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  int k = 0, mode = 0;
  for (; k + 1 < n; k += 2, ++mode) {
    const double wn = std::pow(10.0, -1.0 + 3.0 * u(rng));
    const double zeta = mode % 3 == 0 ? 0.005 : 0.01 + 0.5 * u(rng);
    const double sr = -zeta * wn, si = wn * std::sqrt(1 - zeta * zeta);
    A(k, k) = sr; A(k, k + 1) = si; A(k + 1, k) = -si; A(k + 1, k + 1) = sr;
  }
  if (k < n) A(k, k) = -std::pow(10.0, -1.0 + 3.0 * u(rng));
  Eigen::MatrixXd B(n, m), C(p, n);
  for (long i = 0; i < B.size(); ++i) B.data()[i] = g(rng);
  for (long i = 0; i < C.size(); ++i) C.data()[i] = g(rng);
  // Similarity with a random matrix close to orthogonal (condition number below ~10).
  Eigen::MatrixXd Tm = Eigen::MatrixXd::Identity(n, n);
  for (long i = 0; i < n; ++i) for (long j = 0; j < n; ++j) Tm(i, j) += 0.3 * g(rng) / std::sqrt(n);
  Eigen::MatrixXd Ti = Tm.inverse();
  StateSpace s{Tm * A * Ti, Tm * B, C * Ti, Eigen::MatrixXd::Zero(p, m)};
  if (with_d) for (long i = 0; i < s.D.size(); ++i) s.D.data()[i] = 0.3 * g(rng);
  if (cancel) {
    const double a = std::pow(10.0, 3.0 * u(rng) - 1.0);
    StateSpace f{Eigen::MatrixXd::Constant(1, 1, -a), Eigen::MatrixXd::Constant(1, 1, 1.0),
                 Eigen::MatrixXd::Constant(1, 1, a * 1e-6), Eigen::MatrixXd::Constant(1, 1, 1.0)};
    StateSpace fm = f;  // (s + a + 1e-6 a)/(s + a) on every input
    fm.A = -a * Eigen::MatrixXd::Identity(m, m);
    fm.B = Eigen::MatrixXd::Identity(m, m);
    fm.C = a * 1e-6 * Eigen::MatrixXd::Identity(m, m);
    fm.D = Eigen::MatrixXd::Identity(m, m);
    s = Series(fm, s);
  }
  return s;
}

// A ζ = 0.005 pole pair nearly cancelled by a zero pair 1e-4 (relative) above it, in series with
// `s`: a tiny, extremely narrow bump on top of the response that must neither be missed nor
// confuse the Hamiltonian test.
StateSpace WithNearCancelledResonance(const StateSpace& s, double wn) {
  const double z = 0.005, wz = wn * (1 + 1e-4);
  // (s² + 2 z wz s + wz²)/(s² + 2 z wn s + wn²) = 1 + ((wz² − wn²) + 2z(wz − wn)s)/(s² + ...)
  StateSpace f{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * z * wn).finished(),
               (Eigen::MatrixXd(2, 1) << 0, 1).finished(),
               (Eigen::MatrixXd(1, 2) << wz * wz - wn * wn, 2 * z * (wz - wn)).finished(),
               Eigen::MatrixXd::Ones(1, 1)};
  Eigen::MatrixXd I = Eigen::MatrixXd::Identity(s.inputs(), s.inputs());
  StateSpace fm{Eigen::kroneckerProduct(I, f.A).eval(), Eigen::kroneckerProduct(I, f.B).eval(),
                Eigen::kroneckerProduct(I, f.C).eval(), I};
  return Series(fm, s);
}

// Reference: σ_max on 5000 log-spaced points over the pole range ± 3 decades plus 40 points
// across every resonance (spacing ζωn/10), then golden-section at every local maximum within
// 1 % of the largest sample, and the value at ω = 0 and ω = ∞.
double ReferenceNorm(const StateSpace& s) {
  FrequencyResponseEvaluator ev(s);
  auto sig = [&](double w) {
    Eigen::MatrixXcd G = ev.Evaluate(w);
    return Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0);
  };
  double lo = 1e300, hi = 0;
  std::vector<double> w;
  for (const auto& p : DescribePoles(Poles(s))) {
    lo = std::min(lo, p.natural_frequency);
    hi = std::max(hi, p.natural_frequency);
    if (p.pole.imag() > 0)
      for (int k = -20; k <= 20; ++k) w.push_back(p.natural_frequency * (1 + 0.1 * k * p.damping));
  }
  for (int i = 0; i < 5000; ++i) w.push_back(lo * 1e-3 * std::pow(1e6 * hi / lo, i / 4999.0));
  std::sort(w.begin(), w.end());
  std::vector<double> v(w.size());
  double best = std::max(sig(0.0), Eigen::JacobiSVD<Eigen::MatrixXd>(s.D).singularValues()(0));
  for (size_t i = 0; i < w.size(); ++i) best = std::max(best, v[i] = sig(w[i]));
  const double r = (std::sqrt(5.0) - 1) / 2;
  for (size_t i = 1; i + 1 < w.size(); ++i) {
    if (!(v[i] >= v[i - 1] && v[i] >= v[i + 1] && v[i] > 0.99 * best)) continue;
    double a = std::log(w[i - 1]), b = std::log(w[i + 1]);
    for (int it = 0; it < 100; ++it) {
      double c = b - r * (b - a), d = a + r * (b - a);
      if (sig(std::exp(c)) > sig(std::exp(d))) b = d; else a = c;
    }
    best = std::max(best, sig(std::exp(0.5 * (a + b))));
  }
  return best;
}

TEST(HinfNorm, MatchesDenseGridOnSeededRandomSystems) {
  std::mt19937 rng(20261213);
  int count = 0, max_it = 0;
  double worst = 0;
  for (int n : {2, 3, 4, 6, 8, 11, 16, 24, 32, 48, 64}) {
    for (int variant = 0; variant < 5; ++variant) {
      const int p = variant == 3 ? 2 : 1, m = variant == 3 ? 3 : 1;
      StateSpace s = RandomStable(rng, variant == 4 ? std::max(2, n - 2) : n, p, m,
                                  variant == 1 || variant == 3, variant == 2);
      if (variant == 4) s = WithNearCancelledResonance(s, 0.3 + 30 * std::uniform_real_distribution<double>(0, 1)(rng));
      HinfResult h = HinfNorm(s);
      ASSERT_EQ(h.status, HinfStatus::kOk) << "n=" << n << " variant=" << variant << " " << h.message;
      const double ref = ReferenceNorm(s);
      EXPECT_NEAR(h.norm / ref, 1.0, 1e-6) << "n=" << n << " variant=" << variant << " hinf "
                                           << h.norm << " ref " << ref;
      // The reported peak frequency attains the norm.
      const double at_peak = std::isinf(h.peak_frequency)
                                 ? Eigen::JacobiSVD<Eigen::MatrixXd>(s.D).singularValues()(0)
                                 : SigmaMax(s, h.peak_frequency);
      EXPECT_NEAR(at_peak / h.norm, 1.0, 1e-12);
      EXPECT_LE(h.iterations, 20);
      worst = std::max(worst, std::fabs(h.norm / ref - 1.0));
      max_it = std::max(max_it, h.iterations);
      ++count;
    }
  }
  EXPECT_EQ(count, 55);
  std::printf("55 systems: worst |hinf/ref - 1| = %.2e, most iterations %d\n", worst, max_it);
}

TEST(HinfNorm, LightlyDampedOscillatorClosedForm) {
  for (double zeta : {0.005, 0.0005, 0.05}) {
    const double wn = 42.7;
    StateSpace s{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * zeta * wn).finished(),
                 (Eigen::MatrixXd(2, 1) << 0, wn * wn).finished(),
                 (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
    HinfResult h = HinfNorm(s);
    ASSERT_EQ(h.status, HinfStatus::kOk);
    const double exact = 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(h.norm / exact, 1.0, 1e-10) << zeta;
    EXPECT_NEAR(h.peak_frequency / (wn * std::sqrt(1 - 2 * zeta * zeta)), 1.0, 1e-6) << zeta;
  }
}

TEST(HinfNorm, FeedthroughDominatedAndStaticGain) {
  // G = 2 + 1/(s + 1): peak at ω = 0 (3); G = −2 + ... a high-pass (s/(s+1)) peaks at ∞.
  StateSpace a{Eigen::MatrixXd::Constant(1, 1, -1), Eigen::MatrixXd::Constant(1, 1, 1),
               Eigen::MatrixXd::Constant(1, 1, 1), Eigen::MatrixXd::Constant(1, 1, 2)};
  EXPECT_NEAR(HinfNorm(a).norm, 3.0, 1e-12);
  StateSpace hp{Eigen::MatrixXd::Constant(1, 1, -1), Eigen::MatrixXd::Constant(1, 1, 1),
                Eigen::MatrixXd::Constant(1, 1, -1), Eigen::MatrixXd::Constant(1, 1, 1)};
  HinfResult h = HinfNorm(hp);
  EXPECT_EQ(h.status, HinfStatus::kOk);
  EXPECT_NEAR(h.norm, 1.0, 1e-8);
  EXPECT_NEAR(HinfNorm(StaticGain(Eigen::MatrixXd::Constant(1, 1, -4))).norm, 4.0, 0);
}

TEST(HinfNorm, StatusForUnstableAndAxisPoles) {
  StateSpace un{Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::MatrixXd::Constant(1, 1, 1),
                Eigen::MatrixXd::Constant(1, 1, 1), Eigen::MatrixXd::Zero(1, 1)};
  HinfResult h = HinfNorm(un);
  EXPECT_EQ(h.status, HinfStatus::kUnstable);
  EXPECT_TRUE(std::isinf(h.norm));
  StateSpace osc{(Eigen::MatrixXd(2, 2) << 0, 3, -3, 0).finished(),
                 (Eigen::MatrixXd(2, 1) << 0, 1).finished(),
                 (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  h = HinfNorm(osc);
  EXPECT_EQ(h.status, HinfStatus::kPoleOnAxis);
  EXPECT_TRUE(std::isinf(h.norm));
  EXPECT_NEAR(h.peak_frequency, 3.0, 1e-12);
  EXPECT_FALSE(std::isnan(h.norm));
}

TEST(HinfNorm, BadInputThrowsNamingTheArgument) {
  StateSpace s{Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(2, 1), Eigen::MatrixXd::Zero(1, 2),
               Eigen::MatrixXd::Zero(1, 1)};
  try {
    HinfNorm(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "sys.A: expected a square matrix, got a 2x3 matrix");
  }
  StateSpace nan{Eigen::MatrixXd::Constant(1, 1, std::nan("")), Eigen::MatrixXd::Ones(1, 1),
                 Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  EXPECT_THROW(HinfNorm(nan), InputError);
  HinfOptions o;
  o.tolerance = -1;
  try {
    HinfNorm(StaticGain(Eigen::MatrixXd::Ones(1, 1)), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "options.tolerance");
  }
}

}  // namespace
}  // namespace ew::lti

namespace ew::lti {
namespace {

TEST(HinfNorm, ManyEqualLightlyDampedPeaks) {
  // 32 modes, all ζ = 0.005, residues scaled so that every peak has nearly the same height (the
  // case where a two-step iteration started from one peak must still find the highest).
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int modes = 32;
  StateSpace s{Eigen::MatrixXd::Zero(2 * modes, 2 * modes), Eigen::MatrixXd::Zero(2 * modes, 1),
               Eigen::MatrixXd::Zero(1, 2 * modes), Eigen::MatrixXd::Zero(1, 1)};
  for (int i = 0; i < modes; ++i) {
    const double wn = std::pow(10.0, 3.0 * i / modes) * (1 + 0.01 * u(rng)), z = 0.005;
    s.A(2 * i, 2 * i + 1) = 1;
    s.A(2 * i + 1, 2 * i) = -wn * wn;
    s.A(2 * i + 1, 2 * i + 1) = -2 * z * wn;
    s.B(2 * i + 1, 0) = 1;
    s.C(0, 2 * i + 1) = 2 * z * wn * (1 + 1e-6 * u(rng));  // velocity output: peak ≈ 1 + 1e-6 u
  }
  HinfResult h = HinfNorm(s);
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  const double ref = ReferenceNorm(s);
  EXPECT_NEAR(h.norm / ref, 1.0, 1e-6) << h.norm << " " << ref;
  EXPECT_GE(h.norm, ref * (1 - 1e-12));
  std::printf("32 equal peaks: hinf %.12f ref %.12f at %.6f rad/s, %d iterations\n", h.norm, ref,
              h.peak_frequency, h.iterations);
}

}  // namespace
}  // namespace ew::lti

namespace ew::lti {
namespace {

TEST(HinfNorm, ExtremeLightDampingAcrossScales) {
  // Closed form 1/(2ζ√(1−ζ²)) from ζ = 1e-3 down to 1e-8 and ωn from 1e-3 to 1e4 rad/s. At
  // ζ = 1e-6, ωn = 1e4 the pivot of jωI − A is 2e-6 beside entries of 1e8: the evaluator must
  // not mistake it for a pole (it did with a max|M|-relative test).
  for (double z : {1e-3, 1e-4, 1e-6, 1e-8}) {
    for (double wn : {1e-3, 1.0, 1e4}) {
      StateSpace s{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * z * wn).finished(),
                   (Eigen::MatrixXd(2, 1) << 0, wn * wn).finished(),
                   (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
      HinfResult h = HinfNorm(s);
      ASSERT_EQ(h.status, HinfStatus::kOk) << z << " " << wn << " " << h.message;
      EXPECT_NEAR(h.norm * 2 * z * std::sqrt(1 - z * z), 1.0, 1e-9) << z << " " << wn;
      EXPECT_TRUE(std::isfinite(std::abs(FrequencyResponseEvaluator(s).Evaluate(wn)(0, 0))));
    }
  }
}

TEST(HinfNorm, TwoNearlyEqualPeaksSixDecadesApart) {
  // 100·(peak of ζ = 0.005 at 0.01 rad/s) vs the same at 1000 rad/s scaled by (1 + 1e-7): the
  // answer must match the dense reference whichever peak wins.
  auto osc = [](double wn, double k) {
    const double z = 0.005;
    return StateSpace{(Eigen::MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * z * wn).finished(),
                      (Eigen::MatrixXd(2, 1) << 0, k * wn * wn).finished(),
                      (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  };
  StateSpace s = Parallel(osc(1e-2, 1.0), osc(1e3, 1.0 + 1e-7));
  HinfResult h = HinfNorm(s);
  ASSERT_EQ(h.status, HinfStatus::kOk);
  EXPECT_NEAR(h.norm / ReferenceNorm(s), 1.0, 1e-9);
}

}  // namespace
}  // namespace ew::lti
