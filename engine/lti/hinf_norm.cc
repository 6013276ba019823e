#include "lti/hinf_norm.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "core/fault_injection.h"
#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/pole_residue.h"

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

// 1/(jω − λ) without the scaling of the library's complex division (|jω − λ| is far from
// overflow and underflow for any model that passed the pole checks).
inline std::complex<double> InverseOfJwMinus(double w, std::complex<double> l) {
  const double x = -l.real(), y = w - l.imag(), den = x * x + y * y;
  return {x / den, -y / den};
}

// σ_max(G(jω)) of the pole–residue form.
double SigmaModal(const PoleResidue& pr, double w) {
  const long n = pr.lambda.size();
  if (pr.siso) {
    std::complex<double> g = pr.d0;
    for (long i = 0; i < n; ++i) g += pr.r[i] * InverseOfJwMinus(w, pr.lambda[i]);
    return std::sqrt(std::norm(g));
  }
  Eigen::VectorXcd z(n);
  for (long i = 0; i < n; ++i) z[i] = InverseOfJwMinus(w, pr.lambda[i]);
  return SigmaMaxOf(pr.D + pr.C * z.asDiagonal() * pr.B);
}

// Upper bound of σ_max(G(jω)) over ω ∈ [a, b] from the first-order Taylor model at the centre c
// with h = (b − a)/2: σ_max(F(c) + t F′(c)) is convex in t, so its maximum over |t| ≤ h is at an
// end; the remainder is at most ½h² max‖F″‖ ≤ h² Σ ‖R_i‖/d_i³ with d_i the distance from λ_i to
// the segment j[a, b]; `kappa` Σ ‖R_i‖/d_i allows for the rounding of this evaluation. Also
// returns σ_max(F(c)).
double IntervalBound(const PoleResidue& pr, double a, double b, double kappa, double* at_centre) {
  using Cd = std::complex<double>;
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const long n = pr.lambda.size();
  // Distance terms and, for SISO, F and F′ in one pass.
  double rem = 0.0, err = 0.0;
  Cd f = pr.siso ? pr.d0 : Cd(0.0), f1 = 0.0;
  Eigen::VectorXcd z, z2;
  if (!pr.siso) z.resize(n), z2.resize(n);
  for (long i = 0; i < n; ++i) {
    const Cd l = pr.lambda[i];
    const Cd zi = InverseOfJwMinus(c, l);
    const Cd z2i = Cd(zi.imag() * 2.0 * zi.real(), -(zi.real() * zi.real() - zi.imag() * zi.imag()));  // −j z²: d/dω
    if (pr.siso) {
      f += pr.r[i] * zi;
      f1 += pr.r[i] * z2i;
    } else {
      z[i] = zi;
      z2[i] = z2i;
    }
    const double x = l.real(), ya = a - l.imag(), yb = b - l.imag();
    const double d2 = (ya <= 0 && yb >= 0) ? x * x : x * x + std::min(ya * ya, yb * yb);
    const double d = std::sqrt(d2);
    rem += pr.rnorm[i] / (d2 * d);
    err += pr.rnorm[i] / d;
  }
  if (pr.siso) {
    *at_centre = std::sqrt(std::norm(f));
    return std::sqrt(std::max(std::norm(f - h * f1), std::norm(f + h * f1))) + h * h * rem + kappa * err;
  }
  const Eigen::MatrixXcd F = pr.D + pr.C * z.asDiagonal() * pr.B;
  const Eigen::MatrixXcd F1 = pr.C * z2.asDiagonal() * pr.B;
  *at_centre = SigmaMaxOf(F);
  return std::max(SigmaMaxOf(F - h * F1), SigmaMaxOf(F + h * F1)) + h * h * rem + kappa * err;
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
  if (!(max_eigenvector_condition >= 1))
    return "max_eigenvector_condition: expected a number >= 1, got " + std::to_string(max_eigenvector_condition);
  if (max_intervals < 1)
    return "max_intervals: expected at least 1, got " + std::to_string(max_intervals);
  return "";
}

double SigmaMax(const StateSpace& sys, double omega) {
  return SigmaMaxOf(FrequencyResponseEvaluator(sys).Evaluate(omega));
}

namespace {
// The H∞ norm by the modal bound (HinfMethod::kModalBound). Lower bound: σ_max at the peak
// frequencies of all modes, polished by golden section on the pole–residue form and then
// evaluated from the state-space matrices (an attained value; the two evaluations must agree to
// the rounding allowance). Upper bound: [0, Ω] is cut at the modal frequencies and bisected until
// IntervalBound stays below (1 + tolerance)·γ_lb on every piece; beyond Ω ≥ 2 max|λ_i|,
// σ_max ≤ σ_max(D) + 2 Σ‖R_i‖/Ω. A piece whose centre exceeds the bound holds a higher peak,
// which raises γ_lb. Returns false with the reason in `why` when the Hamiltonian test must decide.
// `eval` is the state-space evaluator if already built (for a dense A it was, for the
// decomposition).
bool ModalNorm(const StateSpace& sys, const PoleResidue& pr, const HinfOptions& opt,
               std::optional<FrequencyResponseEvaluator>& eval, HinfResult* res, std::string* why) {
  using Cd = std::complex<double>;
  const long n = pr.lambda.size();
  if (!(pr.condition <= opt.max_eigenvector_condition)) {
    *why = "the eigenvector basis has condition number " + std::to_string(pr.condition);
    return false;
  }
  // Rounding of the bound's own evaluation, relative to Σ‖R_i‖/d_i. The decomposition is
  // backward stable (the pole–residue form is exact for a model within about ε·cond(V)·‖A‖ of
  // the given one, the accuracy of any H∞ algorithm; PoleResidueMethod::kInverseIteration checks
  // the eigenvector residuals for that a posteriori), so its forward error, which near a lightly
  // damped peak grows like ‖A‖/|jω − λ_i| per term, enters only the consistency check of `attain`.
  const double eps = std::numeric_limits<double>::epsilon();
  const double kappa = 16.0 * double(n + 1) * eps;
  const double sigma_d = SigmaMaxOf(pr.D);
  const double norm_a = sys.A.norm();
  auto sigma = [&](double w) { return SigmaModal(pr, w); };
  auto forward_error = [&](double w) {
    double e = 0.0;
    for (long i = 0; i < n; ++i) {
      const double d = std::abs(Cd(0.0, w) - pr.lambda[i]);
      e += pr.rnorm[i] / d * (1.0 + norm_a / d);
    }
    return kappa * pr.condition * e + 16.0 * eps * sigma_d;
  };

  // Lower bound from the modes' peak frequencies and ω = 0, polished near the best one.
  double best = sigma(0.0), w_best = 0.0;
  auto consider = [&](double w) {
    if (!(w >= 0) || !std::isfinite(w)) return;
    const double g = sigma(w);
    if (g > best) best = g, w_best = w;
  };
  double lam_max = 0.0;
  for (long i = 0; i < n; ++i) {
    const Cd l = pr.lambda[i];
    lam_max = std::max(lam_max, std::abs(l));
    if (l.imag() < 0) continue;
    const double wn = std::abs(l), z = -l.real() / wn;
    consider(wn);
    consider(l.imag());
    if (z < 0.7) consider(wn * std::sqrt(1.0 - 2.0 * z * z));
  }
  if (w_best > 0) {
    double zeta_near = 0.5, dist = kInf;
    for (long i = 0; i < n; ++i) {
      const double wn = std::abs(pr.lambda[i]);
      if (!(wn > 0)) continue;
      const double d = std::fabs(std::log(wn / w_best));
      if (d < dist) dist = d, zeta_near = -pr.lambda[i].real() / wn;
    }
    const double rel = std::clamp(4.0 * zeta_near, 1e-6, 0.5);
    auto [g, w] = GoldenMax(sigma, w_best / (1.0 + rel), w_best * (1.0 + rel));
    if (g > best) best = g, w_best = w;
  }
  // lb: the largest attained value, from the state-space matrices (what SigmaMax returns) at a
  // maximum of the pole–residue form; level: the larger of lb and the pole–residue values there,
  // which the bound must not exceed by more than the tolerance.
  double lb = sigma_d, w_peak = kInf, level = sigma_d;
  auto attain = [&](double w, double g_modal) {
    if (!eval) eval.emplace(sys);  // built on first use (a Hessenberg reduction)
    const double g = SigmaMaxOf(eval->Evaluate(w));
    if (!std::isfinite(g) || std::fabs(g - g_modal) > forward_error(w)) {
      *why = "the pole-residue form and the state-space response differ at " + std::to_string(w) +
             " rad/s by more than their rounding";
      return false;
    }
    if (g > lb) lb = g, w_peak = w;
    level = std::max({level, g, g_modal});
    return true;
  };
  if (!(best > sigma_d)) {
    *why = "the response peaks at infinite frequency or is zero";
    return false;
  }
  if (!attain(w_best, best)) return false;

  // Upper bound.
  double target = (1.0 + opt.tolerance) * level;
  const double rsum = pr.rnorm.sum();
  const double omega = std::max(2.0 * lam_max, 2.0 * rsum * (1.0 + kappa) / (target - sigma_d));
  // Cuts at the modal frequencies and at ±1, 3, 9, ... times the decay rate around them: the
  // Taylor remainder near a lightly damped pole needs pieces about as wide as |Re λ|, which
  // bisection from the gaps between the modes would reach only after many levels.
  std::vector<double> cuts = {0.0, omega};
  for (long i = 0; i < n; ++i) {
    const double w0 = pr.lambda[i].imag(), decay = std::fabs(pr.lambda[i].real());
    if (!(w0 > 0 && w0 < omega)) continue;
    cuts.push_back(w0);
    double gap = kInf;  // to the nearest other modal frequency: beyond half of it that mode's cuts take over
    for (long j = 0; j < n; ++j)
      if (j != i && pr.lambda[j].imag() > 0) gap = std::min(gap, std::fabs(pr.lambda[j].imag() - w0));
    for (double k = 1.0; k < 300.0 && k * decay < w0 && k * decay < 0.5 * gap; k *= 3.0) {
      cuts.push_back(w0 - k * decay);
      if (w0 + k * decay < omega) cuts.push_back(w0 + k * decay);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<std::pair<double, double>> todo;
  todo.reserve(64 + 4 * cuts.size());
  for (size_t k = cuts.size() - 1; k > 0; --k) todo.emplace_back(cuts[k - 1], cuts[k]);
  int count = 0;
  while (!todo.empty()) {
    if (++count > opt.max_intervals) {
      *why = "the bound needed more than " + std::to_string(opt.max_intervals) + " intervals";
      return false;
    }
    const auto [a, b] = todo.back();
    todo.pop_back();
    double at_centre = 0.0;
    if (IntervalBound(pr, a, b, kappa, &at_centre) <= target) continue;
    if (at_centre > target) {  // a higher peak inside [a, b]
      auto [g, w] = GoldenMax(sigma, a, b);
      if (at_centre > g) g = at_centre, w = 0.5 * (a + b);
      const double before = level;
      if (!attain(w, g)) return false;
      if (!(level > before)) {
        *why = "no attained value above the bound near " + std::to_string(w) + " rad/s";
        return false;
      }
      target = (1.0 + opt.tolerance) * level;
    }
    if (b - a <= 1e-14 * b) {
      *why = "no bound below the tolerance on an interval at " + std::to_string(a) + " rad/s";
      return false;
    }
    const double m = (a > 0 && b > 2.0 * a) ? std::sqrt(a * b) : 0.5 * (a + b);
    todo.emplace_back(m, b);
    todo.emplace_back(a, m);
  }
  res->status = HinfStatus::kOk;
  res->norm = lb;
  res->peak_frequency = w_peak;
  res->iterations = 0;
  res->intervals = count;
  res->certified_by = HinfMethod::kModalBound;
  res->message = "converged (modal bound, " + std::to_string(count) + " intervals)";
  return true;
}
}  // namespace

namespace {
HinfResult HinfNormUnchecked(const StateSpace& input, const HinfOptions& opt) {
  input.Validate("sys");
  if (std::string e = opt.Check(); !e.empty()) throw InputError("options." + e.substr(0, e.find(':')), e.substr(e.find(':') + 2));
  // Everything below works on the balanced realization (the same transfer function exactly):
  // unbalanced, a structural loop with ω² ~ 1e8 beside a rigid-body mode had its Hamiltonian
  // eigenvalues off the axis by more than the test's tolerance, and the test missed a peak of
  // ‖Wp S‖ = 1.055 at 13 354 rad/s, reporting 0.974 (the block with a hole, Hy = 40 %).
  const StateSpace sys = Balanced(input);
  HinfResult res;
  PoleResidue pr;
  std::string why_not_modal;
  bool modal = false;
  // The state-space evaluator's Hessenberg form serves the decomposition of a dense A too.
  std::optional<FrequencyResponseEvaluator> modal_eval;
  if (opt.method != HinfMethod::kHamiltonian && sys.states() > 0) {
    if (DiagonalBlocks(sys.A).empty()) modal_eval.emplace(sys);
    modal = MakePoleResidue(sys, modal_eval ? &*modal_eval : nullptr, &pr,
                            PoleResidueMethod::kInverseIteration, opt.max_eigenvector_condition);
    if (!modal) why_not_modal = "the eigenvalue problem of A failed";
  }
  const Eigen::VectorXcd poles = modal ? pr.lambda : Poles(sys);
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

  if (modal && ModalNorm(sys, pr, opt, modal_eval, &res, &why_not_modal)) return res;

  const FrequencyResponseEvaluator eval = modal_eval ? *std::move(modal_eval) : FrequencyResponseEvaluator(sys);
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
  if (opt.method == HinfMethod::kModalBound && !why_not_modal.empty())
    res.message += " (Hamiltonian test: " + why_not_modal + ")";
  return res;
}
}  // namespace

HinfResult HinfNorm(const StateSpace& input, const HinfOptions& opt) {
  const fault::Kind injected = fault::At(fault::Site::kHinf);  // tests only (core/fault_injection.h)
  HinfResult res = HinfNormUnchecked(input, opt);
  if (res.status != HinfStatus::kOk) return res;
  if (injected == fault::Kind::kIterationLimit) {
    res.status = HinfStatus::kNotConverged;
    res.message = "no convergence in " + std::to_string(opt.max_iterations) +
                  " iterations; norm is a lower bound (injected fault)";
  } else if (injected == fault::Kind::kNoConvergence) {
    res.status = HinfStatus::kNotConverged;
    res.message = "Hamiltonian eigenvalue problem failed at iteration 1 (injected fault)";
  }
  return res;
}

}  // namespace ew::lti
