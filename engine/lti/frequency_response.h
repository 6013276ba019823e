// Frequency response G(jω) = C (jωI − A)⁻¹ B + D, evaluated through one Hessenberg reduction of
// A so that each frequency costs O(n² m) instead of a dense O(n³) solve.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "lti/state_space.h"

namespace ew::lti {

class FrequencyResponseEvaluator {
 public:
  explicit FrequencyResponseEvaluator(const StateSpace& sys);
  /// G(jω), outputs x inputs. Entries are ±inf when jω is (numerically) a pole.
  Eigen::MatrixXcd Evaluate(double omega) const;
  /// The one entry G_out,in(jω) without allocating (the optimizers' sampled constraints call
  /// this millions of times, from several threads): ±inf when jω is (numerically) a pole.
  /// (out, in) must be a channel of the model.
  std::complex<double> EvaluateEntry(double omega, long out, long in) const;
  /// The Hessenberg form H = QᵀAQ (Q orthogonal) and QᵀB, CQ, D: the same transfer function.
  const Eigen::MatrixXd& hessenberg() const { return H_; }
  const Eigen::MatrixXd& transformed_b() const { return Bt_; }
  const Eigen::MatrixXd& transformed_c() const { return Ct_; }

 private:
  // Solves (jωI − H) X = X in place (X holds columns of QᵀB on entry); false at a pole.
  bool SolveShifted(double omega, Eigen::MatrixXcd& X) const;

  Eigen::MatrixXd H_;   // Qᵀ A Q, upper Hessenberg
  Eigen::MatrixXd Bt_;  // Qᵀ B
  Eigen::MatrixXd Ct_;  // C Q
  Eigen::MatrixXcd Ct_complex_;  // C Q as complex, for the product in Evaluate
  Eigen::MatrixXd D_;
};

/// Bode data of one SISO channel on a frequency grid [rad/s].
struct BodeData {
  std::vector<double> omega;          // rad/s, increasing
  std::vector<double> magnitude_db;   // 20 log10 |G|
  std::vector<double> phase_deg;      // unwrapped, continuous along the grid
};

/// Log-spaced grid on [w_min, w_max] with `points` points, refined around every lightly damped
/// pole inside the range so that resonance peaks are resolved (a pole with damping ζ gets points
/// at ωn·(1 + kζ), k in [−8, 8]), sorted and without duplicates.
std::vector<double> AdaptiveFrequencyGrid(const StateSpace& sys, double w_min, double w_max,
                                          int points);

/// A frequency range that shows every pole and zero-free decade of interest: two decades below
/// the smallest nonzero pole magnitude to two above the largest (1e-2..1e2 for a static gain).
std::pair<double, double> DefaultFrequencyRange(const StateSpace& sys);

/// Poles minus zeros of channel (out, in) at the origin: those of magnitude below 1e-3·w0 (at
/// the lowest plotted frequency w0 they act as integrators or differentiators; the rigid-body
/// mode of a structure counts 2). Zeros of a non-minimal channel cancel its decoupled poles.
int OriginPoleExcess(const StateSpace& sys, long out, long in, double w0);

/// The 360° branch of the phase at the lowest frequency w0 as MATLAB draws it: G ≈ k/sⁿ there
/// starts at −90n° (k > 0) or −90n° + 180° (k < 0, k ≈ G(jw0)·(jw0)ⁿ), so the principal
/// `principal_deg` of G(jw0) = `g0` is moved by the multiple of 360° that brings it nearest to
/// that value: a double integrator starts at −180°, not +180°; a triple one at −270°.
double LowFrequencyPhaseBranch(double principal_deg, int n, std::complex<double> g0, double w0);

/// Bode data of channel (out, in) on the given grid: the phase starts on the branch of
/// LowFrequencyPhaseBranch and is unwrapped continuously from there; unwrapping assumes the grid
/// resolves the phase (AdaptiveFrequencyGrid does for lightly damped poles).
BodeData Bode(const StateSpace& sys, long out, long in, const std::vector<double>& omega);

/// Largest gain |G_out,in(jω)| on the grid, refined by golden-section search between the grid
/// neighbours of the largest sample. Returns {gain, omega}.
std::pair<double, double> PeakGain(const StateSpace& sys, long out, long in,
                                   const std::vector<double>& omega);

/// Singular values of G(jω) (MIMO "sigma plot"), one vector per frequency, each sorted in
/// decreasing order; +inf entries at a pole.
std::vector<Eigen::VectorXd> SingularValueResponse(const StateSpace& sys,
                                                   const std::vector<double>& omega);

}  // namespace ew::lti
