// H∞ norm of a continuous-time state-space model by the two-step algorithm of Bruinsma and
// Steinbuch (1990) (the algorithm behind MATLAB's norm(sys, Inf) and SLICOT AB13DD), thesis A
// eq. (2-6), (5-2). With the AB13DD refinements: the lower bound is started from the peak
// frequencies of all modes, from 0, ∞ and a coarse grid; eigenvalues of the Hamiltonian are taken
// as imaginary with a relative tolerance and then verified against the frequency response; the
// iteration count is bounded and a failure is a status, not a wrong number.
#pragma once

#include <string>

#include "lti/state_space.h"

namespace ew::lti {

/// How the upper bound of the two-step iteration is certified.
enum class HinfMethod {
  /// The modal bound when A is diagonalizable with a well-conditioned eigenvector basis (always
  /// for the engine's modal models), otherwise the Hamiltonian test.
  kAuto,
  /// Bruinsma–Steinbuch: the Hamiltonian H(γ) has no imaginary eigenvalue (a (2n)×(2n)
  /// nonsymmetric eigenvalue problem per iteration).
  kHamiltonian,
  /// Interval bound on the pole–residue form G(jω) = D + Σ R_i/(jω − λ_i): on every interval of
  /// [0, ∞) a first-order Taylor model with a rigorous remainder stays below (1 + tolerance)·γ_lb
  /// (bisection until it does); O(n) work per interval instead of O(n³) per test. Falls back to
  /// the Hamiltonian test when the eigenvector basis is ill-conditioned, the decomposition and the
  /// state-space response disagree, or the interval budget runs out.
  kModalBound,
};

struct HinfOptions {
  /// Relative accuracy of the two-step iteration: the Hamiltonian test is made at
  /// γ = (1 + 2·tolerance)·γ_lb. The result is then polished by golden-section search on
  /// σ_max(G(jω)) near the peak, so the returned norm is usually far more accurate.
  double tolerance = 1e-8;
  int max_iterations = 60;
  /// Number of log-spaced frequencies of the coarse initial grid (besides the mode peaks).
  int coarse_grid_points = 40;
  /// A pole with |Re λ| ≤ axis_tolerance · max(1, |λ|) counts as lying on the imaginary axis.
  double axis_tolerance = 1e-12;
  HinfMethod method = HinfMethod::kAuto;
  /// Modal bound: largest accepted condition number of the eigenvector basis (estimate), and the
  /// number of intervals after which the Hamiltonian test takes over.
  double max_eigenvector_condition = 1e8;
  int max_intervals = 50000;
  /// Returns "" or a message naming the option and the violated constraint.
  std::string Check() const;
};

enum class HinfStatus {
  kOk,            // norm is the H∞ norm (to the tolerance)
  kUnstable,      // a pole in the open right half plane: the H∞ norm is infinite
  kPoleOnAxis,    // a pole on the imaginary axis: infinite norm, peak_frequency = |Im λ|
  kNotConverged,  // iteration limit reached: norm is a lower bound (an attained gain)
};

const char* ToString(HinfStatus s);

struct HinfResult {
  HinfStatus status = HinfStatus::kOk;
  double norm = 0.0;            // ‖G‖∞; +inf for kUnstable and kPoleOnAxis
  double peak_frequency = 0.0;  // rad/s where σ_max(G(jω)) = norm; +inf if attained at ω → ∞
  int iterations = 0;           // two-step iterations (Hamiltonian eigenvalue problems)
  int intervals = 0;            // intervals of the modal bound (0 with the Hamiltonian test)
  HinfMethod certified_by = HinfMethod::kHamiltonian;  // kModalBound or kHamiltonian
  std::string message;
};

/// H∞ norm of `sys` (any number of inputs and outputs, D term included). Throws ew::InputError
/// for invalid models or options; numerical outcomes are reported in the status.
HinfResult HinfNorm(const StateSpace& sys, const HinfOptions& options = {});

/// Largest singular value of G(jω) (|G(jω)| for SISO); +inf at a pole.
double SigmaMax(const StateSpace& sys, double omega);

}  // namespace ew::lti
