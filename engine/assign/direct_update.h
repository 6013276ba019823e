// Direct updating of thesis B §4.2.1 (after Yang et al. [62]): a system (M_s, K_s) whose
// eigenvalues λ_1..λ_p (eigenvectors u_1..u_p, mass-normalized, U_1ᵀ M0 U_1 = I) become
// μ_1..μ_p while every other eigenpair of (M0, K0) is kept, eq. (4.1)–(4.7):
//
//   ΔM = M0 Ψ M0, ΔK = M0 Φ M0, Ψ, Φ symmetric n × n                          (4.4)
//   min ‖(M0 + M0ΨM0) U1 Σ1 − (K0 + M0ΦM0) U1‖²_F                              (4.6)
//   s.t. Φ (M0 − M0U1U1ᵀM0) − Ψ (K0 − M0U1Λ1U1ᵀM0) = 0   (no spill-over, (4.3))
//
// The unknowns are the n(n+1)/2 upper-triangle entries of Φ and of Ψ. The problem is an
// equality-constrained linear least-squares problem whose solution is not unique (the cantilever
// of §4.3.1: 42 unknowns, see `rank`); the thesis solves it with Gurobi and does not say which
// solution it takes. Here the choice is explicit (`DirectSolution`): the minimum-norm solution
// (‖Φ‖² + ‖Ψ‖² smallest, Frobenius norms of the upper triangles) or a basic solution of a
// column-pivoted QR (as many zero unknowns as the rank leaves free). The flow of §4.2.2 ends at
// a different design for each, so the study reports which one it used.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::assign {

enum class DirectSolution { kMinimumNorm, kBasic };

struct DirectUpdateOptions {
  DirectSolution solution = DirectSolution::kMinimumNorm;
  /// Singular values below rank_tolerance × the largest (of the column-equilibrated system) count
  /// as zero: the null space of the constraint and the rank of the least-squares system.
  double rank_tolerance = 1e-11;
};

struct DirectUpdateResult {
  Eigen::MatrixXd Ms, Ks;        // eq. (4.7)
  Eigen::MatrixXd Phi, Psi;      // the optimal Φ̂, Ψ̂
  Eigen::VectorXd lambda0;       // every eigenvalue of (M0, K0), ascending (rad²/s²)
  Eigen::VectorXd lambda_s;      // every eigenvalue of (M_s, K_s), ascending
  Eigen::VectorXd lambda_wanted; // lambda0 with the assigned entries replaced by μ
  int unknowns = 0;              // n(n+1)
  int rank = 0;                  // rank of [constraint; objective] (stacked, equilibrated)
  int null_space = 0;            // dimension of the constraint's null space
  double residual = 0.0;         // ‖objective‖_F at the solution, relative to ‖K0 U1‖_F
  double constraint = 0.0;       // ‖constraint‖_F, relative to ‖K0‖‖M0‖
  double rel_error_max = 0.0;    // max_i |λ_s,i − wanted_i| / wanted_i
  bool ms_positive_definite = true;
  std::string solution_name;     // "minimum-norm" or "basic"
};

/// `modes`: 0-based indices (ascending order of eigenvalues) of the eigenvalues to move; `mu`
/// their targets (rad²/s², same order). Throws ew::InputError naming `prefix.assigned[k].target`
/// for a target that is not positive or that changes the order of the spectrum (the thesis's
/// method keeps every other eigenpair, so the k-th eigenvalue must stay the k-th),
/// `prefix.assigned[k].mode` for an index out of range or repeated, and `prefix` for matrices that
/// are not square, symmetric, of equal size, or a mass matrix that is not positive definite.
DirectUpdateResult DirectUpdate(const Eigen::MatrixXd& M0, const Eigen::MatrixXd& K0, const std::vector<int>& modes,
                                const Eigen::VectorXd& mu, const DirectUpdateOptions& options = {},
                                const std::string& prefix = "assignment");

/// Eigenvalues of the pencil (M, K), ascending; M symmetric positive definite.
Eigen::VectorXd PencilEigenvalues(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K);

}  // namespace ew::assign
