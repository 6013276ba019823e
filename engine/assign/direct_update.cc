#include "assign/direct_update.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "optim/problem.h"

namespace ew::assign {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string Num(double v) { return optim::FormatNumber(v); }

void CheckSystem(const MatrixXd& M0, const MatrixXd& K0, const std::string& prefix) {
  if (M0.rows() != M0.cols() || K0.rows() != K0.cols() || M0.rows() != K0.rows() || M0.rows() == 0)
    throw InputError(prefix, "square mass and stiffness matrices of one size",
                     std::to_string(M0.rows()) + " x " + std::to_string(M0.cols()) + " and " +
                         std::to_string(K0.rows()) + " x " + std::to_string(K0.cols()));
  const double sm = M0.cwiseAbs().maxCoeff(), sk = K0.cwiseAbs().maxCoeff();
  if ((M0 - M0.transpose()).cwiseAbs().maxCoeff() > 1e-12 * sm || (K0 - K0.transpose()).cwiseAbs().maxCoeff() > 1e-12 * sk)
    throw InputError(prefix, "symmetric M and K", "an unsymmetric matrix");
  Eigen::LLT<MatrixXd> llt(M0);
  if (llt.info() != Eigen::Success) throw InputError(prefix, "a positive definite mass matrix", "one that is not");
}

// Upper-triangle basis of the symmetric n × n matrices: S_ab = e_a e_bᵀ + e_b e_aᵀ (a < b), e_a e_aᵀ.
struct SymIndex {
  int a, b;
};
std::vector<SymIndex> SymBasis(int n) {
  std::vector<SymIndex> s;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a <= b; ++a) s.push_back({a, b});
  return s;
}
MatrixXd Unvec(const VectorXd& z, const std::vector<SymIndex>& basis, int n) {
  MatrixXd S = MatrixXd::Zero(n, n);
  for (size_t k = 0; k < basis.size(); ++k) {
    S(basis[k].a, basis[k].b) = z[k];
    S(basis[k].b, basis[k].a) = z[k];
  }
  return S;
}
// S_ab · X for the basis matrix (rows a, b of X swapped in): cheap products.
MatrixXd BasisTimes(const SymIndex& s, const MatrixXd& X) {
  MatrixXd R = MatrixXd::Zero(X.rows(), X.cols());
  R.row(s.a) += X.row(s.b);
  if (s.a != s.b) R.row(s.b) += X.row(s.a);
  return R;
}
Eigen::Map<const VectorXd> Vec(const MatrixXd& A) { return {A.data(), A.size()}; }

// Column norms (zero columns stay 1) for equilibration.
VectorXd ColumnScale(const MatrixXd& A) {
  VectorXd d(A.cols());
  for (long j = 0; j < A.cols(); ++j) {
    const double c = A.col(j).norm();
    d[j] = c > 0 ? 1.0 / c : 1.0;
  }
  return d;
}

int NumericalRank(const VectorXd& sv, double tol) {
  if (sv.size() == 0 || sv[0] == 0) return 0;
  int r = 0;
  for (long i = 0; i < sv.size(); ++i) r += sv[i] > tol * sv[0];
  return r;
}

}  // namespace

VectorXd PencilEigenvalues(const MatrixXd& M, const MatrixXd& K) {
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

DirectUpdateResult DirectUpdate(const MatrixXd& M0, const MatrixXd& K0, const std::vector<int>& modes,
                                const VectorXd& mu, const DirectUpdateOptions& options, const std::string& prefix) {
  CheckSystem(M0, K0, prefix);
  const int n = static_cast<int>(M0.rows());
  const int p = static_cast<int>(modes.size());
  if (p == 0 || static_cast<int>(mu.size()) != p)
    throw InputError(prefix + ".assigned", "at least one {mode, target} pair", std::to_string(p) + " modes, " +
                                                                                    std::to_string(mu.size()) + " targets");
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(K0, M0);  // eigenvectors: Uᵀ M0 U = I
  DirectUpdateResult r;
  r.lambda0 = es.eigenvalues();
  r.lambda_wanted = r.lambda0;
  std::vector<bool> used(n, false);
  for (int k = 0; k < p; ++k) {
    const std::string at = prefix + ".assigned[" + std::to_string(k) + "]";
    if (modes[k] < 0 || modes[k] >= n)
      throw InputError(at + ".mode", "a mode number from 1 to " + std::to_string(n), std::to_string(modes[k] + 1));
    if (used[modes[k]]) throw InputError(at + ".mode", "a mode not assigned twice", std::to_string(modes[k] + 1));
    used[modes[k]] = true;
    if (!(mu[k] > 0) || !std::isfinite(mu[k]))
      throw InputError(at + ".target", "a positive eigenvalue (rad^2/s^2)", Num(mu[k]));
    r.lambda_wanted[modes[k]] = mu[k];
  }
  for (int k = 0; k < p; ++k) {
    const int i = modes[k];
    const bool below = i > 0 && !(r.lambda_wanted[i - 1] < r.lambda_wanted[i]);
    const bool above = i + 1 < n && !(r.lambda_wanted[i] < r.lambda_wanted[i + 1]);
    if (below || above)
      throw InputError(prefix + ".assigned[" + std::to_string(k) + "].target",
                       "a target that keeps mode " + std::to_string(i + 1) + " between its neighbours " +
                           (i > 0 ? Num(r.lambda_wanted[i - 1]) : std::string("0")) + " and " +
                           (i + 1 < n ? Num(r.lambda_wanted[i + 1]) : std::string("inf")) +
                           " (the spectrum may not be reordered: thesis B §4.2.1 keeps the other eigenpairs)",
                       Num(mu[k]));
  }
  MatrixXd U1(n, p);
  VectorXd lam1(p);
  for (int k = 0; k < p; ++k) {
    U1.col(k) = es.eigenvectors().col(modes[k]);
    lam1[k] = r.lambda0[modes[k]];
  }
  const MatrixXd Sigma1 = mu.asDiagonal();
  const MatrixXd MU = M0 * U1;
  const MatrixXd A = M0 - MU * MU.transpose();                          // Φ's factor in (4.5)
  const MatrixXd B = K0 - MU * lam1.asDiagonal() * MU.transpose();     // Ψ's factor in (4.5)
  const std::vector<SymIndex> basis = SymBasis(n);
  const int m = static_cast<int>(basis.size());
  r.unknowns = 2 * m;
  // z = [φ; ψ]: objective h0 + G z (n·p rows), constraint E z = 0 (n² rows).
  const MatrixXd h0m = MU * Sigma1 - K0 * U1;
  const VectorXd h0 = Vec(h0m);
  MatrixXd G(n * p, 2 * m), E(n * n, 2 * m);
  const MatrixXd MUS = MU * Sigma1;
  for (int k = 0; k < m; ++k) {
    const MatrixXd SMU = BasisTimes(basis[k], MU), SMUS = BasisTimes(basis[k], MUS);
    G.col(k) = -Vec(MatrixXd(M0 * SMU));      // −M0 Φ M0 U1
    G.col(m + k) = Vec(MatrixXd(M0 * SMUS));  // +M0 Ψ M0 U1 Σ1
    E.col(k) = Vec(BasisTimes(basis[k], A));
    E.col(m + k) = -Vec(BasisTimes(basis[k], B));
  }
  // Null space of the equilibrated constraint, mapped back and orthonormalized (so that ‖w‖ = ‖z‖).
  const VectorXd dE = ColumnScale(E);
  Eigen::BDCSVD<MatrixXd> svdE(E * dE.asDiagonal(), Eigen::ComputeFullV);
  const int rE = NumericalRank(svdE.singularValues(), options.rank_tolerance);
  r.null_space = 2 * m - rE;
  const MatrixXd N0 = dE.asDiagonal() * svdE.matrixV().rightCols(r.null_space);
  Eigen::HouseholderQR<MatrixXd> qr(N0);
  const MatrixXd N = qr.householderQ() * MatrixXd::Identity(2 * m, r.null_space);
  {
    MatrixXd stacked(E.rows() + G.rows(), 2 * m);
    stacked << E, G;
    const VectorXd ds = ColumnScale(stacked);
    Eigen::BDCSVD<MatrixXd> s(stacked * ds.asDiagonal());
    r.rank = NumericalRank(s.singularValues(), options.rank_tolerance);
  }
  const MatrixXd GN = G * N;
  VectorXd w;
  if (options.solution == DirectSolution::kMinimumNorm) {
    Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(GN);
    cod.setThreshold(options.rank_tolerance);
    w = cod.solve(-h0);
    r.solution_name = "minimum-norm";
  } else {
    Eigen::ColPivHouseholderQR<MatrixXd> cq(GN);
    cq.setThreshold(options.rank_tolerance);
    w = cq.solve(-h0);
    r.solution_name = "basic";
  }
  const VectorXd z = N * w;
  r.Phi = Unvec(z.head(m), basis, n);
  r.Psi = Unvec(z.tail(m), basis, n);
  r.Ms = M0 + M0 * r.Psi * M0;
  r.Ks = K0 + M0 * r.Phi * M0;
  r.Ms = 0.5 * (r.Ms + r.Ms.transpose()).eval();
  r.Ks = 0.5 * (r.Ks + r.Ks.transpose()).eval();
  r.residual = (h0 + G * z).norm() / std::max(h0.norm(), 1e-300);
  r.constraint = (E * z).norm() / std::max(M0.norm() * K0.norm(), 1e-300);
  r.ms_positive_definite = Eigen::LLT<MatrixXd>(r.Ms).info() == Eigen::Success;
  if (r.ms_positive_definite) {
    r.lambda_s = PencilEigenvalues(r.Ms, r.Ks);
    r.rel_error_max = ((r.lambda_s - r.lambda_wanted).cwiseAbs().array() / r.lambda_wanted.array()).maxCoeff();
  }
  return r;
}

}  // namespace ew::assign
