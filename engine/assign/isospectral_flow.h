// The isospectral descent flow of thesis B §4.2.2–4.2.4 (after Chu [66]): among the systems
// (Pᵀ M_s P, Pᵀ K_s P), P invertible, which all have the eigenvalues of (M_s, K_s) (4.8), find
// the one closest to the feasible space
//
//   V̂ = {(M0 + Σ x_i M_i, K0 + Σ y_i K_i) : x ∈ Γ_x, y ∈ Γ_y}                  (4.9), (4.21)–(4.22)
//
// (bounds x_L ≤ x ≤ x_U, possibly infinite, and linear constraints lo ≤ A x ≤ hi; equality where
// lo = hi), by integrating Ṗ = −∇F(P), P(0) = I (4.17) with
//
//   γ1 = PᵀM_sP − P1(PᵀM_sP), γ2 = PᵀK_sP − P2(PᵀK_sP)                          (4.15)
//   F(P) = ½(‖γ1‖²_F + ‖γ2‖²_F),  ∇F(P) = 2(M_s P γ1 + K_s P γ2)                  (4.16), (4.18)
//
// P1, P2 are the orthogonal (Frobenius) projections onto the convex sets of (4.22): a bounded
// linear least-squares problem (4.13) per evaluation, solved by a primal active-set method on
// its normal equations (factorized once; warm-started from the previous solution and active set,
// which stays feasible because only the right-hand side changes). ½ dist² to a convex set is
// differentiable with gradient X − P(X), so (4.18) holds with the constraints as well.
//
// Scalings: the pencil is solved as (α M_s, β K_s) with the feasible space α M0 + …, β K0 + …
// (4.24)–(4.26); the thesis calls α, β "η, τ" in §4.3.2–4.3.3 (η = 1, τ = 1e-5 for the 10-dof
// system). Within P1, P2 the coefficients are scaled so that every topology column has unit
// Frobenius norm (the "judicious choice" of (4.23): coefficients of order 1). The end is the
// projection (4.20) of (P_∞ᵀ M_s P_∞, P_∞ᵀ K_s P_∞), unscaled.
//
// The integrator is Boost.Odeint's Rosenbrock4 (a stiff L-stable method, as Matlab's ode15s of
// §4.3) with step-size control; its Jacobian ∂(−∇F)/∂P (n² × n²) is formed by forward
// differences of the right-hand side (n² evaluations). The flow stops at T_f or when
// ‖∇F‖_F ≤ gradient_tolerance · ‖∇F(I)‖_F, and says which.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace ew::assign {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One half of V̂ (the mass side x, M_i or the stiffness side y, K_i).
struct AffineFamily {
  Eigen::MatrixXd base;                 // M0 or K0
  std::vector<Eigen::MatrixXd> topology;  // M_i or K_i, per unit of the coefficient
  Eigen::VectorXd lower, upper;           // bounds of the coefficients (±kInf allowed)
  Eigen::MatrixXd A;                      // linear constraints lo ≤ A x ≤ hi (rows × coefficients)
  Eigen::VectorXd A_lower, A_upper;
  std::vector<std::string> paths;         // input path of each coefficient (errors), optional
  std::vector<std::string> row_paths;     // input path of each row of A (errors), optional
  int size() const { return static_cast<int>(topology.size()); }
};

/// min ½‖Σ c_i T_i − D‖²_F over lower ≤ c ≤ upper, A_lower ≤ A c ≤ A_upper (thesis B (4.13) with
/// (4.21)): primal active set on the normal equations, columns scaled to unit norm.
class BoundedProjection {
 public:
  /// `start` must be feasible (the study requires the unmodified design, c = 0, to be).
  BoundedProjection(const std::vector<Eigen::MatrixXd>& topology, const Eigen::VectorXd& lower,
                    const Eigen::VectorXd& upper, const Eigen::MatrixXd& A, const Eigen::VectorXd& A_lower,
                    const Eigen::VectorXd& A_upper, const Eigen::VectorXd& start);
  /// Coefficients of the projection of D (n × n) onto span{T_i} ∩ constraints.
  Eigen::VectorXd Solve(const Eigen::MatrixXd& D);
  /// Which constraint rows (0..k-1: bounds of c_i; k..: rows of A) are active at the last solution.
  const std::vector<int>& active() const { return active_; }
  long iterations() const { return iterations_; }
  int rank() const { return rank_; }

 private:
  struct Row {
    Eigen::VectorXd a;  // in scaled coefficients
    double lo, hi;
  };
  Eigen::MatrixXd S_;       // vec(T_i) d_i columns (n² × k)
  Eigen::VectorXd d_;       // column scales
  Eigen::MatrixXd H_;       // S_ᵀ S_
  Eigen::LLT<Eigen::MatrixXd> llt_;
  std::vector<Row> rows_;
  std::vector<int> working_;  // signed: +(r+1) lower side active, −(r+1) upper side
  std::vector<int> active_;
  Eigen::VectorXd c_;         // scaled coefficients of the last solution
  long iterations_ = 0;
  int rank_ = 0;
};

enum class FlowStop { kFinalTime, kGradientTolerance, kCancelled, kStepFailure };
const char* ToString(FlowStop s);

struct FlowSample {
  double t = 0.0;
  double F = 0.0;                // of the scaled problem (4.24)
  double gradient_norm = 0.0;
  Eigen::VectorXd x, y;          // coefficients of the projection (4.20) at P(t), unscaled
  Eigen::VectorXd lambda_projected;  // eigenvalues of (P1(PᵀM_sP), P2(PᵀK_sP)), unscaled
  double isospectral_error = 0.0;    // max_i |λ_i(PᵀM_sP, PᵀK_sP) − λ_i(M_s, K_s)| / λ_i(M_s, K_s)
};

struct FlowOptions {
  double mass_scale = 1.0;       // α of (4.24) ("η" in §4.3)
  double stiffness_scale = 1.0;  // β of (4.24) ("τ" in §4.3)
  double t_final = 100.0;        // T_f
  double gradient_tolerance = 1e-10;  // relative to ‖∇F(I)‖_F
  double rel_tol = 1e-8, abs_tol = 1e-10;  // Rosenbrock4 error control on P (dimensionless)
  long max_steps = 200000;
  /// Called after every accepted step with its sample (t, F, the projected system's eigenvalues;
  /// the UI's live plot); return false to cancel.
  std::function<bool(const FlowSample&)> on_step;
};

struct FlowResult {
  FlowStop stop = FlowStop::kFinalTime;
  std::string message;
  double t_end = 0.0;
  Eigen::MatrixXd P, M_inf, K_inf;  // (4.19), unscaled
  Eigen::MatrixXd M, K;             // (4.20)
  Eigen::VectorXd x, y;             // the modifications
  std::vector<bool> x_active, y_active;  // a bound of the coefficient is active (to 1e-9 relative)
  std::vector<FlowSample> history;  // P(0) = I and every accepted step
  long steps = 0, rejected = 0, rhs_evaluations = 0, jacobian_evaluations = 0, projection_iterations = 0;
  double projection_seconds = 0.0, seconds = 0.0;
  bool ok() const { return stop == FlowStop::kFinalTime || stop == FlowStop::kGradientTolerance; }
};

/// The input checks of IsospectralFlow alone (for a study's validation at load, before any
/// solve): sizes, topologies, bounds and linear constraints of both halves of V̂.
void CheckFeasibleSpace(const AffineFamily& mass, const AffineFamily& stiffness, int n, const std::string& prefix);

/// Throws ew::InputError (path `prefix.…`) for sizes that do not match, a zero or linearly
/// dependent topology, bounds with lower > upper or that exclude the unmodified design (0), and
/// linear constraints that 0 violates. Integration failures are a status (stop, message).
FlowResult IsospectralFlow(const Eigen::MatrixXd& Ms, const Eigen::MatrixXd& Ks, const AffineFamily& mass,
                           const AffineFamily& stiffness, const FlowOptions& options = {},
                           const std::string& prefix = "assignment");

}  // namespace ew::assign
