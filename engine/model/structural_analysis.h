// The analysis of a structural model: the assembled matrices on the free dofs, the dof maps, the
// affine bases of the modifiable parameters, the modes and the modal state-space model
// (thesis A eq. (3-4)–(3-7)). A study that changes parameters or needs receptances forms them
// from what is kept here, without assembling again:
//   K(x) = K + Σ_p (x_p − x0_p) ΔK_p,   M(x) = M + Σ_p (x_p − x0_p) ΔM_p   (thesis B eq. (4.9)),
//   H(s) = (K + sC + s²M)⁻¹                                               (receptance matrix).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <complex>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lti/state_space.h"
#include "modal/modal_analysis.h"
#include "modal/modal_state_space.h"
#include "model/structural_model.h"
#include "structure/assembled_model.h"

namespace ew::model {

using structure::SparseMatrix;

/// K, M, C on the free dofs: M q'' + C q' + K q = L f (thesis A eq. (3-1)). Copies are deep; moves
/// swap, since Eigen 3.4's SparseMatrix has no move operations (moving would copy 50 MB for the
/// 201 × 401 block).
struct FreeDofMatrices {
  FreeDofMatrices() = default;
  FreeDofMatrices(const FreeDofMatrices&) = default;
  FreeDofMatrices& operator=(const FreeDofMatrices&) = default;
  FreeDofMatrices(FreeDofMatrices&& other) noexcept { *this = std::move(other); }
  FreeDofMatrices& operator=(FreeDofMatrices&& other) noexcept {
    K.swap(other.K);
    M.swap(other.M);
    C.swap(other.C);
    return *this;
  }

  SparseMatrix K;  // n_free × n_free, symmetric positive semi-definite (N/m, N·m/rad)
  SparseMatrix M;  // n_free × n_free, symmetric positive definite (kg, kg·m²)
  /// The viscous damping matrix where the model gives one (lumped networks: their dampers,
  /// n × n, zero without dampers); 0 × 0 where damping is modal only (beam, block).
  SparseMatrix C;
};

/// One modifiable parameter and its derivative matrices on the free dofs (per unit of the
/// parameter; an empty matrix where the parameter does not enter). K, M and C are affine in every
/// parameter listed, so ΔK_p = ∂K/∂x_p exactly.
///   lumped: every named parameter of the network (plain and derived: a derived k(m) is its own
///           entry; its value follows from the plain ones, ParameterValues); ΔK from the springs,
///           ΔM from the masses, ΔC from the dampers that name it.
///   beam:   "elements[e].rhoA" (ΔM = M_e) and "elements[e].EJ" (ΔK = K_e), thesis B eq. (4.9)
///           with the M_e, K_e of structure::BeamElementMatrices.
///   mechanism: "links[<l>].rhoA", "links[<l>].E", "joints[<j>].mass", "joints[<j>].inertia",
///           "springs[<i>].k": the linearized M, C, K are linear in each (mechanism/mechanism_parameters.h).
///   block:  none. Its sampled parameters (hole size) change the mesh, which no basis expresses;
///           E and ρ scale K and M as a whole.
struct ParameterBasis {
  std::string name;
  double value = 0.0;  // x0_p: the value K, M, C were assembled at
  SparseMatrix dK, dM, dC;
};

/// Everything a structural study needs: matrices, dof maps, parameter bases, modes and the modal
/// state-space model.
struct StructuralAnalysis {
  ModelKind kind = ModelKind::kLumped;
  double mass_kg = 0.0;
  long free_dofs = 0;
  double assembly_seconds = 0.0;

  FreeDofMatrices matrices;
  /// Dof maps between the full numbering of the model (lumped: mass i; beam: w_i = 2i,
  /// θ_i = 2i + 1; block: u_n = 2n, v_n = 2n + 1) and the free one of `matrices`:
  /// full_to_free[d] is −1 where d is fixed or unused (a node inside the hole).
  std::vector<long> full_to_free;
  std::vector<long> free_to_full;
  /// Free indices of the inputs (unit forces) and outputs, as in the state-space model.
  std::vector<long> actuators;
  std::vector<modal::ModalSensor> sensors;
  std::vector<ParameterBasis> parameters;

  modal::ModalResult modes;
  lti::StateSpace state_space;

  /// What a drawing of the block's modes needs (study/mode_shapes.h): the solid flag of every
  /// element and its actuator and sensor nodes.
  std::vector<bool> block_solid;
  int block_actuator_node = -1, block_sensor_node = -1;

  /// Mechanisms (thesis B §5.2): the linearized ERLS model (M, C, K, S, mesh, configuration) the
  /// matrices above come from, and the poles of M z'' + C z' + K z = 0 (Rayleigh damping, gravity
  /// and springs included; ascending |Im|). For a mechanism `matrices.C` is the (non-symmetric)
  /// ERLS damping matrix, the state space is the physical first-order form
  /// [0 I; −M⁻¹K −M⁻¹C] with B = [0; M⁻¹ [I; Sᵀ]] (actuators) and modes are those of (K, M).
  std::shared_ptr<const mechanism::LinearizedMechanism> mechanism;
  Eigen::VectorXcd poles;

  /// The index of parameter `name` in `parameters`, or −1.
  long FindParameter(const std::string& name) const;
  /// x0: the value of every parameter, in the order of `parameters`.
  Eigen::VectorXd ParameterValues() const;
  /// K(x), M(x), C(x) for x in the order of `parameters` (x.size() == parameters.size(); x = x0
  /// gives the matrices as assembled). C(x) is 0 × 0 where the model has no damping matrix.
  SparseMatrix Stiffness(const Eigen::VectorXd& x) const;
  SparseMatrix Mass(const Eigen::VectorXd& x) const;
  SparseMatrix Damping(const Eigen::VectorXd& x) const;
  /// H(s) of the matrices as assembled, rows `outputs` and columns `inputs` (free indices).
  /// Damping is that of C only: the modal ζ of ModalSetup (the state space's) is not in it.
  Eigen::MatrixXcd Receptance(std::complex<double> s, const std::vector<long>& outputs,
                              const std::vector<long>& inputs) const;
};

/// The values of the analysis' parameters after `overrides` (name → value) of plain parameters:
/// for a lumped network the derived parameters follow (structure::EvaluateParameters), for a
/// beam the overrides replace the element values. Throws InputError (path "parameters") for a
/// name that is not a parameter, or a derived one.
Eigen::VectorXd ParameterValues(const StructuralModel& s, const StructuralAnalysis& a,
                                const std::map<std::string, double>& overrides);

/// H(s) = (K + sC + s²M)⁻¹ restricted to rows `outputs` and columns `inputs` (free indices):
/// |outputs| × |inputs|, by one sparse LU factorization of K + sC + s²M and one solve per input.
/// An empty C (0 × 0) means no viscous damping. Throws InputError (path "receptance") for an
/// index out of range or a singular K + sC + s²M (s at an undamped eigenvalue, a rigid-body mode
/// at s = 0).
Eigen::MatrixXcd Receptance(const SparseMatrix& K, const SparseMatrix& C, const SparseMatrix& M,
                            std::complex<double> s, const std::vector<long>& outputs,
                            const std::vector<long>& inputs);

/// Assembles, solves the eigenproblem and builds the modal state-space model. A solver failure
/// comes back in `modes.status` (matrices, maps and bases are set; the state space is empty).
/// Throws InputError for an actuator or sensor on a fixed dof.
StructuralAnalysis AnalyzeStructure(const StructuralModel& s);

}  // namespace ew::model
