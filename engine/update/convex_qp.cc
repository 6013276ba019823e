#include "update/convex_qp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ew::update {

const char* ToString(QpStatus s) {
  switch (s) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration limit";
  }
  return "?";
}

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Least squares on the columns `cols` of A; the other entries of the result are 0.
VectorXd SubsetLeastSquares(const MatrixXd& A, const VectorXd& b, const std::vector<int>& cols) {
  MatrixXd Ap(A.rows(), static_cast<long>(cols.size()));
  for (size_t k = 0; k < cols.size(); ++k) Ap.col(static_cast<long>(k)) = A.col(cols[k]);
  const VectorXd sp = Ap.colPivHouseholderQr().solve(b);
  VectorXd s = VectorXd::Zero(A.cols());
  for (size_t k = 0; k < cols.size(); ++k) s[cols[k]] = sp[static_cast<long>(k)];
  return s;
}

double Violation(const MatrixXd& E, const VectorXd& f, const VectorXd& x) {
  return E.rows() ? std::max(0.0, (E * x - f).maxCoeff()) : 0.0;
}

}  // namespace

VectorXd SolveNnls(const MatrixXd& A, const VectorXd& b, int* iterations, int max_iterations,
                   const std::function<void(const VectorXd& u)>& on_iteration) {
  const long n = A.cols();
  if (max_iterations < 0) max_iterations = static_cast<int>(3 * n + 30);
  VectorXd u = VectorXd::Zero(n);
  std::vector<bool> passive(n, false);
  // Dual-feasibility threshold: rounding of Aᵀ(b − Au) (Lawson & Hanson use 10 eps ‖A‖ ‖b‖ scale).
  const double tol = 1e3 * std::numeric_limits<double>::epsilon() * (A.norm() + 1.0) * (A.norm() * b.norm() + b.norm() + 1.0);
  int it = 0;
  std::vector<bool> refused(n, false);  // entered, solved to s_t ≤ 0: skip until u changes
  while (it < max_iterations) {
    const VectorXd w = A.transpose() * (b - A * u);
    long t = -1;
    double best = tol;
    for (long j = 0; j < n; ++j)
      if (!passive[j] && !refused[j] && w[j] > best) best = w[j], t = j;
    if (t < 0) break;
    ++it;
    passive[t] = true;
    bool entered = true;
    for (int inner = 0; inner < 3 * n + 10; ++inner) {
      std::vector<int> cols;
      for (long j = 0; j < n; ++j)
        if (passive[j]) cols.push_back(static_cast<int>(j));
      const VectorXd s = SubsetLeastSquares(A, b, cols);
      if (entered && s[t] <= 0) {  // degenerate: the entering column does not help
        passive[t] = false;
        refused[t] = true;
        break;
      }
      entered = false;
      bool all_positive = true;
      for (int j : cols) all_positive = all_positive && s[j] > 0;
      if (all_positive) {
        u = s;
        std::fill(refused.begin(), refused.end(), false);
        break;
      }
      double alpha = 1.0;
      for (int j : cols)
        if (s[j] <= 0) alpha = std::min(alpha, u[j] / (u[j] - s[j]));
      u += alpha * (s - u);
      for (int j : cols)
        if (u[j] <= 1e-300 || (s[j] <= 0 && u[j] <= 1e-14 * (1.0 + u.cwiseAbs().maxCoeff()))) {
          u[j] = 0.0;
          passive[j] = false;
        }
      std::fill(refused.begin(), refused.end(), false);
    }
    if (on_iteration) on_iteration(u);
  }
  if (iterations) *iterations = it;
  return u;
}

QpResult SolveConvexQp(const MatrixXd& H, const VectorXd& g, const MatrixXd& E, const VectorXd& f,
                       const std::function<void(const QpIteration&)>& on_iteration) {
  const long n = H.rows(), m = E.rows();
  Eigen::LLT<MatrixXd> llt(H);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("SolveConvexQp: H is not positive definite");
  QpResult res;
  auto cost = [&](const VectorXd& x) { return 0.5 * x.dot(H * x) - g.dot(x); };
  const VectorXd x_free = llt.solve(g);
  if (m == 0 || Violation(E, f, x_free) == 0.0) {
    res.status = QpStatus::kSolved;
    res.x = x_free;
    res.multipliers = VectorXd::Zero(m);
    res.cost = cost(x_free);
    res.message = "unconstrained minimum is feasible";
    res.history.push_back({0, res.cost, 0.0});
    if (on_iteration) on_iteration(res.history.back());
    return res;
  }
  const MatrixXd L = llt.matrixL();
  // G = −E L⁻ᵀ (m × n), h = E H⁻¹ g − f: the least-distance program G z ≥ h.
  const MatrixXd ELt = L.triangularView<Eigen::Lower>().solve(E.transpose()).transpose();  // E L⁻ᵀ
  const MatrixXd G = -ELt;
  const VectorXd h = E * x_free - f;
  MatrixXd A(n + 1, m);
  A.topRows(n) = G.transpose();
  A.row(n) = h.transpose();
  VectorXd e = VectorXd::Zero(n + 1);
  e[n] = 1.0;
  auto primal = [&](const VectorXd& u, VectorXd& x) {
    const VectorXd r = A * u - e;
    if (std::abs(r[n]) < 1e-300) return false;
    const VectorXd z = -r.head(n) / r[n];
    x = x_free + L.transpose().triangularView<Eigen::Upper>().solve(z);  // x = L⁻ᵀ(z + L⁻¹g)
    return true;
  };
  int it = 0;
  const VectorXd u = SolveNnls(A, e, &it, 3 * static_cast<int>(m) + 30, [&](const VectorXd& uk) {
    VectorXd xk;
    if (!primal(uk, xk)) return;
    QpIteration q{static_cast<int>(res.history.size()) + 1, cost(xk), Violation(E, f, xk)};
    res.history.push_back(q);
    if (on_iteration) on_iteration(q);
  });
  res.iterations = it;
  const VectorXd r = A * u - e;
  if (r.norm() <= 1e-10) {
    res.status = QpStatus::kInfeasible;
    res.message = "the constraints E x <= f have no common point (NNLS residual " + std::to_string(r.norm()) + ")";
    return res;
  }
  VectorXd x;
  primal(u, x);
  for (long i = 0; i < m; ++i)
    if (u[i] > 0) res.active.push_back(static_cast<int>(i));
  // Polish on the active set: [H Eₐᵀ; Eₐ 0] [x; μ] = [g; fₐ]. The NNLS active set is refined
  // until the KKT conditions hold (feasible x, μ ≥ 0; stationarity holds by construction): add
  // the most violated constraint, or drop the most negative multiplier. Far from the feasible set
  // (noisy updating data: a target χ of order 10 against bounds of 0.15) NNLS alone can end a few
  // 1e-9 infeasible or on a wrong set; an accepted point here is a certified optimum.
  const double scale = 1.0 + f.cwiseAbs().maxCoeff() + E.cwiseAbs().maxCoeff() * (1.0 + x.cwiseAbs().maxCoeff());
  std::vector<int> work = res.active;
  bool polished = false;
  res.multipliers = VectorXd::Zero(m);
  for (int round = 0; round < 4 * static_cast<int>(m) + 10 && !polished; ++round) {
    const long k = static_cast<long>(work.size());
    MatrixXd K = MatrixXd::Zero(n + k, n + k);
    VectorXd rhs(n + k);
    K.topLeftCorner(n, n) = H;
    rhs.head(n) = g;
    for (long a = 0; a < k; ++a) {
      K.block(n + a, 0, 1, n) = E.row(work[a]);
      K.block(0, n + a, n, 1) = E.row(work[a]).transpose();
      rhs[n + a] = f[work[a]];
    }
    const VectorXd sol = K.completeOrthogonalDecomposition().solve(rhs);
    const VectorXd xp = sol.head(n);
    // A row dependent on the working set's (the lower and upper rows of one bound or of the
    // total mass) cannot join it: the KKT matrix would be singular.
    auto independent = [&](long i) {
      MatrixXd R(k + 1, n);
      for (long a = 0; a < k; ++a) R.row(a) = E.row(work[a]);
      R.row(k) = E.row(i);
      Eigen::FullPivLU<MatrixXd> lu(R);
      lu.setThreshold(1e-12);
      return lu.rank() == k + 1;
    };
    long worst = -1;
    double viol = 1e-12 * scale;
    for (long i = 0; i < m; ++i)
      if (E.row(i).dot(xp) - f[i] > viol && std::find(work.begin(), work.end(), static_cast<int>(i)) == work.end())
        viol = E.row(i).dot(xp) - f[i], worst = i;
    if (worst >= 0 && !independent(worst)) {
      // E_i = Σ c_a E_a over the working set: it replaces the constraint a with c_a > 0 whose
      // multiplier runs out first (μ_a / c_a smallest), the ratio test of Goldfarb and Idnani's
      // dual method; with no c_a > 0 the constraints cannot all hold: keep the NNLS point.
      MatrixXd R(n, k);
      for (long a = 0; a < k; ++a) R.col(a) = E.row(work[a]).transpose();
      const VectorXd c = R.completeOrthogonalDecomposition().solve(E.row(worst).transpose());
      long out = -1;
      double ratio = 1e300;
      for (long a = 0; a < k; ++a)
        if (c[a] > 1e-12 && std::max(0.0, sol[n + a]) / c[a] < ratio) ratio = std::max(0.0, sol[n + a]) / c[a], out = a;
      if (out < 0) break;
      work.erase(work.begin() + out);
    }
    if (worst >= 0) {
      work.push_back(static_cast<int>(worst));
      continue;
    }
    long drop = -1;
    double most = -1e-9 * (1.0 + (k ? sol.tail(k).cwiseAbs().maxCoeff() : 0.0));
    for (long a = 0; a < k; ++a)
      if (sol[n + a] < most) most = sol[n + a], drop = a;
    if (drop >= 0) {
      work.erase(work.begin() + drop);
      continue;
    }
    if (Violation(E, f, xp) > 1e-12 * scale) break;  // a dependent working set: keep the NNLS point
    x = xp;
    for (long a = 0; a < k; ++a) res.multipliers[work[a]] = std::max(0.0, sol[n + a]);
    res.active = work;
    polished = true;
  }
  if (!polished) res.message = "active-set polish did not settle; NNLS point kept. ";
  const long k = static_cast<long>(res.active.size());
  res.x = x;
  res.cost = cost(x);
  res.violation = Violation(E, f, x);
  res.status = res.violation <= 1e-9 * scale ? QpStatus::kSolved : QpStatus::kIterationLimit;
  res.message += std::to_string(k) + " active constraints, " + std::to_string(it) + " NNLS iterations";
  if (res.history.empty() || res.history.back().cost != res.cost)
    res.history.push_back({static_cast<int>(res.history.size()) + 1, res.cost, res.violation});
  return res;
}

}  // namespace ew::update
