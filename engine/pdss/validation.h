// Validation indicators of a PDSS model against "true" models on a dense grid (thesis A §4-4):
//   E_tot   = 1/M Σ_i max_j σ(E(jω_i)/G_true(jω_i))_j   (eq. (4-15), (4-16)), E = G_true − G_pdss,
//             M log-spaced ω_i in [ω1, ωM], N_v validation models j;
//   E_νg∞   = max_j δν(G_true,j, G_pdss,j)                (eq. (4-17), (4-18));
//   E_νg2   = 1/N_v Σ_j δν(G_true,j, G_pdss,j)             (eq. (4-19)).
// σ(E/G) of a SISO model is |E|/|G_true| (the thesis's models are SISO); for several channels the
// largest |E_ab/G_true,ab| over the channels is used (an element-wise relative error, since E/G
// is not defined for matrices). The validation models are independent evaluations and run in
// parallel.
//
// Alongside: the per-model error curves |E(jω)/G_true(jω)| (figure 4-4 left), the gap per model
// (figure 4-4 right), and the first eigenfrequency and its resonance peak (figure 4-6).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "lti/state_space.h"
#include "core/parallel.h"
#include "pdss/pdss_model.h"

namespace ew::pdss {

struct ValidationOptions {
  double w_min = 10.0, w_max = 100.0;  // ω1, ωM [rad/s]
  int frequencies = 500;               // M
  int threads = 2;
  bool gaps = true;   // ν-gap indicators (the expensive part)
  bool peaks = true;  // first eigenfrequency and resonance peak per model
  /// Empty if valid, otherwise the option and the violated constraint.
  std::string Validate() const;
};

struct ModelComparison {
  double gap = 1.0;                    // δν(G_true, G_pdss)
  bool winding_condition = false;      // false: δν = 1 by definition (eq. (4-17), Index ≠ 0)
  std::vector<double> relative_error;  // |E/G_true| at each ω_i
  // First nonzero eigenfrequency [rad/s] and |G(jω)| at its resonance peak; NaN if none.
  double omega1_true = 0.0, omega1_pdss = 0.0;
  double peak_true = 0.0, peak_pdss = 0.0;
};

struct ValidationResult {
  bool ok = true;
  bool cancelled = false;
  std::string message;
  std::vector<double> omega;            // the M frequencies
  std::vector<double> envelope;         // max_j |E/G_true| at each ω_i (the summand of eq. (4-16))
  std::vector<ModelComparison> models;  // per validation point
  double e_tot = 0.0;                   // eq. (4-16)
  double gap_inf = 0.0;                 // eq. (4-18)
  double gap_2 = 0.0;                   // eq. (4-19)
  int winding_failures = 0;             // models whose gap is 1 because Index ≠ 0
  double seconds = 0.0;
};

/// M log-spaced frequencies from w_min to w_max (both included).
std::vector<double> LogGrid(double w_min, double w_max, int points);

/// Compares the frozen PDSS model P(points_j) with true_models[j] for every validation point.
/// Throws ew::InputError for invalid options or mismatched sizes/shapes.
ValidationResult ValidatePdss(const PdssModel& model, const Eigen::MatrixXd& points,
                              const std::vector<lti::StateSpace>& true_models,
                              const ValidationOptions& options = {}, const core::Control& control = {},
                              double progress_from = 0.0, double progress_to = 1.0);

/// The lowest nonzero natural frequency of the poles [rad/s] (rigid-body poles, |λ| below 1e-8 of
/// the largest, are skipped) and its damping ratio; NaN if every pole is at the origin.
std::pair<double, double> FirstEigenfrequency(const lti::StateSpace& sys);
/// |G(jω)| (channel 0,0) at the resonance peak near a lightly damped pole ωn with damping ζ: the
/// maximum over [ωn(1 − 4ζ), ωn(1 + 4ζ)], refined by golden-section search.
double ResonancePeak(const lti::StateSpace& sys, double omega_n, double zeta);

}  // namespace ew::pdss
