#include "hybrid/partial_assignment.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/input_error.h"
#include "hybrid/allowable_subspace.h"

namespace ew::hybrid {

double AbsCosine(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double na = a.norm(), nb = b.norm();
  return na > 0 && nb > 0 ? std::min(1.0, std::abs(a.dot(b)) / (na * nb)) : 0.0;
}

void UndampedModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, Eigen::VectorXd& hz,
                   Eigen::MatrixXd& shapes) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
  hz = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2 * M_PI);
  shapes = eig.eigenvectors();  // Φᵀ M Φ = I
}

ActiveAssignment AssignActive(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                              const Eigen::MatrixXd& B, const std::vector<ActiveTarget>& targets,
                              const std::string& prefix) {
  const int n = static_cast<int>(M.rows());
  const int ne = static_cast<int>(targets.size());
  const int nb = static_cast<int>(B.cols());
  if (K.rows() != n || B.rows() != n) throw InputError(prefix, "M, K and B must have one number of rows");
  ActiveAssignment a;
  if (ne == 0 || nb == 0) {
    a.message = "nothing to assign (no target or no actuator)";
    return a;
  }
  const Eigen::LLT<Eigen::MatrixXd> mllt(M);
  if (mllt.info() != Eigen::Success) {
    a.message = "the mass matrix is not positive definite";
    return a;
  }
  Eigen::MatrixXd Phi;
  UndampedModes(M, K, a.open_loop_hz, Phi);

  // Replaced modes: for each target, the nearest open-loop frequency not yet taken.
  std::vector<bool> taken(n, false);
  for (int j = 0; j < ne; ++j) {
    int best = -1;
    for (int k = 0; k < n; ++k)
      if (!taken[k] && (best < 0 || std::abs(a.open_loop_hz(k) - targets[j].frequency_hz) <
                                        std::abs(a.open_loop_hz(best) - targets[j].frequency_hz)))
        best = k;
    taken[best] = true;
    a.replaced.push_back(best);
  }

  a.projected.resize(n, ne);
  a.projection_cosine.resize(ne);
  Eigen::MatrixXd X(nb, ne);
  for (int j = 0; j < ne; ++j) {
    const std::string field = prefix + ".targets[" + std::to_string(j) + "]";
    if (targets[j].u.size() != n)
      throw InputError(field + ".u", "a vector of " + std::to_string(n) + " entries",
                       std::to_string(targets[j].u.size()) + " entries");
    const double w = 2 * M_PI * targets[j].frequency_hz;
    Eigen::MatrixXd L;
    try {
      L = ReceptanceTimesB(M, K, B, w, field + ".frequency_hz");
    } catch (const InputError& e) {
      a.message = e.what();
      return a;
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(L);
    if (qr.rank() < nb) {
      a.message = field + ": H(omega) B has rank " + std::to_string(qr.rank()) + " < N_B = " +
                  std::to_string(nb) + " (B without full column rank)";
      return a;
    }
    X.col(j) = qr.solve(targets[j].u);
    a.projected.col(j) = L * X.col(j);
    a.projection_cosine(j) = AbsCosine(a.projected.col(j), targets[j].u);
  }
  Eigen::MatrixXd Phi1(n, ne);
  for (int j = 0; j < ne; ++j) Phi1.col(j) = Phi.col(a.replaced[j]);
  const Eigen::MatrixXd W = Phi1.transpose() * M * a.projected;  // Φ1ᵀ M Y (b)
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(W);
  // W's scale: the projected vectors are M-normalizable; relative pivot threshold.
  if (!lu.isInvertible() || lu.rcond() < 1e-12) {
    a.message = "Phi1^T M Y is singular (rcond " + std::to_string(lu.rcond()) +
                "): a projected target is M-orthogonal to the open-loop modes it should replace";
    return a;
  }
  const Eigen::MatrixXd Z = X * lu.inverse();
  a.G = M * Phi1 * Z.transpose();

  // Closed loop check.
  const Eigen::MatrixXd Kc = K - B * a.G.transpose();
  const Eigen::MatrixXd A = mllt.solve(Kc);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success) {
    a.message = "the closed-loop eigenvalue problem did not converge";
    return a;
  }
  const Eigen::VectorXcd lam = es.eigenvalues();
  std::vector<std::pair<double, int>> order;
  for (int k = 0; k < n; ++k) {
    const double re = lam(k).real();
    a.max_imag_rel = std::max(a.max_imag_rel, std::abs(lam(k).imag()) / std::max(std::abs(lam(k)), 1e-300));
    order.push_back({std::sqrt(std::max(re, 0.0)) / (2 * M_PI), k});
  }
  std::sort(order.begin(), order.end());
  a.closed_loop_hz.resize(n);
  for (int k = 0; k < n; ++k) a.closed_loop_hz(k) = order[k].first;
  a.obtained_hz.resize(ne);
  a.obtained_cosine.resize(ne);
  std::vector<bool> used(n, false);
  for (int j = 0; j < ne; ++j) {
    int best = -1;
    for (int k = 0; k < n; ++k)
      if (!used[k] && (best < 0 || std::abs(order[k].first - targets[j].frequency_hz) <
                                       std::abs(order[best].first - targets[j].frequency_hz)))
        best = k;
    used[best] = true;
    a.obtained_hz(j) = order[best].first;
    const Eigen::VectorXd v = es.eigenvectors().col(order[best].second).real();
    a.obtained_cosine(j) = AbsCosine(v, targets[j].u);
    const double w = 2 * M_PI * targets[j].frequency_hz;
    const Eigen::VectorXd y = a.projected.col(j);
    a.assignment_residual = std::max(a.assignment_residual,
                                     ((Kc - w * w * M) * y).norm() / std::max((K * y).norm(), 1e-300));
  }
  // Spill-over: the kept modes' frequencies against the closed-loop ones not matched to targets.
  std::vector<double> kept_open, kept_closed;
  for (int k = 0; k < n; ++k) {
    if (std::find(a.replaced.begin(), a.replaced.end(), k) == a.replaced.end())
      kept_open.push_back(a.open_loop_hz(k));
    if (!used[k]) kept_closed.push_back(order[k].first);
  }
  for (size_t k = 0; k < kept_open.size() && k < kept_closed.size(); ++k)
    a.spillover_hz = std::max(a.spillover_hz, std::abs(kept_open[k] - kept_closed[k]));
  a.ok = true;
  return a;
}

}  // namespace ew::hybrid
