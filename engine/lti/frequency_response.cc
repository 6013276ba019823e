#include "lti/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lti/interconnect.h"

namespace ew::lti {

FrequencyResponseEvaluator::FrequencyResponseEvaluator(const StateSpace& sys) : D_(sys.D) {
  const long n = sys.states();
  if (n == 0) {
    H_.resize(0, 0);
    Bt_.resize(0, sys.inputs());
    Ct_.resize(sys.outputs(), 0);
    return;
  }
  // The balanced realization (lti::Balanced, exact): unbalanced, the resolvent of a structural
  // model with ω² ~ 1e8 beside a rigid-body mode lost about 1e-6 relative accuracy.
  const StateSpace b = Balanced(sys);
  Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(b.A);
  H_ = hd.matrixH();
  // Q as the Householder sequence, O(n²) per column of B and row of C, not formed (O(n³)).
  Bt_ = hd.matrixQ().transpose() * b.B;
  Ct_ = b.C * hd.matrixQ();
  Ct_complex_ = Ct_.cast<std::complex<double>>();
}

namespace {

// Evaluate's elimination workspace, one per thread: the optimizers evaluate millions of
// frequencies on worker threads, and a malloc per matrix per call made them contend for the
// allocator's lock (in WASM, whose allocator has one lock, two threads ran 3× slower than one).
// The shifted matrix is kept row by row (the elimination works on rows) as separate real and
// imaginary parts: complex arithmetic written out, without the C99 inf/nan recovery of
// std::complex's operators, which in WASM (no SIMD) made the solve a third of the optimizers'
// run time.
struct EvaluateWorkspace {
  Eigen::MatrixXcd X;
  std::vector<double> re, im, r;  // n × n row-major: Re M, Im M, the magnitude sums R
  std::vector<double> xre, xim;   // n × m row-major: Re X, Im X
};
thread_local EvaluateWorkspace tls_workspace;

// a / b by Smith's algorithm (b ≠ 0): a few real operations where the library's complex division
// (__divdc3, with its scaling and inf/nan cases) was a tenth of the optimizers' run time.
inline std::complex<double> Div(std::complex<double> a, std::complex<double> b) {
  const double br = b.real(), bi = b.imag();
  if (std::fabs(br) >= std::fabs(bi)) {
    const double r = bi / br, d = br + bi * r;
    return {(a.real() + a.imag() * r) / d, (a.imag() - a.real() * r) / d};
  }
  const double r = br / bi, d = bi + br * r;
  return {(a.real() * r + a.imag()) / d, (a.imag() * r - a.real()) / d};
}

}  // namespace

bool FrequencyResponseEvaluator::SolveShifted(double omega, Eigen::MatrixXcd& X) const {
  using C = std::complex<double>;
  const long n = H_.rows();
  const long m = X.cols();
  // Solve (jωI − H) X = Bt by Gaussian elimination with partial pivoting restricted to the one
  // subdiagonal of the Hessenberg form. R carries, entry by entry, the sum of the magnitudes that
  // were combined into M (|ω| + |h_kk| on the diagonal, |h_ij| elsewhere, plus |l|·R of the pivot
  // row at each update), so that a pivot can be recognized as pure rounding noise: then jω is
  // (numerically) a pole. A test against max|M| instead would flag lightly damped poles of
  // high-frequency modes (ζ = 1e-6 at 1e4 rad/s has a true pivot of 2e-6 next to entries of 1e8).
  // Pivots are compared by |re| + |im| (LAPACK's cabs1, no square root): then |l| ≤ √2.
  EvaluateWorkspace& ws = tls_workspace;
  ws.re.resize(n * n);
  ws.im.assign(n * n, 0.0);
  ws.r.resize(n * n);
  ws.xre.resize(n * m);
  ws.xim.resize(n * m);
  double* const re = ws.re.data();
  double* const im = ws.im.data();
  double* const r = ws.r.data();
  double* const xre = ws.xre.data();
  double* const xim = ws.xim.data();
  for (long i = 0; i < n; ++i) {
    for (long j = 0; j < n; ++j) {
      re[i * n + j] = -H_(i, j);
      r[i * n + j] = std::fabs(H_(i, j));
    }
    im[i * n + i] = omega;
    r[i * n + i] += std::fabs(omega);
    for (long j = 0; j < m; ++j) {
      xre[i * m + j] = X(i, j).real();
      xim[i * m + j] = X(i, j).imag();
    }
  }
  const auto abs1 = [&](long i, long j) { return std::fabs(re[i * n + j]) + std::fabs(im[i * n + j]); };
  for (long k = 0; k + 1 < n; ++k) {
    double* const rk = re + k * n;
    double* const ik = im + k * n;
    double* const sk = r + k * n;
    double* const r1 = rk + n;
    double* const i1 = ik + n;
    double* const s1 = sk + n;
    if (abs1(k + 1, k) > abs1(k, k)) {
      for (long c = k; c < n; ++c) {
        std::swap(rk[c], r1[c]);
        std::swap(ik[c], i1[c]);
        std::swap(sk[c], s1[c]);
      }
      for (long j = 0; j < m; ++j) {
        std::swap(xre[k * m + j], xre[(k + 1) * m + j]);
        std::swap(xim[k * m + j], xim[(k + 1) * m + j]);
      }
    }
    if (rk[k] == 0.0 && ik[k] == 0.0) continue;  // column already zero below the diagonal or singular
    const C l = Div(C(r1[k], i1[k]), C(rk[k], ik[k]));
    const double lr = l.real(), li = l.imag();
    const double al = std::sqrt(lr * lr + li * li);  // |l| ≤ √2 (cabs1 pivoting): no overflow
    for (long c = k; c < n; ++c) {
      r1[c] -= lr * rk[c] - li * ik[c];
      i1[c] -= lr * ik[c] + li * rk[c];
      s1[c] += al * sk[c];
    }
    for (long j = 0; j < m; ++j) {
      const double ar = xre[k * m + j], ai = xim[k * m + j];
      xre[(k + 1) * m + j] -= lr * ar - li * ai;
      xim[(k + 1) * m + j] -= lr * ai + li * ar;
    }
  }
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (long k = n - 1; k >= 0; --k) {
    const C pivot(re[k * n + k], im[k * n + k]);
    if (std::abs(pivot) <= 16.0 * eps * r[k * n + k] + std::numeric_limits<double>::min())
      return false;  // jω is a pole: the response is unbounded
    for (long j = 0; j < m; ++j) {
      double sr = xre[k * m + j], si = xim[k * m + j];
      for (long c = k + 1; c < n; ++c) {
        const double mr = re[k * n + c], mi = im[k * n + c];
        const double yr = xre[c * m + j], yi = xim[c * m + j];
        sr -= mr * yr - mi * yi;
        si -= mr * yi + mi * yr;
      }
      const C q = Div(C(sr, si), pivot);
      xre[k * m + j] = q.real();
      xim[k * m + j] = q.imag();
    }
  }
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < m; ++j) X(i, j) = C(xre[i * m + j], xim[i * m + j]);
  return true;
}

Eigen::MatrixXcd FrequencyResponseEvaluator::Evaluate(double omega) const {
  using C = std::complex<double>;
  Eigen::MatrixXcd G = D_.cast<C>();
  if (H_.rows() == 0) return G;
  Eigen::MatrixXcd& X = tls_workspace.X;
  X = Bt_.cast<C>();
  if (!SolveShifted(omega, X)) {
    const double inf = std::numeric_limits<double>::infinity();
    return Eigen::MatrixXcd::Constant(G.rows(), G.cols(), C(inf, 0.0));
  }
  G.noalias() += Ct_complex_ * X;
  return G;
}

std::complex<double> FrequencyResponseEvaluator::EvaluateEntry(double omega, long out,
                                                               long in) const {
  using C = std::complex<double>;
  const C d = D_(out, in);
  const long n = H_.rows();
  if (n == 0) return d;
  Eigen::MatrixXcd& X = tls_workspace.X;
  X = Bt_.col(in).cast<C>();
  if (!SolveShifted(omega, X)) return C(std::numeric_limits<double>::infinity(), 0.0);
  double gr = d.real(), gi = d.imag();
  for (long k = 0; k < n; ++k) {
    const C c = Ct_complex_(out, k), x = X(k, 0);
    gr += c.real() * x.real() - c.imag() * x.imag();
    gi += c.real() * x.imag() + c.imag() * x.real();
  }
  return C(gr, gi);
}

std::pair<double, double> DefaultFrequencyRange(const StateSpace& sys) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto& p : DescribePoles(Poles(sys))) {
    if (p.natural_frequency <= 1e-12) continue;
    lo = std::min(lo, p.natural_frequency);
    hi = std::max(hi, p.natural_frequency);
  }
  if (!(hi > 0)) return {1e-2, 1e2};
  return {std::pow(10.0, std::floor(std::log10(lo)) - 1.0),
          std::pow(10.0, std::ceil(std::log10(hi)) + 1.0)};
}

std::vector<double> AdaptiveFrequencyGrid(const StateSpace& sys, double w_min, double w_max,
                                          int points) {
  std::vector<double> w;
  w.reserve(points + 64);
  const double l0 = std::log10(w_min), l1 = std::log10(w_max);
  for (int i = 0; i < points; ++i)
    w.push_back(std::pow(10.0, l0 + (l1 - l0) * i / std::max(1, points - 1)));
  for (const auto& p : DescribePoles(Poles(sys))) {
    if (p.pole.imag() <= 0.0) continue;  // one of each conjugate pair
    const double wn = p.natural_frequency;
    const double zeta = std::max(p.damping, 1e-6);
    if (zeta >= 0.3) continue;  // the base grid resolves well damped poles
    // Peak of a second-order resonance lies at ωn·√(1 − 2ζ²); its half-power width is ≈ 2ζωn.
    for (int k = -8; k <= 8; ++k) {
      double wk = wn * (1.0 + 0.25 * k * zeta);
      if (wk >= w_min && wk <= w_max) w.push_back(wk);
    }
    for (int k = -3; k <= 3; ++k) {
      double wk = wn * (1.0 + 3.0 * k * zeta);
      if (wk >= w_min && wk <= w_max) w.push_back(wk);
    }
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end(),
                      [](double a, double b) { return std::fabs(a - b) <= 1e-12 * b; }),
          w.end());
  return w;
}

int OriginPoleExcess(const StateSpace& sys, long out, long in, double w0) {
  const double tol = 1e-3 * w0;
  int n = 0;
  const Eigen::VectorXcd p = Poles(sys);
  for (long i = 0; i < p.size(); ++i) n += std::abs(p[i]) < tol;
  const Eigen::VectorXcd z = TransmissionZeros(sys.Channel(out, in));
  for (long i = 0; i < z.size(); ++i) n -= std::isfinite(std::abs(z[i])) && std::abs(z[i]) < tol;
  return n;
}

double LowFrequencyPhaseBranch(double principal_deg, int n, std::complex<double> g0, double w0) {
  if (!std::isfinite(std::abs(g0))) return principal_deg;
  // k ≈ G(jω0)·(jω0)ⁿ: real at frequencies far below the other poles and zeros.
  const std::complex<double> k = g0 * std::pow(std::complex<double>(0.0, w0), n);
  const double target = -90.0 * n + (k.real() < 0 ? 180.0 : 0.0);
  return principal_deg + 360.0 * std::round((target - principal_deg) / 360.0);
}

BodeData Bode(const StateSpace& sys, long out, long in, const std::vector<double>& omega) {
  FrequencyResponseEvaluator eval(sys);
  const int n_origin = omega.empty() ? 0 : OriginPoleExcess(sys, out, in, omega.front());
  BodeData d;
  d.omega = omega;
  d.magnitude_db.reserve(omega.size());
  d.phase_deg.reserve(omega.size());
  double prev = 0.0;
  for (size_t i = 0; i < omega.size(); ++i) {
    std::complex<double> g = eval.EvaluateEntry(omega[i], out, in);
    double mag = std::abs(g);
    d.magnitude_db.push_back(std::isfinite(mag) ? 20.0 * std::log10(mag)
                                                : std::numeric_limits<double>::infinity());
    double ph = std::isfinite(mag) ? std::arg(g) * 180.0 / M_PI : prev;
    if (i > 0) ph -= 360.0 * std::round((ph - prev) / 360.0);
    else ph = LowFrequencyPhaseBranch(ph, n_origin, g, omega[0]);
    d.phase_deg.push_back(ph);
    prev = ph;
  }
  return d;
}

std::pair<double, double> PeakGain(const StateSpace& sys, long out, long in,
                                   const std::vector<double>& omega) {
  FrequencyResponseEvaluator eval(sys);
  auto gain = [&](double w) { return std::abs(eval.EvaluateEntry(w, out, in)); };
  if (omega.empty()) return {gain(0.0), 0.0};
  size_t best = 0;
  double best_gain = -1.0;
  for (size_t i = 0; i < omega.size(); ++i) {
    double g = gain(omega[i]);
    if (g > best_gain) { best_gain = g; best = i; }
  }
  if (!std::isfinite(best_gain) || omega.size() < 3) return {best_gain, omega[best]};
  double a = std::log(omega[best > 0 ? best - 1 : 0]);
  double b = std::log(omega[std::min(best + 1, omega.size() - 1)]);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), e = a + r * (b - a);
  double gc = gain(std::exp(c)), ge = gain(std::exp(e));
  for (int it = 0; it < 80 && (b - a) > 1e-13; ++it) {
    if (gc > ge) { b = e; e = c; ge = gc; c = b - r * (b - a); gc = gain(std::exp(c)); }
    else { a = c; c = e; gc = ge; e = a + r * (b - a); ge = gain(std::exp(e)); }
  }
  double wm = std::exp(0.5 * (a + b)), gm = gain(wm);
  if (gm >= best_gain) return {gm, wm};
  return {best_gain, omega[best]};
}

std::vector<Eigen::VectorXd> SingularValueResponse(const StateSpace& sys,
                                                   const std::vector<double>& omega) {
  FrequencyResponseEvaluator eval(sys);
  const long k = std::min(sys.outputs(), sys.inputs());
  std::vector<Eigen::VectorXd> out;
  out.reserve(omega.size());
  for (double w : omega) {
    const Eigen::MatrixXcd g = eval.Evaluate(w);
    if (!g.allFinite()) {
      out.push_back(Eigen::VectorXd::Constant(k, std::numeric_limits<double>::infinity()));
      continue;
    }
    out.push_back(Eigen::JacobiSVD<Eigen::MatrixXcd>(g).singularValues());
  }
  return out;
}

}  // namespace ew::lti
