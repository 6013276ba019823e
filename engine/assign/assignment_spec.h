// The eigenstructure-assignment specification shared by thesis B chapters 2, 3 (and the hybrid
// and spill-over chapters that reuse it):
//
//   base system M, K (N × N, SI: kg, kg·m², N/m, N·m/rad), including auxiliary dofs (ch. 3) whose
//   rows are zero until a parameter gives them mass and stiffness;
//   modifiable parameters x_r with ΔM(x) = Σ x_r dM_r, ΔK(x) = Σ x_r dK_r (symmetric topology
//   matrices, so the modified system is symmetric by construction), bounds x^L ≤ x ≤ x^U and
//   linear inequalities c_lo ≤ A [x; y] ≤ c_hi (thesis B eq. (2.1), (3.3));
//   desired eigenpairs (ω_h, u_h(y)) whose entries are prescribed or unknowns y_s with bounds
//   (eq. (2.2)); weights α_h (dimensionless: the cost (2.3) is in N² for u_h as entered, rows of
//   rotational dofs in N·m); an optional penalty γ Σ (x_r / x_r^U)² (thesis B §3.4.1).
//
// Validate() refuses inconsistent input with the path of the offending item; the JSON reader
// (assign_json.h) uses the same paths below its own prefix.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ew::assign {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct ModificationParameter {
  std::string name;
  std::string unit;          // "kg", "N/m", ... (for tables)
  double original = kNoValue;  // the value of the physical element before modification (tables)
  double lower = 0.0, upper = 0.0;  // bounds of the modification x_r (finite: eq. (2.6) needs them)
  Eigen::MatrixXd dM, dK;    // N × N per unit of x_r; an empty (0 × 0) matrix is zero
};

/// One entry u_{h,j} of a desired eigenvector: prescribed (value), or an unknown in [lower,
/// upper]. `desired` is the value the cosine compares with (prescribed: the value; unknowns:
/// optional, e.g. the feeder's zero rotations). `complete` is the value an unknown takes in the
/// complete assignment (the full vectors of [9] in Table 2.3). Entries of one target with the
/// same non-empty `shared` label are one unknown (the feeder's u_zcw).
struct EntrySpec {
  bool prescribed = true;
  double value = 0.0;
  double lower = 0.0, upper = 0.0;
  double desired = kNoValue;
  double complete = kNoValue;
  std::string shared;

  static EntrySpec Prescribed(double v) { EntrySpec e; e.value = v; e.desired = v; return e; }
  static EntrySpec Unknown(double lo, double hi, double desired = kNoValue, std::string shared = {},
                           double complete = kNoValue) {
    EntrySpec e;
    e.complete = complete;
    e.prescribed = false;
    e.lower = lo;
    e.upper = hi;
    e.desired = desired;
    e.shared = std::move(shared);
    return e;
  }
  bool HasDesired() const { return desired == desired; }
};

struct TargetSpec {
  std::string name;
  double frequency_hz = 0.0;
  double weight = 1.0;  // α_h, dimensionless
  std::vector<EntrySpec> entries;  // N
};

/// A reference to x_r (parameter ≥ 0) or to an unknown entry (target, entry) in a constraint.
struct ConstraintTerm {
  int parameter = -1;
  int target = -1, entry = -1;
  double coefficient = 1.0;
};

struct LinearConstraintSpec {
  std::string name;
  std::vector<ConstraintTerm> terms;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

/// γ Σ_{r ∈ parameters} (x_r / x_r^U)²; thesis B §3.4.1 uses γ = 1e9 (in the cost's N²).
struct Regularization {
  double gamma = 0.0;
  std::vector<int> parameters;
};

struct AssignmentSpec {
  Eigen::MatrixXd M, K;  // base system, N × N
  std::vector<std::string> dof_names;  // N (may be empty: "dof j")
  std::vector<ModificationParameter> parameters;
  std::vector<TargetSpec> targets;
  std::vector<LinearConstraintSpec> constraints;
  Regularization regularization;

  int dofs() const { return static_cast<int>(M.rows()); }
  std::string DofName(int j) const;
  /// Throws ew::InputError naming `prefix.parameters[2].dK` etc. for: M, K not square, of
  /// different sizes or not symmetric; a topology matrix of the wrong size or not symmetric; lower
  /// > upper or an infinite bound; a target vector of the wrong length, a non-positive frequency
  /// or weight, no nonzero prescribed entry (u = 0 would solve (2.2)), an unknown's bounds
  /// reversed, shared unknowns with different bounds; a constraint naming what does not exist or
  /// a prescribed entry; a regularized parameter out of range or with a zero upper bound.
  void Validate(const std::string& prefix = "assignment") const;
  /// The same specification with every unknown prescribed to its `complete` value ("complete
  /// assignment", thesis B Table 2.2's column of [9]); constraints on unknowns are dropped.
  /// Throws InputError naming an unknown without a complete value.
  AssignmentSpec Completed(const std::string& prefix = "assignment") const;
};

/// Builds base matrices and parameters from elements: point masses and springs between dofs or to
/// the ground, on the primary dofs or on auxiliary dofs added here (thesis B eq. (3.2)). An
/// element's `value` goes into the base system; `bounds`, when given, make its modification a
/// parameter (for a new auxiliary element, value 0 and bounds [0, x^U] mean "add up to x^U").
class SystemBuilder {
 public:
  static constexpr int kGround = -1;
  SystemBuilder(Eigen::MatrixXd M, Eigen::MatrixXd K, std::vector<std::string> dof_names = {});
  /// Appends a block-diagonal component (another structure, e.g. the feeder's lower beam);
  /// returns the index of its first dof.
  int AddComponent(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const std::string& prefix);
  /// A new auxiliary dof (zero mass and stiffness); returns its index.
  int AddDof(const std::string& name);
  /// Returns the parameter index, or −1 when not modifiable (no bounds).
  int AddMass(const std::string& name, int dof, double value,
              std::optional<std::pair<double, double>> bounds);
  int AddSpring(const std::string& name, int i, int j, double value,
                std::optional<std::pair<double, double>> bounds);
  int AddParameter(ModificationParameter p);
  int dofs() const { return static_cast<int>(M_.rows()); }
  /// The specification without targets (all topology matrices sized to the final N).
  AssignmentSpec Build() const;

 private:
  void Grow(int n);
  Eigen::MatrixXd M_, K_;
  std::vector<std::string> names_;
  std::vector<ModificationParameter> params_;
  std::vector<bool> built_;  // made by AddMass / AddSpring (padded by Build)
};

}  // namespace ew::assign
