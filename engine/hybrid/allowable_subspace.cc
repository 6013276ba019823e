#include "hybrid/allowable_subspace.h"

#include <cmath>

#include "core/input_error.h"

namespace ew::hybrid {

Eigen::MatrixXd ReceptanceTimesB(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                 const Eigen::MatrixXd& B, double omega,
                                 const std::string& field) {
  const auto n = M.rows();
  if (M.cols() != n || K.rows() != n || K.cols() != n)
    throw InputError(field, "M and K must be square of one size (M is " +
                                std::to_string(M.rows()) + "x" + std::to_string(M.cols()) +
                                ", K is " + std::to_string(K.rows()) + "x" +
                                std::to_string(K.cols()) + ")");
  if (B.rows() != n)
    throw InputError(field, "B must have " + std::to_string(n) + " rows, it has " +
                                std::to_string(B.rows()));
  if (!std::isfinite(omega) || !M.allFinite() || !K.allFinite() || !B.allFinite())
    throw InputError(field, "M, K, B and omega must be finite");
  const Eigen::MatrixXd P = K - omega * omega * M;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(P);
  // Relative threshold on the pivots: singular to working precision means ω is an eigenvalue.
  Eigen::FullPivLU<Eigen::MatrixXd> checked = lu;
  checked.setThreshold(1e-13);
  if (!checked.isInvertible())
    throw InputError(field, "K - omega^2 M is singular at omega = " + std::to_string(omega) +
                                " rad/s (an eigenfrequency of (M, K)): the receptance is undefined");
  return lu.solve(B);
}

Eigen::MatrixXd OrthonormalBasis(const Eigen::MatrixXd& L, double rank_tolerance) {
  if (L.cols() == 0 || L.rows() == 0) return Eigen::MatrixXd(L.rows(), 0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(L, Eigen::ComputeThinU);
  const Eigen::VectorXd& s = svd.singularValues();
  Eigen::Index r = 0;
  while (r < s.size() && s(r) > rank_tolerance * s(0)) ++r;
  return svd.matrixU().leftCols(r);
}

Eigen::MatrixXd AllowableBasis(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                               const Eigen::MatrixXd& B, double omega) {
  return OrthonormalBasis(ReceptanceTimesB(M, K, B, omega));
}

Projection ProjectOnto(const Eigen::MatrixXd& Q, const Eigen::VectorXd& u,
                       const std::string& field) {
  if (u.size() != Q.rows())
    throw InputError(field, "a vector of length " + std::to_string(Q.rows()) + " is needed, it has " +
                                std::to_string(u.size()));
  if (!u.allFinite()) throw InputError(field, "the vector has a non-finite entry");
  const double norm = u.norm();
  if (norm == 0) throw InputError(field, "the vector is zero");
  Projection p;
  p.projected = Q * (Q.transpose() * u);
  p.cosine = std::min(1.0, p.projected.norm() / norm);
  return p;
}

}  // namespace ew::hybrid
