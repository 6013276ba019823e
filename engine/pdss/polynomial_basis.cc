#include "pdss/polynomial_basis.h"

#include <cmath>

#include "core/input_error.h"

namespace ew::pdss {

PolynomialBasis::PolynomialBasis(int max_order, const Eigen::MatrixXd& points, bool scale)
    : mo_(max_order) {
  if (max_order < 0) throw InputError("max_order", "an order >= 0", std::to_string(max_order));
  if (points.rows() == 0 || points.cols() == 0)
    throw InputError("points", "at least one sample of at least one parameter", "none");
  const long np = points.cols();
  center_ = Eigen::VectorXd::Zero(np);
  scale_ = Eigen::VectorXd::Ones(np);
  for (long i = 0; i < np; ++i) {
    const double lo = points.col(i).minCoeff(), hi = points.col(i).maxCoeff();
    if (!scale) continue;
    center_(i) = 0.5 * (lo + hi);
    if (hi > lo) scale_(i) = 0.5 * (hi - lo);
  }
  size_ = 1;
  for (long i = 0; i < np; ++i) size_ *= (mo_ + 1);
}

std::vector<int> PolynomialBasis::Exponents(long j) const {
  std::vector<int> l(parameters());
  for (int i = 0; i < parameters(); ++i) {
    l[i] = static_cast<int>(j % (mo_ + 1));
    j /= (mo_ + 1);
  }
  return l;
}

std::string PolynomialBasis::Name(long j, const std::vector<std::string>& names) const {
  const std::vector<int> l = Exponents(j);
  std::string out;
  for (int i = 0; i < parameters(); ++i) {
    if (l[i] == 0) continue;
    const std::string n = i < (int)names.size() ? names[i] : "p" + std::to_string(i + 1);
    out += (out.empty() ? "" : " ") + n + (l[i] > 1 ? "^" + std::to_string(l[i]) : "");
  }
  return out.empty() ? "1" : out;
}

Eigen::VectorXd PolynomialBasis::Scaled(const Eigen::VectorXd& p) const {
  if (p.size() != parameters())
    throw InputError("p", std::to_string(parameters()) + " parameter values",
                     std::to_string(p.size()));
  return (p - center_).cwiseQuotient(scale_);
}

namespace {
// Row of ∏ x_i^{l_i} for all multi-indices (first index fastest).
Eigen::RowVectorXd MonomialRow(const Eigen::VectorXd& x, int mo, long size) {
  const long np = x.size();
  Eigen::MatrixXd pw(np, mo + 1);  // pw(i, l) = x_i^l
  for (long i = 0; i < np; ++i) {
    pw(i, 0) = 1.0;
    for (int l = 1; l <= mo; ++l) pw(i, l) = pw(i, l - 1) * x(i);
  }
  Eigen::RowVectorXd row(size);
  for (long j = 0; j < size; ++j) {
    long r = j;
    double v = 1.0;
    for (long i = 0; i < np; ++i) {
      v *= pw(i, r % (mo + 1));
      r /= (mo + 1);
    }
    row(j) = v;
  }
  return row;
}

double Binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}
}  // namespace

Eigen::RowVectorXd PolynomialBasis::Row(const Eigen::VectorXd& p) const {
  return MonomialRow(Scaled(p), mo_, size_);
}

Eigen::MatrixXd PolynomialBasis::Matrix(const Eigen::MatrixXd& points) const {
  Eigen::MatrixXd X(points.rows(), size_);
  for (long k = 0; k < points.rows(); ++k) X.row(k) = Row(points.row(k).transpose());
  return X;
}

Eigen::MatrixXd PolynomialBasis::RawMatrix(const Eigen::MatrixXd& points) const {
  Eigen::MatrixXd X(points.rows(), size_);
  for (long k = 0; k < points.rows(); ++k)
    X.row(k) = MonomialRow(points.row(k).transpose(), mo_, size_);
  return X;
}

namespace {
// Kronecker assembly of one-parameter factors: out(a, b) = ∏_i t[i](l_i(a), l_i(b)).
Eigen::MatrixXd TensorFactor(const PolynomialBasis& b, const std::vector<Eigen::MatrixXd>& t) {
  Eigen::MatrixXd out(b.size(), b.size());
  for (long r = 0; r < b.size(); ++r) {
    const std::vector<int> l = b.Exponents(r);
    for (long c = 0; c < b.size(); ++c) {
      const std::vector<int> k = b.Exponents(c);
      double v = 1.0;
      for (int i = 0; i < b.parameters() && v != 0.0; ++i) v *= t[i](l[i], k[i]);
      out(r, c) = v;
    }
  }
  return out;
}
}  // namespace

Eigen::MatrixXd PolynomialBasis::ScaledToRaw() const {
  // One parameter: q^k = ((p − c)/s)^k = Σ_{l ≤ k} C(k, l) (−c)^{k−l} s^{−k} p^l, so the raw
  // coefficient of p^l collects t(l, k) = C(k, l) (−c)^{k−l} s^{−k} from every scaled β_k.
  // Several parameters: the product of the one-parameter factors (tensor-product basis).
  std::vector<Eigen::MatrixXd> t(parameters(), Eigen::MatrixXd::Zero(mo_ + 1, mo_ + 1));
  for (int i = 0; i < parameters(); ++i)
    for (int k = 0; k <= mo_; ++k)
      for (int l = 0; l <= k; ++l)
        t[i](l, k) = Binomial(k, l) * std::pow(-center_(i), k - l) * std::pow(scale_(i), -k);
  return TensorFactor(*this, t);
}

Eigen::MatrixXd PolynomialBasis::RawToScaled() const {
  // p^l = (c + s q)^l = Σ_{k ≤ l} C(l, k) c^{l−k} s^k q^k: the scaled coefficient of q^k
  // collects t(k, l) = C(l, k) c^{l−k} s^k from every raw β_l.
  std::vector<Eigen::MatrixXd> t(parameters(), Eigen::MatrixXd::Zero(mo_ + 1, mo_ + 1));
  for (int i = 0; i < parameters(); ++i)
    for (int l = 0; l <= mo_; ++l)
      for (int k = 0; k <= l; ++k)
        t[i](k, l) = Binomial(l, k) * std::pow(center_(i), l - k) * std::pow(scale_(i), k);
  return TensorFactor(*this, t);
}

}  // namespace ew::pdss
