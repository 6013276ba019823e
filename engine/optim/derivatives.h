// Central-difference derivatives (the fallback when no analytic derivative is written) and a
// derivative checker in the spirit of Ipopt's derivative_test, for tests and debugging.
#pragma once

#include <string>
#include <vector>

#include "optim/problem.h"

namespace ew::optim {

/// Step for variable x_i: h = ε^(1/3)·max(1, |x_i|), which balances the O(h²) truncation error
/// of the central difference against the O(ε/h) rounding error (ε = machine epsilon).
double CentralDifferenceStep(double xi);

/// ∇f(x) by central differences (2n evaluations of f).
Vec CentralDifferenceGradient(const ScalarFn& f, const Vec& x);
/// Dense Jacobian (m × n) of a vector function by central differences.
Mat CentralDifferenceJacobian(const VectorFn& f, int m, const Vec& x);

struct DerivativeMismatch {
  std::string where;  // e.g. `cost "f" gradient[1]` or `constraint "c" Jacobian(0,2)`
  double analytic = 0.0;
  double numeric = 0.0;
  double relative_error = 0.0;
};

struct DerivativeCheck {
  bool ok = true;
  double max_relative_error = 0.0;
  std::vector<DerivativeMismatch> mismatches;  // entries above the tolerance
  std::string Report() const;
};

/// Compares every analytic gradient and Jacobian in `problem` with central differences at x.
/// Relative error |a − d| / max(1, |a|, |d|); entries above `tolerance` are reported.
/// Terms without analytic derivatives are skipped (they already are central differences).
DerivativeCheck CheckDerivatives(const Problem& problem, const Vec& x, double tolerance = 1e-5);

}  // namespace ew::optim
