#include "assign/bounded_least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ew::assign {

namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

// One inequality aᵀv ≥ β: a bound (index j, sign ±1) or a row k of C (sign ±1).
struct Row {
  int bound = -1, general = -1;
  double sign = 1.0;
  double beta = 0.0;
};

double Dot(const Row& row, const Mat& C, const Vec& p) {
  if (row.bound >= 0) return row.sign * p[row.bound];
  return row.sign * C.row(row.general).dot(p);
}

Vec Normal(const Row& row, const Mat& C, int n) {
  if (row.bound >= 0) {
    Vec a = Vec::Zero(n);
    a[row.bound] = row.sign;
    return a;
  }
  return row.sign * C.row(row.general).transpose();
}

}  // namespace

BoundedLeastSquaresResult SolveBoundedLeastSquares(const Mat& A, const Vec& b, const Vec& lower, const Vec& upper,
                                                   const Mat& C, const Vec& c_lo, const Vec& c_hi, const Vec& start,
                                                   int max_iterations) {
  const int n = static_cast<int>(A.cols());
  BoundedLeastSquaresResult out;
  Vec v = start.cwiseMax(lower).cwiseMin(upper);
  std::vector<Row> rows;
  for (int j = 0; j < n; ++j) {
    if (std::isfinite(lower[j])) rows.push_back({j, -1, 1.0, lower[j]});
    if (std::isfinite(upper[j])) rows.push_back({j, -1, -1.0, -upper[j]});
  }
  for (int k = 0; k < C.rows(); ++k) {
    const double a = C.row(k).dot(v);
    // A row the start violates is relaxed to the start's value (header).
    if (std::isfinite(c_lo[k])) rows.push_back({-1, k, 1.0, std::min(c_lo[k], a)});
    if (std::isfinite(c_hi[k])) rows.push_back({-1, k, -1.0, -std::max(c_hi[k], a)});
  }
  const int m = static_cast<int>(rows.size());
  if (max_iterations <= 0) max_iterations = 50 * (n + m) + 100;
  std::vector<int> working;
  std::vector<bool> in_working(m, false);
  const double a_norm = std::max(A.norm(), 1e-300);
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    const Vec r = A * v + b;
    const int k = static_cast<int>(working.size());
    Mat N(n, k);  // normals of the working set (independent by construction)
    for (int i = 0; i < k; ++i) N.col(i) = Normal(rows[working[i]], C, n);
    Eigen::HouseholderQR<Mat> qr(N);
    const Mat Q = qr.householderQ() * Mat::Identity(n, n);
    const Mat Z = Q.rightCols(n - k);
    Vec p = Vec::Zero(n);
    if (n - k > 0) {
      Eigen::CompleteOrthogonalDecomposition<Mat> cod(A * Z);
      cod.setThreshold(1e-12);
      p = Z * cod.solve(-r);
    }
    if (p.lpNorm<Eigen::Infinity>() <= 1e-13 * std::max(1.0, v.lpNorm<Eigen::Infinity>())) {
      // Stationary on the working set: multipliers of g = Aᵀr = Σ μ_i a_i.
      if (k == 0) {
        out.converged = true;
        break;
      }
      const Vec g = A.transpose() * r;
      const Vec mu = qr.solve(g);
      int worst = -1;
      double most_negative = -1e-10 * std::max(1.0, a_norm * r.norm());
      for (int i = 0; i < k; ++i)
        if (mu[i] < most_negative) {
          most_negative = mu[i];
          worst = i;
        }
      if (worst < 0) {
        out.converged = true;
        break;
      }
      in_working[working[worst]] = false;
      working.erase(working.begin() + worst);
      continue;
    }
    double alpha = 1.0;
    int blocking = -1;
    for (int i = 0; i < m; ++i) {
      if (in_working[i]) continue;
      const double ap = Dot(rows[i], C, p);
      if (ap >= 0) continue;
      const double slack = std::min(0.0, rows[i].beta - Dot(rows[i], C, v));  // ≤ 0 when feasible
      const double a_i = slack / ap;
      if (a_i < alpha) {
        alpha = a_i;
        blocking = i;
      }
    }
    v += alpha * p;
    if (blocking >= 0) {
      working.push_back(blocking);
      in_working[blocking] = true;
      const Row& row = rows[blocking];
      if (row.bound >= 0) v[row.bound] = row.sign > 0 ? lower[row.bound] : upper[row.bound];
    }
  }
  v = v.cwiseMax(lower).cwiseMin(upper);
  out.v = v;
  out.cost = (A * v + b).squaredNorm();
  out.message = out.converged ? "converged in " + std::to_string(out.iterations) + " active-set iterations"
                              : "iteration limit (" + std::to_string(max_iterations) + ") reached";
  return out;
}

}  // namespace ew::assign
