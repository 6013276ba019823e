#include "lti/state_space.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace ew::lti {

namespace {
void RequireFinite(const Eigen::MatrixXd& m, const std::string& path) {
  for (long i = 0; i < m.rows(); ++i)
    for (long j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j)))
        throw InputError(path + "[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                         "a finite number", "a non-finite number");
}
std::string Shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}
}  // namespace

void StateSpace::Validate(const std::string& prefix) const {
  const std::string p = prefix.empty() ? "" : prefix + ".";
  if (A.rows() != A.cols())
    throw InputError(p + "A", "a square matrix", "a " + Shape(A) + " matrix");
  const long n = A.rows();
  if (B.rows() != n)
    throw InputError(p + "B", "a matrix with " + std::to_string(n) + " rows (the states of A)",
                     "a " + Shape(B) + " matrix");
  if (C.cols() != n)
    throw InputError(p + "C", "a matrix with " + std::to_string(n) + " columns (the states of A)",
                     "a " + Shape(C) + " matrix");
  if (B.cols() == 0) throw InputError(p + "B", "at least one input column", "none");
  if (C.rows() == 0) throw InputError(p + "C", "at least one output row", "none");
  if (D.rows() != C.rows() || D.cols() != B.cols())
    throw InputError(p + "D",
                     "a " + std::to_string(C.rows()) + "x" + std::to_string(B.cols()) +
                         " matrix (outputs x inputs)",
                     "a " + Shape(D) + " matrix");
  RequireFinite(A, p + "A");
  RequireFinite(B, p + "B");
  RequireFinite(C, p + "C");
  RequireFinite(D, p + "D");
}

StateSpace StateSpace::Channel(long out, long in) const {
  return StateSpace{A, B.col(in), C.row(out), D.block(out, in, 1, 1)};
}

namespace {

// Parlett–Reinsch on `a` in place; returns the diagonal T of T⁻¹ a T.
Eigen::VectorXd BalanceInPlace(Eigen::MatrixXd& a) {
  const long n = a.rows();
  Eigen::VectorXd t = Eigen::VectorXd::Ones(n);
  if (n < 2) return t;
  constexpr double kRadix = 2.0, kRadix2 = kRadix * kRadix;
  for (int sweep = 0, done = 0; !done && sweep < 100; ++sweep) {
    done = 1;
    for (long i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (long j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::fabs(a(j, i));
        r += std::fabs(a(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0, g = r / kRadix;
      while (c < g && f < 1e150) f *= kRadix, c *= kRadix2;
      g = r * kRadix;
      while (c > g && f > 1e-150) f /= kRadix, c /= kRadix2;
      if ((c + r) / f < 0.95 * s) {
        done = 0;
        a.row(i) /= f;
        a.col(i) *= f;
        t[i] *= f;
      }
    }
  }
  return t;
}

}  // namespace

Eigen::VectorXd BalancingScaling(const Eigen::MatrixXd& A) {
  Eigen::MatrixXd a = A;
  return BalanceInPlace(a);
}

StateSpace Balanced(const StateSpace& sys) {
  StateSpace b = sys;
  if (sys.states() < 2) return b;
  const Eigen::VectorXd t = BalanceInPlace(b.A);
  for (long i = 0; i < t.size(); ++i) {
    b.B.row(i) /= t[i];
    b.C.col(i) *= t[i];
  }
  return b;
}

namespace {
// Poles' eigenvalue problem, one per thread: the optimizers' stability constraints ask for the
// poles of small closed loops millions of times from worker threads, and a fresh solver costs a
// dozen allocations per call (in WASM they serialize on the allocator's one lock). compute()
// reuses the storage of a solver whose size has not changed.
struct PolesWorkspace {
  Eigen::MatrixXd a;
  Eigen::EigenSolver<Eigen::MatrixXd> solver;
};
thread_local PolesWorkspace tls_poles;
}  // namespace

Eigen::VectorXcd Poles(const StateSpace& sys) { return Poles(sys.A); }

Eigen::VectorXcd Poles(const Eigen::MatrixXd& A) {
  if (A.rows() == 0) return Eigen::VectorXcd();
  PolesWorkspace& ws = tls_poles;
  ws.a = A;
  BalanceInPlace(ws.a);
  ws.solver.compute(ws.a, /*computeEigenvectors=*/false);
  Eigen::VectorXcd p = ws.solver.eigenvalues();
  std::sort(p.data(), p.data() + p.size(), [](auto a, auto b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) < std::abs(b);
    return a.imag() < b.imag();
  });
  return p;
}

std::vector<PoleInfo> DescribePoles(const Eigen::VectorXcd& poles) {
  std::vector<PoleInfo> out;
  for (long i = 0; i < poles.size(); ++i) {
    double wn = std::abs(poles[i]);
    double zeta = wn > 0 ? -poles[i].real() / wn : 1.0;
    out.push_back({poles[i], wn, zeta});
  }
  return out;
}

}  // namespace ew::lti
