#include "optim/mccormick.h"

#include <algorithm>
#include <cmath>

#include "optim/derivatives.h"

namespace ew::optim {

std::optional<std::vector<int>> AddMcCormickEnvelopes(Problem& problem,
                                                      const std::vector<BilinearTerm>& terms,
                                                      const std::string& name, std::string* error) {
  const int n0 = problem.num_variables();
  const auto fail = [&](const std::string& message) -> std::optional<std::vector<int>> {
    if (error) *error = message;
    return std::nullopt;
  };
  for (size_t i = 0; i < terms.size(); ++i) {
    for (int v : {terms[i].x, terms[i].y}) {
      const std::string path = name + "[" + std::to_string(i) + "]";
      if (v < 0 || v >= n0)
        return fail(path + ": expected a variable index in [0," + std::to_string(n0) + "), got " +
                    std::to_string(v));
      const Variable& var = problem.variables()[v];
      if (!std::isfinite(var.lower) || !std::isfinite(var.upper))
        return fail(path + ": expected finite bounds on \"" + var.name + "\", got [" +
                    FormatNumber(var.lower) + ", " + FormatNumber(var.upper) + "]");
    }
  }
  const int nt = static_cast<int>(terms.size());
  std::vector<int> t(nt);
  for (int i = 0; i < nt; ++i) {
    const Variable& x = problem.variables()[terms[i].x];
    const Variable& y = problem.variables()[terms[i].y];
    const double c[4] = {x.lower * y.lower, x.lower * y.upper, x.upper * y.lower, x.upper * y.upper};
    t[i] = problem.AddVariable("t[" + std::to_string(i) + "] = " + x.name + "*" + y.name,
                               *std::min_element(c, c + 4), *std::max_element(c, c + 4));
  }
  // Eq. (2.6) written as rows of A·(x, y, t) compared with a bound, one block for all terms.
  const int n = problem.num_variables();
  Mat A = Mat::Zero(4 * nt, n);
  Vec lo = Vec::Constant(4 * nt, -kInf), hi = Vec::Constant(4 * nt, kInf);
  for (int i = 0; i < nt; ++i) {
    const int r = terms[i].x, s = terms[i].y;
    const double xL = problem.variables()[r].lower, xU = problem.variables()[r].upper;
    const double yL = problem.variables()[s].lower, yU = problem.variables()[s].upper;
    // (xa, ya) pairs: t − xa·y − ya·x compared with −xa·ya.
    const auto row = [&](int k, double xa, double ya) {
      A(4 * i + k, t[i]) += 1.0;
      A(4 * i + k, s) -= xa;
      A(4 * i + k, r) -= ya;
    };
    row(0, xL, yL);  // t ≥ x^L y + y^L x − x^L y^L
    lo[4 * i + 0] = -xL * yL;
    row(1, xU, yU);  // t ≥ x^U y + y^U x − x^U y^U
    lo[4 * i + 1] = -xU * yU;
    row(2, xU, yL);  // t ≤ x^U y + y^L x − x^U y^L
    hi[4 * i + 2] = -xU * yL;
    row(3, xL, yU);  // t ≤ x^L y + y^U x − x^L y^U
    hi[4 * i + 3] = -xL * yU;
  }
  problem.AddLinearConstraint(name, A, lo, hi);
  return t;
}

namespace {

// Copies every term of `base` into `out`, whose variables extend base's: functions see head(n).
void CopyWidened(const Problem& base, Problem& out) {
  const int n = base.num_variables();
  for (const Cost& c : base.costs()) {
    ScalarFn value = [f = c.value, n](const Vec& x) { return f(x.head(n)); };
    GradientFn grad;
    if (c.gradient)
      grad = [g = c.gradient, n](const Vec& x, Vec& out) {
        Vec gn = Vec::Zero(n);
        g(x.head(n), gn);
        out.head(n) = gn;
      };
    else
      grad = [f = c.value, n](const Vec& x, Vec& out) {
        out.head(n) = CentralDifferenceGradient(f, x.head(n));
      };
    out.AddCost(c.name, value, grad);
  }
  for (const LeastSquaresCost& c : base.least_squares()) {
    const int m = c.residuals;
    VectorFn r = [f = c.residual, n](const Vec& x, Vec& out) { f(x.head(n), out); };
    DenseJacobianFn jac = [f = c.residual, j = c.jacobian, n, m](const Vec& x, Mat& out) {
      Mat J = Mat::Zero(m, n);
      if (j)
        j(x.head(n), J);
      else
        J = CentralDifferenceJacobian(f, m, x.head(n));
      out.leftCols(n) = J;
    };
    out.AddLeastSquaresCost(c.name, m, r, jac);
  }
  if (base.linear_cost().size() > 0) out.AddLinearCost(base.linear_cost(), base.constant_cost());
  for (const NonlinearConstraint& c : base.constraints()) {
    NonlinearConstraint w = c;
    w.values = [f = c.values, n](const Vec& x, Vec& out) { f(x.head(n), out); };
    if (c.jacobian) {
      w.jacobian = [j = c.jacobian, n](const Vec& x, Vec& v) { j(x.head(n), v); };
    } else {  // keep a dense pattern over the original variables only
      const int m = static_cast<int>(c.lower.size());
      w.pattern.clear();
      for (int r = 0; r < m; ++r)
        for (int col = 0; col < n; ++col) w.pattern.emplace_back(r, col);
      w.jacobian = [f = c.values, n, m](const Vec& x, Vec& v) {
        const Mat J = CentralDifferenceJacobian(f, m, x.head(n));
        v.resize(static_cast<Eigen::Index>(m) * n);
        for (int r = 0, k = 0; r < m; ++r)
          for (int col = 0; col < n; ++col) v[k++] = J(r, col);
      };
    }
    out.AddConstraint(std::move(w));
  }
  for (const LinearConstraint& c : base.linear_constraints()) {
    Mat A = Mat::Zero(c.A.rows(), out.num_variables());
    A.leftCols(c.A.cols()) = c.A;
    out.AddLinearConstraint(c.name, A, c.lower, c.upper);
  }
  for (const LinearMatrixInequality& L : base.lmis()) out.AddLmi(L);
}

}  // namespace

McCormickHomotopy::McCormickHomotopy(Problem base, std::vector<BilinearTerm> terms,
                                     BilinearResidual residual)
    : base_(std::move(base)), terms_(std::move(terms)), residual_(std::move(residual)) {
  Problem probe = base_;
  std::string why;
  if (!AddMcCormickEnvelopes(probe, terms_, "mccormick", &why)) error_ = why;
  else if (residual_.residuals <= 0 || !residual_.value)
    error_ = "residual: expected a positive residual count and a value function, got " +
             std::to_string(residual_.residuals) + " residuals";
}

Vec McCormickHomotopy::Products(const Vec& z) const {
  Vec w(terms_.size());
  for (size_t i = 0; i < terms_.size(); ++i) w[i] = z[terms_[i].x] * z[terms_[i].y];
  return w;
}

Vec McCormickHomotopy::Lift(const Vec& z) const {
  Vec zt(z.size() + terms_.size());
  zt << z, Products(z);
  return zt;
}

Problem McCormickHomotopy::Original() const {
  // The residual sees the exact products w_i = z_x z_y; no auxiliary variables.
  Problem p = base_;
  if (error_) {
    p.AddBuildError(*error_);
    return p;
  }
  const int n = base_.num_variables(), m = residual_.residuals;
  const int nt = static_cast<int>(terms_.size());
  const auto terms = terms_;
  const auto residual = residual_;
  const auto products = [terms, nt](const Vec& z) {
    Vec w(nt);
    for (int i = 0; i < nt; ++i) w[i] = z[terms[i].x] * z[terms[i].y];
    return w;
  };
  p.AddLeastSquaresCost(
      "bilinear residual", m,
      [residual, products](const Vec& z, Vec& r) { residual.value(z, products(z), r); },
      [residual, products, terms, n, m, nt](const Vec& z, Mat& J) {
        if (!residual.jacobian) {
          J = CentralDifferenceJacobian(
              [&](const Vec& zz, Vec& r) { residual.value(zz, products(zz), r); }, m, z);
          return;
        }
        Mat dz = Mat::Zero(m, n), dw = Mat::Zero(m, nt);
        residual.jacobian(z, products(z), dz, dw);
        J = dz;
        for (int i = 0; i < nt; ++i) {  // ∂w_i/∂z_x = z_y, ∂w_i/∂z_y = z_x
          J.col(terms[i].x) += dw.col(i) * z[terms[i].y];
          J.col(terms[i].y) += dw.col(i) * z[terms[i].x];
        }
      });
  return p;
}

Problem McCormickHomotopy::Lifted(double lambda) const {
  const int n = base_.num_variables(), m = residual_.residuals;
  const int nt = static_cast<int>(terms_.size());
  Problem p;
  for (const Variable& v : base_.variables()) p.AddVariable(v.name, v.lower, v.upper);
  if (error_) {
    p.AddBuildError(*error_);
    return p;
  }
  AddMcCormickEnvelopes(p, terms_);  // t and eq. (2.6); validity checked in the constructor
  CopyWidened(base_, p);
  const auto terms = terms_;
  const auto residual = residual_;
  // w_i(λ) = (1 − λ) t_i + λ z_x z_y  (eq. 2.8)
  const auto blended = [terms, n, nt, lambda](const Vec& x) {
    Vec w(nt);
    for (int i = 0; i < nt; ++i)
      w[i] = (1 - lambda) * x[n + i] + lambda * x[terms[i].x] * x[terms[i].y];
    return w;
  };
  p.AddLeastSquaresCost(
      "bilinear residual (homotopy)", m,
      [residual, blended, n](const Vec& x, Vec& r) { residual.value(x.head(n), blended(x), r); },
      [residual, blended, terms, n, m, nt, lambda](const Vec& x, Mat& J) {
        if (!residual.jacobian) {
          J = CentralDifferenceJacobian(
              [&](const Vec& xx, Vec& r) { residual.value(xx.head(n), blended(xx), r); }, m, x);
          return;
        }
        Mat dz = Mat::Zero(m, n), dw = Mat::Zero(m, nt);
        residual.jacobian(x.head(n), blended(x), dz, dw);
        J.leftCols(n) = dz;
        for (int i = 0; i < nt; ++i) {
          J.col(terms[i].x) += lambda * dw.col(i) * x[terms[i].y];
          J.col(terms[i].y) += lambda * dw.col(i) * x[terms[i].x];
          J.col(n + i) += (1 - lambda) * dw.col(i);
        }
      });
  return p;
}

ProblemFamily McCormickHomotopy::Family() const {
  auto self = *this;
  return [self](double lambda) { return self.Lifted(lambda); };
}

}  // namespace ew::optim
