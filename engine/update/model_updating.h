// Model updating from measured modal data (thesis B §5.4, eq. (5.14)–(5.24)). The structure is
// any one that provides its nominal M⁰, K⁰ (N × N) and, per updating parameter p, the
// sub-matrices ∂M/∂p, ∂K/∂p (a lumped chain, a beam, later the four-bar mechanism of §6.3).
//
//   dimensionless corrections (5.16):   χ_j = Δp_j / p_j^ref      (p^ref = p⁰, or given where p⁰ = 0)
//   sub-matrices (5.17):                A_j = p_j^ref ∂M/∂p_j,  B_j = p_j^ref ∂K/∂p_j
//   one equation per measured pair (5.20), the measured eigenvector η̂ᵢ on BOTH sides (the text
//   prints the model's ηⱼ on the left, a typo: the scalar equation is η̂ᵢᵀ(5.19)):
//     a_ij = ω̂ᵢ² η̂ᵢᵀ A_j η̂ᵢ − η̂ᵢᵀ B_j η̂ᵢ,   b_i = −η̂ᵢᵀ (ω̂ᵢ² M⁰ − K⁰) η̂ᵢ            (5.21)
//   (homogeneous of degree 2 in η̂ᵢ: any normalization of the measured shapes gives the same t)
//   target (5.23):                      t = (W A)† W b       (minimum-norm least squares)
//   problem (5.24), implemented as printed:
//     min ‖χ − t‖² + ‖λ Ω χ‖²   s.t.  χ_L ≤ χ ≤ χ_U,  G χ ≤ γ  (total mass (5.18) among G's rows)
// (5.23)/(5.24) are not equivalent to (5.22) once bounds are active or A has a null space: the
// bounded solution of (5.24) is the feasible point closest to the minimum-norm target, not the
// bounded least-squares fit of (5.22). With λ = 0 and no active bound, χ = t: exact data recover
// the parameters when A has full column rank, and the minimum-norm solution otherwise.
//
// Modes measured without a shape (frequencies only, §8.6) use the current model's eigenvector of
// the paired mode as η̂; the problem is then solved again with the updated model's shapes until χ
// stops changing (the outer iterations). With every shape measured one solve is exact, since the
// sub-matrices are constant for E, ρ, masses, inertias and springs (§5.4.1).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "update/convex_qp.h"

namespace ew::update {

struct UpdatingParameter {
  std::string name;
  std::string unit;
  double nominal = 0.0;    // p⁰ (the value M⁰, K⁰ were built with)
  double reference = 0.0;  // p^ref of (5.16): p⁰, or (p⁰ = 0) a given value, by default the upper bound
  double lower = -1e300, upper = 1e300;  // absolute bounds on p (±1e300: none)
  Eigen::MatrixXd dM, dK;  // ∂M/∂p, ∂K/∂p per unit of p (N × N); 0 × 0 where p does not enter
  double dmass = 0.0;      // ∂(total mass)/∂p in kg per unit of p, for the constraint (5.18)
  double omega = 1.0;      // diagonal entry of the regularization operator Ω
};

struct MeasuredMode {
  std::string label;
  double frequency_hz = 0.0;
  Eigen::VectorXd shape;  // N entries in the model's dofs (expanded), or empty: frequency only
  double weight = 1.0;    // w_i of W
  int model_mode = -1;    // frequency-only modes: index of the model mode paired with it (−1: its own index)
};

struct TotalMassBounds {
  bool enabled = false;
  double nominal = 0.0;  // total mass of the nominal model (kg)
  double lower = 0.0, upper = 0.0;
};

struct UpdatingProblem {
  Eigen::MatrixXd M0, K0;  // N × N nominal matrices
  std::vector<UpdatingParameter> parameters;
  std::vector<MeasuredMode> modes;
  TotalMassBounds total_mass;
  Eigen::MatrixXd G;  // further polyhedral constraints G χ ≤ γ on the corrections (rows × parameters)
  Eigen::VectorXd gamma;
  double lambda = 0.0;

  int size() const { return static_cast<int>(M0.rows()); }
  /// Throws std::invalid_argument for inconsistent sizes (a programming error of the builder; the
  /// study reports user mistakes as InputError before building).
  void CheckSizes() const;
  /// The input check: one message per parameter whose nominal value lies outside its own bounds
  /// (thesis B Table 5.3 has four), and for a nominal total mass outside its bounds.
  std::vector<std::string> InputWarnings() const;
};

struct UpdatingOptions {
  int max_outer_iterations = 30;
  double outer_tolerance = 1e-12;  // on ‖χ_{k+1} − χ_k‖_∞
  double rank_tolerance = 1e-10;   // relative singular-value threshold of the pseudo-inverse (5.23)
  /// "active_set" (update/convex_qp.h, exact) or a backend of engine/optim by name ("Ipopt",
  /// "NLopt SLSQP"): the same problem through the general optimization layer.
  std::string solver = "active_set";
};

/// One measured mode against the model mode paired with it.
struct ModeComparison {
  double measured_hz = 0.0;
  double model_hz = 0.0;
  double error_percent = 0.0;  // (5.26), signed
  double mac = -1.0;           // (5.27) with squared norms; −1 without a measured shape
  int model_mode = -1;
};

struct ModalComparison {
  std::vector<ModeComparison> modes;
  Eigen::MatrixXd mac;  // measured (with shapes) × model modes, first `columns` model modes
  double mean_abs_error_percent = 0.0;
  double mean_mac = -1.0;  // over the modes with shapes; −1 when none has one
};

struct UpdatingResult {
  bool ok = false;
  std::string message;
  Eigen::VectorXd chi;     // dimensionless corrections (5.16)
  Eigen::VectorXd values;  // updated parameters p⁰ + p^ref χ
  Eigen::MatrixXd M, K;    // updated matrices M⁰ + Σ A_j χ_j, K⁰ + Σ B_j χ_j
  Eigen::MatrixXd A;       // (5.21) of the last outer iteration (rows weighted by W)
  Eigen::VectorXd b, target;
  int rank = 0;            // rank of W A
  ModalComparison before, after;
  std::vector<QpIteration> history;  // the cost (5.24) along the iterations, all outer ones chained
  int outer_iterations = 0;
  double mass_before = 0.0, mass_after = 0.0;
  std::vector<std::string> warnings;
  std::vector<int> at_bound;  // per parameter: −1 at its lower, +1 at its upper bound, 0 inside
};

/// MAC of eq. (5.27) with the squared norms the definition needs: (aᵀb)² / (‖a‖² ‖b‖²).
double Mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
/// Eq. (5.26): 100 (f_model − f_measured) / f_measured.
double FrequencyErrorPercent(double model_hz, double measured_hz);

/// Undamped modes of (K, M), frequencies in Hz ascending, shapes M-normalized (columns).
struct DenseModes {
  Eigen::VectorXd hz;
  Eigen::MatrixXd shapes;
};
DenseModes SolveModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K);

/// Compares measured modes with the modes of (M, K): a mode with a shape is paired with the model
/// mode of highest MAC, one without with model mode `model_mode` (or its own index).
ModalComparison CompareModes(const DenseModes& model, const std::vector<MeasuredMode>& measured);

/// The rows a_i and b_i of eq. (5.20)/(5.21) for the given measured shapes (one per mode).
void UpdatingEquations(const UpdatingProblem& p, const std::vector<Eigen::VectorXd>& shapes, Eigen::MatrixXd& A,
                       Eigen::VectorXd& b);

/// Solves the updating problem. Never throws for numerical outcomes (ok = false and the message).
UpdatingResult SolveUpdating(const UpdatingProblem& p, const UpdatingOptions& options = {});

/// Synthetic "measured" modes of the model with corrections `chi_true`: the lowest `n_modes`
/// modes, shapes with additive Gaussian noise of `shape_noise` × their largest entry, frequencies
/// multiplied by (1 + `frequency_noise` · N(0, 1)). Deterministic for a seed on every platform
/// (mt19937_64 and Box–Muller, not std::normal_distribution). With `observe` (channels × N, not
/// empty) the shapes are the channels' values observe · η (a mechanism's sensors in the physical
/// frame, mechanism/measured_frame.h), the noise added there.
std::vector<MeasuredMode> SyntheticModes(const UpdatingProblem& p, const Eigen::VectorXd& chi_true, int n_modes,
                                         double shape_noise, double frequency_noise, unsigned long long seed,
                                         const Eigen::MatrixXd& observe = {});

/// M⁰ + Σ A_j χ_j and K⁰ + Σ B_j χ_j.
void UpdatedMatrices(const UpdatingProblem& p, const Eigen::VectorXd& chi, Eigen::MatrixXd& M, Eigen::MatrixXd& K);

}  // namespace ew::update
