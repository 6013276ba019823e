#include "pdss/validation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/nu_gap.h"

namespace ew::pdss {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::string ValidationOptions::Validate() const {
  if (!(std::isfinite(w_min) && w_min > 0)) return "w_min: expected a positive frequency";
  if (!(std::isfinite(w_max) && w_max > w_min)) return "w_max: expected a frequency above w_min";
  if (frequencies < 2) return "frequencies: expected at least 2";
  if (threads < 1) return "threads: expected at least 1";
  return {};
}

std::vector<double> LogGrid(double w_min, double w_max, int points) {
  std::vector<double> w(static_cast<size_t>(points));
  const double a = std::log10(w_min), b = std::log10(w_max);
  for (int i = 0; i < points; ++i) w[i] = std::pow(10.0, a + (b - a) * i / (points - 1.0));
  w.front() = w_min;
  w.back() = w_max;
  return w;
}

std::pair<double, double> FirstEigenfrequency(const lti::StateSpace& sys) {
  const std::vector<lti::PoleInfo> poles = lti::DescribePoles(lti::Poles(sys));
  double largest = 0.0;
  for (const auto& p : poles) largest = std::max(largest, p.natural_frequency);
  for (const auto& p : poles)  // sorted by |λ|
    if (p.natural_frequency > 1e-8 * largest) return {p.natural_frequency, p.damping};
  return {kNaN, kNaN};
}

double ResonancePeak(const lti::StateSpace& sys, double omega_n, double zeta) {
  if (!(omega_n > 0)) return kNaN;
  const double half = std::max(4.0 * std::fabs(zeta), 1e-3);
  std::vector<double> grid;
  for (int i = 0; i <= 40; ++i) grid.push_back(omega_n * (1.0 - half + 2.0 * half * i / 40.0));
  return lti::PeakGain(sys, 0, 0, grid).first;
}

ValidationResult ValidatePdss(const PdssModel& model, const Eigen::MatrixXd& points,
                              const std::vector<lti::StateSpace>& true_models,
                              const ValidationOptions& options, const core::Control& control,
                              double progress_from, double progress_to) {
  if (std::string why = options.Validate(); !why.empty()) throw InputError("validation", why);
  if ((size_t)points.rows() != true_models.size())
    throw InputError("points", std::to_string(true_models.size()) + " rows (one per true model)",
                     std::to_string(points.rows()));
  for (size_t j = 0; j < true_models.size(); ++j)
    if (true_models[j].inputs() != model.inputs() || true_models[j].outputs() != model.outputs())
      throw InputError("true_models[" + std::to_string(j) + "]",
                       "a model with the inputs and outputs of the PDSS model");
  const auto t0 = std::chrono::steady_clock::now();
  ValidationResult out;
  out.omega = LogGrid(options.w_min, options.w_max, options.frequencies);
  const size_t nv = true_models.size(), M = out.omega.size();
  out.models.assign(nv, {});
  const bool complete = core::ParallelFor(
      nv, options.threads,
      [&](size_t j) {
        ModelComparison& c = out.models[j];
        const lti::StateSpace& g = true_models[j];
        const lti::StateSpace p = model.Evaluate(points.row((long)j).transpose());
        const lti::FrequencyResponseEvaluator eg(g), ep(p);
        c.relative_error.resize(M);
        for (size_t i = 0; i < M; ++i) {
          const Eigen::MatrixXcd G = eg.Evaluate(out.omega[i]), P = ep.Evaluate(out.omega[i]);
          double worst = 0.0;
          for (long a = 0; a < G.rows(); ++a)
            for (long b = 0; b < G.cols(); ++b)
              worst = std::max(worst, std::abs(G(a, b) - P(a, b)) / std::abs(G(a, b)));
          c.relative_error[i] = worst;
        }
        if (options.gaps) {
          const lti::NuGapResult r = lti::NuGap(g, p);
          c.gap = r.gap;
          c.winding_condition = r.winding_condition;
        }
        if (options.peaks) {
          const auto [wt, zt] = FirstEigenfrequency(g);
          const auto [wp, zp] = FirstEigenfrequency(p);
          c.omega1_true = wt;
          c.omega1_pdss = wp;
          c.peak_true = ResonancePeak(g, wt, zt);
          c.peak_pdss = ResonancePeak(p, wp, zp);
        }
      },
      control, "validation models", progress_from, progress_to);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!complete) {
    out.ok = false;
    out.cancelled = true;
    out.message = "cancelled";
    return out;
  }
  out.envelope.assign(M, 0.0);
  for (const auto& c : out.models)
    for (size_t i = 0; i < M; ++i) out.envelope[i] = std::max(out.envelope[i], c.relative_error[i]);
  double sum = 0.0;
  for (double e : out.envelope) sum += e;
  out.e_tot = sum / static_cast<double>(M);
  if (options.gaps) {
    double gsum = 0.0;
    for (const auto& c : out.models) {
      out.gap_inf = std::max(out.gap_inf, c.gap);
      gsum += c.gap;
      out.winding_failures += c.winding_condition ? 0 : 1;
    }
    out.gap_2 = nv ? gsum / static_cast<double>(nv) : 0.0;
  }
  return out;
}

}  // namespace ew::pdss
