// Undamped free vibration K φ = ω² M φ (thesis A appendix D): the k lowest modes, mass-normalized
// with the sign rule of thesis A §3-2, and the residual ‖Kφ − ω² Mφ‖ of every mode.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <limits>
#include <string>
#include <vector>

namespace ew::modal {

using SparseMatrix = Eigen::SparseMatrix<double>;

enum class ModalMethod {
  kAuto,         // dense up to `dense_limit` dofs, shift-invert above
  kDense,        // Eigen::GeneralizedSelfAdjointEigenSolver on dense copies
  kShiftInvert,  // Spectra SymGEigsShiftSolver, (K − σM)⁻¹ by a sparse factorization
};

/// The sparse factorization of K − σM behind the shift-invert operator.
/// With kSupernodalLlt the Lanczos iteration runs on the equivalent standard symmetric problem
/// L⁻¹ P M Pᵀ L⁻ᵀ ψ = ψ / (λ − σ) (P (K − σM) Pᵀ = L Lᵀ, φ = Pᵀ L⁻ᵀ ψ), which needs no
/// M-inner products; the other factorizations use Spectra's generalized shift-invert solver.
enum class LinearSolver {
  kAuto,               // kSupernodalLlt
  kSupernodalLlt,      // ew::sparse::SupernodalCholesky: multifrontal, Eigen dense blocks (all builds)
  kSimplicialLdlt,     // Eigen::SimplicialLDLT, column by column (all builds)
  kCholmodSupernodal,  // SuiteSparse CHOLMOD supernodal LLᵀ (native builds: EIGENWORK_HAVE_CHOLMOD)
};

/// True when this build has CHOLMOD (LinearSolver::kCholmodSupernodal).
bool CholmodAvailable();

struct ModalOptions {
  int num_modes = 8;                   // k lowest modes
  ModalMethod method = ModalMethod::kAuto;
  long dense_limit = 600;              // kAuto: dense at or below this many dofs (O(n³))
  /// Shift σ (rad²/s²). Must be below the lowest eigenvalue, which is 0 for a structure with
  /// rigid-body modes; K − σM is then positive definite and LDLᵀ needs no pivoting.
  /// NaN: σ = −1e-6 · tr(K)/tr(M), i.e. scaled to the model, well below its first flexible mode.
  double shift = std::numeric_limits<double>::quiet_NaN();
  int ncv = 0;                         // Lanczos basis size; 0: max(2k + 1, k + 16), ≤ n
  int max_iterations = 1000;
  double tolerance = 1e-10;            // Spectra's relative tolerance on the Ritz values
  /// Eigenvalues with |λ| ≤ rigid_body_tolerance · tr(K)/tr(M) are rigid-body modes and set to
  /// exactly 0 (a solver returns them as round-off of either sign, e.g. λ ≈ 3e-4 on the
  /// 201 × 401 block whose first flexible λ is 2.3e8). 0 disables the snapping.
  double rigid_body_tolerance = 1e-12;
  LinearSolver linear_solver = LinearSolver::kAuto;
  /// Fill-reducing elimination order for the factorization of K − σM: ordering[k] = the free
  /// dof eliminated k-th (a permutation of 0 … n−1). Empty: AMD (CHOLMOD: its own choice of
  /// AMD or METIS). A model that knows its geometry does better, e.g.
  /// BlockWithHoleModel::NestedDissectionOrdering() (201 × 401 block: 2.6e9 flops of
  /// factorization against 4.6e9 with AMD; docs/validation_notes/block_with_hole.md).
  std::vector<int> ordering;

  /// Empty if valid, otherwise a message naming the option and the violated constraint.
  std::string Validate() const;
};

enum class ModalStatus { kOk, kInvalidOptions, kFactorizationFailed, kNotConverged, kCancelled };

struct ModalResult {
  ModalStatus status = ModalStatus::kOk;
  std::string message;
  std::string method;           // "dense" or "shift-invert"
  std::string linear_solver;    // shift-invert: "supernodal-llt", "simplicial-ldlt" or "cholmod-supernodal"
  long factor_entries = 0;      // shift-invert: stored entries of the factor of K − σM
  double shift = 0.0;           // shift-invert: the σ used (rad²/s²)
  Eigen::VectorXd eigenvalues;  // λ_r = ω_r², ascending
  Eigen::VectorXd omega;        // rad/s, √max(λ, 0) (rigid-body modes: 0)
  Eigen::MatrixXd modes;        // n × k; φᵀ M φ = 1; first significant entry positive
  Eigen::VectorXd residuals;    // ‖K φ_r − λ_r M φ_r‖₂ (N per unit modal coordinate)
  /// Backward error residuals_r / ((‖K‖∞ + |λ_r| ‖M‖∞) ‖φ_r‖₂): scale-free, ≲ 1e-10 for a
  /// converged mode, rigid-body modes included (their Kφ is round-off, so a ratio to ‖Kφ‖ would
  /// mean nothing).
  Eigen::VectorXd relative_residuals;
  double residual_max = 0.0;    // max of relative_residuals
  int rigid_body_modes = 0;     // number of eigenvalues snapped to 0
  /// Shift-invert: factorization of K − σM (symbolic analysis included); Lanczos iterations.
  double factorization_seconds = 0.0, solve_seconds = 0.0;
  int iterations = 0;           // shift-invert: Lanczos restarts
  int operations = 0;           // shift-invert: applications of (K − σM)⁻¹ (one solve each)

  bool ok() const { return status == ModalStatus::kOk; }
};

ModalResult ComputeModes(const SparseMatrix& K, const SparseMatrix& M,
                         const ModalOptions& options = {});
ModalResult ComputeModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                         const ModalOptions& options = {});

/// Index of the first entry with |φ_i| > 1e-6 · max|φ| (the "first element" of thesis A §3-2,
/// made robust against entries that are zero only up to round-off).
long FirstSignificantEntry(const Eigen::VectorXd& phi);

/// Scales every column to φᵀ M φ = 1 and flips it so that its first significant entry is
/// positive (thesis A §3-2: μ_r := 1, sign(φ_r(1)) = 1).
void NormalizeModes(const SparseMatrix& M, Eigen::MatrixXd& modes);

}  // namespace ew::modal
