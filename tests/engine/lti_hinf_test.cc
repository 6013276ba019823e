// H∞ norm (Bruinsma–Steinbuch two-step) against an independent dense-grid + golden-section
// evaluation on seeded random stable systems, including ζ = 0.005 resonances and near-cancelled
// pole/zero pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/hinf_norm.h"
#include "lti/interconnect.h"
#include "lti_random_systems.h"

namespace ew::lti {
namespace {

using test_systems::ReferenceNorm;

TEST(HinfNorm, MatchesDenseGridOnSeededRandomSystems) {
  int count = 0, max_it = 0;
  double worst = 0;
  for (const test_systems::SeededCase& c : test_systems::SeededRandomSystems()) {
    const int n = c.n, variant = c.variant;
    const StateSpace& s = c.sys;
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

namespace ew::lti {
namespace {

// The modal bound (HinfMethod::kAuto) and the Hamiltonian test certify the same norms; the fast
// path must be the one taken on these systems (all have simple, well-separated poles).
TEST(HinfNorm, ModalBoundAgreesWithTheHamiltonianTest) {
  HinfOptions hamiltonian;
  hamiltonian.method = HinfMethod::kHamiltonian;
  int modal = 0, count = 0;
  double worst = 0;
  for (const test_systems::SeededCase& c : test_systems::SeededRandomSystems()) {
    const HinfResult a = HinfNorm(c.sys), h = HinfNorm(c.sys, hamiltonian);
    ASSERT_EQ(a.status, HinfStatus::kOk) << a.message;
    ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
    EXPECT_EQ(h.certified_by, HinfMethod::kHamiltonian);
    EXPECT_EQ(h.intervals, 0);
    EXPECT_NEAR(a.norm / h.norm, 1.0, 1e-10) << "n=" << c.n << " variant=" << c.variant;
    worst = std::max(worst, std::fabs(a.norm / h.norm - 1.0));
    if (a.certified_by == HinfMethod::kModalBound) {
      ++modal;
      EXPECT_EQ(a.iterations, 0);
      EXPECT_GT(a.intervals, 0);
    }
    ++count;
  }
  EXPECT_EQ(count, 55);
  EXPECT_EQ(modal, 55);
  std::printf("55 systems: modal bound certified %d, worst |modal/hamiltonian - 1| = %.2e\n", modal, worst);
}

TEST(HinfNorm, IllConditionedEigenvectorsFallBackToTheHamiltonianTest) {
  // Nearly defective: the two eigenvectors are almost parallel (cond(V) about 1e12).
  StateSpace s{(Eigen::MatrixXd(2, 2) << -1.0, 1e6, 0.0, -1.000001).finished(),
               (Eigen::MatrixXd(2, 1) << 0, 1).finished(), (Eigen::MatrixXd(1, 2) << 1, 0).finished(),
               Eigen::MatrixXd::Zero(1, 1)};
  HinfOptions o;
  o.method = HinfMethod::kModalBound;
  const HinfResult h = HinfNorm(s, o);
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  EXPECT_EQ(h.certified_by, HinfMethod::kHamiltonian);
  EXPECT_NE(h.message.find("(Hamiltonian test: the eigenvector basis has condition number"), std::string::npos)
      << h.message;
  // G = 1e6/((s + 1)(s + 1.000001)) peaks at ω = 0.
  EXPECT_NEAR(h.norm / (1e6 / 1.000001), 1.0, 1e-12);
}

TEST(HinfNorm, ModalBoundWithFeedthroughCertifiesTheTail) {
  // G = 1 + 0.01/(s² + 0.01 s + 1): |G(j1)| = |1 − j| = √2, |G(j∞)| = 1; the modal bound covers
  // [Ω, ∞) with σ_max(D) + 2 Σ‖R_i‖/Ω.
  StateSpace s{(Eigen::MatrixXd(2, 2) << 0, 1, -1, -0.01).finished(), (Eigen::MatrixXd(2, 1) << 0, 1).finished(),
               (Eigen::MatrixXd(1, 2) << 0.01, 0).finished(), Eigen::MatrixXd::Constant(1, 1, 1.0)};
  const HinfResult h = HinfNorm(s);
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  EXPECT_EQ(h.certified_by, HinfMethod::kModalBound);
  EXPECT_NEAR(h.norm / ReferenceNorm(s), 1.0, 1e-9);
  EXPECT_GT(h.norm, std::sqrt(2.0) * (1 - 1e-3));
}

TEST(HinfNorm, ModalBoundIntervalBudgetFallsBack) {
  const std::vector<test_systems::SeededCase> cases = test_systems::SeededRandomSystems();
  const test_systems::SeededCase& c = cases.back();
  HinfOptions o;
  o.method = HinfMethod::kModalBound;
  o.max_intervals = 3;
  const HinfResult h = HinfNorm(c.sys, o);
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  EXPECT_EQ(h.certified_by, HinfMethod::kHamiltonian);
  EXPECT_NE(h.message.find("more than 3 intervals"), std::string::npos) << h.message;
  EXPECT_NEAR(h.norm / HinfNorm(c.sys).norm, 1.0, 1e-10);
  o.max_intervals = 0;
  try {
    HinfNorm(c.sys, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "options.max_intervals");
  }
}

}  // namespace
}  // namespace ew::lti
