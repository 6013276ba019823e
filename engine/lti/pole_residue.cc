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
  explicit ShiftedHessenbergLU(long n) : Ut_(n, n), l_(n), inv_pivot_(n), swapped_(n) {}

  void Factor(const Eigen::MatrixXd& H, Cd lambda, double small) {
    const long n = H.rows();
    for (long r = 0; r < n; ++r)  // Ut_(c, r) = H(r, c) − λδ_rc for c ≥ r − 1 (H is Hessenberg)
      for (long c = std::max(r - 1, 0L); c < n; ++c) Ut_(c, r) = H(r, c);
    Ut_.diagonal().array() -= lambda;
    for (long k = 0; k + 1 < n; ++k) {
      // Row k of the working matrix is Ut_.col(k) from entry k on; its subdiagonal entry is Ut_(k, k + 1).
      swapped_[k] = std::norm(Ut_(k, k + 1)) > std::norm(Ut_(k, k));
      if (swapped_[k]) Ut_.col(k).segment(k, n - k).swap(Ut_.col(k + 1).segment(k, n - k));
      if (std::norm(Ut_(k, k)) < small * small) Ut_(k, k) = small;
      inv_pivot_[k] = Reciprocal(Ut_(k, k));
      l_[k] = Ut_(k, k + 1) * inv_pivot_[k];
      Ut_.col(k + 1).segment(k + 1, n - k - 1) -= l_[k] * Ut_.col(k).segment(k + 1, n - k - 1);
      Ut_(k, k + 1) = 0.0;
    }
    if (std::norm(Ut_(n - 1, n - 1)) < small * small) Ut_(n - 1, n - 1) = small;
    inv_pivot_[n - 1] = Reciprocal(Ut_(n - 1, n - 1));
  }
  // x ← U⁻¹ x.
  void SolveU(Eigen::VectorXcd* x) const {
    const long n = x->size();
    for (long k = n - 1; k >= 0; --k) {
      const Cd s = Ut_.col(k).segment(k + 1, n - k - 1).cwiseProduct(x->segment(k + 1, n - k - 1)).sum();
      (*x)[k] = ((*x)[k] - s) * inv_pivot_[k];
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
  // 1/p without the library's scaled complex division (pivots are at least ε‖H‖_F, far from
  // overflow and underflow).
  static Cd Reciprocal(Cd p) { return std::conj(p) / std::norm(p); }
  Eigen::MatrixXcd Ut_;
  Eigen::VectorXcd l_, inv_pivot_;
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
// Pole–residue form from a real pseudo-eigenvector matrix P with A P ≈ P Λ_r (both paths for a
// dense A): λ_i real: column i of P; a pair λ_i = a + jb, λ_{i+1} = a − jb (b > 0): columns i,
// i+1 hold Re x, Im x of the eigenvector x of λ_i, the block of Λ_r is [a b; −b a] with the
// unitary eigenvector matrix [1 1; j −j]/√2 (condition 1). Residues from CP and P⁻¹B (one real
// LU); condition = the LU estimate of cond₁(P). P is overwritten.
bool PoleResidueOfRealModalForm(Eigen::MatrixXd& P, const Eigen::VectorXcd& lambda,
                                const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                const Eigen::MatrixXd& D, PoleResidue* pr) {
  const long n = P.rows();
  const Eigen::MatrixXd Cp = C * P;
  const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>> lu(P);  // in place
  const double rc = lu.rcond();
  if (!(rc > 0)) return false;
  const Eigen::MatrixXd Pb = lu.solve(B);
  if (!Pb.allFinite() || !Cp.allFinite()) return false;
  pr->lambda = lambda;
  pr->D = D.cast<Cd>();
  pr->B.resize(n, B.cols());
  pr->C.resize(C.rows(), n);
  const double h = std::sqrt(0.5);
  for (long i = 0; i < n; ++i) {
    if (lambda[i].imag() == 0.0) {
      pr->B.row(i) = Pb.row(i).cast<Cd>();
      pr->C.col(i) = Cp.col(i).cast<Cd>();
      continue;
    }
    if (!(lambda[i].imag() > 0 && i + 1 < n && lambda[i + 1] == std::conj(lambda[i]))) return false;
    pr->C.col(i) = h * (Cp.col(i).cast<Cd>() + Cd(0.0, 1.0) * Cp.col(i + 1).cast<Cd>());
    pr->B.row(i) = h * (Pb.row(i).cast<Cd>() - Cd(0.0, 1.0) * Pb.row(i + 1).cast<Cd>());
    pr->C.col(i + 1) = pr->C.col(i).conjugate();
    pr->B.row(i + 1) = pr->B.row(i).conjugate();
    ++i;
  }
  pr->condition = 1.0 / rc;
  Finish(pr);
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
  Eigen::VectorXcd lambda;
  {
    Eigen::RealSchur<Eigen::MatrixXd> schur;
    schur.computeFromHessenberg(H, Eigen::MatrixXd(), /*computeU=*/false);
    if (schur.info() != Eigen::Success) return false;
    if (!QuasiTriangularEigenvalues(schur.matrixT(), &lambda)) return false;
  }

  const double norm_h = H.norm();
  const double tau = 16.0 * double(n + 1) * kEps * norm_h;
  const double small = std::max(kEps * norm_h, std::numeric_limits<double>::min());
  Eigen::MatrixXd P(n, n);
  {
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
      P.col(i) = x.real();  // a real shift keeps the iteration real
      if (!pair) continue;
      // H [Re x, Im x] = [Re x, Im x] [a b; −b a] for λ = a + jb.
      P.col(i + 1) = x.imag();
      ++i;
    }
  }
  return PoleResidueOfRealModalForm(P, lambda, eval.transformed_b(), eval.transformed_c(), D, pr);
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
  // complex one, a third of the cost).
  Eigen::EigenSolver<Eigen::MatrixXd> es(s.A, true);
  if (es.info() != Eigen::Success) return false;
  Eigen::MatrixXd P = es.pseudoEigenvectors();
  return PoleResidueOfRealModalForm(P, es.eigenvalues(), s.B, s.C, s.D, pr);
}

}  // namespace ew::lti
