// The one-degree-of-freedom feedback loop of thesis A figure 5-1 / eq. (5-1): plant G, controller C,
// u = C e, e = r − y. For SISO G and C.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "lti/hinf_norm.h"
#include "lti/margins.h"
#include "lti/state_space.h"
#include "lti/tunable.h"

namespace ew::lti {

struct OneDofLoop {
  StateSpace L;   // G C, the loop transfer (states [x_C; x_G])
  StateSpace S;   // (1 + L)⁻¹, sensitivity (r → e), thesis A eq. (5-1)
  StateSpace T;   // L (1 + L)⁻¹, complementary sensitivity (r → y)
  StateSpace SG;  // (1 + G C)⁻¹ G, input disturbance → output (d at the plant input)
  Eigen::VectorXcd closed_loop_poles;  // eigenvalues of the closed-loop A (states of G and C)
  /// All closed-loop poles with Re λ < −1e-12 · max(1, |λ|): internally stable (the closed-loop
  /// A contains every state of G and C, so hidden unstable cancellations are caught).
  bool closed_loop_stable = false;
};

/// Builds the loop of figure 5-1. Throws ew::InputError unless G and C are SISO and valid.
OneDofLoop MakeOneDofLoop(const StateSpace& G, const StateSpace& C);

/// OneDofLoop::closed_loop_poles alone: the eigenvalues of the closed-loop A (states [x_C; x_G]),
/// sorted as Poles sorts, without building the loop's transfer functions (the optimizers'
/// stability constraints evaluate this millions of times). Throws ew::InputError as
/// MakeOneDofLoop does.
Eigen::VectorXcd ClosedLoopPoles(const StateSpace& G, const StateSpace& C);

/// The quantities of the `loop_analysis` study (issue 4) for plant G, tunable controller C and
/// performance weight Wp: margins of L = GC, Ms, ‖Wp S‖∞ (thesis A eq. (2-6)) with its gradient.
struct LoopAnalysis {
  OneDofLoop loop;
  MarginsResult margins;  // pm_deg, gm_db, wc_gain, wc_phase, ms, closed_loop_stable, ...
  HinfResult wps;         // ‖Wp S‖∞ and its peak frequency
  /// d‖Wp S‖∞ / d(parameter), parameters ordered as C.ParameterNames() then Wp.ParameterNames()
  /// (names in `gradient_names`). By Danskin's theorem, at the peak frequency ω*:
  ///   d|Wp S| = Re(conj(Wp S) · (dWp · S − Wp S² G dC)) / |Wp S|,
  /// valid when the peak is attained at a single frequency (otherwise a subgradient). Empty if
  /// the closed loop is unstable or the norm did not converge.
  std::vector<double> gradient;
  std::vector<std::string> gradient_names;
};

LoopAnalysis AnalyzeLoop(const StateSpace& G, const TunableBlock& C, const TunableBlock& Wp);

}  // namespace ew::lti
