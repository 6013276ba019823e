// The allowable subspace of active eigenstructure assignment (thesis B §7.2) and the projection
// of a desired eigenvector onto it.
//
// For M q̈ + K q = B u with state feedback, an eigenpair (ω, u) can be assigned only if
// u = H(ω) B x for some x ∈ R^{N_B} (7.8), with the (undamped) receptance H(ω) = (K − ω²M)⁻¹.
// So the eigenvectors reachable at ω span Ψ(ω) = span{H(ω) B} (7.9). A desired vector outside
// Ψ(ω) is replaced by its orthogonal projection (7.22); the cosine of the angle between the two,
// ‖u_p‖ / ‖u‖, measures how far active control alone is from the desired shape (1: reachable).
#pragma once

#include <Eigen/Dense>
#include <string>

namespace ew::hybrid {

/// H(ω) B = (K − ω²M)⁻¹ B by a pivoted LU. Throws ew::InputError naming `field` when the sizes
/// disagree, an entry is not finite, or K − ω²M is singular (ω is an eigenfrequency of (M, K)).
Eigen::MatrixXd ReceptanceTimesB(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                 const Eigen::MatrixXd& B, double omega,
                                 const std::string& field = "omega");

/// Orthonormal basis (N × r) of span{L}: the left singular vectors of L whose singular value
/// exceeds rank_tolerance · σ_max (r = numerical rank; a zero L gives r = 0).
Eigen::MatrixXd OrthonormalBasis(const Eigen::MatrixXd& L, double rank_tolerance = 1e-12);

/// Orthonormal basis of Ψ(ω) (7.9).
Eigen::MatrixXd AllowableBasis(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                               const Eigen::MatrixXd& B, double omega);

struct Projection {
  Eigen::VectorXd projected;  // u_p = Q Qᵀ u, equal to L (LᵀL)⁻¹ Lᵀ u of (7.22) for full-rank L
  double cosine = 0;          // ‖u_p‖ / ‖u‖ ∈ [0, 1]
};

/// Projection (7.22) of u onto the span of the orthonormal basis Q (from OrthonormalBasis).
/// Throws ew::InputError naming `field` when u has the wrong length, is not finite or is zero.
Projection ProjectOnto(const Eigen::MatrixXd& Q, const Eigen::VectorXd& u,
                       const std::string& field = "u");

}  // namespace ew::hybrid
