#include "optim/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/fault_injection.h"
#include "core/input_error.h"
#include "optim/derivatives.h"

namespace ew::optim {

namespace {


std::string Quote(const std::string& s) { return "\"" + s + "\""; }

// Messages in the engine's one format: `path: expected …, got …`.
std::string Expected(const std::string& path, const std::string& expected, const std::string& got) {
  return InputError(path, expected, got).what();
}

// Symmetric matrices are stored full; tolerance relative to the largest entry.
bool IsSymmetric(const Mat& M) {
  return (M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, M.cwiseAbs().maxCoeff());
}

}  // namespace

std::string FormatNumber(double v) {
  if (std::isnan(v)) return "nan";  // the sign of a NaN prints differently between libraries
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

int Problem::AddVariable(std::string name, double lower, double upper) {
  variables_.push_back({std::move(name), lower, upper});
  return num_variables() - 1;
}

int Problem::AddVariables(const std::string& name, int count, double lower, double upper) {
  const int first = num_variables();
  for (int i = 0; i < count; ++i) AddVariable(name + "[" + std::to_string(i) + "]", lower, upper);
  return first;
}

void Problem::SetBounds(int index, double lower, double upper) {
  variables_.at(index).lower = lower;
  variables_.at(index).upper = upper;
}

void Problem::AddCost(std::string name, ScalarFn value, GradientFn gradient) {
  costs_.push_back({std::move(name), std::move(value), std::move(gradient)});
}

void Problem::AddLeastSquaresCost(std::string name, int residuals, VectorFn residual,
                                  DenseJacobianFn jacobian) {
  least_squares_.push_back({std::move(name), residuals, std::move(residual), std::move(jacobian)});
}

void Problem::AddLinearCost(const Vec& c, double constant) {
  if (linear_cost_.size() < c.size()) {
    const auto old = linear_cost_.size();
    linear_cost_.conservativeResize(c.size());
    linear_cost_.tail(c.size() - old).setZero();
  }
  linear_cost_.head(c.size()) += c;
  constant_cost_ += constant;
}

void Problem::AddConstraint(NonlinearConstraint constraint) {
  constraints_.push_back(std::move(constraint));
}

void Problem::AddConstraint(std::string name, const Vec& lower, const Vec& upper, VectorFn values) {
  AddConstraint(NonlinearConstraint{std::move(name), lower, upper, std::move(values), {}, {}});
}

void Problem::AddLinearConstraint(std::string name, const Mat& A, const Vec& lower,
                                  const Vec& upper) {
  linear_.push_back({std::move(name), A, lower, upper});
}

void Problem::AddLinearEquality(std::string name, const Mat& A, const Vec& b) {
  AddLinearConstraint(std::move(name), A, b, b);
}

void Problem::AddLinearInequality(std::string name, const Mat& A, const Vec& b) {
  AddLinearConstraint(std::move(name), A, Vec::Constant(b.size(), -kInf), b);
}

void Problem::AddLmi(LinearMatrixInequality lmi) { lmis_.push_back(std::move(lmi)); }

Vec Problem::lower_bounds() const {
  Vec l(num_variables());
  for (int i = 0; i < num_variables(); ++i) l[i] = variables_[i].lower;
  return l;
}

Vec Problem::upper_bounds() const {
  Vec u(num_variables());
  for (int i = 0; i < num_variables(); ++i) u[i] = variables_[i].upper;
  return u;
}

ProblemFeatures Problem::Features() const {
  ProblemFeatures f;
  f.smooth_cost = !costs_.empty() || !least_squares_.empty();
  f.linear_cost = linear_cost_.size() > 0 && linear_cost_.cwiseAbs().maxCoeff() > 0;
  f.nonlinear_constraints = !constraints_.empty();
  for (const auto& c : constraints_)
    for (int r = 0; r < c.lower.size(); ++r)
      if (c.lower[r] == c.upper[r]) f.nonlinear_equalities = true;
  for (const auto& c : linear_)
    for (int r = 0; r < c.lower.size(); ++r)
      (c.lower[r] == c.upper[r] ? f.linear_equalities : f.linear_inequalities) = true;
  f.lmi = !lmis_.empty();
  for (const auto& v : variables_)
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper)) f.all_bounds_finite = false;
  return f;
}

std::optional<std::string> Problem::Validate(const Vec& x0) const {
  if (!build_errors_.empty()) return build_errors_.front();
  const int n = num_variables();
  if (n == 0) return Expected("variables", "at least one variable", "none");
  for (int i = 0; i < n; ++i) {
    const Variable& v = variables_[i];
    const std::string path = "variables[" + std::to_string(i) + "] " + Quote(v.name);
    if (std::isnan(v.lower) || std::isnan(v.upper))
      return Expected(path, "bounds that are numbers", "nan");
    if (v.lower > v.upper)
      return Expected(path, "lower bound <= upper bound",
                      "lower " + FormatNumber(v.lower) + " > upper " + FormatNumber(v.upper));
  }
  if (x0.size() != n) return Expected("x0", std::to_string(n) + " values", std::to_string(x0.size()));
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x0[i]))
      return Expected("x0[" + std::to_string(i) + "] " + Quote(variables_[i].name),
                      "a finite number", FormatNumber(x0[i]));
  if (costs_.empty() && least_squares_.empty() && linear_cost_.size() == 0)
    return Expected("cost", "at least one cost term", "none");
  if (linear_cost_.size() > n)
    return Expected("linear cost", "at most " + std::to_string(n) + " coefficients",
                    std::to_string(linear_cost_.size()));

  for (size_t k = 0; k < costs_.size(); ++k) {
    const Cost& c = costs_[k];
    const std::string path = "costs[" + std::to_string(k) + "] " + Quote(c.name);
    if (!c.value) return Expected(path, "a value function", "none");
    const double f = c.value(x0);
    if (!std::isfinite(f)) return Expected(path + " at x0", "a finite value", FormatNumber(f));
    if (c.gradient) {
      Vec g = Vec::Zero(n);
      c.gradient(x0, g);
      if (g.size() != n)
        return Expected(path + " gradient", std::to_string(n) + " values", std::to_string(g.size()));
      if (!g.allFinite()) return Expected(path + " gradient at x0", "finite values", "a non-finite entry");
    } else if (!CentralDifferenceGradient(c.value, x0).allFinite()) {
      // The fallback is checked once here: x0 on the edge of the cost's domain (sqrt at 0, log
      // near 0) gives a non-finite difference quotient that would derail the backend.
      return Expected(path + " central-difference gradient at x0", "finite values",
                      "a non-finite entry (x0 too close to the edge of the cost's domain?)");
    }
  }
  for (size_t k = 0; k < least_squares_.size(); ++k) {
    const LeastSquaresCost& c = least_squares_[k];
    const std::string path = "least_squares[" + std::to_string(k) + "] " + Quote(c.name);
    if (c.residuals <= 0 || !c.residual)
      return Expected(path, "a positive residual count and a residual function",
                      std::to_string(c.residuals) + " residuals");
    Vec r = Vec::Zero(c.residuals);
    c.residual(x0, r);
    if (r.size() != c.residuals)
      return Expected(path + " residual", std::to_string(c.residuals) + " values",
                      std::to_string(r.size()));
    if (!r.allFinite()) return Expected(path + " residual at x0", "finite values", "a non-finite entry");
    if (c.jacobian) {
      Mat J = Mat::Zero(c.residuals, n);
      c.jacobian(x0, J);
      if (J.rows() != c.residuals || J.cols() != n)
        return Expected(path + " Jacobian",
                        std::to_string(c.residuals) + "x" + std::to_string(n) + " matrix",
                        std::to_string(J.rows()) + "x" + std::to_string(J.cols()));
      if (!J.allFinite()) return Expected(path + " Jacobian at x0", "finite values", "a non-finite entry");
    } else if (!CentralDifferenceJacobian(c.residual, c.residuals, x0).allFinite()) {
      return Expected(path + " central-difference Jacobian at x0", "finite values", "a non-finite entry");
    }
  }
  for (size_t k = 0; k < constraints_.size(); ++k) {
    const NonlinearConstraint& c = constraints_[k];
    const std::string path = "constraints[" + std::to_string(k) + "] " + Quote(c.name);
    const int m = static_cast<int>(c.lower.size());
    if (m == 0 || c.upper.size() != m)
      return Expected(path + " bounds", "lower and upper of one positive size",
                      std::to_string(c.lower.size()) + " and " + std::to_string(c.upper.size()));
    for (int r = 0; r < m; ++r)
      if (!(c.lower[r] <= c.upper[r]))
        return Expected(path + " row " + std::to_string(r), "lower bound <= upper bound",
                        "lower " + FormatNumber(c.lower[r]) + " > upper " + FormatNumber(c.upper[r]));
    if (!c.values) return Expected(path, "a value function", "none");
    Vec g = Vec::Zero(m);
    c.values(x0, g);
    if (g.size() != m)
      return Expected(path + " values", std::to_string(m) + " values", std::to_string(g.size()));
    if (!g.allFinite()) return Expected(path + " at x0", "finite values", "a non-finite entry");
    if (c.jacobian) {
      for (size_t e = 0; e < c.pattern.size(); ++e) {
        const auto [row, col] = c.pattern[e];
        if (row < 0 || row >= m || col < 0 || col >= n)
          return Expected(path + " Jacobian pattern[" + std::to_string(e) + "]",
                          "row in [0," + std::to_string(m) + ") and column in [0," +
                              std::to_string(n) + ")",
                          "(" + std::to_string(row) + "," + std::to_string(col) + ")");
      }
      Vec values;
      c.jacobian(x0, values);
      if (values.size() != static_cast<int>(c.pattern.size()))
        return Expected(path + " Jacobian",
                        std::to_string(c.pattern.size()) + " values (one per declared nonzero)",
                        std::to_string(values.size()));
      if (!values.allFinite()) return Expected(path + " Jacobian at x0", "finite values", "a non-finite entry");
    } else if (!c.pattern.empty()) {
      return Expected(path + " Jacobian", "a Jacobian function for the declared pattern", "none");
    } else if (!CentralDifferenceJacobian(c.values, m, x0).allFinite()) {
      return Expected(path + " central-difference Jacobian at x0", "finite values", "a non-finite entry");
    }
  }
  for (size_t k = 0; k < linear_.size(); ++k) {
    const LinearConstraint& c = linear_[k];
    const std::string path = "linear_constraints[" + std::to_string(k) + "] " + Quote(c.name);
    if (c.A.cols() != n)
      return Expected(path + " A", std::to_string(n) + " columns", std::to_string(c.A.cols()));
    if (c.lower.size() != c.A.rows() || c.upper.size() != c.A.rows())
      return Expected(path + " bounds", std::to_string(c.A.rows()) + " values each",
                      std::to_string(c.lower.size()) + " and " + std::to_string(c.upper.size()));
    if (!c.A.allFinite()) return Expected(path + " A", "finite entries", "a non-finite entry");
    for (int r = 0; r < c.A.rows(); ++r)
      if (!(c.lower[r] <= c.upper[r]))
        return Expected(path + " row " + std::to_string(r), "lower bound <= upper bound",
                        "lower " + FormatNumber(c.lower[r]) + " > upper " + FormatNumber(c.upper[r]));
  }
  for (size_t k = 0; k < lmis_.size(); ++k) {
    const LinearMatrixInequality& L = lmis_[k];
    const std::string path = "lmis[" + std::to_string(k) + "] " + Quote(L.name);
    const auto s = L.F0.rows();
    if (s == 0 || L.F0.cols() != s)
      return Expected(path + " F0", "a non-empty square matrix",
                      std::to_string(L.F0.rows()) + "x" + std::to_string(L.F0.cols()));
    if (!IsSymmetric(L.F0)) return Expected(path + " F0", "a symmetric matrix", "an unsymmetric one");
    if (L.vars.size() != L.F.size())
      return Expected(path, "one matrix per variable", std::to_string(L.F.size()) + " matrices for " +
                                                           std::to_string(L.vars.size()) + " variables");
    for (size_t i = 0; i < L.F.size(); ++i) {
      const std::string fi = path + " F[" + std::to_string(i) + "]";
      if (L.vars[i] < 0 || L.vars[i] >= n)
        return Expected(fi + " variable", "an index in [0," + std::to_string(n) + ")",
                        std::to_string(L.vars[i]));
      if (L.F[i].rows() != s || L.F[i].cols() != s)
        return Expected(fi, std::to_string(s) + "x" + std::to_string(s) + " matrix",
                        std::to_string(L.F[i].rows()) + "x" + std::to_string(L.F[i].cols()));
      if (!IsSymmetric(L.F[i])) return Expected(fi, "a symmetric matrix", "an unsymmetric one");
    }
  }
  return std::nullopt;
}

double Problem::EvalCost(const Vec& x, Vec* grad) const {
  const int n = num_variables();
  double f = constant_cost_;
  if (grad) grad->setZero(n);
  if (linear_cost_.size() > 0) {
    f += linear_cost_.dot(x.head(linear_cost_.size()));
    if (grad) grad->head(linear_cost_.size()) += linear_cost_;
  }
  for (const Cost& c : costs_) {
    f += c.value(x);
    if (!grad) continue;
    if (c.gradient) {
      Vec g = Vec::Zero(n);
      c.gradient(x, g);
      *grad += g;
    } else {
      *grad += CentralDifferenceGradient(c.value, x);
    }
  }
  for (const LeastSquaresCost& c : least_squares_) {
    Vec r = Vec::Zero(c.residuals);
    c.residual(x, r);
    f += r.squaredNorm();
    if (!grad) continue;
    Mat J = Mat::Zero(c.residuals, n);
    if (c.jacobian)
      c.jacobian(x, J);
    else
      J = CentralDifferenceJacobian(c.residual, c.residuals, x);
    *grad += 2.0 * J.transpose() * r;  // ∇‖r‖² = 2 Jᵀ r
  }
  if (fault::At(fault::Site::kOptimEval) == fault::Kind::kNaN) {  // tests only
    if (grad) grad->setConstant(std::numeric_limits<double>::quiet_NaN());
    return std::numeric_limits<double>::quiet_NaN();
  }
  return f;
}

int Problem::num_constraint_rows() const {
  int m = 0;
  for (const auto& c : constraints_) m += static_cast<int>(c.lower.size());
  for (const auto& c : linear_) m += static_cast<int>(c.A.rows());
  return m;
}

void Problem::ConstraintBounds(Vec& lower, Vec& upper) const {
  const int m = num_constraint_rows();
  lower.resize(m);
  upper.resize(m);
  int row = 0;
  for (const auto& c : constraints_) {
    lower.segment(row, c.lower.size()) = c.lower;
    upper.segment(row, c.upper.size()) = c.upper;
    row += static_cast<int>(c.lower.size());
  }
  for (const auto& c : linear_) {
    lower.segment(row, c.A.rows()) = c.lower;
    upper.segment(row, c.A.rows()) = c.upper;
    row += static_cast<int>(c.A.rows());
  }
}

void Problem::EvalConstraints(const Vec& x, Vec& g) const {
  g.resize(num_constraint_rows());
  int row = 0;
  for (const auto& c : constraints_) {
    const int m = static_cast<int>(c.lower.size());
    Vec gi = Vec::Zero(m);
    c.values(x, gi);
    g.segment(row, m) = gi;
    row += m;
  }
  for (const auto& c : linear_) {
    g.segment(row, c.A.rows()) = c.A * x;
    row += static_cast<int>(c.A.rows());
  }
}

std::vector<std::pair<int, int>> Problem::ConstraintJacobianPattern() const {
  std::vector<std::pair<int, int>> pattern;
  const int n = num_variables();
  int row = 0;
  for (const auto& c : constraints_) {
    const int m = static_cast<int>(c.lower.size());
    if (c.jacobian) {
      for (auto [r, col] : c.pattern) pattern.emplace_back(row + r, col);
    } else {
      for (int r = 0; r < m; ++r)
        for (int col = 0; col < n; ++col) pattern.emplace_back(row + r, col);
    }
    row += m;
  }
  // Linear rows: dense in their matrix's structural nonzeros (fixed: A does not change).
  for (const auto& c : linear_) {
    for (int r = 0; r < c.A.rows(); ++r)
      for (int col = 0; col < n; ++col)
        if (c.A(r, col) != 0.0) pattern.emplace_back(row + r, col);
    row += static_cast<int>(c.A.rows());
  }
  return pattern;
}

void Problem::EvalConstraintJacobian(const Vec& x, Vec& values) const {
  std::vector<double> out;
  const int n = num_variables();
  for (const auto& c : constraints_) {
    const int m = static_cast<int>(c.lower.size());
    if (c.jacobian) {
      Vec v;
      c.jacobian(x, v);
      out.insert(out.end(), v.data(), v.data() + v.size());
    } else {
      const Mat J = CentralDifferenceJacobian(c.values, m, x);
      for (int r = 0; r < m; ++r)
        for (int col = 0; col < n; ++col) out.push_back(J(r, col));
    }
  }
  for (const auto& c : linear_)
    for (int r = 0; r < c.A.rows(); ++r)
      for (int col = 0; col < n; ++col)
        if (c.A(r, col) != 0.0) out.push_back(c.A(r, col));
  values = Eigen::Map<Vec>(out.data(), static_cast<Eigen::Index>(out.size()));
}

Mat Problem::LmiMatrix(int k, const Vec& x) const {
  const LinearMatrixInequality& L = lmis_.at(k);
  Mat M = L.F0;
  for (size_t i = 0; i < L.F.size(); ++i) M += x[L.vars[i]] * L.F[i];
  return M;
}

double Problem::MaxViolation(const Vec& x) const {
  double v = 0.0;
  for (int i = 0; i < num_variables(); ++i)
    v = std::max({v, variables_[i].lower - x[i], x[i] - variables_[i].upper});
  if (num_constraint_rows() > 0) {
    Vec g, lo, hi;
    EvalConstraints(x, g);
    ConstraintBounds(lo, hi);
    v = std::max({v, (lo - g).maxCoeff(), (g - hi).maxCoeff()});
  }
  for (int k = 0; k < static_cast<int>(lmis_.size()); ++k) {
    Eigen::SelfAdjointEigenSolver<Mat> es(LmiMatrix(k, x), Eigen::EigenvaluesOnly);
    v = std::max(v, -es.eigenvalues().minCoeff());
  }
  return std::isnan(v) ? kInf : v;
}

}  // namespace ew::optim
