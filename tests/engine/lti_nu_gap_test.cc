// ν-gap (thesis A eq. (4-17)): values with closed forms, symmetry, range, winding condition.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/input_error.h"
#include "lti/frequency_response.h"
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

TEST(NuGap, LightlyDampedTwoMassPairsAgreeWithDenseGrid) {
  // ζ = 0.005 plants at neighbouring masses: the chordal distance has narrow peaks at both
  // resonances (and a broad one where |P| ≈ 1). Reference: 400000 log-spaced points on
  // [1e-3, 1e3] rad/s + golden refinement.
  for (auto [m1, m2] : {std::pair{0.8944, 0.9}, std::pair{0.5, 0.52}, std::pair{1.2, 1.1999}}) {
    StateSpace a = TwoMassPlant(m1, 0.005), b = TwoMassPlant(m2, 0.005);
    NuGapResult r = NuGap(a, b);
    ASSERT_TRUE(r.winding_condition) << r.message;
    FrequencyResponseEvaluator ea(a), eb(b);
    auto kappa = [&](double w) { return ChordalDistance(ea.Evaluate(w)(0, 0), eb.Evaluate(w)(0, 0)); };
    double best = 0, wbest = 1;
    const int N = 400000;
    for (int i = 0; i < N; ++i) {
      const double w = 1e-3 * std::pow(1e6, i / (N - 1.0));
      if (const double k = kappa(w); k > best) { best = k; wbest = w; }
    }
    double lo = std::log(wbest * (1 - 1e-4)), hi = std::log(wbest * (1 + 1e-4));
    for (int it = 0; it < 100; ++it) {
      const double c = hi - 0.618 * (hi - lo), d = lo + 0.618 * (hi - lo);
      if (kappa(std::exp(c)) > kappa(std::exp(d))) hi = d; else lo = c;
    }
    best = std::max(best, kappa(std::exp(0.5 * (lo + hi))));
    EXPECT_NEAR(r.gap / best, 1.0, 1e-9) << m1 << " vs " << m2;
    std::printf("nu-gap(m=%.4f, m=%.4f) = %.9f at %.4f rad/s (dense %.9f)\n", m1, m2, r.gap,
                r.peak_frequency, best);
  }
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

// Random SISO model of order n with real poles, some unstable (no poles near the axis).
StateSpace RandomReal(std::mt19937& rng, int n, bool allow_unstable) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  StateSpace s{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1), Eigen::MatrixXd::Zero(1, n),
               Eigen::MatrixXd::Constant(1, 1, 0.2 * g(rng))};
  for (int i = 0; i < n; ++i) {
    const double mag = 0.2 + 5 * u(rng);
    s.A(i, i) = (allow_unstable && u(rng) < 0.4) ? mag : -mag;
    if (i + 1 < n) s.A(i, i + 1) = g(rng);
    s.B(i, 0) = g(rng);
    s.C(0, i) = g(rng);
  }
  return s;
}

TEST(NuGap, AlgebraicIndexAgreesWithArgumentPrincipleOnADenseGrid) {
  // Independent check of the pole/zero count: the index is −(counter-clockwise winding of
  // F(jω) = 1 + P2~P1 for ω from −∞ to ∞) + η(P1) − η(P2) − η0(P2). F(−jω) = conj F(jω), so the
  // winding is twice the unwrapped phase change over [0, ∞) divided by 2π.
  std::mt19937 rng(11);
  int agreed = 0, violated = 0;
  for (int trial = 0; trial < 60; ++trial) {
    StateSpace p1 = RandomReal(rng, 1 + trial % 4, true), p2 = RandomReal(rng, 1 + (trial / 4) % 4, true);
    NuGapResult r = NuGap(p1, p2);
    if (r.message.find("vanishes") != std::string::npos) continue;
    FrequencyResponseEvaluator e1(p1), e2(p2);
    double prev = 0, total = 0, fmin = 1e300;
    for (int i = 0; i <= 40000; ++i) {
      const double w = i == 0 ? 0.0 : 1e-4 * std::pow(1e9, (i - 1) / 39999.0);
      const std::complex<double> f = 1.0 + std::conj(e2.Evaluate(w)(0, 0)) * e1.Evaluate(w)(0, 0);
      fmin = std::min(fmin, std::abs(f));
      const double a = std::arg(f);
      if (i > 0) total += std::remainder(a - prev, 2 * M_PI);
      prev = a;
    }
    if (fmin < 1e-3) continue;  // too close to F(jω) = 0 for the grid to be trusted
    const int ccw = static_cast<int>(std::lround(2 * total / (2 * M_PI)));
    auto unstable = [](const StateSpace& p) {
      int k = 0;
      for (long i = 0; i < p.A.rows(); ++i) k += p.A(i, i) > 0;
      return k;
    };
    const int index = -ccw + unstable(p1) - unstable(p2);
    EXPECT_EQ(r.index, index) << "trial " << trial;
    agreed += r.index == index;
    violated += index != 0;
  }
  EXPECT_GE(agreed, 40);
  EXPECT_GE(violated, 5);  // the sample exercises both outcomes
  std::printf("winding check: %d pairs agreed, %d of them violate the condition\n", agreed, violated);
}

// Block-diagonal 2x2 model diag(a, b).
StateSpace Diag(const StateSpace& a, const StateSpace& b) {
  const long na = a.states(), nb = b.states();
  StateSpace s{Eigen::MatrixXd::Zero(na + nb, na + nb), Eigen::MatrixXd::Zero(na + nb, 2),
               Eigen::MatrixXd::Zero(2, na + nb), Eigen::MatrixXd::Zero(2, 2)};
  s.A.topLeftCorner(na, na) = a.A;
  s.A.bottomRightCorner(nb, nb) = b.A;
  s.B.block(0, 0, na, 1) = a.B;
  s.B.block(na, 1, nb, 1) = b.B;
  s.C.block(0, 0, 1, na) = a.C;
  s.C.block(1, na, 1, nb) = b.C;
  s.D(0, 0) = a.D(0, 0);
  s.D(1, 1) = b.D(0, 0);
  return s;
}

TEST(NuGap, MimoBlockDiagonalIsTheLargerChannelGap) {
  // For diagonal plants Ψ is diagonal, so δν(diag(a1, b1), diag(a2, b2)) = max(δν(a1, a2),
  // δν(b1, b2)), and the indices add.
  StateSpace a1 = TwoMassPlant(0.8944, 0.02), a2 = TwoMassPlant(0.9, 0.02);
  StateSpace b1 = FirstOrder(1, -1), b2 = FirstOrder(2, -1);
  NuGapResult d = NuGap(Diag(a1, b1), Diag(a2, b2));
  ASSERT_TRUE(d.winding_condition) << d.message;
  EXPECT_NEAR(d.gap, std::max(NuGap(a1, a2).gap, NuGap(b1, b2).gap), 1e-9);
  EXPECT_NEAR(NuGap(Diag(a1, b1), Diag(a1, b1)).gap, 0.0, 1e-12);
  // One channel violating the winding condition makes the MIMO gap 1.
  NuGapResult v = NuGap(Diag(a1, FirstOrder(0.5, -1)), Diag(a1, FirstOrder(0.5, 1)));
  EXPECT_FALSE(v.winding_condition);
  EXPECT_EQ(v.index, -1);
  EXPECT_EQ(v.gap, 1.0);
}

TEST(NuGap, RejectsMismatchedShapesAndNaN) {
  StateSpace m{Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 2), Eigen::MatrixXd::Ones(1, 1),
               Eigen::MatrixXd::Zero(1, 2)};
  try {
    NuGap(FirstOrder(1, -1), m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "p2: expected a 1x1 model (the outputs x inputs of p1), got a 1x2 model");
  }
  EXPECT_THROW(NuGap(FirstOrder(std::nan(""), -1), FirstOrder(1, -1)), InputError);
}

}  // namespace
}  // namespace ew::lti
