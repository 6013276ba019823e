// Active partial eigenstructure assignment of the undamped second-order model by position
// feedback without spill-over (thesis B §7.3 "Summary of method application", the method of its
// reference [35], Datta et al.; derived here for M q̈ + K q = B v, v = Gᵀ q).
//
// Open loop: K Φ = M Φ Λ with Φᵀ M Φ = I. Split Φ = [Φ1 Φ2]: Φ1 (N × N_e) holds the open-loop
// modes to be replaced (for each target the not yet taken mode nearest in frequency), Φ2 the
// others. Take the gain in the form
//     Gᵀ = Z Φ1ᵀ M,   Z ∈ R^{N_B × N_e}.                                         (a)
// No spill-over: (K − B Gᵀ) Φ2 = K Φ2 − B Z Φ1ᵀ M Φ2 = M Φ2 Λ2, because Φ1ᵀ M Φ2 = 0: the kept
// eigenpairs of the closed loop (7.5) are the open-loop ones, for any Z.
// Assigned pairs: a target (ω_j, u_j) becomes y_j = L_j x_j, the projection (7.22) of u_j onto
// Ψ(ω_j) = span{L_j}, L_j = H(ω_j) B, x_j = (L_jᵀ L_j)⁻¹ L_jᵀ u_j. (K − ω_j² M) y_j = B x_j, so
// (7.5) holds for (ω_j, y_j) iff B x_j = B Gᵀ y_j, i.e. (B of full column rank) x_j = Z Φ1ᵀ M y_j.
// With Y = [y_1 … y_Ne], X = [x_1 … x_Ne]:
//     Z (Φ1ᵀ M Y) = X   ⇒   Z = X (Φ1ᵀ M Y)⁻¹,   G = M Φ1 Zᵀ.                     (b)
// The closed-loop spectrum is Λ2 ∪ {ω_j²}; G does not depend on the scale of Φ1's columns nor on
// the common scale of (x_j, y_j). It exists when Φ1ᵀ M Y is invertible (a projected target
// M-orthogonal to the replaced modes cannot replace them: a status, not a gain) and when no ω_j is
// an open-loop eigenfrequency (the receptance does not exist there).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::hybrid {

struct ActiveTarget {
  double frequency_hz = 0.0;
  Eigen::VectorXd u;  // desired (not yet projected)
};

struct ActiveAssignment {
  bool ok = false;
  std::string message;                 // why not, when !ok
  Eigen::MatrixXd G;                   // N × N_B, v = Gᵀ q
  std::vector<int> replaced;           // open-loop mode index (ascending frequency) per target
  Eigen::VectorXd open_loop_hz;        // N
  Eigen::MatrixXd projected;           // N × N_e: y_j (7.22)
  Eigen::VectorXd projection_cosine;   // N_e: ‖y_j‖ / ‖u_j‖ = |u_jᵀ y_j| / (‖u_j‖ ‖y_j‖)
  // Check of the closed loop K − B Gᵀ (eigenvalues of M⁻¹(K − B Gᵀ)):
  Eigen::VectorXd closed_loop_hz;      // N, ascending, from the real parts of the eigenvalues
  double max_imag_rel = 0.0;           // largest |Im λ| / |λ| (0 for a real spectrum)
  Eigen::VectorXd obtained_hz;         // N_e: the closed-loop frequency nearest to each target
  Eigen::VectorXd obtained_cosine;     // N_e: |cos| of the closed-loop eigenvector there with u_j
  double assignment_residual = 0.0;    // max_j ‖(K − BGᵀ − ω_j²M) y_j‖ / ‖K y_j‖
  double spillover_hz = 0.0;           // max |f_kept,closed − f_kept,open|
};

/// Throws ew::InputError (naming `prefix`) for inconsistent sizes; numerical failures are `ok =
/// false` with a message.
ActiveAssignment AssignActive(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                              const Eigen::MatrixXd& B, const std::vector<ActiveTarget>& targets,
                              const std::string& prefix = "hybrid");

/// Open-loop frequencies (Hz, ascending) and mass-normalized modes of (M, K).
void UndampedModes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, Eigen::VectorXd& hz,
                   Eigen::MatrixXd& shapes);

/// |aᵀb| / (‖a‖‖b‖), 0 when either is zero.
double AbsCosine(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace ew::hybrid
