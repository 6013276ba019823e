// Stability margins of a SISO loop transfer L(s) from its state-space frequency response, with
// every crossover listed (like MATLAB's allmargin) and root refinement by bisection.
#pragma once

#include <string>
#include <vector>

#include "lti/state_space.h"

namespace ew::lti {

struct GainCrossover {
  double omega;             // rad/s, |L(jω)| = 1
  double phase_margin_deg;  // 180° + arg L(jω), arg in (−180°, 180°]: a value in (0°, 360°]
  double delay_margin;      // s: phase margin [rad] / ω (the delay that destabilizes here)
};

struct PhaseCrossover {
  double omega;           // rad/s, arg L(jω) = −180° (mod 360°): L real and negative
  double gain_margin;     // 1 / |L(jω)| (linear)
  double gain_margin_db;  // −20 log10 |L(jω)|
};

struct MarginsResult {
  std::vector<GainCrossover> gain_crossovers;    // increasing frequency
  std::vector<PhaseCrossover> phase_crossovers;  // increasing frequency
  /// Headline values as the thesis tables report them: PM at the first (lowest-frequency) gain
  /// crossover, GM at the first phase crossover. +inf when there is no such crossover.
  double pm_deg = 0.0;
  double wc_gain = 0.0;   // rad/s, frequency of the headline PM
  double gm_db = 0.0;
  double wc_phase = 0.0;  // rad/s, frequency of the headline GM
  /// Smallest delay margin over all gain crossovers (s); +inf without crossover.
  double delay_margin = 0.0;
  /// Poles of the unity-feedback loop L/(1 + L) all in the open left half plane (margins of an
  /// unstable loop are not stability margins).
  bool closed_loop_stable = false;
  /// Ms = ‖S‖∞ = ‖(1 + L)⁻¹‖∞ (thesis A eq. (5-2)) and its frequency; +inf if unstable.
  double ms = 0.0;
  double ms_frequency = 0.0;
  std::string message;
};

struct MarginsOptions {
  double w_min = 0.0;  // rad/s; 0: two decades below DefaultFrequencyRange
  double w_max = 0.0;  // rad/s; 0: two decades above DefaultFrequencyRange
  int grid_points = 2000;  // log-spaced base grid (refined around lightly damped poles)
  std::string Check() const;
};

/// All gain and phase crossovers of a SISO loop L on [w_min, w_max]. Crossings are bracketed on
/// an adaptive grid (AdaptiveFrequencyGrid, which resolves lightly damped resonances) and refined
/// by bisection in log ω to 1e-13 relative: on log|L| for gain crossovers and on Im L (with
/// Re L < 0) for phase crossovers. A resonance that pokes through |L| = 1 between two grid
/// points is caught by golden-section refinement of every local extremum of |L| on the grid.
MarginsResult AllMargins(const StateSpace& loop, const MarginsOptions& options = {});

}  // namespace ew::lti
