// A dense, strictly convex quadratic program with linear inequalities, solved exactly (to
// rounding) by an active-set method. It is the solver of the model-updating problem (thesis B
// eq. (5.24)): there the Hessian is I + λ²ΩᵀΩ (positive definite) and the constraints are the
// box χ_L ≤ χ ≤ χ_U and the polyhedron Gχ ≤ γ of eq. (5.18).
//
//   minimize ½ xᵀ H x − gᵀ x   subject to   E x ≤ f           (H symmetric positive definite)
//
// Method (Lawson & Hanson, "Solving Least Squares Problems", ch. 23): with H = L Lᵀ and
// z = Lᵀx − L⁻¹g the problem becomes the least-distance program min ½‖z‖² s.t. G z ≥ h
// (G = −E L⁻ᵀ, h = E H⁻¹ g − f), whose dual is the non-negative least-squares problem
// min ‖[Gᵀ; hᵀ] u − e_{n+1}‖, u ≥ 0, solved by the NNLS active-set algorithm; z = −r_{1:n}/r_{n+1}
// from its residual r, and r = 0 certifies infeasibility. The constraints with u_i > 0 are the
// active set; x is then polished by solving the equality-constrained KKT system on that set, so a
// problem whose solution has no active constraint returns H⁻¹g to rounding.
//
// The general optimization layer (engine/optim) solves the same problem (Ipopt, NLopt SLSQP) to
// its tolerances, about 1e-8 on the cost; the updating tests recover parameters to 1e-8
// relative, which is why the exact method lives here (tests/engine/update_qp_test.cc compares it
// with Ipopt and with an enumeration of the active sets).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

namespace ew::update {

enum class QpStatus { kSolved, kInfeasible, kIterationLimit };
const char* ToString(QpStatus s);

struct QpIteration {
  int iteration = 0;
  double cost = 0.0;           // ½ xᵀHx − gᵀx of the iterate's primal point
  double infeasibility = 0.0;  // max(E x − f)⁺ of that point (0 at the end)
};

struct QpResult {
  QpStatus status = QpStatus::kIterationLimit;
  Eigen::VectorXd x;
  Eigen::VectorXd multipliers;  // one per row of E, ≥ 0 (KKT: H x − g + Eᵀμ = 0)
  std::vector<int> active;      // rows of E active at x
  double cost = 0.0;
  double violation = 0.0;  // max(E x − f)⁺
  int iterations = 0;
  std::vector<QpIteration> history;
  std::string message;
  bool ok() const { return status == QpStatus::kSolved; }
};

/// Solves the QP above. H: n × n symmetric positive definite (checked by its Cholesky factor:
/// a non-definite H throws std::invalid_argument, a programming error of the caller); E: m × n,
/// f: m (m may be 0). `on_iteration` (may be empty) sees each NNLS outer iteration.
QpResult SolveConvexQp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& E,
                       const Eigen::VectorXd& f,
                       const std::function<void(const QpIteration&)>& on_iteration = {});

/// Lawson–Hanson NNLS: min ‖A u − b‖ subject to u ≥ 0. Returns u; `iterations` counts the outer
/// loop. Exposed for its own test.
Eigen::VectorXd SolveNnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int* iterations = nullptr,
                          int max_iterations = -1,
                          const std::function<void(const Eigen::VectorXd& u)>& on_iteration = {});

}  // namespace ew::update
