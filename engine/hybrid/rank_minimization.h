// Structural modifications that shape the allowable subspaces (thesis B §7.3): the rank
// minimization (7.15)
//     minimize rank X(x),  X(x) = [B | s_1 c_1(x) | … | s_Ne c_Ne(x)]  (hybrid_spec.h),  x ∈ Γ,
// whose optimum rank N_B means u_i ∈ Ψ̂(ω_i) for every target (7.10)–(7.14).
//
// Algorithm 1 (7.17), non-convex: minimize ‖R X(x)‖² over x ∈ Γ and R ∈ R^{N_e × (N_B+N_e)} with
// R Rᵀ = I (here R multiplies X from the right as R Xᵀ, the text's X being our Xᵀ; rank ≤ N_B ⇔
// some orthonormal R has X Rᵀ = 0, Theorem 1). The norm is the Frobenius norm (a smooth
// least-squares cost; the text names the 2-norm, which has the same zero set). Initial guesses
// (§7.3.2): 1 — x = 0 (projected into Γ); 2 — x from the passive assignment (engine/assign, all
// entries prescribed: "DSM" of Table 7.4). In both R⁰ᵀ = the right singular vectors of X(x⁰)
// of its N_e smallest singular values (7.18)–(7.19): X̃⁰ R⁰ᵀ = 0 for the rank-N_B truncation X̃⁰.
// Solved by the optim layer's NLopt SLSQP (in every build) with variables scaled to [0, 1].
//
// Algorithm 2 (7.21), convex: the semidefinite embedding (Theorem 2) with the trace heuristic,
//     minimize tr Y + tr Z  s.t.  [Y X(x); X(x)ᵀ Z] ⪰ 0,  x ∈ Γ,
// whose optimum is the nuclear norm ‖X(x)‖_* minimized over Γ. Solved by the SDP backend (CSDP)
// with Y (N × N) and Z ((N_B+N_e) × (N_B+N_e)) as symmetric matrix variables.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <optional>

#include "hybrid/hybrid_spec.h"

namespace ew::hybrid {

enum class InitialGuess { kZero = 1, kPassive = 2 };

struct RankMinOptions {
  std::string solver = "NLopt SLSQP";  // Algorithm 1
  std::string sdp_solver = "CSDP";     // Algorithm 2
  int max_iterations = 2000;
  double tolerance = 1e-12;            // Algorithm 1 (NLopt ftol_rel / xtol_rel)
  double sdp_tolerance = 1e-9;         // Algorithm 2 (CSDP objtol)
  /// Algorithm 1 with guess 2: the passive assignment's multi-start count (engine/assign).
  int passive_starts = 1;
  std::optional<std::string> Validate() const;
};

struct RankMinResult {
  bool ok = false;
  std::string status;          // the backend's status and message
  std::string solver;
  Eigen::VectorXd x;           // modifications (SI), in Γ
  Eigen::VectorXd x_start;     // Algorithm 1: the initial guess' x
  Eigen::MatrixXd R;           // Algorithm 1: N_e × (N_B + N_e)
  double cost = 0.0;           // ‖R Xᵀ‖_F² (Algorithm 1) or tr Y + tr Z (Algorithm 2)
  /// RankResidual(X(x), N_B): 0 when rank X = N_B. A design can also reach a high cosine by
  /// making the c_i small instead (Algorithm 2's nuclear norm does on the 5-dof example), so the
  /// cosine onto Ψ̂ (hybrid_pipelines.h) is the measure that counts.
  double rank_residual = 0.0;
  double orthogonality = 0.0;  // ‖R Rᵀ − I‖_F (Algorithm 1)
  double bounds_violation = 0.0;
  int iterations = 0;
  double seconds = 0.0;        // wall time of the optimization (guess 2: its passive solve too)
};

/// Validates the spec (InputError naming the path) and options.
RankMinResult MinimizeRankNonconvex(const HybridSpec& spec, InitialGuess guess,
                                    const RankMinOptions& options = {});
/// Algorithm 1 from a given start x0 (for guess 2 computed elsewhere).
RankMinResult MinimizeRankNonconvexFrom(const HybridSpec& spec, const Eigen::VectorXd& x0,
                                        const RankMinOptions& options = {});
RankMinResult MinimizeRankTrace(const HybridSpec& spec, const RankMinOptions& options = {});

/// The passive assignment (DSM) of the spec's targets: engine/assign with every entry prescribed.
/// `ok` false with its message when it fails.
RankMinResult PassiveAssignment(const HybridSpec& spec, const RankMinOptions& options = {});

}  // namespace ew::hybrid
