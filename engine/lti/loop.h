// The one-degree-of-freedom feedback loop of thesis A figure 5-1 / eq. (5-1): plant G, controller C,
// u = C e, e = r − y. For SISO G and C.
#pragma once

#include <Eigen/Dense>

#include "lti/state_space.h"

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

}  // namespace ew::lti
