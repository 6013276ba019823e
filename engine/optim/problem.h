// One solver-neutral description of a continuous optimization problem (after Drake's
// MathematicalProgram). It knows no backend; backends (solver.h) read it and say whether it fits.
//
//   minimize    Σ costs_k(x) + Σ ‖r_j(x)‖² + cᵀx
//   subject to  lower ≤ x ≤ upper                       (variable bounds)
//               g_lo ≤ g(x) ≤ g_hi                      (nonlinear constraints, sparse Jacobian)
//               b_lo ≤ A x ≤ b_hi                       (linear constraints; b_lo = b_hi: equality)
//               F0 + Σ_i x_{v_i} F_i ⪰ 0                (linear matrix inequalities, symmetric F)
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ew::optim {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Shortest round-trip-ish text of a number for messages (12 significant digits, "nan", "inf").
std::string FormatNumber(double v);

struct Variable {
  std::string name;
  double lower = -kInf;
  double upper = kInf;
};

/// Value of a smooth scalar cost.
using ScalarFn = std::function<double(const Vec& x)>;
/// Gradient of a scalar cost; `grad` arrives sized to x.size() and zeroed.
using GradientFn = std::function<void(const Vec& x, Vec& grad)>;
/// Values of a vector function; `out` arrives sized to the declared dimension.
using VectorFn = std::function<void(const Vec& x, Vec& out)>;
/// Values of a sparse Jacobian in the order of the declared (row, col) pattern. `values` arrives
/// empty; the function must leave exactly one value per declared nonzero (checked).
using SparseJacobianFn = std::function<void(const Vec& x, Vec& values)>;
/// Dense Jacobian (rows = residuals, cols = variables); `jac` arrives sized and zeroed.
using DenseJacobianFn = std::function<void(const Vec& x, Mat& jac)>;

struct Cost {
  std::string name;
  ScalarFn value;
  GradientFn gradient;  // empty: central differences (derivatives.h)
};

/// Σ r_i(x)² for a residual r: R^n → R^m.
struct LeastSquaresCost {
  std::string name;
  int residuals = 0;
  VectorFn residual;
  DenseJacobianFn jacobian;  // empty: central differences
};

struct NonlinearConstraint {
  std::string name;
  Vec lower, upper;  // size m; ±kInf allowed; lower = upper: equality
  VectorFn values;
  std::vector<std::pair<int, int>> pattern;  // (row, col) of each Jacobian nonzero
  SparseJacobianFn jacobian;                 // empty: pattern is dense, central differences
};

struct LinearConstraint {
  std::string name;
  Mat A;  // rows × num_variables
  Vec lower, upper;
};

/// F0 + Σ_i x_{vars[i]} F[i] ⪰ 0 with symmetric F0, F[i] of equal size.
struct LinearMatrixInequality {
  std::string name;
  Mat F0;
  std::vector<int> vars;
  std::vector<Mat> F;
};

/// What a problem contains; backends decide from this whether they fit.
struct ProblemFeatures {
  bool smooth_cost = false;        // a Cost or LeastSquaresCost term
  bool linear_cost = false;
  bool nonlinear_constraints = false;
  bool linear_inequalities = false;
  bool linear_equalities = false;  // linear or nonlinear rows with lower = upper
  bool nonlinear_equalities = false;
  bool lmi = false;
  bool all_bounds_finite = true;
};

class Problem {
 public:
  /// Returns the index of the new variable.
  int AddVariable(std::string name, double lower = -kInf, double upper = kInf);
  /// Adds `count` variables named name[0], name[1], … and returns the index of the first.
  int AddVariables(const std::string& name, int count, double lower = -kInf, double upper = kInf);
  void SetBounds(int index, double lower, double upper);

  void AddCost(std::string name, ScalarFn value, GradientFn gradient = {});
  void AddLeastSquaresCost(std::string name, int residuals, VectorFn residual,
                           DenseJacobianFn jacobian = {});
  /// Adds cᵀx + constant (accumulates with earlier linear costs).
  void AddLinearCost(const Vec& c, double constant = 0.0);

  void AddConstraint(NonlinearConstraint constraint);
  /// Convenience: m nonlinear rows with a dense Jacobian by central differences.
  void AddConstraint(std::string name, const Vec& lower, const Vec& upper, VectorFn values);
  void AddLinearConstraint(std::string name, const Mat& A, const Vec& lower, const Vec& upper);
  void AddLinearEquality(std::string name, const Mat& A, const Vec& b);   // A x = b
  void AddLinearInequality(std::string name, const Mat& A, const Vec& b); // A x ≤ b
  void AddLmi(LinearMatrixInequality lmi);
  /// Records a mistake found while building the problem (for example by a builder such as
  /// McCormickHomotopy); Validate reports the first one, so a solve ends as "invalid input".
  void AddBuildError(std::string message) { build_errors_.push_back(std::move(message)); }

  int num_variables() const { return static_cast<int>(variables_.size()); }
  const std::vector<Variable>& variables() const { return variables_; }
  const std::vector<Cost>& costs() const { return costs_; }
  const std::vector<LeastSquaresCost>& least_squares() const { return least_squares_; }
  const Vec& linear_cost() const { return linear_cost_; }  // empty when none
  double constant_cost() const { return constant_cost_; }
  const std::vector<NonlinearConstraint>& constraints() const { return constraints_; }
  const std::vector<LinearConstraint>& linear_constraints() const { return linear_; }
  const std::vector<LinearMatrixInequality>& lmis() const { return lmis_; }
  Vec lower_bounds() const;
  Vec upper_bounds() const;

  ProblemFeatures Features() const;

  /// Checks the description and a start point; evaluates every function once at x0 to check
  /// sizes and finiteness. Returns the first problem found as `path: expected …, got …`.
  std::optional<std::string> Validate(const Vec& x0) const;

  // ---- Evaluation (used by backends and drivers). ----
  /// Total cost; `grad` (if not null) is resized and filled (analytic or central differences).
  double EvalCost(const Vec& x, Vec* grad = nullptr) const;
  /// Stacked rows: all nonlinear constraints first, then all linear constraints.
  int num_constraint_rows() const;
  void ConstraintBounds(Vec& lower, Vec& upper) const;
  void EvalConstraints(const Vec& x, Vec& g) const;
  /// Sparsity pattern of the stacked Jacobian (fixed for the problem's life).
  std::vector<std::pair<int, int>> ConstraintJacobianPattern() const;
  /// Values in the order of ConstraintJacobianPattern().
  void EvalConstraintJacobian(const Vec& x, Vec& values) const;
  /// Largest violation of bounds, constraints and LMIs (−λ_min) at x; 0 when feasible.
  double MaxViolation(const Vec& x) const;
  /// F0 + Σ x_i F_i for LMI k.
  Mat LmiMatrix(int k, const Vec& x) const;

 private:
  std::vector<Variable> variables_;
  std::vector<Cost> costs_;
  std::vector<LeastSquaresCost> least_squares_;
  Vec linear_cost_;
  double constant_cost_ = 0.0;
  std::vector<NonlinearConstraint> constraints_;
  std::vector<LinearConstraint> linear_;
  std::vector<LinearMatrixInequality> lmis_;
  std::vector<std::string> build_errors_;
};

}  // namespace ew::optim
