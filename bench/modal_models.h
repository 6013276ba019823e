// Test systems of the frequency-response benchmarks: modal models in thesis A's regime, modes at
// 10, 20, … rad/s with ζ = 0.005, force input on every mode and alternating-sign position output.
#pragma once

#include "lti/state_space.h"

namespace ew::bench {

inline lti::StateSpace LightlyDampedModalModel(int modes) {
  lti::StateSpace s;
  const int n = 2 * modes;
  s.A = Eigen::MatrixXd::Zero(n, n);
  s.B = Eigen::MatrixXd::Zero(n, 1);
  s.C = Eigen::MatrixXd::Zero(1, n);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  for (int k = 0; k < modes; ++k) {
    const double w = 10.0 * (k + 1), z = 0.005;
    s.A(2 * k, 2 * k + 1) = 1;
    s.A(2 * k + 1, 2 * k) = -w * w;
    s.A(2 * k + 1, 2 * k + 1) = -2 * z * w;
    s.B(2 * k + 1, 0) = 1;
    s.C(0, 2 * k) = (k % 2 ? -1.0 : 1.0);
  }
  return s;
}

}  // namespace ew::bench
