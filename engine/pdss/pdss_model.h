// Polynomial parameter-dependent state-space (PDSS) model of thesis A §4-1–§4-3:
//   P(p) = Σ_{j=1..j_max} f_j(p) P_j   (eq. (4-2)), f_j the tensor-product monomials of eq. (4-3),
// fitted entry by entry to N coherent local models Q_k (eq. (4-8)) by linear least squares
// y = X β + ε (eq. (4-11), (4-12)). Entries that do not vary over the samples (§4-2) are held at
// their fixed value; every varying entry gets its own coefficient vector β.
//
// Solving: X is built in the scaled parameters of PolynomialBasis (well conditioned).
//  * full column rank (N ≥ j_max): Householder QR with column pivoting, the least-squares
//    solution; the same polynomial as a raw-monomial solve, so the scaling changes nothing but
//    the round-off.
//  * underdetermined (N < j_max, eq. (4-13)) or rank deficient, one of
//      kMinimumNorm        the interpolant with the smallest 2-norm of the coefficients of
//                          eq. (4-2), the monomials of p in its own units (default);
//      kMinimumNormScaled  the smallest 2-norm of the coefficients of the scaled monomials of
//                          q ∈ [−1, 1] (independent of the parameter's units, usually smoother);
//      kBasic              the basic solution of QR with column pivoting on the raw monomials,
//                          with at most rank(X) nonzero coefficients: what MATLAB's mldivide
//                          (`X \ y`, the thesis's solver, §4-3) returns for an underdetermined X.
//    The minimum-norm solutions are computed from the well-conditioned scaled system: a
//    particular solution plus the null-space component that minimizes the chosen norm. A
//    warning says that the fit is underdetermined.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "lti/state_space.h"
#include "pdss/element_classification.h"
#include "pdss/polynomial_basis.h"

namespace ew::pdss {

enum class Underdetermined { kMinimumNorm, kMinimumNormScaled, kBasic };

struct PdssOptions {
  int max_order = 3;  // mo of eq. (4-3)
  ClassificationOptions classification;
  Underdetermined underdetermined = Underdetermined::kMinimumNorm;
  bool scale_parameters = true;  // internal scaling (off: raw monomials, for checks only)
  /// Empty if valid, otherwise the option and the violated constraint.
  std::string Validate() const;
};

/// One varying entry Q(row, col) and its fit.
struct VaryingEntry {
  long row = 0, col = 0;     // in the augmented Q
  Eigen::VectorXd beta;      // j_max coefficients in the scaled basis
  Eigen::VectorXd residual;  // ε of eq. (4-11), N entries (data − fit)
};

enum class PdssStatus { kOk, kUnderdetermined };

struct PdssModel {
  PdssStatus status = PdssStatus::kOk;
  std::string warning;  // eq. (4-13) and rank deficiency, for the log
  PolynomialBasis basis;
  ElementClassification elements;
  std::vector<VaryingEntry> entries;
  long samples = 0;  // N
  long rank = 0;     // numerical rank of X
  /// r2 = ‖ε‖₂ of eq. (4-14) over all varying entries together (the stacked residual).
  double residual_norm = 0.0;

  long states() const { return elements.states; }
  long inputs() const { return elements.inputs; }
  long outputs() const { return elements.outputs; }
  /// The augmented P(p) of eq. (4-1) at p (np values).
  Eigen::MatrixXd Augmented(const Eigen::VectorXd& p) const;
  /// The frozen PDSS model at p: (A, B, C, D) of P(p).
  lti::StateSpace Evaluate(const Eigen::VectorXd& p) const;
  /// Coefficients of entry e in the raw monomials f_j(p) of eq. (4-2) (the P_j entries).
  Eigen::VectorXd RawCoefficients(size_t e) const {
    return basis.ToRawCoefficients(entries[e].beta);
  }
};

/// Fits the PDSS model. `points` is N × np, `samples` the N coherent local models. Throws
/// ew::InputError for invalid options, fewer than 2 samples, mismatched shapes or a point count
/// that does not match; numerical outcomes (underdetermined) are in the status.
PdssModel FitPdss(const Eigen::MatrixXd& points, const std::vector<lti::StateSpace>& samples,
                  const PdssOptions& options = {});

/// Solves X β = y in the least-squares sense (full rank) or as the minimum-norm interpolant with
/// respect to the weight W (‖W β‖₂ minimal among the solutions, W = I for the plain minimum
/// norm). Returns the numerical rank through `rank`.
Eigen::VectorXd SolveLeastSquares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                  const Eigen::MatrixXd& W, long* rank = nullptr);

}  // namespace ew::pdss
