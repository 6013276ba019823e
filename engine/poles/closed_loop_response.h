// Open- and closed-loop responses of a rank-1 feedback on a second-order system (thesis B ch. 6):
//
//   M q̈ + (C + b fᵀ) q̇ + (K + b gᵀ) q = b r,
//
// i.e. u = −fᵀq̇ − gᵀq + r: the input r acts like the control force (a force disturbance at the
// actuator, distributed by b), the output is the displacement q_j of one dof. (f = g = 0 is the
// open loop.) Two routes:
//  - the receptance formula (Sherman–Morrison on the closed-loop pencil, as eq. (6.3)):
//      H_cl(s) b = H(s) b / (1 + (s f + g)ᵀ H(s) b),  H(s) = (s²M + sC + K)⁻¹,
//    one complex LU of the N × N pencil per frequency, no M⁻¹: the frequency response shown;
//  - the state space x = {q̇; q}, A = [−M⁻¹(C + bfᵀ)  −M⁻¹(K + bgᵀ); I 0], B = {M⁻¹b; 0},
//    C = e_{N+j}ᵀ, balanced, by engine/lti: the impulse response (exact ZOH) and the check of
//    the frequency response (largest relative difference of the two routes: frf_check). On the
//    5-dof and beam examples they agree to 1e-10; on the four-bar (‖g‖ = 4e8 N/m against a
//    minimum-norm 9e6) they differ by O(1) near the lightly damped assigned pair −10 ± 220i:
//    that closed loop is so ill-conditioned that its responses are known to a few percent at
//    best (a dense solve of either route in double precision moves them by 0.5 %).
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "lti/state_space.h"
#include "poles/pole_placement.h"

namespace ew::poles {

/// The state-space model above (f, g of size N; zero for the open loop), output dof j in [0, N).
lti::StateSpace FeedbackStateSpace(const SecondOrderSystem& sys, const Eigen::VectorXd& f,
                                   const Eigen::VectorXd& g, long output_dof);

/// Entry j of H_cl(s) b by the receptance formula (m/N for forces and displacements).
std::complex<double> ClosedLoopReceptance(const SecondOrderSystem& sys, const Eigen::VectorXd& f,
                                          const Eigen::VectorXd& g, long output_dof,
                                          std::complex<double> s);

struct ResponseOptions {
  long output_dof = 0;
  int frequency_points = 400;  // base log grid, refined around lightly damped poles
  /// End of the impulse response [s]; ≤ 0: 8 time constants of the slowest closed-loop pole
  /// (its envelope is then down to e⁻⁸), at most 1e4 s.
  double t_final = 0.0;
  int time_samples = 4000;
};

struct FeedbackResponses {
  long output_dof = 0;
  // Frequency response at the output, r → q_j (receptance route).
  std::vector<double> omega;                      // rad/s
  std::vector<double> open_db, closed_db;         // 20 log10 |q_j / r| [dB re 1 m/N, or rad/(N m)]
  std::vector<double> open_phase, closed_phase;   // deg, unwrapped
  double frf_check = 0.0;  // max relative |lti − receptance formula| over the grid, both loops
  double open_peak = 0.0, closed_peak = 0.0;      // largest |q_j / r| on the grid [m/N]
  // Impulse response r = δ(t) [N s], x(0⁻) = 0 (exact ZOH discretization of the free response).
  std::vector<double> t;                          // s
  std::vector<double> open_impulse, closed_impulse;  // q_j(t) [m]
  /// min over the closed-loop poles of −Re λ [1/s]: the rate the closed-loop response decays at.
  double slowest_decay_rate = 0.0;
  std::string message;  // an unstable open or closed loop (empty otherwise)
};

/// Frequency and impulse responses, open vs closed loop, at `options.output_dof`; the
/// closed-loop poles (PlacementResult::closed_loop) fix the time span. Throws ew::InputError
/// naming `prefix` for an output dof out of range; a closed loop that is not asymptotically
/// stable gets t_final from the open loop's scale and says so in `message`.
FeedbackResponses ComputeFeedbackResponses(const SecondOrderSystem& sys, const Eigen::VectorXd& f,
                                           const Eigen::VectorXd& g, const CVec& closed_loop_poles,
                                           const ResponseOptions& options,
                                           const std::string& prefix = "pole_placement");

}  // namespace ew::poles
