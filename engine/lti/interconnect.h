// Interconnections of state-space models (series, parallel, feedback) and transmission zeros.
// All functions are MIMO-capable, validate their arguments (ew::InputError naming the argument)
// and return a realization whose state is the concatenation [x_first; x_second].
#pragma once

#include <Eigen/Dense>
#include <string>

#include "lti/state_space.h"

namespace ew::lti {

/// y = second(first(u)): `first` drives `second` (transfer matrix G2·G1). Requires
/// second.inputs() == first.outputs().
StateSpace Series(const StateSpace& first, const StateSpace& second);

/// y = G1 u + G2 u (same inputs and outputs).
StateSpace Parallel(const StateSpace& g1, const StateSpace& g2);

/// Negative feedback y = G e, e = u − H y: transfer (I + G H)⁻¹ G. Throws ew::InputError if the
/// loop is not well posed (I + D_G D_H singular), because then no proper closed loop exists.
StateSpace Feedback(const StateSpace& g, const StateSpace& h);

/// Negative unity feedback y = G (u − y): (I + G)⁻¹ G. G must be square.
StateSpace Feedback(const StateSpace& g);

/// A static gain (zero states) as a model: y = K u.
StateSpace StaticGain(const Eigen::MatrixXd& k);

/// Scales the outputs: y = k · G u.
StateSpace Scale(const StateSpace& g, double k);

/// Transmission (invariant) zeros of a SISO model: the finite generalized eigenvalues of the
/// Rosenbrock pencil ([A B; C D], [I 0; 0 0]). Eigenvalues whose |β| ≤ 1e-10 · |α|-scale are
/// infinite and dropped. Uncontrollable or unobservable modes of a non-minimal realization
/// appear as zeros (they are invariant zeros of the realization).
Eigen::VectorXcd TransmissionZeros(const StateSpace& sys);

/// Minimal realization: removes uncontrollable, then unobservable states by orthogonal staircase
/// reductions (controllability/observability Hessenberg forms). A direction counts as reachable
/// when its singular value exceeds `tolerance` · max(1, ‖[A B; C D]‖). The transfer function is
/// unchanged; near-cancellations weaker than the tolerance are kept.
StateSpace MinimalRealization(const StateSpace& sys, double tolerance = 1e-10);

}  // namespace ew::lti
