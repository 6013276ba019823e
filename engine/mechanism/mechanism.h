// Flexible-link planar mechanisms in the ERLS formulation (thesis B §5.2, eq. (5.1)–(5.10)):
// the rigid-body kinematics of the equivalent rigid-link system (closure equations solved for the
// dependent joint positions, sensitivity matrix S of eq. (5.3) and its derivative), links meshed
// with two-node Euler–Bernoulli frame elements (axial + bending, 6 dofs per element), joints and
// motors as lumped masses and rotational inertias, balancing springs, Rayleigh damping α, β, the
// n_q elastic dofs forced to zero that make [I S] square (eq. (5.7), checked non-singular), and the
// model linearized about the configuration q_e (eq. (5.10)) with gravity and springs:
//   M z'' + C z' + K z = B v,   z = [u_in; q],
//   M = [Me  Me S; Sᵀ Me  Sᵀ Me S],  C = [αMe + βKe  0; α Sᵀ Me  0],
//   K = [Ke  0; 0  −d(Sᵀ Me g)/dq] + springs,  B = [I; Sᵀ].
//
// Numbering. Nodal ("full") dofs: first the translations of every joint (x, y in the order of
// `joints`), then per link in the order of `links`: the rotation of its end at joint a, the
// (x, y, θ) of each of its elements − 1 interior nodes, the rotation of its end at joint b; then
// the n_q ERLS coordinates q. A revolute joint shares the translations of the link ends it joins;
// each link end keeps its own rotation. Ground joints have fixed translations; the zeroed dofs
// (by default the rotation of each actuated link at its ground joint) are removed. The model
// coordinates z are the remaining nodal dofs in full order, then q.
// Dof names: "B.x", "B.y", "crank@A.th", "coupler#1.x" (interior node 1 of link coupler), "q:crank".
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "core/json_reader.h"

namespace ew::mechanism {

struct Section {
  double E = 210e9;     // Young's modulus (Pa)
  double A = 36e-6;     // cross-section area (m²), axial stiffness E·A
  double J = 1.08e-10;  // second moment of area (m⁴), bending stiffness E·J
  double rhoA = 0.272;  // mass per unit length (kg/m)
};

struct Joint {
  std::string name;
  bool ground = false;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // ground joints only (m)
  double mass = 0.0;     // kg, on the joint's translations
  double inertia = 0.0;  // kg·m², on the rotation of the end of link `inertia_link` at this joint
  int inertia_link = -1;  // −1: the first link (in `links` order) with an end at this joint
  /// Assembly branch of a joint closed by a dyad: it lies to the left (+1) or right (−1) of the
  /// directed line from joint branch_from to joint branch_to (both joined to it by links).
  int branch_from = -1, branch_to = -1, side = 0;
};

struct Link {
  std::string name;
  int a = 0, b = 0;  // joints at its ends
  double length = 1.0;
  int elements = 1;
  Section section;
};

/// One ERLS coordinate: the absolute angle (rad, from +x, counter-clockwise) of link `link`
/// measured at its ground joint `joint`, with the nodal dof forced to zero (default: that link's
/// rotation at that joint, i.e. the motor rotation defines the ERLS).
struct Actuated {
  int link = 0;
  int joint = 0;
  double angle = 0.0;
  std::string zeroed;  // a dof name; empty: "<link>@<joint>.th"
};

struct Spring {
  int joint = 0;
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  // fixed end (m)
  double k = 0.0;                                    // N/m
  double free_length = 0.0;                          // m
};

struct MechanismSpec {
  std::vector<Joint> joints;
  std::vector<Link> links;
  std::vector<Actuated> actuated;
  std::vector<Spring> springs;
  bool gravity = false;
  Eigen::Vector2d g = Eigen::Vector2d(0.0, -9.81);
  double alpha = 0.0, beta = 0.0;  // Rayleigh damping C = αMe + βKe on the elastic dofs

  int FindJoint(const std::string& name) const;
  int FindLink(const std::string& name) const;
};

/// Joint positions of the ERLS at q and their derivatives (eq. (5.2), (5.3)).
struct Configuration {
  Eigen::MatrixXd P;                 // joints × 2
  std::vector<Eigen::MatrixXd> dP;   // [k]: joints × 2, ∂P/∂q_k
  std::vector<Eigen::MatrixXd> d2P;  // [k * nq + m]: ∂²P/∂q_k∂q_m
  double closure_residual = 0.0;     // max |Φ| of the closure equations at P
};

/// Solves the closure equations at q (n_q angles) for the dependent joint positions: dyads are
/// closed analytically on their branch, then Newton on the full set Φ(P, q) = 0 (link lengths and
/// actuated angles). Throws InputError at `path` for a linkage that cannot close (naming the joint
/// and the distances), a mobility different from n_q, or a singular configuration.
Configuration SolveConfiguration(const MechanismSpec& spec, const Eigen::VectorXd& q,
                                 const std::string& path = "model.mechanism");

/// One node of the mesh (ERLS position) and its dof numbers in the full numbering (−1: none).
struct Node {
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  long x = -1, y = -1, th = -1;
  int link = -1;       // link of the element chain the node belongs to (its rotation's owner)
  int joint = -1;      // joint, for link ends
  double xi = 0.0;     // position along the link, 0 at joint a, 1 at joint b
};

struct Element {
  int link = 0;
  int a = 0, b = 0;  // indices into nodes
  double length = 0.0, angle = 0.0;
};

/// The linearized model about q_e and what was needed to build it.
struct LinearizedMechanism {
  Eigen::MatrixXd M, C, K;  // n × n, z = [u_in; q]
  long n_elastic = 0, n_q = 0;
  std::vector<std::string> dof_names;   // per model coordinate
  std::vector<std::string> full_names;  // per full dof (nodal dofs, then q)
  std::vector<long> full_to_free;       // −1: fixed or zeroed
  std::vector<long> free_to_full;
  std::vector<long> zeroed;             // full numbers of the zeroed dofs
  Eigen::MatrixXd S;                    // n_b × n_q at q_e (nodal dofs only)
  Eigen::MatrixXd Me, Ke;               // n_b × n_b assembled (fixed nodes included)
  Eigen::VectorXd gravity_load;         // n_b: Me · g (consistent, element by element)
  Eigen::VectorXd generalized_gravity;  // n_q: Sᵀ Me g
  Eigen::VectorXd static_torque;        // n_q: actuator torques that hold q_e (−Sᵀ(Me g + springs))
  Eigen::MatrixXd K_qq_gravity;         // n_q × n_q: −d(Sᵀ Me g)/dq
  double closure_residual = 0.0;
  double s0_condition = 0.0;            // reciprocal condition number of S_0 (eq. (5.7))
  double total_mass = 0.0;
  Configuration config;
  std::vector<Node> nodes;
  std::vector<Element> elements;

  long size() const { return M.rows(); }
  long FullDof(const std::string& name) const;  // −1 if unknown
  /// B = [I; Sᵀ] for unit generalized forces on full dofs (a nodal force or torque, or a
  /// torque on q): n × |dofs|. Throws InputError for a fixed dof.
  Eigen::MatrixXd InputMatrix(const std::vector<long>& full_dofs) const;
  /// Eigenvalues of the first-order form [0 I; −M⁻¹K −M⁻¹C], sorted by |Im|, then Re.
  Eigen::VectorXcd Poles() const;
};

/// Builds the mesh, assembles, and linearizes about the configuration of `spec.actuated` angles.
/// Throws InputError naming `path` for infeasible geometry or a singular S_0.
LinearizedMechanism Linearize(const MechanismSpec& spec, const std::string& path = "model.mechanism");

/// Generalized gravity force Sᵀ Me g at q, computed from the assembled mesh at q (for checks
/// against finite differences of the potential energy).
Eigen::VectorXd GeneralizedGravity(const MechanismSpec& spec, const Eigen::VectorXd& q);
/// Potential energy of gravity and springs of the rigid ERLS at q (J), from its geometry only.
double PotentialEnergy(const MechanismSpec& spec, const Eigen::VectorXd& q);

/// Reads the "mechanism" object of a model (docs/schema.md). Throws InputError naming the path.
MechanismSpec ParseMechanism(const JsonReader& in);

/// The four-bar of thesis B Table 6.1 with the assumptions of docs/validation_notes/fourbar.md.
/// What the receptance pole placement (issue 18) uses:
///   const LinearizedMechanism lin = Linearize(FourBarTable61());   // lin.M, lin.C, lin.K (16 × 16)
///   const Eigen::MatrixXd b = lin.InputMatrix({lin.FullDof("q:crank")});  // motor torque: e_q
/// Geometry:
/// frame AD horizontal (A at the origin, D at (0.632, 0)), crank horizontal towards D, C above
/// the frame, elements 1 / 2 / 2 on crank / coupler / follower (N = 16), J = 1.1102e-10 m⁴
/// (`J` overrides), gravity on, Rayleigh α, β of Table 6.1.
MechanismSpec FourBarTable61(double J = 1.1102e-10, bool gravity = true);

}  // namespace ew::mechanism
