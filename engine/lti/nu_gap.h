// Vinnicombe ν-gap metric δν(P1, P2), thesis A eq. (4-17), for SISO models.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "lti/state_space.h"

namespace ew::lti {

struct NuGapResult {
  double gap = 1.0;              // δν in [0, 1]
  bool winding_condition = false;  // true: δν = sup_ω κ(P1(jω), P2(jω)); false: δν = 1
  /// wno det(1 + P2~ P1) + η(P1) − η(P2) − η0(P2), the index that must be 0 (Vinnicombe 1993);
  /// meaningless when 1 + P2~P1 vanishes on the imaginary axis (then `message` says so).
  int index = 0;
  double peak_frequency = 0.0;   // rad/s where the chordal distance is largest (+inf: at ω → ∞)
  std::string message;
};

/// ν-gap of two models with the same numbers of inputs and outputs (thesis A eq. (4-17)). The
/// winding-number condition (with det(I + P2~P1) for MIMO) is decided
/// algebraically, without any frequency grid: with F = 1 + P2~ P1 (P~(s) = P(−s)ᵀ, realized as
/// (−Aᵀ, −Cᵀ, Bᵀ, Dᵀ)) and the D-contour indented to the right around imaginary-axis poles,
/// the argument principle gives wno F = Z(F) − P(F), the open right-half-plane zeros
/// (eigenvalues of A_F − B_F D_F⁻¹ C_F) minus poles (eigenvalues of A1 and −A2ᵀ) of F. The
/// condition is F(jω) ≠ 0 for all ω including ∞ and wno F + η(P1) − η(P2) − η0(P2) = 0,
/// η = open RHP poles, η0 = imaginary-axis poles. Realizations are assumed minimal (an
/// uncontrollable or unobservable unstable mode changes the counts).
/// When the condition holds, δν = sup_ω κ(ω), κ = |P1 − P2| / √((1 + |P1|²)(1 + |P2|²)), taken on
/// an adaptive grid that resolves every lightly damped pole of both models, at ω = 0 and ∞, and
/// refined by golden-section search at every local maximum.
NuGapResult NuGap(const StateSpace& p1, const StateSpace& p2);

/// Chordal distance κ(a, b) = |a − b| / √((1 + |a|²)(1 + |b|²)); infinite arguments allowed.
double ChordalDistance(std::complex<double> a, std::complex<double> b);

/// Matrix chordal distance σ_max((I + b b*)^−½ (a − b) (I + a* a)^−½) (Vinnicombe's Ψ(a, b)).
/// Thesis A eq. (4-17) prints (I + P1 P1*)^−½ on the right, which only fits square P; the
/// standard (I + P1* P1)^−½ is used (identical for SISO). Throws ew::InputError for non-finite
/// entries.
double ChordalDistance(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b);

}  // namespace ew::lti
