#include "lti/pole_residue.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <vector>

namespace ew::lti {

namespace {
using Cd = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();

// rnorm and the SISO shortcut from lambda, C, B, D.
void Finish(PoleResidue* pr) {
  const long n = pr->lambda.size();
  pr->rnorm.resize(n);
  for (long i = 0; i < n; ++i) pr->rnorm[i] = pr->C.col(i).norm() * pr->B.row(i).norm();
  pr->siso = pr->B.cols() == 1 && pr->C.rows() == 1;
  if (pr->siso) {
    pr->r = pr->C.row(0).transpose().cwiseProduct(pr->B.col(0));
    pr->d0 = pr->D(0, 0);
  }
}

// The eigenvalues of a real quasi-triangular T (Eigen's RealSchur: 2×2 blocks hold complex
// pairs), the one with positive imaginary part first, as EigenSolver computes them.
bool QuasiTriangularEigenvalues(const Eigen::MatrixXd& T, Eigen::VectorXcd* lambda) {
  const long n = T.rows();
  lambda->resize(n);
  for (long i = 0; i < n;) {
    if (i == n - 1 || T(i + 1, i) == 0.0) {
      (*lambda)[i] = T(i, i);
      ++i;
      continue;
    }
    const double p = 0.5 * (T(i, i) - T(i + 1, i + 1));
    double t0 = T(i + 1, i), t1 = T(i, i + 1);
    const double maxval = std::max({std::fabs(p), std::fabs(t0), std::fabs(t1)});
    t0 /= maxval;
    t1 /= maxval;
    const double p0 = p / maxval, z = maxval * std::sqrt(std::fabs(p0 * p0 + t0 * t1));
    (*lambda)[i] = Cd(T(i + 1, i + 1) + p, z);
    (*lambda)[i + 1] = Cd(T(i + 1, i + 1) + p, -z);
    i += 2;
  }
  return lambda->allFinite();
}

// H − λI = P L U for an upper Hessenberg H: Gaussian elimination with partial pivoting over the
// one subdiagonal (row swaps k ↔ k+1 and multipliers l_k), O(n²). U is stored transposed so that
// its rows are contiguous. Pivots below ε‖H‖_F are replaced by ε‖H‖_F (LAPACK's hsein): λ is an
// eigenvalue to working precision, so the last pivot is rounding noise, and a solve with U then
// amplifies the eigenvector direction by about 1/ε.
class ShiftedHessenbergLU {
 public:
  explicit ShiftedHessenbergLU(long n) : Ut_(n, n), l_(n), swapped_(n) {}

  void Factor(const Eigen::MatrixXd& H, Cd lambda, double small) {
    const long n = H.rows();
    Ut_ = H.transpose().cast<Cd>();
    Ut_.diagonal().array() -= lambda;
    for (long k = 0; k + 1 < n; ++k) {
      // Row k of the working matrix is Ut_.col(k) from entry k on; its subdiagonal entry is Ut_(k, k + 1).
      swapped_[k] = std::abs(Ut_(k, k + 1)) > std::abs(Ut_(k, k));
      if (swapped_[k]) Ut_.col(k).segment(k, n - k).swap(Ut_.col(k + 1).segment(k, n - k));
      if (std::abs(Ut_(k, k)) < small) Ut_(k, k) = small;
      l_[k] = Ut_(k, k + 1) / Ut_(k, k);
      Ut_.col(k + 1).segment(k + 1, n - k - 1) -= l_[k] * Ut_.col(k).segment(k + 1, n - k - 1);
      Ut_(k, k + 1) = 0.0;
    }
    if (std::abs(Ut_(n - 1, n - 1)) < small) Ut_(n - 1, n - 1) = small;
  }
  // x ← U⁻¹ x.
  void SolveU(Eigen::VectorXcd* x) const {
    const long n = x->size();
    for (long k = n - 1; k >= 0; --k) {
      const Cd s = Ut_.col(k).segment(k + 1, n - k - 1).cwiseProduct(x->segment(k + 1, n - k - 1)).sum();
      (*x)[k] = ((*x)[k] - s) / Ut_(k, k);
    }
  }
  // x ← (H − λI)⁻¹ x.
  void Solve(Eigen::VectorXcd* x) const {
    const long n = x->size();
    for (long k = 0; k + 1 < n; ++k) {
      if (swapped_[k]) std::swap((*x)[k], (*x)[k + 1]);
      (*x)[k + 1] -= l_[k] * (*x)[k];
    }
    SolveU(x);
  }

 private:
  Eigen::MatrixXcd Ut_;
  Eigen::VectorXcd l_;
  std::vector<char> swapped_;
};

// ‖H v − μ v‖₂ for real H (‖H‖_F = norm_h) and complex v, plus a bound on its own rounding, so
// that the value bounds the exact residual from above: |fl(Hv − μv) − (Hv − μv)| ≤
// γ_{n+3} (|H| + |μ|)|v| componentwise and ‖|H|‖₂ ≤ ‖H‖_F.
double Residual(const Eigen::MatrixXd& H, const Eigen::VectorXcd& v, Cd mu, double norm_h) {
  const long n = v.size();
  const Eigen::VectorXd ar = H * v.real(), ai = H * v.imag();
  double s = 0.0;
  for (long k = 0; k < n; ++k) s += std::norm(Cd(ar[k], ai[k]) - mu * v[k]);
  return std::sqrt(s) * (1.0 + 4.0 * kEps) + 2.0 * double(n + 4) * kEps * (norm_h + std::abs(mu)) * v.norm();
}
}  // namespace

std::vector<std::pair<long, long>> DiagonalBlocks(const Eigen::MatrixXd& A) {
  const long n = A.rows();
  std::vector<std::pair<long, long>> blocks;
  for (long i = 0; i < n;) {
    const long size = (i + 1 < n && (A(i + 1, i) != 0.0 || A(i, i + 1) != 0.0)) ? 2 : 1;
    blocks.emplace_back(i, size);
    i += size;
  }
  for (const auto& [first, size] : blocks)
    for (long r = first; r < first + size; ++r)
      for (long c = 0; c < n; ++c)
        if ((c < first || c >= first + size) && A(r, c) != 0.0) return {};
  return blocks;
}

namespace {
// Block-diagonal A (1×1 and 2×2 blocks): each 2×2 block by its own eigen-decomposition.
bool PoleResidueOfBlocks(const StateSpace& s, const std::vector<std::pair<long, long>>& blocks,
                         PoleResidue* pr);

// Real modal form (Λ_r, P⁻¹B, CP, D) of `s` for a real invertible P with H P ≈ P Λ_r, Λ_r real
// block diagonal, then the blocks; condition = the blocks' times the LU estimate of cond₁(P).
bool PoleResidueOfRealModalForm(const Eigen::MatrixXd& P, const Eigen::MatrixXd& lambda_r,
                                const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                const Eigen::MatrixXd& D, PoleResidue* pr) {
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(P);
  const double rc = lu.rcond();
  if (!(rc > 0)) return false;
  const StateSpace real_modal{lambda_r, lu.solve(B), C * P, D};
  const auto blocks = DiagonalBlocks(real_modal.A);
  if (blocks.empty() || !PoleResidueOfBlocks(real_modal, blocks, pr)) return false;
  pr->condition /= rc;
  return true;
}
}  // namespace

// Eigenvalues of H from its real Schur form without Schur vectors (the accumulation of the
// orthogonal transformations is most of the cost of EigenSolver with eigenvectors); for each
// eigenvalue λ (one of each conjugate pair) the eigenvector x by inverse iteration on H − λI
// (LAPACK's hsein), ‖x‖ = 1, accepted when ‖Hx − λx‖ (bounded from above, rounding included) is
// at most τ = 16(n + 1)·ε·‖H‖_F: then the real pseudo-eigenvector matrix P (columns Re x, Im x)
// satisfies HP = PΛ_r + R with ‖R‖_F ≤ √n τ, the same backward error as EigenSolver's
// eigenvectors, and the form is the real modal form of (H − RP⁻¹, B̃, C̃, D) exactly as there (P⁻¹B̃
// by the same LU). Nearly equal eigenvalues give nearly parallel vectors, hence a large condition
// estimate, which the caller checks.
bool PoleResidueByInverseIteration(const FrequencyResponseEvaluator& eval, const Eigen::MatrixXd& D,
                                   PoleResidue* pr) {
  const Eigen::MatrixXd& H = eval.hessenberg();
  const long n = H.rows();
  if (n == 0) return false;
  Eigen::RealSchur<Eigen::MatrixXd> schur;
  schur.computeFromHessenberg(H, Eigen::MatrixXd(), /*computeU=*/false);
  if (schur.info() != Eigen::Success) return false;
  Eigen::VectorXcd lambda;
  if (!QuasiTriangularEigenvalues(schur.matrixT(), &lambda)) return false;

  const double norm_h = H.norm();
  const double tau = 16.0 * double(n + 1) * kEps * norm_h;
  const double small = std::max(kEps * norm_h, std::numeric_limits<double>::min());
  Eigen::MatrixXd P(n, n), lambda_r = Eigen::MatrixXd::Zero(n, n);
  ShiftedHessenbergLU lu(n);
  Eigen::VectorXcd x(n);
  for (long i = 0; i < n; ++i) {
    const Cd l = lambda[i];
    const bool pair = l.imag() != 0.0;  // then lambda[i + 1] = conj(l), from the same 2×2 block
    if (pair && !(i + 1 < n && lambda[i + 1] == std::conj(l) && l.imag() > 0)) return false;
    lu.Factor(H, l, small);
    x.setOnes();  // start vector: U⁻¹1 (hsein), then up to two more steps
    lu.SolveU(&x);
    double rx = kInf;
    for (int step = 0; step < 3; ++step) {
      const double nx = x.norm();
      if (!(nx > 0 && std::isfinite(nx))) return false;
      x /= nx;
      rx = Residual(H, x, l, norm_h);
      if (rx <= tau || step == 2) break;
      lu.Solve(&x);
    }
    if (!(rx <= tau)) return false;
    if (!pair) {
      P.col(i) = x.real();  // a real shift keeps the iteration real
      lambda_r(i, i) = l.real();
      continue;
    }
    // H [Re x, Im x] = [Re x, Im x] [a b; −b a] for λ = a + jb.
    P.col(i) = x.real();
    P.col(i + 1) = x.imag();
    lambda_r(i, i) = lambda_r(i + 1, i + 1) = l.real();
    lambda_r(i, i + 1) = l.imag();
    lambda_r(i + 1, i) = -l.imag();
    ++i;
  }
  return PoleResidueOfRealModalForm(P, lambda_r, eval.transformed_b(), eval.transformed_c(), D, pr);
}

namespace {
bool PoleResidueOfBlocks(const StateSpace& s, const std::vector<std::pair<long, long>>& blocks,
                         PoleResidue* pr) {
  const long n = s.states();
  pr->D = s.D.cast<Cd>();
  pr->lambda.resize(n);
  pr->B.resize(n, s.inputs());
  pr->C.resize(s.outputs(), n);
  pr->condition = 1.0;
  for (const auto& [i, size] : blocks) {
    if (size == 1) {
      pr->lambda[i] = s.A(i, i);
      pr->B.row(i) = s.B.row(i).cast<Cd>();
      pr->C.col(i) = s.C.col(i).cast<Cd>();
      continue;
    }
    Eigen::EigenSolver<Eigen::Matrix2d> es(s.A.block<2, 2>(i, i), true);
    if (es.info() != Eigen::Success) return false;
    const Eigen::Matrix2cd V = es.eigenvectors();
    const Eigen::Matrix2cd Vi = V.inverse();
    const Eigen::JacobiSVD<Eigen::Matrix2cd> svd(V);
    const double smin = svd.singularValues()(1);
    pr->condition = std::max(pr->condition, smin > 0 ? svd.singularValues()(0) / smin : kInf);
    pr->lambda.segment<2>(i) = es.eigenvalues();
    pr->B.middleRows<2>(i) = Vi * s.B.middleRows(i, 2).cast<Cd>();
    pr->C.middleCols<2>(i) = s.C.middleCols(i, 2).cast<Cd>() * V;
  }
  Finish(pr);
  return true;
}
}  // namespace

bool MakePoleResidue(const StateSpace& s, const FrequencyResponseEvaluator* eval, PoleResidue* pr,
                     PoleResidueMethod method, double max_condition) {
  const auto blocks = DiagonalBlocks(s.A);
  if (!blocks.empty()) return PoleResidueOfBlocks(s, blocks, pr);
  if (method == PoleResidueMethod::kInverseIteration && eval != nullptr &&
      PoleResidueByInverseIteration(*eval, s.D, pr) && pr->condition <= max_condition)
    return true;
  // Real modal form first (A P = P Λ_r with Λ_r real block diagonal: real LU instead of a
  // complex one, a third of the cost), then the blocks as above.
  Eigen::EigenSolver<Eigen::MatrixXd> es(s.A, true);
  if (es.info() != Eigen::Success) return false;
  return PoleResidueOfRealModalForm(es.pseudoEigenvectors(), es.pseudoEigenvalueMatrix(), s.B, s.C, s.D, pr);
}

}  // namespace ew::lti
