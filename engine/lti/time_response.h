// Time responses by exact zero-order-hold discretization: for a sample time h,
//   exp([A B; 0 0] h) = [Φ Γ; 0 I],  x[k+1] = Φ x[k] + Γ u[k],  y[k] = C x[k] + D u[k],
// which is exact for inputs that are constant between samples (steps).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "lti/state_space.h"

namespace ew::lti {

struct DiscreteStateSpace {
  Eigen::MatrixXd Phi, Gamma, C, D;
  double h = 0.0;  // s
};

/// ZOH discretization with sample time h > 0 (matrix exponential by Padé scaling and squaring).
DiscreteStateSpace DiscretizeZoh(const StateSpace& sys, double h);

struct TimeResponse {
  std::vector<double> t;  // s, 0, h, 2h, ..., t_final
  std::vector<double> y;  // output `out` for a unit step on input `in` (x(0) = 0)
};

/// Unit-step response of channel (out, in) on [0, t_final] with `samples` + 1 equally spaced
/// points. For a disturbance response pass the disturbance-to-output system (OneDofLoop::SG).
TimeResponse StepResponse(const StateSpace& sys, double t_final, int samples = 2000, long out = 0,
                          long in = 0);

struct StepInfo {
  double final_value = 0.0;      // DC gain −C A⁻¹ B + D when A is invertible, else last sample
  double rise_time = 0.0;        // s, first 10 % to first 90 % of the final value (interpolated)
  double overshoot_percent = 0;  // (max y − final) / |final| · 100, ≥ 0
  double peak = 0.0;
  double peak_time = 0.0;
  double settling_time = 0.0;    // s, last time |y − final| > 2 % |final| (interpolated)
  bool settled = false;          // the response is within the 2 % band at t_final
  std::string message;
};

/// Step characteristics (MATLAB stepinfo conventions: 10–90 % rise time, 2 % settling band).
/// `final_value` is used as the reference when finite; pass NaN to take it from `sys`.
StepInfo ComputeStepInfo(const TimeResponse& r, double final_value);

/// DC gain of channel (out, in): −C A⁻¹ B + D; NaN-free: returns +inf when A is singular.
double DcGain(const StateSpace& sys, long out = 0, long in = 0);

}  // namespace ew::lti
