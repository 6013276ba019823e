// Receptance-based partial pole placement with the free poles in an LMI region (thesis B ch. 6)
// for a general second-order system with one input (eq. (6.1)):
//   M q̈ + C q̇ + K q = b u,   u = −fᵀ q̇ − gᵀ q.
//
// 1. Controllability (6.2), per open-loop pole λ: with w the left singular vector of
//    P(λ) = λ²M + λC + K for its smallest singular value, the measure |wᴴ b| / ‖b‖ (0 when
//    rank[P(λ) | b] < N). Poles below `controllability_tolerance` make the problem an error.
// 2. Receptance method (6.3)–(6.7): t_i = H(μ_i) b by a complex LU of P(μ_i) (no state-space
//    inversion); the rows [μ_i t_iᵀ, t_iᵀ] k = −1 are written in real form (a real μ gives one
//    real row, a conjugate pair gives the real and imaginary parts of one row), so T is p × 2N
//    real and k = {f; g} real. Minimum-norm particular solution k0 = T⁺(−1) and an orthonormal
//    basis V of ker T, both from one SVD (rank p required, else an error naming the reason).
// 3. Reduced system (6.12)–(6.15): with U = Vᵀ (V orthonormal, so U is its pseudo-inverse),
//    Â = Vᵀ(A − B k0ᵀ)V, B̂ = VᵀB, k = k0 + V k̂ (k̂ = VᵀV k_r = k_r). The eigenvalues of Â − B̂k̂ᵀ
//    are the 2N − p free poles: the columns x_i = {μ_i t_i; t_i} span an A_CL-invariant subspace
//    for every k with Tk = −1, and V spans its orthogonal complement, so in the basis [X, V]
//    A_CL is block triangular (this is the proof the thesis says is missing after (6.20)).
// 4. Synthesis (6.17)–(6.18) by CSDP. As printed (6.18) is homogeneous in (X, l), so its infimum
//    is 0 at X → 0: we normalize by X ⪰ I. The strict ≺ 0 is replaced by a tightened region: each
//    part's R becomes R + (margin / margin_scale) I, so the free poles end at least `margin` from
//    the boundary (the minimum-norm solution otherwise puts them on it). The SDP is
//      minimize τ  s.t.  X − I ⪰ 0,  −F_k(X, l)/ω0 ⪰ 0 for each part k,  [τ l; lᵀ I] ⪰ 0,
//    with ω0 = max(1, max |λ(Â)|) (a uniform scaling of an LMI, which changes nothing). For
//    conditioning: V is orthonormal in the mass- and frequency-scaled state (pole_placement.cc);
//    the SDP sees Â in a similarity G (its real modal basis when well conditioned, else
//    diagonal balancing), so ‖l‖ is measured in those coordinates; l enters as l/σ with σ
//    retried over max(1, ‖k0‖)·100^j, j = 0..3 (CSDP fails for too small a σ, the optimum
//    does not depend on it). None of these changes the free poles a given k̂ produces.
// 5. Asymmetric C, K: we do not use the asymmetric extension (6.21)–(6.23). Step 2 factors the
//    full (possibly non-symmetric) P(μ) directly, and the invariance argument of step 3 needs no
//    symmetry: t_i = H(μ_i)b gives a closed-loop eigenvector {μ_i t_i; t_i} for any M, C, K
//    (P(μ)t = b and (kᵀx)= −1 give (P(μ) + b(μfᵀ + gᵀ))t = 0). So the full receptance makes the
//    decomposition C = C_s + C_a unnecessary.
// 6. Checks: the relative characteristic residual at each μ_i
//      |1 + (μ_i f + g)ᵀ H(μ_i) b| / (1 + |μ_i fᵀt_i| + |gᵀ t_i|),
//    and the free poles' margins from the balanced reduced matrix (a small, well-conditioned
//    problem); the closed-loop poles of the balanced full state matrix are reported as well.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "poles/lmi_region.h"

namespace ew::poles {

using CVec = Eigen::VectorXcd;

struct SecondOrderSystem {
  Eigen::MatrixXd M, C, K;  // N × N (C, K need not be symmetric)
  Eigen::VectorXd b;        // N
  int dofs() const { return static_cast<int>(M.rows()); }
  /// Throws ew::InputError naming `prefix.M` etc. for sizes, non-finite entries, a singular M.
  void Validate(const std::string& prefix) const;
};

struct PlacementOptions {
  /// Distance every free pole must keep from the region boundary (rad/s); ≤ 0: 1e-4 × the
  /// largest open-loop |λ|.
  double margin = 0.0;
  double controllability_tolerance = 1e-8;
  /// Relative tolerance for pairing a target with its conjugate.
  double conjugate_tolerance = 1e-9;
  std::string solver = "CSDP";
};

struct PlacementResult {
  bool ok = false;
  std::string message;  // the reason when !ok, a summary otherwise
  int n = 0, p = 0;     // dofs N, assigned poles p
  CVec open_loop;                          // 2N, balanced companion matrix
  Eigen::VectorXd controllability;         // per open-loop pole, |wᴴb| / ‖b‖
  CVec desired;                            // p, as given
  Eigen::VectorXd residuals;               // p, relative characteristic residuals
  CVec assigned_closed_loop;               // p, the closed-loop pole nearest to each target
  CVec free_poles;                         // 2N − p, eigenvalues of Â − B̂k̂ᵀ
  Eigen::VectorXd free_margins;            // per free pole (RegionSpec::Margin)
  CVec closed_loop;                        // 2N, balanced full closed-loop state matrix
  Eigen::VectorXd f, g, f0, g0;            // gains and the minimum-norm particular gains
  double margin_used = 0.0;
  double assigned_residual_max = 0.0;
  bool free_poles_in_region = false;
  double free_pole_margin_min = 0.0;
  // SDP
  std::string sdp_status;
  int sdp_iterations = 0;
  int sdp_variables = 0;
  std::vector<int> sdp_blocks;
  double sdp_seconds = 0.0;
  double sdp_sigma = 0.0;  // the scaling of l that CSDP solved with
};

/// Open-loop poles (eigenvalues of the balanced state matrix of M q̈ + C q̇ + K q = 0).
CVec OpenLoopPoles(const SecondOrderSystem& sys);
/// |wᴴ b| / ‖b‖ with w the left singular vector of λ²M + λC + K for its smallest singular value.
double ControllabilityMeasure(const SecondOrderSystem& sys, std::complex<double> lambda);
/// t = H(μ) b = (μ²M + μC + K)⁻¹ b.
CVec ReceptanceTimesB(const SecondOrderSystem& sys, std::complex<double> mu);
/// Relative characteristic residual |1 + (μf + g)ᵀH(μ)b| / (1 + |μ fᵀt| + |gᵀt|).
double CharacteristicResidual(const SecondOrderSystem& sys, const Eigen::VectorXd& f,
                              const Eigen::VectorXd& g, std::complex<double> mu);
/// Eigenvalues after diagonal balancing (Parlett–Reinsch, powers of 2).
CVec BalancedEigenvalues(const Eigen::MatrixXd& A);
Eigen::VectorXd BalancingScaling(const Eigen::MatrixXd& A);

/// The whole method; never throws for numerical outcomes (ok = false with the reason). Throws
/// ew::InputError (naming `prefix`) for malformed input: sizes, empty region list is allowed
/// (the free poles are then unconstrained and the gains are the minimum-norm ones).
PlacementResult PlacePoles(const SecondOrderSystem& sys, const CVec& targets,
                           const RegionSpec& region, const PlacementOptions& options = {},
                           const std::string& prefix = "pole_placement");

}  // namespace ew::poles
