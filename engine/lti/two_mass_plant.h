// The double mass-spring-damper showcase of thesis A §2-6 in the modal state-space form of
// eq. (3-15): force F on mass 1, position u2 of mass 2 measured.
#pragma once

#include "lti/state_space.h"

namespace ew::lti {

/// Stiffness k(m) = f0 + f1 (m − a) + f2/2 (m − a)², f0 = 900, f1 = 700, f2 = −2000, a = 1
/// [N/m], thesis A eq. (2-14).
double TwoMassStiffness(double m);

/// Flexible-mode damping ratio that reproduces thesis A Table 5-1 ("True model" column). The text
/// (eq. (2-13), (3-5), (3-15)) reads as ζ = 0.005, which does not reproduce the table; see
/// /work/shared/FINDINGS.md and docs/validation.md.
inline constexpr double kTwoMassTableDamping = 0.02;

/// Modal model of thesis A eq. (3-15): x = [q1, q2, q1', q2'] (rigid-body and flexible modal
/// coordinates, modes η1 = [1, 1], η2 = [1, −1] of eq. (3-14), modal mass 2m),
///   A = [0 0 1 0; 0 0 0 1; 0 0 0 0; 0 −ω2² 0 −2ζω2],  B = [0; 0; 1/(2m); 1/(2m)],
///   C = [1 −1 0 0],  D = 0,
/// with ω2 = √(2k/m) (eq. (2-12)). The thesis prints +ω2² in A(4,2) (and ω1² = 0 in A(3,1)); the
/// stable oscillator needs −ω2². −2ζω2 equals −2c/m of eq. (3-15) for c = ζ√(2mk) (eq. (2-13)).
/// The transfer function is eq. (2-11) with c/k = 2ζ/ω2. The rigid-body mode is undamped (a double
/// integrator). Throws ew::InputError unless m > 0, k(m) > 0 and ζ ≥ 0.
StateSpace TwoMassPlant(double m, double zeta_flex = kTwoMassTableDamping);

}  // namespace ew::lti
