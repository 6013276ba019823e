#include "lti/nu_gap.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/interconnect.h"

namespace ew::lti {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A root with |Re| ≤ kAxisTol · max(1, |λ|) is taken to lie on the imaginary axis.
constexpr double kAxisTol = 1e-9;

struct Counts {
  int rhp = 0;   // open right half plane
  int axis = 0;  // imaginary axis
};
Counts Count(const Eigen::VectorXcd& roots) {
  Counts c;
  for (long i = 0; i < roots.size(); ++i) {
    const double tol = kAxisTol * std::max(1.0, std::abs(roots[i]));
    if (std::fabs(roots[i].real()) <= tol) ++c.axis;
    else if (roots[i].real() > 0) ++c.rhp;
  }
  return c;
}
Eigen::VectorXcd Eig(const Eigen::MatrixXd& a) {
  if (a.rows() == 0) return Eigen::VectorXcd();
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
}

StateSpace ParaConjugate(const StateSpace& p) {
  return StateSpace{-p.A.transpose(), -p.C.transpose(), p.B.transpose(), p.D.transpose()};
}

std::pair<double, double> GoldenMaxLog(const std::function<double(double)>& f, double lo,
                                       double hi) {
  double a = std::log(lo), b = std::log(hi);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(std::exp(c)), fd = f(std::exp(d));
  for (int it = 0; it < 200 && (b - a) > 1e-14; ++it) {
    if (fc > fd) { b = d; d = c; fd = fc; c = b - r * (b - a); fc = f(std::exp(c)); }
    else { a = c; c = d; fc = fd; d = a + r * (b - a); fd = f(std::exp(d)); }
  }
  return fc > fd ? std::make_pair(fc, std::exp(c)) : std::make_pair(fd, std::exp(d));
}
}  // namespace

double ChordalDistance(std::complex<double> a, std::complex<double> b) {
  const bool ia = !std::isfinite(std::abs(a)), ib = !std::isfinite(std::abs(b));
  if (ia && ib) return 0.0;
  if (ia) return 1.0 / std::sqrt(1.0 + std::norm(b));
  if (ib) return 1.0 / std::sqrt(1.0 + std::norm(a));
  return std::min(1.0, std::abs(a - b) / std::sqrt((1.0 + std::norm(a)) * (1.0 + std::norm(b))));
}

double ChordalDistance(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  if (!a.allFinite()) throw InputError("a", "a finite matrix", "a non-finite entry");
  if (!b.allFinite()) throw InputError("b", "a finite matrix", "a non-finite entry");
  using M = Eigen::MatrixXcd;
  auto inv_sqrt = [](const M& h) {  // h Hermitian positive definite
    Eigen::SelfAdjointEigenSolver<M> es(h);
    return M(es.eigenvectors() * es.eigenvalues().cwiseInverse().cwiseSqrt().asDiagonal() *
             es.eigenvectors().adjoint());
  };
  const M l = inv_sqrt(M::Identity(b.rows(), b.rows()) + b * b.adjoint());
  const M r = inv_sqrt(M::Identity(a.cols(), a.cols()) + a.adjoint() * a);
  const M psi = l * (a - b) * r;
  return std::min(1.0, Eigen::JacobiSVD<M>(psi).singularValues()(0));
}

NuGapResult NuGap(const StateSpace& p1, const StateSpace& p2) {
  p1.Validate("p1");
  p2.Validate("p2");
  if (p2.inputs() != p1.inputs() || p2.outputs() != p1.outputs())
    throw InputError("p2",
                     "a " + std::to_string(p1.outputs()) + "x" + std::to_string(p1.inputs()) +
                         " model (the outputs x inputs of p1)",
                     "a " + std::to_string(p2.outputs()) + "x" + std::to_string(p2.inputs()) +
                         " model");
  NuGapResult res;
  const long m = p1.inputs();

  // --- Winding-number condition (algebraic) ---
  // det F = det D_F · det(sI − (A_F − B_F D_F⁻¹ C_F)) / det(sI − A_F) (Schur complement), so the
  // zeros of det F are the eigenvalues of A_F − B_F D_F⁻¹ C_F, for SISO and MIMO alike.
  const StateSpace F = Parallel(StaticGain(Eigen::MatrixXd::Identity(m, m)),
                                Series(p1, ParaConjugate(p2)));
  Eigen::FullPivLU<Eigen::MatrixXd> luF(F.D);
  if (!luF.isInvertible() || luF.rcond() <= 1e-12) {
    res.message = "1 + P2~P1 vanishes at infinite frequency";
    return res;
  }
  const Eigen::VectorXcd zeros = Eig(F.A - F.B * luF.solve(F.C));
  const Eigen::VectorXcd poles_F = Eig(F.A);
  const Counts zF = Count(zeros);
  // Axis zeros of F not cancelled by an axis pole of F: F(jω) = 0 somewhere on the axis.
  int axis_zeros = 0;
  {
    std::vector<bool> used(poles_F.size(), false);
    for (long i = 0; i < zeros.size(); ++i) {
      const double tol = kAxisTol * std::max(1.0, std::abs(zeros[i]));
      if (std::fabs(zeros[i].real()) > tol) continue;
      bool cancelled = false;
      for (long k = 0; k < poles_F.size() && !cancelled; ++k)
        if (!used[k] && std::abs(poles_F[k] - zeros[i]) <= 1e-6 * std::max(1.0, std::abs(zeros[i]))) {
          used[k] = true;
          cancelled = true;
        }
      if (!cancelled) ++axis_zeros;
    }
  }
  // Poles of F are eig(A1) ∪ eig(−A2ᵀ) (F is block triangular), so P(F) = η(P1) + (n2 − η(P2) −
  // η0(P2)) and the index wno F + η(P1) − η(P2) − η0(P2) = Z(F) − P(F) + η(P1) − η(P2) − η0(P2)
  // reduces to Z(F) − n2: no pole of P1 or P2 has to be classified, which matters for the
  // multiple poles at 0 of rigid-body modes (a Jordan block whose computed eigenvalues scatter
  // by √(ε‖A‖) around 0).
  res.index = zF.rhp - static_cast<int>(p2.states());
  if (axis_zeros > 0) {
    res.message = "1 + P2~P1 vanishes on the imaginary axis";
    return res;
  }
  if (res.index != 0) {
    res.message = "winding-number condition violated (index " + std::to_string(res.index) + ")";
    return res;
  }
  res.winding_condition = true;

  // --- sup of the chordal distance ---
  FrequencyResponseEvaluator e1(p1), e2(p2);
  auto kappa = [&](double w) {
    if (m == 1 && p1.outputs() == 1)
      return ChordalDistance(e1.Evaluate(w)(0, 0), e2.Evaluate(w)(0, 0));
    const Eigen::MatrixXcd g1 = e1.Evaluate(w), g2 = e2.Evaluate(w);
    // At a pole (e.g. ω = 0 for rigid-body modes) κ is the limit of its neighbours, which the
    // grid samples; the point itself is skipped.
    if (!g1.allFinite() || !g2.allFinite()) return 0.0;
    return ChordalDistance(g1, g2);
  };
  res.gap = m == 1 && p1.outputs() == 1 ? ChordalDistance(p1.D(0, 0), p2.D(0, 0))
                                        : ChordalDistance(p1.D.cast<std::complex<double>>(),
                                                          p2.D.cast<std::complex<double>>());
  res.peak_frequency = kInf;
  if (const double k0 = kappa(0.0); k0 > res.gap) { res.gap = k0; res.peak_frequency = 0.0; }
  auto [lo1, hi1] = DefaultFrequencyRange(p1);
  auto [lo2, hi2] = DefaultFrequencyRange(p2);
  double lo = std::min(lo1, lo2) * 1e-2;
  const double hi = std::max(hi1, hi2) * 1e2;
  // Poles at the origin (rigid-body modes) make |P| grow without bound as ω → 0, and κ peaks
  // where |P| ≈ 1, which can lie decades below every other pole (block with a hole: |G| =
  // 1/(m ω²) = 1 near 0.04 rad/s, flexible modes from 1.5e4 rad/s). Extend the grid down until
  // both responses exceed 1e3 (κ has fallen to 1e-3 of its peak there, as ω²), both are below
  // 1e-3, or they stop changing (a finite DC gain, whose limit κ(0) is taken above).
  for (int decade = 0; decade < 24; ++decade) {
    const double a1 = e1.Evaluate(lo).norm(), a2 = e2.Evaluate(lo).norm();
    const double b1 = e1.Evaluate(lo * 10).norm(), b2 = e2.Evaluate(lo * 10).norm();
    const bool large = a1 > 1e3 && a2 > 1e3;
    // Zeros at the origin: both small and still falling towards ω = 0, so κ ≤ |P1| + |P2| → 0.
    const bool small = a1 < 1e-3 && a2 < 1e-3 && a1 <= b1 && a2 <= b2;
    const bool flat = std::fabs(a1 - b1) <= 1e-3 * a1 && std::fabs(a2 - b2) <= 1e-3 * a2;
    if (large || small || flat || !std::isfinite(a1) || !std::isfinite(a2)) break;
    lo /= 10;
  }
  std::vector<double> w = AdaptiveFrequencyGrid(p1, lo, hi, 600);
  for (double x : AdaptiveFrequencyGrid(p2, lo, hi, 0)) w.push_back(x);
  std::sort(w.begin(), w.end());
  std::vector<double> k(w.size());
  for (size_t i = 0; i < w.size(); ++i) k[i] = kappa(w[i]);
  for (size_t i = 0; i < w.size(); ++i)
    if (k[i] > res.gap) { res.gap = k[i]; res.peak_frequency = w[i]; }
  // Refine every strict local maximum within 10 % of the largest sample. The adaptive grid
  // samples every resonance of both models at a spacing of ζωn/4, so the highest peak has a
  // sample within that margin (checked against dense grids in nu_gap_test).
  const double sampled_max = res.gap;
  for (size_t i = 1; i + 1 < w.size(); ++i) {
    const bool local_max = k[i] > k[i - 1] && k[i] >= k[i + 1] && k[i] >= 0.9 * sampled_max;
    if (!local_max) continue;
    auto [g, wm] = GoldenMaxLog(kappa, w[i - 1], w[i + 1]);
    if (g > res.gap) { res.gap = g; res.peak_frequency = wm; }
  }
  res.gap = std::clamp(res.gap, 0.0, 1.0);
  res.message = "ok";
  return res;
}

}  // namespace ew::lti
