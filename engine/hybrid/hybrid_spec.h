// The hybrid (passive + active) eigenstructure-assignment specification of thesis B §7.2–7.3.
//
//   base system M q̈ + K q = B v (7.1), N dofs, SI units; v = Gᵀ q (7.3), closed loop
//   M q̈ + (K − B Gᵀ) q = … (7.4);
//   B = unit forces on the actuated dofs (N × N_B);
//   structural modifications ΔM(x) = Σ x_r dM_r, ΔK(x) = Σ x_r dK_r with x in the box
//   Γ = {x^L ≤ x ≤ x^U} (the modifiable parameters and topology matrices of engine/assign,
//   assign::ModificationParameter);
//   desired eigenpairs (ω_i, u_i), i = 1 … N_e, with complete vectors u_i ∈ R^N.
//
// Clamped dofs are fixed to the ground: Reduced() removes their rows and columns (a desired
// vector must be 0 there, an actuator there is refused: a force on a fixed point does nothing).
//
// The rank-minimization problems (7.15) work on the affine matrix
//   X(x) = [B | s_1 c_1(x) | … | s_Ne c_Ne(x)],  c_i(x) = (K + ΔK(x) − ω_i²(M + ΔM(x))) u_i (7.12),
// with fixed column scales s_i (ColumnScales): the rank of X does not depend on them, but the
// two algorithms' costs do (Frobenius norm, trace): s_i = 1/‖c_i(0)‖ puts the c columns on the
// unit scale of B's columns, so the costs weigh a wrong direction of c_i rather than its size.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "assign/assignment_spec.h"

namespace ew::hybrid {

struct HybridTarget {
  std::string name;
  double frequency_hz = 0.0;
  Eigen::VectorXd u;  // N, desired eigenvector (any scale, nonzero)
};

struct HybridSpec {
  Eigen::MatrixXd M, K;                 // N × N, symmetric
  std::vector<std::string> dof_names;   // N or empty
  std::vector<assign::ModificationParameter> parameters;  // Γ (bounds) and topologies
  std::vector<HybridTarget> targets;
  std::vector<int> actuators;           // dofs with a unit control force: the columns of B
  std::vector<int> clamped;             // dofs fixed to the ground

  int dofs() const { return static_cast<int>(M.rows()); }
  /// Throws ew::InputError naming `prefix.targets[1].u`, `prefix.parameters[2]`,
  /// `prefix.actuators[0]` … for: M, K not square, of different sizes, not symmetric or not
  /// finite; a topology matrix of the wrong size or not symmetric; lower > upper or an infinite
  /// bound; a target vector of the wrong length, zero, or nonzero at a clamped dof; a non-positive
  /// frequency; no target; no actuator, an actuator out of range, repeated or on a clamped dof.
  /// `vector_key` names the target vectors in messages (a project file calls them "entries").
  void Validate(const std::string& prefix = "hybrid", const std::string& vector_key = "u") const;
  /// Clamped dofs removed (Validate first). Without clamped dofs: a copy.
  HybridSpec Reduced() const;
  /// B (N × N_B).
  Eigen::MatrixXd InputMatrix() const;
  /// M + ΔM(x), K + ΔK(x).
  Eigen::MatrixXd ModifiedMass(const Eigen::VectorXd& x) const;
  Eigen::MatrixXd ModifiedStiffness(const Eigen::VectorXd& x) const;
  /// The same problem as a passive assignment (engine/assign) with every entry prescribed: the
  /// "DSM" of Table 7.5 and Algorithm 1's initial guess 2.
  assign::AssignmentSpec ToAssignment() const;
  /// x^L, x^U.
  Eigen::VectorXd Lower() const;
  Eigen::VectorXd Upper() const;
};

/// c_i(x) = c0.col(i) + C[i] x (7.12): c0 is N × N_e, C[i] is N × N_x.
struct AffineResiduals {
  Eigen::MatrixXd c0;
  std::vector<Eigen::MatrixXd> C;
  Eigen::MatrixXd At(const Eigen::VectorXd& x) const;  // N × N_e
};
AffineResiduals MakeAffineResiduals(const HybridSpec& spec);

/// s_i = 1/‖c_i(0)‖ (1/‖K u_i‖ when c_i(0) = 0, i.e. u_i is already an eigenvector at ω_i).
Eigen::VectorXd ColumnScales(const HybridSpec& spec, const AffineResiduals& c);

/// X(x) = [B | s_i c_i(x)] (N × (N_B + N_e)).
Eigen::MatrixXd RankMatrix(const Eigen::MatrixXd& B, const AffineResiduals& c,
                           const Eigen::VectorXd& scales, const Eigen::VectorXd& x);

/// max_i ‖(I − P_B) c_i‖ / ‖c_i‖ for X = [B | c_1 … c_Ne] (P_B the orthogonal projector onto
/// span B; a zero column counts 0): 0 exactly when rank X = N_B (7.14), for B of full column rank;
/// the sine of the largest angle between a c_i and span B otherwise. Scale-free in each column.
double RankResidual(const Eigen::MatrixXd& X, int nb);

}  // namespace ew::hybrid
