// Reference problems for the optimization layer, each with its known optimum and where that
// number comes from. Shared by the optim_*_test.cc files.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "optim/mccormick.h"
#include "optim/problem.h"
#include "optim/solver.h"

namespace ew::optim::fixtures {

struct Reference {
  std::string name;
  Problem problem;
  Vec x0;
  SolveStatus expected = SolveStatus::kSolved;
  double f_star = 0.0;  // known optimal cost (when expected == kSolved)
  Vec x_star;           // known minimizer (empty: not checked)
  std::string source;   // where f_star and x_star come from
};

// Hock & Schittkowski problem 71, Ipopt's standard example (Ipopt's examples/hs071_cpp and
// documentation): min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 ≥ 25, Σ xi² = 40, 1 ≤ x ≤ 5,
// x0 = (1, 5, 5, 1). f* = 17.0140172891520, x* = (1, 4.74299964, 3.82114998, 1.37940829).
inline Reference Hs071() {
  Reference r;
  r.name = "HS071";
  r.source = "Hock & Schittkowski (1981) no. 71; Ipopt's hs071 example: f* = 17.0140172891520";
  Problem& p = r.problem;
  for (int i = 0; i < 4; ++i) p.AddVariable("x" + std::to_string(i + 1), 1.0, 5.0);
  p.AddCost(
      "x1 x4 (x1+x2+x3) + x3",
      [](const Vec& x) { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; },
      [](const Vec& x, Vec& g) {
        g[0] = x[0] * x[3] + x[3] * (x[0] + x[1] + x[2]);
        g[1] = x[0] * x[3];
        g[2] = x[0] * x[3] + 1;
        g[3] = x[0] * (x[0] + x[1] + x[2]);
      });
  NonlinearConstraint c;
  c.name = "product and sphere";
  c.lower = Eigen::Vector2d(25, 40);
  c.upper = Eigen::Vector2d(kInf, 40);
  c.values = [](const Vec& x, Vec& g) {
    g[0] = x.prod();
    g[1] = x.squaredNorm();
  };
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 4; ++col) c.pattern.emplace_back(row, col);
  c.jacobian = [](const Vec& x, Vec& v) {
    v.resize(8);
    v << x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2],
        2 * x[0], 2 * x[1], 2 * x[2], 2 * x[3];
  };
  p.AddConstraint(c);
  r.x0 = Eigen::Vector4d(1, 5, 5, 1);
  r.f_star = 17.0140172891520;
  r.x_star = Eigen::Vector4d(1.0, 4.74299964, 3.82114998, 1.37940829);
  return r;
}

// Rosenbrock 100 (y − x²)² + (1 − x)² as a least-squares cost with residuals (10 (y − x²), 1 − x),
// on the box x ∈ [−2, 0.5], y ∈ [−2, 2], from the classic start (−1.2, 1).
// Closed form: for x ≤ 0.5, f ≥ (1 − x)² ≥ 0.25, with equality at x = 0.5, y = x² = 0.25.
inline Reference BoundedRosenbrock() {
  Reference r;
  r.name = "bounded Rosenbrock";
  r.source = "closed form: f >= (1-x)^2 >= 0.25 on x <= 0.5, attained at (0.5, 0.25)";
  Problem& p = r.problem;
  p.AddVariable("x", -2.0, 0.5);
  p.AddVariable("y", -2.0, 2.0);
  p.AddLeastSquaresCost(
      "rosenbrock", 2,
      [](const Vec& z, Vec& res) {
        res[0] = 10 * (z[1] - z[0] * z[0]);
        res[1] = 1 - z[0];
      },
      [](const Vec& z, Mat& J) {
        J(0, 0) = -20 * z[0];
        J(0, 1) = 10;
        J(1, 0) = -1;
      });
  r.x0 = Eigen::Vector2d(-1.2, 1.0);
  r.f_star = 0.25;
  r.x_star = Eigen::Vector2d(0.5, 0.25);
  return r;
}

// Convex QP: min (x1 − 1)² + (x2 − 2.5)² s.t. x1 − 2 x2 ≥ −2, x1 + 2 x2 ≤ 6, x1 − 2 x2 ≤ 2, x ≥ 0
// (the constrained example of SciPy's scipy.optimize.minimize documentation).
// Closed form: (1, 2.5) violates only x1 − 2 x2 ≥ −2; its projection onto that half-plane is
// (1, 2.5) + (2/5)(1, −2) = (1.4, 1.7), which satisfies the rest: f* = 0.4² + 0.8² = 0.8.
inline Reference ConvexQp() {
  Reference r;
  r.name = "convex QP";
  r.source = "SciPy minimize docs example; closed form by projection: x* = (1.4, 1.7), f* = 0.8";
  Problem& p = r.problem;
  p.AddVariable("x1", 0.0, kInf);
  p.AddVariable("x2", 0.0, kInf);
  const Vec target = Eigen::Vector2d(1.0, 2.5);
  p.AddCost(
      "distance to (1, 2.5)", [target](const Vec& x) { return (x - target).squaredNorm(); },
      [target](const Vec& x, Vec& g) { g = 2 * (x - target); });
  Mat A(3, 2);
  A << -1, 2,  // −x1 + 2 x2 ≤ 2
      1, 2,    // x1 + 2 x2 ≤ 6
      1, -2;   // x1 − 2 x2 ≤ 2
  p.AddLinearInequality("half-planes", A, Eigen::Vector3d(2, 6, 2));
  r.x0 = Eigen::Vector2d(2.0, 0.0);
  r.f_star = 0.8;
  r.x_star = Eigen::Vector2d(1.4, 1.7);
  return r;
}

// Infeasible: x² + y² ≤ 1 and x + y ≥ 3 cannot hold together (max of x + y on the unit disk is
// √2 < 3). Must end as "infeasible", never "solved".
inline Reference Infeasible() {
  Reference r;
  r.name = "infeasible disk and half-plane";
  r.source = "max x+y on the unit disk is sqrt(2) < 3";
  Problem& p = r.problem;
  p.AddVariable("x");
  p.AddVariable("y");
  p.AddCost(
      "x^2 + y^2", [](const Vec& x) { return x.squaredNorm(); },
      [](const Vec& x, Vec& g) { g = 2 * x; });
  NonlinearConstraint disk;
  disk.name = "unit disk";
  disk.lower = Vec::Constant(1, -kInf);
  disk.upper = Vec::Constant(1, 1.0);
  disk.values = [](const Vec& x, Vec& g) { g[0] = x.squaredNorm(); };
  disk.pattern = {{0, 0}, {0, 1}};
  disk.jacobian = [](const Vec& x, Vec& v) { v = 2 * x; };
  p.AddConstraint(disk);
  p.AddLinearConstraint("x + y >= 3", Eigen::RowVector2d(1, 1), Vec::Constant(1, 3.0),
                        Vec::Constant(1, kInf));
  r.x0 = Eigen::Vector2d(0.5, 0.5);
  r.expected = SolveStatus::kInfeasible;
  return r;
}

// Symmetric-matrix basis E_k (k over the upper triangle, row-major) used to parameterize X.
inline std::vector<Mat> SymmetricBasis(int n) {
  std::vector<Mat> basis;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      Mat E = Mat::Zero(n, n);
      E(i, j) = E(j, i) = 1.0;
      basis.push_back(E);
    }
  return basis;
}

// P with AᵀP + PA + I = 0, by the Kronecker form (I ⊗ Aᵀ + Aᵀ ⊗ I) vec(P) = −vec(I).
inline Mat LyapunovSolution(const Mat& A) {
  const int n = static_cast<int>(A.rows());
  Mat K = Mat::Zero(n * n, n * n);
  const Mat I = Mat::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += I(i, j) * A.transpose();  // I ⊗ Aᵀ
      K.block(i * n, j * n, n, n) += A(j, i) * I;              // Aᵀ ⊗ I
    }
  const Vec rhs = -Eigen::Map<const Vec>(I.data(), n * n);
  const Vec p = K.fullPivLu().solve(rhs);
  return Eigen::Map<const Mat>(p.data(), n, n);
}

// LMI: for a stable A, min trace(X) s.t. −(AᵀX + XA + I) ⪰ 0. With D = X − P (P the Lyapunov
// solution), AᵀD + DA ⪯ 0 and A stable give D ⪰ 0, so trace X ≥ trace P: the optimum is X = P.
inline const Mat& StableA() {
  static const Mat A = (Mat(3, 3) << -1.0, 2.0, 0.0,  //
                        0.0, -3.0, 1.0,               //
                        0.5, 0.0, -2.0)
                           .finished();
  return A;
}

// The same LMI for any stable A (n × n: n (n + 1) / 2 variables, one n × n block); the fixture is
// the 3 × 3 StableA(). Larger instances time the SDP backend where BLAS work dominates.
inline Reference LyapunovLmi(const Mat& A, const std::string& name) {
  Reference r;
  r.name = name;
  r.source = "closed form: the optimum is the Lyapunov solution of A'P + PA + I = 0";
  const int n = static_cast<int>(A.rows());
  const std::vector<Mat> E = SymmetricBasis(n);
  Problem& p = r.problem;
  LinearMatrixInequality lmi;
  lmi.name = "-(A'X + XA + I) >= 0";
  lmi.F0 = -Mat::Identity(n, n);
  Vec c(E.size());
  for (size_t k = 0; k < E.size(); ++k) {
    const int v = p.AddVariable("X" + std::to_string(k));
    lmi.vars.push_back(v);
    lmi.F.push_back(-(A.transpose() * E[k] + E[k] * A));
    c[k] = E[k].trace();
  }
  p.AddLinearCost(c);
  p.AddLmi(lmi);
  const Mat P = LyapunovSolution(A);
  r.x_star.resize(E.size());
  for (int i = 0, k = 0; i < n; ++i)
    for (int j = i; j < n; ++j) r.x_star[k++] = P(i, j);
  r.f_star = P.trace();
  r.x0 = Vec::Zero(E.size());
  return r;
}
inline Reference LyapunovLmi() { return LyapunovLmi(StableA(), "Lyapunov LMI"); }

// Small bilinear least squares: z = (x, y) ∈ [−3, 3]², one product w = x·y, residuals
// (w − 2, √ε (x − 2), √ε (y − 1)) with ε = 0.1. Global minimum f = 0 at (2, 1). The hyperbola
// x y = 2 has a second branch in the negative quadrant; there the ε terms have a local minimum
// (f ≈ 1.689 at (−1.186, −1.508), found by all local backends), separated from (2, 1) by the
// region x y ≈ 0 where the first residual is ≈ −2. A local solve from the bad start (−2, −1)
// stays on that branch. The λ = 0 relaxation min (t − 2)² + ε(x − 2)² + ε(y − 1)² over Γ' is
// convex and its minimum (2, 1, t = 2) lies in Γ', so the homotopy starts at the global point
// and only has to hold it while λ → 1 (a small, easy instance by design).
constexpr double kBilinearEps = 0.1;

inline McCormickHomotopy BilinearLeastSquares() {
  Problem base;
  base.AddVariable("x", -3.0, 3.0);
  base.AddVariable("y", -3.0, 3.0);
  BilinearResidual r;
  r.residuals = 3;
  const double s = std::sqrt(kBilinearEps);
  r.value = [s](const Vec& z, const Vec& w, Vec& out) {
    out << w[0] - 2.0, s * (z[0] - 2.0), s * (z[1] - 1.0);
  };
  r.jacobian = [s](const Vec&, const Vec&, Mat& dz, Mat& dw) {
    dw(0, 0) = 1.0;
    dz(1, 0) = s;
    dz(2, 1) = s;
  };
  return McCormickHomotopy(base, {{0, 1}}, r);
}

inline Vec BilinearBadStart() { return Eigen::Vector2d(-2.0, -1.0); }
inline Vec BilinearGlobal() { return Eigen::Vector2d(2.0, 1.0); }

inline std::vector<Reference> All() {
  std::vector<Reference> all{Hs071(), BoundedRosenbrock(), ConvexQp(), Infeasible(), LyapunovLmi()};
  return all;
}

}  // namespace ew::optim::fixtures
