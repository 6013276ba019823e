#include "lti/margins.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <vector>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/hinf_norm.h"
#include "lti/interconnect.h"

namespace ew::lti {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Bisection in log ω for a sign change of f on [a, b] (f(a)·f(b) < 0).
double Bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  double la = std::log(a), lb = std::log(b);
  for (int it = 0; it < 200 && (lb - la) > 1e-13; ++it) {
    const double lm = 0.5 * (la + lb);
    const double fm = f(std::exp(lm));
    if (fm == 0.0) return std::exp(lm);
    if ((fm < 0) == (fa < 0)) { la = lm; fa = fm; }
    else lb = lm;
  }
  return std::exp(0.5 * (la + lb));
}
}  // namespace

std::string MarginsOptions::Check() const {
  if (!(w_min >= 0)) return "w_min: expected a number >= 0, got " + std::to_string(w_min);
  if (!(w_max >= 0)) return "w_max: expected a number >= 0, got " + std::to_string(w_max);
  if (w_min > 0 && w_max > 0 && !(w_max > w_min))
    return "w_max: expected a number > w_min, got " + std::to_string(w_max);
  if (grid_points < 10) return "grid_points: expected at least 10, got " + std::to_string(grid_points);
  return "";
}

// A sign change of Im L between samples i and i + 1 is a phase crossover only if the phase
// leaves −180° by more than round-off around it: |Im L| / |L| above kPhaseResolution at one of
// the samples i − 1 … i + 2. Far below the bandwidth, a rigid-body double integrator under a
// lead controller has arg L = −180° + O(ω/ωc) while |L| ~ 1e12; there the computed Im L is
// round-off of relative size 1e-6 and changes sign at random (spurious crossings with a
// "gain margin" of −250 dB, e.g. the block with a hole of thesis A chapter 6).
namespace {

constexpr double kPhaseResolution = 1e-5;  // rad

bool PhaseResolved(const std::vector<std::complex<double>>& g, size_t i) {
  const size_t a = i > 0 ? i - 1 : 0, b = std::min(g.size() - 1, i + 2);
  for (size_t k = a; k <= b; ++k)
    if (std::isfinite(std::abs(g[k])) && std::fabs(g[k].imag()) > kPhaseResolution * std::abs(g[k]))
      return true;
  return false;
}

}  // namespace

MarginsResult AllMargins(const StateSpace& loop, const MarginsOptions& opt) {
  loop.Validate("loop");
  if (loop.inputs() != 1 || loop.outputs() != 1)
    throw InputError("loop", "a SISO loop transfer",
                     "a " + std::to_string(loop.outputs()) + "x" + std::to_string(loop.inputs()) +
                         " model");
  if (std::string e = opt.Check(); !e.empty())
    throw InputError("options." + e.substr(0, e.find(':')), e.substr(e.find(':') + 2));
  auto [lo0, hi0] = DefaultFrequencyRange(loop);
  const double lo = opt.w_min > 0 ? opt.w_min : lo0 * 1e-2;
  const double hi = opt.w_max > 0 ? opt.w_max : hi0 * 1e2;
  FrequencyResponseEvaluator eval(loop);
  auto L = [&](double w) { return eval.EvaluateEntry(w, 0, 0); };
  auto logmag = [&](double w) { return std::log(std::abs(L(w))); };
  auto imag = [&](double w) { return L(w).imag(); };

  const std::vector<double> w = AdaptiveFrequencyGrid(loop, lo, hi, opt.grid_points);
  std::vector<std::complex<double>> g(w.size());
  for (size_t i = 0; i < w.size(); ++i) g[i] = L(w[i]);

  MarginsResult r;
  auto add_gain_crossover = [&](double wc) {
    const double arg_deg = std::arg(L(wc)) * 180.0 / M_PI;  // (−180°, 180°]
    const double pm360 = 180.0 + arg_deg;                    // (0°, 360°]
    const double pm = pm360 > 180.0 ? pm360 - 360.0 : pm360;  // (−180°, 180°]
    r.gain_crossovers.push_back({wc, pm, pm360, pm360 * M_PI / 180.0 / wc});
  };
  for (size_t i = 0; i + 1 < w.size(); ++i) {
    const double m0 = std::abs(g[i]), m1 = std::abs(g[i + 1]);
    if (!std::isfinite(m0) || !std::isfinite(m1)) continue;
    if ((m0 - 1.0) * (m1 - 1.0) < 0 || m1 == 1.0) {
      add_gain_crossover(m1 == 1.0 ? w[i + 1] : Bisect(logmag, w[i], w[i + 1]));
    } else if (i > 0 && std::isfinite(std::abs(g[i - 1]))) {
      // Local extremum of |L| at sample i on the same side of 1 as its neighbours: refine it;
      // if the refined extremum lies across 1, there are two crossings in (w[i−1], w[i+1]).
      const double mp = std::abs(g[i - 1]);
      const bool is_max = m0 >= mp && m0 >= m1 && m0 < 1.0;
      const bool is_min = m0 <= mp && m0 <= m1 && m0 > 1.0;
      if (is_max || is_min) {
        const double sg = is_max ? 1.0 : -1.0;
        double a = std::log(w[i - 1]), b = std::log(w[i + 1]);
        const double rr = (std::sqrt(5.0) - 1.0) / 2.0;
        for (int it = 0; it < 100 && b - a > 1e-13; ++it) {
          const double c = b - rr * (b - a), d = a + rr * (b - a);
          if (sg * logmag(std::exp(c)) > sg * logmag(std::exp(d))) b = d; else a = c;
        }
        const double we = std::exp(0.5 * (a + b));
        if (sg * logmag(we) > 0) {
          add_gain_crossover(Bisect(logmag, w[i - 1], we));
          add_gain_crossover(Bisect(logmag, we, w[i + 1]));
        }
      }
    }
    // Phase crossover: Im L changes sign while Re L < 0. A sign change of Im L through a pole
    // (|L| → ∞ between the samples) is excluded by checking the refined point.
    const double i0 = g[i].imag(), i1 = g[i + 1].imag();
    if ((i0 * i1 < 0 || i1 == 0.0) && (g[i].real() < 0 || g[i + 1].real() < 0) &&
        PhaseResolved(g, i)) {
      const double wp = i1 == 0.0 ? w[i + 1] : Bisect(imag, w[i], w[i + 1]);
      const std::complex<double> lp = L(wp);
      if (lp.real() < 0 && std::fabs(lp.imag()) <= 1e-6 * std::abs(lp) && std::isfinite(std::abs(lp))) {
        const double gm = 1.0 / std::abs(lp);
        r.phase_crossovers.push_back({wp, gm, 20.0 * std::log10(gm)});
      }
    }
  }
  std::sort(r.gain_crossovers.begin(), r.gain_crossovers.end(),
            [](const GainCrossover& a, const GainCrossover& b) { return a.omega < b.omega; });
  {
    const Eigen::VectorXcd p = Poles(Feedback(loop));
    r.closed_loop_stable = true;
    for (long i = 0; i < p.size(); ++i)
      if (!(p[i].real() < -1e-12 * std::max(1.0, std::abs(p[i])))) r.closed_loop_stable = false;
  }
  {
    const HinfResult ms = HinfNorm(Feedback(StaticGain(Eigen::MatrixXd::Ones(1, 1)), loop));
    r.ms = ms.norm;
    r.ms_frequency = ms.peak_frequency;
  }
  r.pm_deg = kInf;
  r.wc_gain = kInf;
  r.gm_db = kInf;
  r.wc_phase = kInf;
  r.delay_margin = kInf;
  if (!r.gain_crossovers.empty()) {
    r.pm_deg = r.gain_crossovers.front().phase_margin_360_deg;
    r.wc_gain = r.gain_crossovers.front().omega;
    for (const auto& c : r.gain_crossovers) r.delay_margin = std::min(r.delay_margin, c.delay_margin);
  }
  if (!r.phase_crossovers.empty()) {
    r.gm_db = r.phase_crossovers.front().gain_margin_db;
    r.wc_phase = r.phase_crossovers.front().omega;
  }
  r.message = std::to_string(r.gain_crossovers.size()) + " gain and " +
              std::to_string(r.phase_crossovers.size()) + " phase crossovers on [" +
              std::to_string(lo) + ", " + std::to_string(hi) + "] rad/s";
  return r;
}

}  // namespace ew::lti
