#include "lti/hinf_norm.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "core/input_error.h"
#include "lti/frequency_response.h"

namespace ew::lti {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double SigmaMaxOf(const Eigen::MatrixXcd& g) {
  if (g.size() == 1) return std::abs(g(0, 0));
  if (!g.allFinite()) return kInf;
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(g);
  return svd.singularValues()(0);
}

// All singular values of G(jω) (to verify that an imaginary Hamiltonian eigenvalue is a crossing).
Eigen::VectorXd Sigmas(const Eigen::MatrixXcd& g) {
  if (g.size() == 1) return Eigen::VectorXd::Constant(1, std::abs(g(0, 0)));
  if (!g.allFinite()) return Eigen::VectorXd::Constant(1, kInf);
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(g);
  return svd.singularValues();
}

// Hamiltonian of Bruinsma & Steinbuch (1990): γ is a singular value of G(jω) iff jω is an
// eigenvalue of H(γ). Needs γ > σ_max(D).
Eigen::MatrixXd Hamiltonian(const StateSpace& s, double gamma) {
  const long n = s.states(), m = s.inputs(), p = s.outputs();
  const double g2 = gamma * gamma;
  Eigen::MatrixXd R = s.D.transpose() * s.D - g2 * Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd S = s.D * s.D.transpose() - g2 * Eigen::MatrixXd::Identity(p, p);
  Eigen::LDLT<Eigen::MatrixXd> Rl(-R), Sl(-S);  // −R, −S are positive definite for γ > σ_max(D)
  Eigen::MatrixXd RiDtC = -Rl.solve(s.D.transpose() * s.C);  // R⁻¹ Dᵀ C
  Eigen::MatrixXd RiBt = -Rl.solve(s.B.transpose());          // R⁻¹ Bᵀ
  Eigen::MatrixXd SiC = -Sl.solve(s.C);                       // S⁻¹ C
  Eigen::MatrixXd H(2 * n, 2 * n);
  H.topLeftCorner(n, n) = s.A - s.B * RiDtC;
  H.topRightCorner(n, n) = -gamma * s.B * RiBt;
  H.bottomLeftCorner(n, n) = gamma * s.C.transpose() * SiC;
  H.bottomRightCorner(n, n) = -s.A.transpose() + s.C.transpose() * s.D * RiBt;
  return H;
}

// Golden-section maximization of f on [lo, hi] (log-frequency when lo > 0).
std::pair<double, double> GoldenMax(const std::function<double(double)>& f, double lo, double hi) {
  const bool logscale = lo > 0;
  auto w = [&](double x) { return logscale ? std::exp(x) : x; };
  double a = logscale ? std::log(lo) : lo, b = logscale ? std::log(hi) : hi;
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(w(c)), fd = f(w(d));
  for (int it = 0; it < 200 && (b - a) > 1e-15 * std::max(1.0, std::fabs(b)); ++it) {
    if (fc > fd) { b = d; d = c; fd = fc; c = b - r * (b - a); fc = f(w(c)); }
    else { a = c; c = d; fc = fd; d = a + r * (b - a); fd = f(w(d)); }
  }
  return fc > fd ? std::make_pair(fc, w(c)) : std::make_pair(fd, w(d));
}
}  // namespace

const char* ToString(HinfStatus s) {
  switch (s) {
    case HinfStatus::kOk: return "ok";
    case HinfStatus::kUnstable: return "unstable";
    case HinfStatus::kPoleOnAxis: return "pole on the imaginary axis";
    case HinfStatus::kNotConverged: return "not converged";
  }
  return "?";
}

std::string HinfOptions::Check() const {
  if (!(tolerance > 0 && tolerance < 1e-2))
    return "tolerance: expected a number in (0, 1e-2), got " + std::to_string(tolerance);
  if (max_iterations < 1)
    return "max_iterations: expected at least 1, got " + std::to_string(max_iterations);
  if (coarse_grid_points < 0)
    return "coarse_grid_points: expected a number >= 0, got " + std::to_string(coarse_grid_points);
  if (!(axis_tolerance >= 0 && axis_tolerance < 1e-3))
    return "axis_tolerance: expected a number in [0, 1e-3), got " + std::to_string(axis_tolerance);
  return "";
}

double SigmaMax(const StateSpace& sys, double omega) {
  return SigmaMaxOf(FrequencyResponseEvaluator(sys).Evaluate(omega));
}

HinfResult HinfNorm(const StateSpace& sys, const HinfOptions& opt) {
  sys.Validate("sys");
  if (std::string e = opt.Check(); !e.empty()) throw InputError("options." + e.substr(0, e.find(':')), e.substr(e.find(':') + 2));
  HinfResult res;
  const Eigen::VectorXcd poles = Poles(sys);
  for (long i = 0; i < poles.size(); ++i) {
    const double tol = opt.axis_tolerance * std::max(1.0, std::abs(poles[i]));
    if (std::fabs(poles[i].real()) <= tol) {
      res.status = HinfStatus::kPoleOnAxis;
      res.norm = kInf;
      res.peak_frequency = std::fabs(poles[i].imag());
      res.message = "pole on the imaginary axis at " + std::to_string(poles[i].real()) + " + " +
                    std::to_string(poles[i].imag()) + "j";
      return res;
    }
  }
  for (long i = 0; i < poles.size(); ++i) {
    if (poles[i].real() > 0) {
      res.status = HinfStatus::kUnstable;
      res.norm = kInf;
      res.message = "pole in the right half plane at " + std::to_string(poles[i].real()) + " + " +
                    std::to_string(poles[i].imag()) + "j";
      return res;
    }
  }

  FrequencyResponseEvaluator eval(sys);
  auto sigma = [&](double w) { return SigmaMaxOf(eval.Evaluate(w)); };

  // Initial lower bound: ω = ∞ (σ_max(D)), ω = 0, the peak frequency of every mode and a coarse
  // log grid over the range of the poles.
  double lb = SigmaMaxOf(sys.D.cast<std::complex<double>>());
  double w_peak = kInf;
  double singular_at = -1.0;  // a frequency where G(jω) evaluated as infinite (stable model!)
  auto consider = [&](double w) {
    if (!(w >= 0) || !std::isfinite(w)) return;
    double g = sigma(w);
    if (!std::isfinite(g)) { singular_at = w; return; }
    if (g > lb) { lb = g; w_peak = w; }
  };
  consider(0.0);
  for (const auto& p : DescribePoles(poles)) {
    if (p.pole.imag() < 0) continue;  // its conjugate gives the same frequencies
    consider(p.natural_frequency);
    consider(std::fabs(p.pole.imag()));
    if (p.damping < 0.7) consider(p.natural_frequency * std::sqrt(1.0 - 2.0 * p.damping * p.damping));
  }
  if (opt.coarse_grid_points > 1) {
    auto [lo, hi] = DefaultFrequencyRange(sys);
    for (int i = 0; i < opt.coarse_grid_points; ++i)
      consider(lo * std::pow(hi / lo, double(i) / (opt.coarse_grid_points - 1)));
  }
  if (sys.states() == 0 || lb == 0.0) {
    res.norm = lb;
    res.peak_frequency = sys.states() == 0 ? kInf : 0.0;
    res.message = "static gain or zero response";
    return res;
  }

  // Polish the best candidate before the first Hamiltonian test. At a lightly damped peak the
  // sampled value lies below the peak by more than the tolerance (the peak moves off the mode's
  // ωn√(1 − 2ζ²) through the other modes' residues), so the first eigenvalue problem would only
  // find the crossings around it and a second one would be needed to certify the bound; polished
  // within ±4ζ of the nearest mode (golden section: an attained value, lb can only rise), the
  // first test usually certifies it. Each test is a (2n)×(2n) eigenvalue problem, by far the
  // largest cost.
  bool polished = false;  // lb is a golden-section maximum around w_peak
  if (std::isfinite(w_peak) && w_peak > 0) {
    double zeta_near = 0.5, dist = kInf;
    for (const auto& p : DescribePoles(poles)) {
      if (!(p.natural_frequency > 0)) continue;
      const double d = std::fabs(std::log(p.natural_frequency / w_peak));
      if (d < dist) dist = d, zeta_near = p.damping;
    }
    const double rel = std::clamp(4.0 * zeta_near, 1e-6, 0.5);
    auto [g, w] = GoldenMax(sigma, w_peak / (1.0 + rel), w_peak * (1.0 + rel));
    if (g > lb && std::isfinite(g)) { lb = g; w_peak = w; }
    polished = true;
  }

  std::vector<double> last_crossings;
  bool converged = false;
  for (int it = 0; it < opt.max_iterations; ++it) {
    res.iterations = it + 1;
    const double gamma = (1.0 + 2.0 * opt.tolerance) * lb;
    Eigen::MatrixXd H = Hamiltonian(sys, gamma);
    Eigen::EigenSolver<Eigen::MatrixXd> es(H, /*computeEigenvectors=*/false);
    if (es.info() != Eigen::Success) {
      res.status = HinfStatus::kNotConverged;
      res.message = "Hamiltonian eigenvalue problem failed at iteration " + std::to_string(it + 1);
      break;
    }
    const double hscale = H.cwiseAbs().rowwise().sum().maxCoeff();
    std::vector<double> crossings;
    for (long i = 0; i < es.eigenvalues().size(); ++i) {
      const std::complex<double> l = es.eigenvalues()[i];
      if (l.imag() < 0) continue;
      // Relative test: an eigenvalue on the axis has a real part of rounding size relative to
      // |λ|, or (for λ ≈ 0) relative to ‖H‖. Nearly double eigenvalues (γ close to a peak)
      // spread by about √ε, hence the loose 1e-6.
      const double re = std::fabs(l.real()), size = std::abs(l) + 1e-8 * hscale;
      if (re > 1e-6 * size) continue;
      // Verify: γ must be (close to) a singular value of G(jω). Eigenvalues at rounding level
      // from the axis are kept without the check (on a steep flank of a very lightly damped
      // resonance, rounding in ω alone can move σ by more than the check's 1 %).
      const Eigen::VectorXd sv = Sigmas(eval.Evaluate(l.imag()));
      bool match = re <= 1e-11 * size;
      for (long k = 0; k < sv.size(); ++k)
        if (std::fabs(sv[k] - gamma) <= 1e-2 * gamma) match = true;
      if (match) crossings.push_back(l.imag());
    }
    std::sort(crossings.begin(), crossings.end());
    if (crossings.empty()) { converged = true; break; }
    last_crossings = crossings;
    const double before = lb;
    if (crossings.size() == 1) consider(crossings[0]);
    for (size_t k = 0; k + 1 < crossings.size(); ++k) {
      const double a = crossings[k], b = crossings[k + 1];
      consider(a > 0 ? std::sqrt(a * b) : 0.5 * (a + b));
    }
    if (lb > before) polished = false;
    if (lb <= before * (1.0 + opt.tolerance)) {
      // No progress: the crossings bracket a peak that is within the tolerance of lb.
      converged = true;
      break;
    }
  }
  if (!converged && res.status == HinfStatus::kOk) {
    res.status = HinfStatus::kNotConverged;
    res.message = "no convergence in " + std::to_string(opt.max_iterations) +
                  " iterations; norm is a lower bound";
  }

  // Polish the peak between the neighbouring crossings (or a narrow bracket), unless the bound
  // certified by the Hamiltonian test is the polished one already.
  if (!polished && std::isfinite(w_peak) && w_peak > 0) {
    double lo = w_peak * (1.0 - 1e-3), hi = w_peak * (1.0 + 1e-3);
    for (double c : last_crossings) {
      if (c < w_peak && c > 0) lo = std::max(lo, c);
      if (c > w_peak) hi = std::min(hi, c);
    }
    // After convergence the peak lies within a few √tolerance relative widths of w_peak, well
    // inside this bracket; golden section can only raise lb (it is an attained value).
    auto [g, w] = GoldenMax(sigma, lo, hi);
    if (g > lb && std::isfinite(g)) { lb = g; w_peak = w; }
  }
  if (singular_at >= 0 && res.status == HinfStatus::kOk) {
    // A pole so close to the axis that jωI − A is singular to working precision.
    res.status = HinfStatus::kNotConverged;
    res.message = "frequency response numerically infinite at " + std::to_string(singular_at) +
                  " rad/s; norm is a lower bound";
  }
  res.norm = lb;
  res.peak_frequency = w_peak;
  if (res.message.empty()) res.message = "converged";
  return res;
}

}  // namespace ew::lti
