// The polynomial basis of the PDSS model (thesis A eq. (4-2)–(4-6)):
//   f(p) = { ∏_{i=1..np} p_i^{l_i} },  l_i ∈ {0, …, mo},  j_max = (mo + 1)^np,
// numbered with the first parameter's exponent running fastest, as eq. (4-6) lists them
// (w⁰h⁰, w¹h⁰, w²h⁰, w⁰h¹, …).
//
// Internally every parameter is mapped affinely to q_i = (p_i − c_i)/s_i ∈ [−1, 1] over the
// samples, which keeps the least-squares matrix well conditioned (with p = Hy in percent and
// mo = 5 the raw monomials span 1 … 85⁵ ≈ 4e9). The tensor-product space spanned by the q-monomials
// is the same as that of the p-monomials, so a full-rank fit is the same function either way;
// `ToRawCoefficients` converts a coefficient vector back to the monomials of p of eq. (4-2).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::pdss {

class PolynomialBasis {
 public:
  PolynomialBasis() = default;
  /// `points` is N × np (one sample per row); the scaling is taken from their range. A parameter
  /// with a single distinct value is only shifted (s_i = 1).
  PolynomialBasis(int max_order, const Eigen::MatrixXd& points, bool scale = true);

  int max_order() const { return mo_; }
  int parameters() const { return static_cast<int>(center_.size()); }
  /// j_max = (mo + 1)^np, eq. (4-4).
  long size() const { return size_; }
  /// Exponents l_1 … l_np of basis function j (0-based).
  std::vector<int> Exponents(long j) const;
  /// "1", "p1", "p1^2 p2", … with the given parameter names (default p1, p2, …).
  std::string Name(long j, const std::vector<std::string>& names = {}) const;

  const Eigen::VectorXd& center() const { return center_; }
  const Eigen::VectorXd& half_range() const { return scale_; }
  /// q = (p − c)/s.
  Eigen::VectorXd Scaled(const Eigen::VectorXd& p) const;

  /// Row of the scaled basis g_j(q(p)), 1 × j_max.
  Eigen::RowVectorXd Row(const Eigen::VectorXd& p) const;
  /// The least-squares matrix X of eq. (4-11)/(4-12) in the scaled basis, N × j_max.
  Eigen::MatrixXd Matrix(const Eigen::MatrixXd& points) const;
  /// The same rows in the raw monomials f_j(p) of eq. (4-3) (for checks; ill-conditioned).
  Eigen::MatrixXd RawMatrix(const Eigen::MatrixXd& points) const;

  /// T⁻¹ with raw = T⁻¹ · scaled coefficients: Σ_j β_j g_j(q(p)) = Σ_j (T⁻¹β)_j f_j(p).
  Eigen::MatrixXd ScaledToRaw() const;
  /// T, the inverse of ScaledToRaw: scaled = T · raw coefficients.
  Eigen::MatrixXd RawToScaled() const;
  Eigen::VectorXd ToRawCoefficients(const Eigen::VectorXd& scaled) const {
    return ScaledToRaw() * scaled;
  }

 private:
  int mo_ = 0;
  long size_ = 1;
  Eigen::VectorXd center_, scale_;
};

}  // namespace ew::pdss
