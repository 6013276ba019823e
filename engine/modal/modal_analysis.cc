#include "modal/modal_analysis.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "core/fault_injection.h"
#include "sparse/supernodal_cholesky.h"

#ifdef EIGENWORK_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace ew::modal {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

/// P with P x = x reordered so that entry k is x(ordering[k]) (ordering[k]: index eliminated
/// k-th), i.e. P A Pᵀ is A in elimination order.
Permutation EliminationPermutation(const std::vector<int>& ordering) {
  Permutation P(static_cast<Eigen::Index>(ordering.size()));
  for (size_t k = 0; k < ordering.size(); ++k) P.indices()[ordering[k]] = static_cast<int>(k);
  return P;
}

/// A factorization of A = K − σM (symmetric positive definite for σ below the spectrum) and
/// y = A⁻¹ x with it.
class Factorization {
 public:
  virtual ~Factorization() = default;
  /// False if A is not positive definite (or the backend failed).
  virtual bool Compute(const SparseMatrix& A, const std::vector<int>& ordering) = 0;
  virtual void Solve(const double* x, double* y) const = 0;
  virtual long FactorEntries() const = 0;
  /// The factor as P A Pᵀ = L Lᵀ with separate triangular solves, if the backend has them.
  virtual const sparse::SupernodalCholesky* Cholesky() const { return nullptr; }
};

class SupernodalFactorization final : public Factorization {
 public:
  bool Compute(const SparseMatrix& A, const std::vector<int>& ordering) override {
    return llt_.Analyze(A, ordering) && llt_.Factorize(A);
  }
  void Solve(const double* x, double* y) const override { llt_.Solve(x, y); }
  long FactorEntries() const override { return llt_.factor_entries(); }
  const sparse::SupernodalCholesky* Cholesky() const override { return &llt_; }

 private:
  sparse::SupernodalCholesky llt_;
};

/// Eigen's simplicial LDLᵀ: AMD, or the given order applied once as P A Pᵀ.
class SimplicialFactorization final : public Factorization {
 public:
  bool Compute(const SparseMatrix& A, const std::vector<int>& ordering) override {
    if (!ordering.empty()) {
      P_ = EliminationPermutation(ordering);
      SparseMatrix B;
      B = A.twistedBy(P_);
      natural_.compute(B);
      // A negative pivot means σ is not below the spectrum (or K is indefinite).
      return natural_.info() == Eigen::Success && (natural_.vectorD().array() > 0).all();
    }
    amd_.compute(A);
    return amd_.info() == Eigen::Success && (amd_.vectorD().array() > 0).all();
  }
  void Solve(const double* x_in, double* y_out) const override {
    const long n = P_.size() > 0 ? P_.size() : amd_.rows();
    Eigen::Map<const Eigen::VectorXd> x(x_in, n);
    Eigen::Map<Eigen::VectorXd> y(y_out, n);
    if (P_.size() > 0) {
      Eigen::VectorXd xp = P_ * x;
      y.noalias() = P_.transpose() * natural_.solve(xp);
    } else {
      y.noalias() = amd_.solve(x);
    }
  }
  long FactorEntries() const override {
    return P_.size() > 0 ? natural_.matrixL().nestedExpression().nonZeros() + P_.size()
                         : amd_.matrixL().nestedExpression().nonZeros() + amd_.rows();
  }

 private:
  Permutation P_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> amd_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> natural_;
};

#ifdef EIGENWORK_HAVE_CHOLMOD
/// CHOLMOD's supernodal LLᵀ (its dense kernels are the system BLAS/LAPACK). With a given order
/// the matrix is permuted once and CHOLMOD told to keep it; otherwise CHOLMOD chooses.
class CholmodFactorization final : public Factorization {
 public:
  CholmodFactorization() { llt_.cholmod().print = 1; }  // errors only: "not positive definite" is a status
  bool Compute(const SparseMatrix& A, const std::vector<int>& ordering) override {
    if (!ordering.empty()) {
      P_ = EliminationPermutation(ordering);
      SparseMatrix B;
      B = A.twistedBy(P_);
      llt_.cholmod().nmethods = 1;
      llt_.cholmod().method[0].ordering = CHOLMOD_NATURAL;
      llt_.compute(B);
    } else {
      llt_.compute(A);
    }
    lnz_ = static_cast<long>(llt_.cholmod().lnz);
    return llt_.info() == Eigen::Success;
  }
  void Solve(const double* x_in, double* y_out) const override {
    const long n = llt_.rows();
    Eigen::Map<const Eigen::VectorXd> x(x_in, n);
    Eigen::Map<Eigen::VectorXd> y(y_out, n);
    if (P_.size() > 0) {
      Eigen::VectorXd xp = P_ * x;
      y.noalias() = P_.transpose() * llt_.solve(xp);
    } else {
      y.noalias() = llt_.solve(x);
    }
  }
  long FactorEntries() const override { return lnz_; }

 private:
  Permutation P_;
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt_;
  long lnz_ = 0;
};
#endif

std::unique_ptr<Factorization> MakeFactorization(LinearSolver solver, std::string& name) {
  switch (solver) {
    case LinearSolver::kSimplicialLdlt:
      name = "simplicial-ldlt";
      return std::make_unique<SimplicialFactorization>();
    case LinearSolver::kCholmodSupernodal:
#ifdef EIGENWORK_HAVE_CHOLMOD
      name = "cholmod-supernodal";
      return std::make_unique<CholmodFactorization>();
#else
      return nullptr;  // rejected by ModalOptions::Validate
#endif
    case LinearSolver::kAuto:
    case LinearSolver::kSupernodalLlt:
      break;
  }
  name = "supernodal-llt";
  return std::make_unique<SupernodalFactorization>();
}

/// y = (K − σM)⁻¹ x with K − σM already factorized: the operator interface of Spectra's
/// generalized shift-invert solver (rows, cols, set_shift, perform_op).
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const Factorization& factor, long n) : factor_(factor), n_(n) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double) {}  // the factorization is done by ComputeModes, timed on its own
  void perform_op(const double* x_in, double* y_out) const { factor_.Solve(x_in, y_out); }

 private:
  const Factorization& factor_;
  long n_;
};

/// y = L⁻¹ P M Pᵀ L⁻ᵀ x for P (K − σM) Pᵀ = L Lᵀ: the shift-invert problem in standard
/// symmetric form. Its eigenvalues are θ = 1/(λ − σ) and its eigenvectors ψ = Lᵀ P φ, so Lanczos
/// runs with the plain inner product; the generalized solver needs about 8 products with M per
/// step for its M-inner products (measured on the 201 × 401 block), this form one.
class StandardFormOperator {
 public:
  using Scalar = double;
  StandardFormOperator(const sparse::SupernodalCholesky& llt, const SparseMatrix& M)
      : llt_(llt), M_(M), work_(M.rows()), mw_(M.rows()) {}
  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    llt_.SolveLt(x_in, work_.data());
    mw_.noalias() = M_ * work_;
    llt_.SolveL(mw_.data(), y_out);
  }

 private:
  const sparse::SupernodalCholesky& llt_;
  const SparseMatrix& M_;
  mutable Eigen::VectorXd work_, mw_;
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
  if (linear_solver == LinearSolver::kCholmodSupernodal && !CholmodAvailable())
    return "linear_solver: cholmod_supernodal is not available in this build (CHOLMOD is "
           "native-only); use auto, supernodal_llt or simplicial_ldlt";
  return {};
}

bool CholmodAvailable() {
#ifdef EIGENWORK_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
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
  const fault::Kind injected = fault::At(fault::Site::kEigen);  // tests only
  if (es.info() != Eigen::Success || injected == fault::Kind::kSingular)
    return Fail(ModalStatus::kFactorizationFailed,
                "dense generalized eigensolver failed (is M positive definite?)");
  if (injected == fault::Kind::kNoConvergence)
    return Fail(ModalStatus::kNotConverged, "dense generalized eigensolver did not converge");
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
  std::string solver_name;
  std::unique_ptr<Factorization> factor = MakeFactorization(options.linear_solver, solver_name);
  auto t0 = Clock::now();
  const bool factorized = factor->Compute(SparseMatrix(K - sigma * M), options.ordering);
  auto t1 = Clock::now();
  const fault::Kind injected = fault::At(fault::Site::kEigen);  // tests only
  if (!factorized || injected == fault::Kind::kSingular) {
    std::ostringstream s;
    s << "factorization (" << solver_name << ") of K - sigma*M failed or is indefinite at sigma = "
      << sigma
      << " (K must be positive semi-definite, M positive definite, sigma below all eigenvalues)";
    return Fail(ModalStatus::kFactorizationFailed, s.str());
  }
  ModalResult r;
  r.method = "shift-invert";
  r.linear_solver = solver_name;
  r.factor_entries = factor->FactorEntries();
  r.shift = sigma;
  r.factorization_seconds = Seconds(t0, t1);
  bool converged = false;
  if (const sparse::SupernodalCholesky* llt = factor->Cholesky()) {
    StandardFormOperator op(*llt, M);
    Spectra::SymEigsSolver<StandardFormOperator> solver(op, k, ncv);
    solver.init();
    // θ = 1/(λ − σ) > 0: the largest θ are the lowest λ; sorted descending, λ comes ascending.
    solver.compute(Spectra::SortRule::LargestAlge, options.max_iterations, options.tolerance,
                   Spectra::SortRule::LargestAlge);
    r.iterations = static_cast<int>(solver.num_iterations());
    r.operations = static_cast<int>(solver.num_operations());
    converged = solver.info() == Spectra::CompInfo::Successful;
    if (converged) {
      r.eigenvalues = (sigma + solver.eigenvalues().array().inverse()).matrix();
      const Eigen::MatrixXd psi = solver.eigenvectors();
      r.modes.resize(n, psi.cols());
      for (long i = 0; i < psi.cols(); ++i) llt->SolveLt(psi.col(i).data(), r.modes.col(i).data());
    }
  } else {
    using BOp = Spectra::SparseSymMatProd<double>;
    ShiftInvertOperator op(*factor, n);
    BOp bop(M);
    Spectra::SymGEigsShiftSolver<ShiftInvertOperator, BOp, Spectra::GEigsMode::ShiftInvert> solver(
        op, bop, k, ncv, sigma);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                   Spectra::SortRule::SmallestAlge);
    r.iterations = static_cast<int>(solver.num_iterations());
    r.operations = static_cast<int>(solver.num_operations());
    converged = solver.info() == Spectra::CompInfo::Successful;
    if (converged) {
      r.eigenvalues = solver.eigenvalues();
      r.modes = solver.eigenvectors();
    }
  }
  r.solve_seconds = Seconds(t1, Clock::now());
  if (injected == fault::Kind::kNoConvergence) converged = false;
  if (!converged) {
    r.status = ModalStatus::kNotConverged;
    r.message = "Spectra shift-invert did not converge in " +
                std::to_string(options.max_iterations) + " restarts (try a larger ncv)";
    return r;
  }
  Finish(K, M, options, r);
  return r;
}

}  // namespace ew::modal
