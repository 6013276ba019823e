#include "modal/modal_analysis.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>
#include <sstream>

namespace ew::modal {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// y = (K − σM)⁻¹ x through a sparse LDLᵀ; the operator interface Spectra's shift-invert
/// generalized solver expects (rows, cols, set_shift, perform_op). With a given elimination
/// order the matrix is permuted once (P A Pᵀ) and factored without further reordering;
/// otherwise Eigen's AMD ordering is used.
class LdltShiftInvert {
 public:
  using Scalar = double;
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  LdltShiftInvert(const SparseMatrix& K, const SparseMatrix& M, const std::vector<int>& ordering)
      : K_(K), M_(M) {
    if (!ordering.empty()) {
      P_.resize(static_cast<Eigen::Index>(ordering.size()));
      for (size_t k = 0; k < ordering.size(); ++k) P_.indices()[ordering[k]] = static_cast<int>(k);
      permuted_ = true;
    }
  }
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    SparseMatrix A = K_ - sigma * M_;
    if (permuted_) {
      SparseMatrix B;
      B = A.twistedBy(P_);
      natural_.compute(B);
      ok_ = natural_.info() == Eigen::Success && (natural_.vectorD().array() > 0).all();
    } else {
      amd_.compute(A);
      // A negative pivot means σ is not below the spectrum (or K is indefinite).
      ok_ = amd_.info() == Eigen::Success && (amd_.vectorD().array() > 0).all();
    }
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    if (permuted_) {
      Eigen::VectorXd xp = P_ * x;
      y.noalias() = P_.transpose() * natural_.solve(xp);
    } else {
      y.noalias() = amd_.solve(x);
    }
  }
  bool ok() const { return ok_; }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  bool permuted_ = false;
  Permutation P_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> amd_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> natural_;
  bool ok_ = false;
};

ModalResult Fail(ModalStatus status, std::string message) {
  ModalResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

double NormInf(const SparseMatrix& A) {
  Eigen::VectorXd rows = Eigen::VectorXd::Zero(A.rows());
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) rows(it.row()) += std::fabs(it.value());
  return A.rows() > 0 ? rows.maxCoeff() : 0.0;
}

void Finish(const SparseMatrix& K, const SparseMatrix& M, const ModalOptions& o,
            ModalResult& r) {
  NormalizeModes(M, r.modes);
  const long k = r.modes.cols();
  const double scale = K.diagonal().sum() / M.diagonal().sum();
  for (long i = 0; i < k; ++i)
    if (std::fabs(r.eigenvalues(i)) <= o.rigid_body_tolerance * scale) {
      r.eigenvalues(i) = 0.0;
      ++r.rigid_body_modes;
    }
  const double nK = NormInf(K), nM = NormInf(M);
  r.omega = r.eigenvalues.array().max(0.0).sqrt();
  r.residuals.resize(k);
  r.relative_residuals.resize(k);
  for (long i = 0; i < k; ++i) {
    Eigen::VectorXd Kp = K * r.modes.col(i), Mp = M * r.modes.col(i);
    const double lambda = r.eigenvalues(i);
    r.residuals(i) = (Kp - lambda * Mp).norm();
    r.relative_residuals(i) =
        r.residuals(i) / ((nK + std::fabs(lambda) * nM) * r.modes.col(i).norm());
  }
  r.residual_max = k > 0 ? r.relative_residuals.maxCoeff() : 0.0;
}

std::string CheckSizes(long nk, long nkc, long nm, long nmc) {
  if (nk != nkc || nm != nmc || nk != nm) {
    std::ostringstream s;
    s << "K (" << nk << "x" << nkc << ") and M (" << nm << "x" << nmc
      << ") must be square and of the same size";
    return s.str();
  }
  return {};
}

}  // namespace

std::string ModalOptions::Validate() const {
  if (num_modes < 1) return "num_modes: expected at least 1, got " + std::to_string(num_modes);
  if (dense_limit < 0) return "dense_limit: expected >= 0, got " + std::to_string(dense_limit);
  if (!std::isnan(shift) && !(shift < 0))
    return "shift: expected a negative number (below the rigid-body eigenvalue 0), got " +
           std::to_string(shift);
  if (ncv != 0 && ncv <= num_modes)
    return "ncv: expected 0 (automatic) or more than num_modes, got " + std::to_string(ncv);
  if (max_iterations < 1) return "max_iterations: expected at least 1";
  if (!(tolerance > 0)) return "tolerance: expected a positive number";
  if (!(rigid_body_tolerance >= 0)) return "rigid_body_tolerance: expected a number >= 0";
  return {};
}

long FirstSignificantEntry(const Eigen::VectorXd& phi) {
  const double threshold = 1e-6 * phi.cwiseAbs().maxCoeff();
  for (long i = 0; i < phi.size(); ++i)
    if (std::fabs(phi(i)) > threshold) return i;
  return 0;
}

void NormalizeModes(const SparseMatrix& M, Eigen::MatrixXd& modes) {
  for (long r = 0; r < modes.cols(); ++r) {
    auto phi = modes.col(r);
    const double mu = phi.dot(M * phi);
    phi /= std::sqrt(mu);
    if (phi(FirstSignificantEntry(phi)) < 0) phi = -phi;
  }
}

ModalResult ComputeModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                         const ModalOptions& options) {
  if (auto msg = CheckSizes(K.rows(), K.cols(), M.rows(), M.cols()); !msg.empty())
    return Fail(ModalStatus::kInvalidOptions, msg);
  ModalOptions o = options;
  if (o.method == ModalMethod::kAuto && K.rows() > o.dense_limit) {
    return ComputeModes(SparseMatrix(K.sparseView()), SparseMatrix(M.sparseView()), options);
  }
  if (auto msg = o.Validate(); !msg.empty()) return Fail(ModalStatus::kInvalidOptions, msg);
  if (o.method == ModalMethod::kShiftInvert)
    return ComputeModes(SparseMatrix(K.sparseView()), SparseMatrix(M.sparseView()), options);
  const long n = K.rows();
  const long k = std::min<long>(o.num_modes, n);
  auto t0 = Clock::now();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  auto t1 = Clock::now();
  if (es.info() != Eigen::Success)
    return Fail(ModalStatus::kFactorizationFailed,
                "dense generalized eigensolver failed (is M positive definite?)");
  ModalResult r;
  r.method = "dense";
  r.eigenvalues = es.eigenvalues().head(k);
  r.modes = es.eigenvectors().leftCols(k);
  r.solve_seconds = Seconds(t0, t1);
  Finish(SparseMatrix(K.sparseView()), SparseMatrix(M.sparseView()), o, r);
  return r;
}

ModalResult ComputeModes(const SparseMatrix& K, const SparseMatrix& M,
                         const ModalOptions& options) {
  if (auto msg = CheckSizes(K.rows(), K.cols(), M.rows(), M.cols()); !msg.empty())
    return Fail(ModalStatus::kInvalidOptions, msg);
  if (auto msg = options.Validate(); !msg.empty()) return Fail(ModalStatus::kInvalidOptions, msg);
  const long n = K.rows();
  const bool dense = options.method == ModalMethod::kDense ||
                     (options.method == ModalMethod::kAuto && n <= options.dense_limit);
  // Spectra needs nev < n; tiny problems go dense whatever was asked.
  if (dense || options.num_modes >= n) {
    ModalOptions o = options;
    o.method = ModalMethod::kDense;
    return ComputeModes(Eigen::MatrixXd(K), Eigen::MatrixXd(M), o);
  }
  const int k = options.num_modes;
  const int ncv = static_cast<int>(std::min<long>(
      n, options.ncv > 0 ? options.ncv : std::max(2 * k + 1, k + 16)));
  double sigma = options.shift;
  if (std::isnan(sigma)) {
    const double trK = K.diagonal().sum(), trM = M.diagonal().sum();
    sigma = -1e-6 * trK / trM;
    if (!(sigma < 0)) sigma = -1.0;
  }

  using BOp = Spectra::SparseSymMatProd<double>;
  if (!options.ordering.empty()) {
    std::vector<bool> seen(n, false);
    bool valid = static_cast<long>(options.ordering.size()) == n;
    for (size_t i = 0; valid && i < options.ordering.size(); ++i) {
      const int d = options.ordering[i];
      valid = d >= 0 && d < n && !seen[d];
      if (valid) seen[d] = true;
    }
    if (!valid)
      return Fail(ModalStatus::kInvalidOptions,
                  "ordering: expected a permutation of the " + std::to_string(n) + " free dofs");
  }
  LdltShiftInvert op(K, M, options.ordering);
  BOp bop(M);
  auto t0 = Clock::now();
  Spectra::SymGEigsShiftSolver<LdltShiftInvert, BOp, Spectra::GEigsMode::ShiftInvert> solver(
      op, bop, k, ncv, sigma);  // factorizes K − σM
  auto t1 = Clock::now();
  if (!op.ok()) {
    std::ostringstream s;
    s << "LDLT of K - sigma*M failed or is indefinite at sigma = " << sigma
      << " (K must be positive semi-definite, M positive definite, sigma below all eigenvalues)";
    return Fail(ModalStatus::kFactorizationFailed, s.str());
  }
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                 Spectra::SortRule::SmallestAlge);
  auto t2 = Clock::now();
  ModalResult r;
  r.method = "shift-invert";
  r.factorization_seconds = Seconds(t0, t1);
  r.solve_seconds = Seconds(t1, t2);
  r.iterations = static_cast<int>(solver.num_iterations());
  if (solver.info() != Spectra::CompInfo::Successful) {
    r.status = ModalStatus::kNotConverged;
    r.message = "Spectra shift-invert did not converge in " +
                std::to_string(options.max_iterations) + " restarts (try a larger ncv)";
    return r;
  }
  r.eigenvalues = solver.eigenvalues();
  r.modes = solver.eigenvectors();
  Finish(K, M, options, r);
  return r;
}

}  // namespace ew::modal
