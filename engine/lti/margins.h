// Stability margins of a SISO loop transfer L(s) from its state-space frequency response, with
// every crossover listed (like MATLAB's allmargin) and root refinement by bisection.
#pragma once

#include <string>
#include <vector>

#include "lti/state_space.h"

namespace ew::lti {

struct GainCrossover {
  double omega;  // rad/s, |L(jω)| = 1
  /// 180° + arg L(jω) wrapped to (−180°, 180°], as MATLAB's allmargin reports PhaseMargin: a
  /// crossover where L lags by 221° reads −41°, not 319°.
  double phase_margin_deg;
  /// The same margin in (0°, 360°]: 180° + arg L with arg in (−180°, 180°], the convention of
  /// Octave's margin and of the thesis's headline PM (see MarginsResult::pm_deg).
  double phase_margin_360_deg;
  /// s: the smallest positive delay that destabilizes here, phase_margin_360_deg [rad] / ω (as
  /// allmargin's DelayMargin: a delay only adds lag, so a negative PM needs PM + 360°).
  double delay_margin;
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
  /// crossover in (0°, 360°] (phase_margin_360_deg; for thesis A Table 5-1 it equals Octave
  /// margin's minimum over the crossovers, shared/FINDINGS.md), GM at the first phase crossover.
  /// +inf when there is no such crossover. Every crossover's allmargin value is in the lists.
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
