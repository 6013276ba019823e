// The physical parameters of a flexible-link mechanism and the derivatives of its linearized
// matrices with respect to them (thesis B eq. (5.14), (5.17)): what model updating corrects.
//
// The linearized M, C, K of eq. (5.10) are linear in every parameter listed here at a fixed
// configuration q_e (which depends on the geometry only): M in ρA, the joint masses and
// inertias; K in E (through E·A and E·J), in the masses (the gravity stiffness −d(SᵀMe g)/dq) and
// in the spring rates k (tangent stiffness and preload T = k(ℓ − ℓ0)); C = αMe + βKe in all of them.
// So ∂M/∂p is the M of the mechanism with that parameter at 1 and every other one at 0 (exact,
// no finite difference), and M(p) = Σ p ∂M/∂p.
//
// Names: "links[<link>].rhoA" (kg/m), "links[<link>].E" (Pa), "joints[<joint>].mass" (kg, moving
// joints only: a ground joint's mass does not enter), "joints[<joint>].inertia" (kg·m², on the
// link end of Joint::inertia_link), "springs[<i>].k" (N/m).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "mechanism/mechanism.h"

namespace ew::mechanism {

struct ParameterDerivative {
  std::string name;
  double value = 0.0;           // the value in the spec
  Eigen::MatrixXd dM, dC, dK;   // n × n, per unit of the parameter
  double dmass = 0.0;           // ∂(total mass)/∂p (kg per unit)
};

/// All parameters above, in the order links (rhoA, E), joints (mass, inertia), springs (k).
/// Throws InputError naming `path` where the spec cannot be linearized (as Linearize).
std::vector<ParameterDerivative> ParameterDerivatives(const MechanismSpec& spec,
                                                      const std::string& path = "model.mechanism");

/// The spec with parameter `name` set to `value` (for checks against a new linearization).
/// Throws InputError naming `path` for an unknown parameter name.
MechanismSpec WithParameter(MechanismSpec spec, const std::string& name, double value,
                            const std::string& path = "parameters");

}  // namespace ew::mechanism
