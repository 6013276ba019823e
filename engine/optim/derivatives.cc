#include "optim/derivatives.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ew::optim {

double CentralDifferenceStep(double xi) {
  static const double kCbrtEps = std::cbrt(std::numeric_limits<double>::epsilon());
  return kCbrtEps * std::max(1.0, std::abs(xi));
}

Vec CentralDifferenceGradient(const ScalarFn& f, const Vec& x) {
  Vec g(x.size());
  Vec xp = x;
  for (int i = 0; i < x.size(); ++i) {
    const double h = CentralDifferenceStep(x[i]);
    xp[i] = x[i] + h;
    const double fp = f(xp);
    xp[i] = x[i] - h;
    const double fm = f(xp);
    xp[i] = x[i];
    g[i] = (fp - fm) / (2 * h);
  }
  return g;
}

Mat CentralDifferenceJacobian(const VectorFn& f, int m, const Vec& x) {
  Mat J(m, x.size());
  Vec xp = x, fp(m), fm(m);
  for (int i = 0; i < x.size(); ++i) {
    const double h = CentralDifferenceStep(x[i]);
    xp[i] = x[i] + h;
    fp.setZero();
    f(xp, fp);
    xp[i] = x[i] - h;
    fm.setZero();
    f(xp, fm);
    xp[i] = x[i];
    J.col(i) = (fp - fm) / (2 * h);
  }
  return J;
}

namespace {
void Compare(DerivativeCheck& check, const std::string& where, double a, double d, double tol) {
  const double rel = std::abs(a - d) / std::max({1.0, std::abs(a), std::abs(d)});
  const double err = std::isfinite(rel) ? rel : kInf;
  check.max_relative_error = std::max(check.max_relative_error, err);
  if (err > tol) {
    check.ok = false;
    check.mismatches.push_back({where, a, d, err});
  }
}
}  // namespace

std::string DerivativeCheck::Report() const {
  std::ostringstream os;
  os << (ok ? "derivatives ok" : "derivative mismatch") << ", max relative error "
     << max_relative_error;
  for (const auto& m : mismatches)
    os << "\n  " << m.where << ": analytic " << m.analytic << ", central difference " << m.numeric
       << " (relative error " << m.relative_error << ")";
  return os.str();
}

DerivativeCheck CheckDerivatives(const Problem& problem, const Vec& x, double tolerance) {
  DerivativeCheck check;
  const int n = problem.num_variables();
  for (const Cost& c : problem.costs()) {
    if (!c.gradient) continue;
    Vec g = Vec::Zero(n);
    c.gradient(x, g);
    const Vec d = CentralDifferenceGradient(c.value, x);
    for (int i = 0; i < n; ++i)
      Compare(check, "cost \"" + c.name + "\" gradient[" + std::to_string(i) + "]", g[i], d[i],
              tolerance);
  }
  for (const LeastSquaresCost& c : problem.least_squares()) {
    if (!c.jacobian) continue;
    Mat J = Mat::Zero(c.residuals, n);
    c.jacobian(x, J);
    const Mat D = CentralDifferenceJacobian(c.residual, c.residuals, x);
    for (int r = 0; r < c.residuals; ++r)
      for (int i = 0; i < n; ++i)
        Compare(check,
                "least-squares cost \"" + c.name + "\" Jacobian(" + std::to_string(r) + "," +
                    std::to_string(i) + ")",
                J(r, i), D(r, i), tolerance);
  }
  for (const NonlinearConstraint& c : problem.constraints()) {
    if (!c.jacobian) continue;
    const int m = static_cast<int>(c.lower.size());
    Vec values;
    c.jacobian(x, values);
    if (values.size() != static_cast<int>(c.pattern.size())) {
      check.ok = false;
      check.mismatches.push_back({"constraint \"" + c.name + "\" Jacobian size", 0, 0, kInf});
      continue;
    }
    Mat J = Mat::Zero(m, n);
    for (size_t k = 0; k < c.pattern.size(); ++k) J(c.pattern[k].first, c.pattern[k].second) += values[k];
    const Mat D = CentralDifferenceJacobian(c.values, m, x);
    for (int r = 0; r < m; ++r)
      for (int i = 0; i < n; ++i)
        Compare(check,
                "constraint \"" + c.name + "\" Jacobian(" + std::to_string(r) + "," +
                    std::to_string(i) + ")",
                J(r, i), D(r, i), tolerance);
  }
  return check;
}

}  // namespace ew::optim
