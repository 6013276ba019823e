// Pole–residue form G(s) = D + Σ_i c_i b_iᵀ/(s − λ_i) of a diagonalizable state-space model, with
// what the H∞ modal bound (lti/hinf_norm.cc) needs to know about its accuracy. Internal to the lti
// module (used by HinfNorm and its tests).
#pragma once

#include <Eigen/Dense>

#include "lti/frequency_response.h"
#include "lti/state_space.h"

namespace ew::lti {

struct PoleResidue {
  Eigen::VectorXcd lambda;
  Eigen::MatrixXcd C;     // p × n, column i is c_i
  Eigen::MatrixXcd B;     // n × m, row i is b_iᵀ
  Eigen::MatrixXcd D;     // p × m
  Eigen::VectorXd rnorm;  // ‖c_i‖ ‖b_iᵀ‖ = ‖R_i‖₂ of the rank-one residue R_i = c_i b_iᵀ
  /// Estimate of the condition number of the eigenvector basis: for a block-diagonal A the
  /// largest cond₂ of the 2×2 blocks' eigenvector matrices, for a dense A the LU estimate of cond₁
  /// of the real pseudo-eigenvector matrix (its 2×2 blocks [a b; −b a] have unitary ones).
  double condition = 1.0;
  bool siso = false;      // then r holds the residues c_i b_i and d0 = D
  Eigen::VectorXcd r;
  std::complex<double> d0;
};

/// How a dense A was decomposed.
enum class PoleResidueMethod {
  /// Real Schur form of the Hessenberg form without Schur vectors, then per eigenvalue the
  /// eigenvector by inverse iteration on H − λI (O(n²) each) with an a posteriori bound on its
  /// residual, and the LU of the eigenvector matrix as with kEigenSolver.
  kInverseIteration,
  /// Eigen's EigenSolver with eigenvectors and an LU of the eigenvector matrix (O(n³)).
  kEigenSolver,
};

/// The diagonal blocks of a real block-diagonal A with 1×1 and 2×2 blocks (the engine's modal
/// models), as (first row, size); empty when A is not of that form.
std::vector<std::pair<long, long>> DiagonalBlocks(const Eigen::MatrixXd& A);

/// Pole–residue form of `s`: block by block for a block-diagonal A; otherwise by `method`, where
/// kInverseIteration uses the Hessenberg form of `eval` (built from `s`; required) and falls back
/// to kEigenSolver when a residual is too large or the condition estimate exceeds
/// `max_condition` (nearly equal eigenvalues give nearly parallel inverse-iteration vectors,
/// where EigenSolver's back-substitution on the Schur form may still separate them). Returns
/// false if the eigenvalue problem fails or the eigenvector matrix is singular.
bool MakePoleResidue(const StateSpace& s, const FrequencyResponseEvaluator* eval, PoleResidue* pr,
                     PoleResidueMethod method, double max_condition);

/// The kInverseIteration decomposition alone, from the evaluator's H = QᵀAQ, QᵀB, CQ and `D`;
/// false when a residual exceeds 16(n + 1)·ε·‖H‖_F or the eigenvector matrix is singular.
bool PoleResidueByInverseIteration(const FrequencyResponseEvaluator& eval, const Eigen::MatrixXd& D,
                                   PoleResidue* pr);

}  // namespace ew::lti
