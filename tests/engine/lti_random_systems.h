// Seeded random stable test systems of the H∞-norm tests (orders 2–64, ζ = 0.005 resonances,
// near-cancelled pole/zero pairs) and the independent dense-grid + golden-section reference norm.
// Shared by tests/engine/lti_hinf_test.cc and tests/engine/lti_octave_test.cc (the same systems
// are cross-checked against GNU Octave).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <unsupported/Eigen/KroneckerProduct>

#include "lti/frequency_response.h"
#include "lti/interconnect.h"
#include "lti/state_space.h"

namespace ew::lti::test_systems {

// Random stable model of order n (n even gets only oscillatory modes; odd adds one real pole),
// p outputs, m inputs, in a random well-conditioned basis. Every third mode has ζ = 0.005; if
// `cancel`, a real pole/zero pair (s + a(1 + 1e-6)) / (s + a) is put in series.
inline StateSpace RandomStable(std::mt19937& rng, int n, int p, int m, bool with_d, bool cancel) {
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
inline StateSpace WithNearCancelledResonance(const StateSpace& s, double wn) {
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
inline double ReferenceNorm(const StateSpace& s) {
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

/// One case of the seeded set: its order n and variant (0: SISO, 1: SISO with D, 2: SISO with a
/// real near-cancelled pole/zero pair, 3: 2x3 MIMO with D, 4: SISO with a near-cancelled ζ = 0.005
/// resonance pair).
struct SeededCase {
  int n = 0, variant = 0;
  StateSpace sys;
};

/// The 55 systems of HinfNorm.MatchesDenseGridOnSeededRandomSystems, in its order (orders 2–64 ×
/// 5 variants, seed 20261213).
inline std::vector<SeededCase> SeededRandomSystems() {
  std::mt19937 rng(20261213);
  std::vector<SeededCase> out;
  for (int n : {2, 3, 4, 6, 8, 11, 16, 24, 32, 48, 64}) {
    for (int variant = 0; variant < 5; ++variant) {
      const int p = variant == 3 ? 2 : 1, m = variant == 3 ? 3 : 1;
      StateSpace s = RandomStable(rng, variant == 4 ? std::max(2, n - 2) : n, p, m,
                                  variant == 1 || variant == 3, variant == 2);
      if (variant == 4)
        s = WithNearCancelledResonance(
            s, 0.3 + 30 * std::uniform_real_distribution<double>(0, 1)(rng));
      out.push_back({n, variant, std::move(s)});
    }
  }
  return out;
}

}  // namespace ew::lti::test_systems
