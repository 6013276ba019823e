#include "pdss/pdss_model.h"

#include <cmath>

#include "core/input_error.h"

namespace ew::pdss {

std::string PdssOptions::Validate() const {
  if (max_order < 0 || max_order > 12) return "max_order: expected an order in [0, 12]";
  if (std::string why = classification.Validate(); !why.empty()) return "classification." + why;
  return {};
}

Eigen::VectorXd SolveLeastSquares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                  const Eigen::MatrixXd& W, long* rank) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  const long r = qr.rank();
  if (rank) *rank = r;
  if (r == X.cols()) return qr.solve(y);
  // β = β0 + Z z: β0 the minimum-norm least-squares solution, Z an orthonormal basis of the null
  // space of X (the trailing columns of Q in X' Π = Q R), z minimizing ‖W (β0 + Z z)‖₂.
  const Eigen::VectorXd beta0 = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(X).solve(y);
  if (W.size() == 0) return beta0;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qrt(X.transpose());
  const long rt = qrt.rank();
  const Eigen::MatrixXd Q = qrt.householderQ();
  const Eigen::MatrixXd Z = Q.rightCols(X.cols() - rt);
  if (Z.cols() == 0) return beta0;
  const Eigen::VectorXd z = (W * Z).colPivHouseholderQr().solve(-(W * beta0));
  return beta0 + Z * z;
}

PdssModel FitPdss(const Eigen::MatrixXd& points, const std::vector<lti::StateSpace>& samples,
                  const PdssOptions& options) {
  if (std::string why = options.Validate(); !why.empty()) throw InputError("pdss", why);
  if ((size_t)points.rows() != samples.size())
    throw InputError("points", std::to_string(samples.size()) + " rows (one per sample)",
                     std::to_string(points.rows()) + " rows");
  if (!points.allFinite())
    throw InputError("points", "finite parameter values", "a non-finite value");
  PdssModel model;
  model.elements = ClassifyElements(samples, options.classification);
  model.basis = PolynomialBasis(options.max_order, points, options.scale_parameters);
  model.samples = points.rows();
  const Eigen::MatrixXd X = model.basis.Matrix(points);
  const long jmax = model.basis.size();
  const Eigen::MatrixXd W = options.underdetermined == Underdetermined::kMinimumNorm
                                ? model.basis.ScaledToRaw()
                                : Eigen::MatrixXd();
  // kBasic works on the raw monomials (its pivoting depends on their column norms, as MATLAB's);
  // the coefficients are then expressed in the scaled basis.
  const bool basic = options.underdetermined == Underdetermined::kBasic &&
                     Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(X).rank() < jmax;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> raw_qr;
  Eigen::MatrixXd raw_to_scaled;
  if (basic) {
    raw_qr.compute(model.basis.RawMatrix(points));
    raw_to_scaled = model.basis.RawToScaled();
  }
  double r2 = 0.0;
  for (const auto& [i, j] : model.elements.Varying()) {
    VaryingEntry e;
    e.row = i;
    e.col = j;
    Eigen::VectorXd y(model.samples);
    for (long k = 0; k < model.samples; ++k) {
      const auto& s = samples[k];
      const long n = s.states();
      y(k) =
          i < n ? (j < n ? s.A(i, j) : s.B(i, j - n)) : (j < n ? s.C(i - n, j) : s.D(i - n, j - n));
    }
    if (basic) {
      e.beta = raw_to_scaled * raw_qr.solve(y);
      model.rank = raw_qr.rank();
    } else {
      e.beta = SolveLeastSquares(X, y, W, &model.rank);
    }
    e.residual = y - X * e.beta;
    r2 += e.residual.squaredNorm();
    model.entries.push_back(std::move(e));
  }
  if (model.entries.empty()) model.rank = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(X).rank();
  model.residual_norm = std::sqrt(r2);
  const char* how = basic ? "the basic solution of pivoted QR (as MATLAB's mldivide) is used"
                    : options.underdetermined == Underdetermined::kMinimumNormScaled
                        ? "the interpolant with minimal scaled coefficients is used"
                        : "the minimum-norm interpolant is used";
  if (model.samples < jmax) {
    model.status = PdssStatus::kUnderdetermined;
    model.warning =
        "underdetermined least squares (eq. (4-13)): N = " + std::to_string(model.samples) +
        " samples < j_max = " + std::to_string(jmax) +
        " coefficients (mo = " + std::to_string(options.max_order) + "); " + how;
  } else if (model.rank < jmax) {
    model.status = PdssStatus::kUnderdetermined;
    model.warning = "rank-deficient least squares: rank " + std::to_string(model.rank) +
                    " < j_max = " + std::to_string(jmax) +
                    " (samples do not determine every coefficient); " + how;
  }
  return model;
}

Eigen::MatrixXd PdssModel::Augmented(const Eigen::VectorXd& p) const {
  Eigen::MatrixXd q = elements.fixed_value;
  const Eigen::RowVectorXd f = basis.Row(p);
  for (const auto& e : entries) q(e.row, e.col) = f.dot(e.beta);
  return q;
}

lti::StateSpace PdssModel::Evaluate(const Eigen::VectorXd& p) const {
  const Eigen::MatrixXd q = Augmented(p);
  const long n = states(), m = inputs(), o = outputs();
  return lti::StateSpace{q.topLeftCorner(n, n), q.topRightCorner(n, m), q.bottomLeftCorner(o, n),
                         q.bottomRightCorner(o, m)};
}

}  // namespace ew::pdss
