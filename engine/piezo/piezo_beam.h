// The piezo-actuated cantilever of thesis B chapter 8 (simulated): model, hybrid design of two
// added masses, active assignment of the 50 Hz pole.
//
// Model (§8.1–8.3). An Euler–Bernoulli beam (structure::BeamModel, clamped at node 0 on the slip
// table) whose patch element carries the piezo patch's own mass and stiffness (smeared ρA and
// E_p I_p, as the model_updating example of §8.6 does: one beam model for both). Free dofs
// u = {z_1, θ_1, …, z_N, θ_N} (8.2), nodes counted from the clamp. The actuator is the pair of
// opposite torques F_c at the patch element's end nodes (figure 8.2): b = g_p (e_θb − e_θa) with
// the gain g_p = 0.034 N·m/V, so the input is the voltage. Rayleigh damping C = αM + βK (8.1).
// Base excitation (8.5): M ü + C u̇ + K u = b F_c − M S ẍ with S = {1, 0, 1, 0, …} (8.4: the
// index runs to N and v means θ). First-order form (8.6): χ = {u̇; u}.
//
// Outputs (§8.5): the strain-gauge curvature ε(s) of (8.7) — the second derivative of the Hermite
// shape functions of the element holding the gauge, at s from its first node — and the velocity
// ż of one node (laser vibrometer).
//
// Design (§8.4). Added lumped masses m_j at given nodes (no rotational inertia at the design stage,
// as the thesis says in §8.8). With one input the allowable subspace Ψ(ω) = span{H(ω) b} (7.9) is a
// line, so the cosine (7.22) of the desired shape u_d is |tᵀu_d| / (‖t‖ ‖u_d‖), t = H(ω)b. The
// masses maximize it over their bounds: a grid over the box, then a bounded local solve from the
// best grid point through engine/optim (minimize −cos).
//
// Active step. With one input, once the pole μ is chosen the closed-loop eigenvector is fixed,
// t = H(μ) b: assigning the pole *is* assigning the best eigenvector of Ψ. The gains come from the
// receptance pole placement of engine/poles (single input, thesis B ch. 6) with the free poles
// kept in a half-plane; the second-order Datta method of ch. 7 (engine/hybrid, another branch)
// would give the same eigenvector for a single input.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "poles/pole_placement.h"
#include "structure/beam.h"

namespace ew::piezo {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Where the two sensors and the actuator are; the beam itself (with the patch smeared on
/// `patch_element`) comes from the project model.
struct PiezoBeamSpec {
  structure::BeamModel beam;    // clamped at node 0, no added masses
  int patch_element = 5;        // 0-based element index (thesis: the sixth element)
  double torque_gain = 0.034;   // N·m/V (§8.2)
  double alpha = 1.05;          // Rayleigh (8.1) [1/s]
  double beta = 25e-6;          // Rayleigh (8.1) [s]
  std::vector<int> mass_nodes = {8, 4};  // nodes of m1, m2
  double gauge_from_free_end = 0.175;    // m, strain-gauge position (§8.5)
  int velocity_node = 8;                 // node whose velocity the vibrometer measures

  /// Throws ew::InputError naming `prefix.<field>`: a node or element out of range, a clamped
  /// node, a gauge off the beam, non-positive gain, negative damping.
  void Validate(const std::string& prefix) const;
};

/// Lumped additions at the spec's mass nodes (or explicit nodes with rotational inertia: the
/// masses as built, §8.4).
struct AddedMass {
  int node = 0;
  double mass = 0.0;                // kg
  double rotational_inertia = 0.0;  // kg·m²
};

/// The second-order plant (8.5) on the free dofs and its outputs.
struct PiezoPlant {
  MatrixXd M, C, K;   // N × N
  VectorXd b;         // N, per volt
  VectorXd MS;        // N, M S: the base acceleration enters as −M S ẍ
  VectorXd c_curv;    // N, curvature ε = c_curvᵀ u (8.7)  [1/m per m or rad]
  VectorXd c_vel;     // N, vibrometer velocity = c_velᵀ u̇
  std::vector<double> node_x;  // m, node positions from the clamp
  int gauge_element = 0;       // 0-based
  double gauge_s = 0.0;        // m from the element's first node
  long dofs() const { return M.rows(); }
  /// Free index of z_node and θ_node (node ≥ 1).
  static long W(int node) { return 2L * (node - 1); }
  static long Theta(int node) { return 2L * (node - 1) + 1; }
};

PiezoPlant BuildPlant(const PiezoBeamSpec& spec, const std::vector<AddedMass>& added);
/// The spec's mass nodes with these masses (kg), no rotational inertia.
std::vector<AddedMass> DesignMasses(const PiezoBeamSpec& spec, const VectorXd& masses);

/// Natural frequencies (Hz) and mass-normalized undamped modes of (M, K), ascending.
struct Modes {
  VectorXd hz;
  MatrixXd phi;  // N × N
};
Modes UndampedModes(const MatrixXd& M, const MatrixXd& K);

/// Desired shape "confined near the free end" (§8.4, figure 8.5 read as text): nodes 1 … still_node
/// at rest, the outer part moving as the first mode of the beam clamped at still_node (its own
/// elements, patch included). Unit norm, tip deflection positive. `sub_beam_hz` receives that
/// mode's frequency.
VectorXd ConfinedDesiredShape(const PiezoBeamSpec& spec, int still_node, double* sub_beam_hz = nullptr);

/// t = H(ω) b and its cosine with u_d through engine/hybrid ((7.9), (7.22)). At an exact
/// eigenfrequency of the modified system the limit (the mode shape) is taken by moving ω by 1e-9.
struct SubspaceCosine {
  double cosine = 0.0;
  VectorXd projected;  // orthogonal projection of u_d onto Ψ(ω) (7.22)
};
SubspaceCosine CosineAt(const PiezoPlant& plant, const VectorXd& desired, double omega);

struct MassDesignOptions {
  double lower = 0.0, upper = 0.2;  // kg, bounds of every mass (Table 8.3)
  int grid = 21;                    // grid points per mass before the local solve
  std::string solver = "auto";      // an engine/optim backend name or "auto"
};

struct MassDesignResult {
  bool ok = false;
  std::string message;
  VectorXd masses;           // kg
  double cosine = 0.0;       // at the optimum
  double cosine_active_only = 0.0;  // no added masses
  VectorXd projected;        // best assignable shape at the optimum (7.22)
  VectorXd projected_active_only;
  MatrixXd grid_cosine;      // grid × grid, rows m1, cols m2
  VectorXd grid_values;      // the grid's mass values (kg)
  std::string solver_report; // engine/optim's brief report of the local solve
  int at_upper = 0, at_lower = 0;  // masses on their bounds
};

/// Throws ew::InputError naming `prefix` for a desired vector of the wrong length or zero,
/// bounds with lower > upper or negative, a grid < 2.
MassDesignResult DesignAddedMasses(const PiezoBeamSpec& spec, const VectorXd& desired, double omega,
                                   const MassDesignOptions& options, const std::string& prefix);

/// Active step: the pole pair μ = ω(−ζ ± i√(1−ζ²)) by receptance pole placement (engine/poles,
/// one input), free poles in Re(s) < −free_alpha, on the model the controller has: the `modes`
/// lowest modes (the observer's, §8.5), M_R = I, C_R = diag(α + βω²), K_R = diag(ω²), b_R = Φ_Rᵀb.
/// The nodal gains are f = M Φ_R f_R, g = M Φ_R g_R, so that fᵀ(Φ_R η̇) = f_Rᵀη̇ on the estimate
/// (8.13). (On all 32 states the minimum-norm gain puts free poles at Re ≈ +1e7.)
struct ActiveAssignment {
  bool ok = false;
  std::string message;
  std::complex<double> target;
  VectorXd f, g;                 // u = −fᵀu̇ − gᵀu (volts)
  Eigen::VectorXcd closed_loop;  // 2N poles of the full model with this state feedback
  Eigen::VectorXcd reduced_closed_loop;  // 2r poles of the reduced model with it
  Eigen::VectorXcd eigenvector;  // Φ_R t_R, t_R = H_R(μ) b_R, normalized
  double cosine = 0.0;           // |tᴴu_d| / (‖t‖‖u_d‖) of that eigenvector
  double residual = 0.0;         // largest relative characteristic residual
  double max_real = 0.0;         // largest Re of the closed-loop poles
};
ActiveAssignment AssignPole(const PiezoPlant& plant, const VectorXd& desired, double omega, double zeta,
                            double free_alpha, int modes);

/// Hermite interpolation of the deflection of a nodal vector (free dofs) on `per_element` points
/// per element (clamped node 0 included): {x, z}.
std::pair<std::vector<double>, std::vector<double>> DeflectionCurve(const PiezoPlant& plant,
                                                                    const VectorXd& u, int per_element = 8);

}  // namespace ew::piezo
