#include "lti/interconnect.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "core/input_error.h"

namespace ew::lti {

namespace {
std::string Dims(long r, long c) { return std::to_string(r) + "x" + std::to_string(c); }

// Block-diagonal stacking of the two state matrices.
Eigen::MatrixXd BlockDiag(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(a.rows() + b.rows(), a.cols() + b.cols());
  m.topLeftCorner(a.rows(), a.cols()) = a;
  m.bottomRightCorner(b.rows(), b.cols()) = b;
  return m;
}
}  // namespace

StateSpace StaticGain(const Eigen::MatrixXd& k) {
  StateSpace s{Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, k.cols()), Eigen::MatrixXd(k.rows(), 0),
               k};
  s.Validate("gain");
  return s;
}

StateSpace Scale(const StateSpace& g, double k) {
  g.Validate("g");
  if (!std::isfinite(k)) throw InputError("k", "a finite number", "a non-finite number");
  return StateSpace{g.A, g.B, k * g.C, k * g.D};
}

StateSpace Series(const StateSpace& first, const StateSpace& second) {
  first.Validate("first");
  second.Validate("second");
  if (second.inputs() != first.outputs())
    throw InputError("second", "a model with " + std::to_string(first.outputs()) +
                                   " inputs (the outputs of first)",
                     std::to_string(second.inputs()) + " inputs");
  const long n1 = first.states(), n2 = second.states();
  StateSpace s;
  s.A = BlockDiag(first.A, second.A);
  s.A.block(n1, 0, n2, n1) = second.B * first.C;
  s.B.resize(n1 + n2, first.inputs());
  s.B << first.B, second.B * first.D;
  s.C.resize(second.outputs(), n1 + n2);
  s.C << second.D * first.C, second.C;
  s.D = second.D * first.D;
  return s;
}

StateSpace Parallel(const StateSpace& g1, const StateSpace& g2) {
  g1.Validate("g1");
  g2.Validate("g2");
  if (g1.inputs() != g2.inputs() || g1.outputs() != g2.outputs())
    throw InputError("g2", "a " + Dims(g1.outputs(), g1.inputs()) + " model (outputs x inputs of g1)",
                     "a " + Dims(g2.outputs(), g2.inputs()) + " model");
  StateSpace s;
  s.A = BlockDiag(g1.A, g2.A);
  s.B.resize(g1.states() + g2.states(), g1.inputs());
  s.B << g1.B, g2.B;
  s.C.resize(g1.outputs(), g1.states() + g2.states());
  s.C << g1.C, g2.C;
  s.D = g1.D + g2.D;
  return s;
}

StateSpace Feedback(const StateSpace& g, const StateSpace& h) {
  g.Validate("g");
  h.Validate("h");
  if (h.inputs() != g.outputs() || h.outputs() != g.inputs())
    throw InputError("h", "a " + Dims(g.inputs(), g.outputs()) +
                              " model (inputs x outputs of g, to close the loop)",
                     "a " + Dims(h.outputs(), h.inputs()) + " model");
  // e = u − yh, y = C1 x1 + D1 e, yh = C2 x2 + D2 y  ⇒  (I + D1 D2) y = C1 x1 − D1 C2 x2 + D1 u.
  const long p = g.outputs();
  Eigen::MatrixXd W = Eigen::MatrixXd::Identity(p, p) + g.D * h.D;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(W);
  if (!lu.isInvertible() || lu.rcond() < 1e-14)
    throw InputError("h.D", "a feedthrough with I + g.D·h.D invertible (a well-posed loop)",
                     "a singular I + g.D·h.D");
  Eigen::MatrixXd Cy(p, g.states() + h.states());  // y = Cy x + Dy u
  Cy << lu.solve(g.C), lu.solve(-g.D * h.C);
  Eigen::MatrixXd Dy = lu.solve(g.D);
  // e = u − C2 x2 − D2 y
  Eigen::MatrixXd Ce(g.inputs(), g.states() + h.states());
  Ce.setZero();
  Ce.rightCols(h.states()) = -h.C;
  Ce -= h.D * Cy;
  Eigen::MatrixXd De = Eigen::MatrixXd::Identity(g.inputs(), g.inputs()) - h.D * Dy;
  StateSpace s;
  s.A = BlockDiag(g.A, h.A);
  s.A.topRows(g.states()) += g.B * Ce;
  s.A.bottomRows(h.states()) += h.B * Cy;
  s.B.resize(g.states() + h.states(), g.inputs());
  s.B << g.B * De, h.B * Dy;
  s.C = Cy;
  s.D = Dy;
  return s;
}

StateSpace Feedback(const StateSpace& g) {
  g.Validate("g");
  if (g.inputs() != g.outputs())
    throw InputError("g", "a square model for unity feedback",
                     "a " + Dims(g.outputs(), g.inputs()) + " model");
  return Feedback(g, StaticGain(Eigen::MatrixXd::Identity(g.outputs(), g.outputs())));
}

Eigen::VectorXcd TransmissionZeros(const StateSpace& sys) {
  sys.Validate("sys");
  if (sys.inputs() != 1 || sys.outputs() != 1)
    throw InputError("sys", "a SISO model", "a " + Dims(sys.outputs(), sys.inputs()) + " model");
  const long n = sys.states();
  if (n == 0) return Eigen::VectorXcd();
  Eigen::MatrixXd P(n + 1, n + 1), E = Eigen::MatrixXd::Zero(n + 1, n + 1);
  P << sys.A, sys.B, sys.C, sys.D;
  E.topLeftCorner(n, n).setIdentity();
  // The pencil is λE − P; the generalized eigen solver solves P v = λ E v.
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(P, E, /*computeEigenvectors=*/false);
  const Eigen::VectorXcd alpha = ges.alphas();
  const Eigen::VectorXd beta = ges.betas();
  const double scale = std::max(1.0, P.cwiseAbs().maxCoeff());
  std::vector<std::complex<double>> z;
  for (long i = 0; i < alpha.size(); ++i) {
    // Infinite eigenvalues: β is zero up to rounding (relative to the pencil's scale).
    if (std::abs(beta[i]) <= 1e-10 * std::max(scale, std::abs(alpha[i]))) continue;
    std::complex<double> v = alpha[i] / beta[i];
    if (std::abs(v) > 1e10 * scale) continue;
    z.push_back(v);
  }
  return Eigen::Map<Eigen::VectorXcd>(z.data(), (long)z.size());
}

namespace {
// Controllable part of (A, B, C) by the staircase algorithm: orthogonal T with
// T A Tᵀ = [Ac *; 0 Au], T B = [Bc; 0]; returns (Ac, Bc, C Tᵀ restricted).
StateSpace ControllablePart(const StateSpace& s, double abs_tol) {
  const long n = s.states();
  Eigen::MatrixXd A = s.A, B = s.B, C = s.C;
  long k = 0;                  // states identified as controllable so far
  Eigen::MatrixXd M = B;       // the block that drives the remaining n − k states
  long col0 = -1, cols = 0;    // where M sits in A (−1: M is B)
  while (k < n) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU);
    long r = 0;
    for (long i = 0; i < svd.singularValues().size(); ++i)
      if (svd.singularValues()[i] > abs_tol) ++r;
    if (r == 0) break;
    const Eigen::MatrixXd U = svd.matrixU();  // (n − k) x (n − k)
    // Rotate the remaining states: x_rem ← Uᵀ x_rem.
    A.bottomRows(n - k) = U.transpose() * A.bottomRows(n - k);
    A.rightCols(n - k) = A.rightCols(n - k) * U;
    B.bottomRows(n - k) = U.transpose() * B.bottomRows(n - k);
    C.rightCols(n - k) = C.rightCols(n - k) * U;
    // Entries of the new staircase block below rank r are rounding: set them to zero.
    if (col0 < 0) B.bottomRows(n - k - r).setZero();
    else A.block(k + r, col0, n - k - r, cols).setZero();
    col0 = k;
    cols = r;
    k += r;
    if (k == n) break;
    M = A.block(k, col0, n - k, cols);
  }
  return StateSpace{A.topLeftCorner(k, k), B.topRows(k), C.leftCols(k), s.D};
}
}  // namespace

StateSpace MinimalRealization(const StateSpace& sys, double tolerance) {
  sys.Validate("sys");
  if (!(tolerance > 0) || !(tolerance < 1))
    throw InputError("tolerance", "a number in (0, 1)", std::to_string(tolerance));
  if (sys.states() == 0) return sys;
  Eigen::MatrixXd all(sys.states() + sys.outputs(), sys.states() + sys.inputs());
  all << sys.A, sys.B, sys.C, sys.D;
  const double abs_tol = tolerance * std::max(1.0, all.norm());
  const StateSpace c = ControllablePart(sys, abs_tol);
  const StateSpace dual{c.A.transpose(), c.C.transpose(), c.B.transpose(), c.D.transpose()};
  const StateSpace o = ControllablePart(dual, abs_tol);
  return StateSpace{o.A.transpose(), o.C.transpose(), o.B.transpose(), o.D.transpose()};
}

}  // namespace ew::lti
