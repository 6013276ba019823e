// Euler–Bernoulli beams in bending: 2 dofs per node (deflection w, rotation θ), cubic Hermite
// elements with the consistent mass matrix, lumped masses, rotational inertias and springs at
// nodes, and free / pinned / clamped nodes. Thesis B §4.3.1, eq. (4.27) and the element matrices
// M_i, K_i printed after eq. (4.28).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "structure/assembled_model.h"

namespace ew::structure {

struct BeamElement {
  double length = 1.0;  // m
  double rhoA = 1.0;    // linear mass density ρA (kg/m)
  double EJ = 1.0;      // bending stiffness E·J (N·m²)
};

enum class BeamSupport { kFree, kPinned, kClamped };  // pinned: w = 0; clamped: w = θ = 0

struct BeamNodeSupport {
  int node = 0;
  BeamSupport kind = BeamSupport::kClamped;
};

struct BeamNodeMass {
  int node = 0;
  double mass = 0.0;                // kg, on w
  double rotational_inertia = 0.0;  // kg·m², on θ
};

struct BeamNodeSpring {
  int node = 0;
  double translational = 0.0;  // N/m to ground, on w
  double rotational = 0.0;     // N·m/rad to ground, on θ
};

/// Nodes 0 … elements.size() along the beam; element e joins nodes e and e+1. Full dof numbering:
/// w_i = 2i, θ_i = 2i + 1. Thesis B numbers its dofs from the free end: put node 0 there.
struct BeamModel {
  std::vector<BeamElement> elements;
  std::vector<BeamNodeSupport> supports;
  std::vector<BeamNodeMass> masses;
  std::vector<BeamNodeSpring> springs;

  int nodes() const { return static_cast<int>(elements.size()) + 1; }
  /// Throws ew::InputError naming `prefix.elements[1].EJ` etc. for non-positive lengths or
  /// properties, negative lumped values and node indices out of range.
  void Validate(const std::string& prefix) const;
};

/// Element matrices in local dofs (w_a, θ_a, w_b, θ_b): M = ρA l/420 [156 22l 54 −13l; …],
/// K = EJ/l³ [12 6l −12 6l; …] (thesis B, the M_i, K_i after eq. (4.28)).
Eigen::Matrix4d BeamElementMass(const BeamElement& e);
Eigen::Matrix4d BeamElementStiffness(const BeamElement& e);

/// Assembled and constrained matrices; mass = Σ ρA l + lumped masses.
AssembledModel AssembleBeam(const BeamModel& beam);

/// The affine parameterization of thesis B eq. (4.9) for a beam: M = M_lumped + Σ_e ρA_e M_e,
/// K = K_lumped + Σ_e EJ_e K_e, with M_e, K_e the contribution of element e per unit ρA and per
/// unit EJ, in the constrained numbering (thesis B: the M_i, K_i printed after eq. (4.28)).
struct BeamElementBasis {
  std::vector<Eigen::MatrixXd> M;  // one n_free × n_free matrix per element
  std::vector<Eigen::MatrixXd> K;
};
BeamElementBasis BeamElementMatrices(const BeamModel& beam);

/// Thesis B §4.3.1: three equal elements, ρA = 1.4 kg/m, EJ = 27 N·m², node 0 free, node 3
/// clamped. FINDINGS.md: the printed M0, K0 of eq. (4.27) need element length l = 3 m (the text
/// says 1 m), so that is the default.
BeamModel ThesisBCantilever(double element_length = 3.0);

}  // namespace ew::structure
