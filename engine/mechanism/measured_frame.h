// Measured mode shapes of a flexible-link mechanism brought into the coordinates of its
// linearized ERLS model (thesis B §5.3.2, eq. (5.11)–(5.13), and the expansion of §5.5.2).
//
// A sensor measures the displacement of a point of a link along a direction of the physical frame
// (the link's own frame in the static configuration q_e, figure 5.4) or of the global frame. In
// the global frame the absolute nodal displacement of the vibrating mechanism is db = Θ(q_e) η̄
// (eq. (5.11)); the linearized model describes the same motion by z = [u_in; Δq] (eq. (5.12)),
// where Δq moves the ERLS so that the zeroed elastic dofs u_0 stay 0. To first order, with
// r(q_e + Δq) − r̄(q_e) = S Δq, eq. (5.13) is db = u + S Δq with u_0 = 0, i.e. eq. (5.7):
//   db = T z,   T = [I S_in; 0 S_0]  (rows: the free nodal dofs, the zeroed ones last),
// so Δq = S_0⁻¹ db_0 and u_in = db_in − S_in Δq (ModelFromNodal).
//
// Sensors see only translations at a few points. Channel c is one row φ_c over the nodal dofs:
// the beam shape functions N(ξ) of the element holding the point (axial: linear; transverse:
// Hermite cubics with θ = dv/dx) in the element frame, projected on the sensor direction, which
// carries Θ(q_e). The measured vector y = Φ db = Φ T z is then fitted by least squares over z
// (§5.5.2: the unmeasured rotations are estimated and measurement noise is smoothed); since T is
// square and invertible this is the same as fitting db and transforming it by (5.7).
//
// Channel names (the dofs of a measurement file, engine/update/measurements.h):
//   "<link>:<s>:X"  displacement along the link at s metres from its first joint (a → b)
//   "<link>:<s>:Y"  normal to the link (X turned by +90°), both in the physical frame at q_e
//   "<link>:<s>:x", "<link>:<s>:y"   the same point in the global frame
//   a nodal dof name of the model ("B.x", "coupler#1.th", "crank@A.th"): that global nodal dof
//     (a rotation such as the motor encoder's "crank@A.th" is the absolute rotation, not Δq).
// "q:<link>" is refused: the ERLS coordinate is not a physical quantity.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "mechanism/mechanism.h"

namespace ew::mechanism {

struct Channel {
  std::string name;
  int link = -1;         // a point of a link, or −1 for a nodal dof
  double s = 0.0;        // distance from the link's joint a (m)
  char direction = 'Y';  // 'X', 'Y' (link frame at q_e), 'x', 'y' (global)
  long nodal = -1;       // full nodal dof number for a nodal-dof channel
};

/// Reads a channel name (above). Throws InputError at `where` for an unknown link or dof, a
/// position outside the link, an unknown direction, a fixed dof or an ERLS coordinate.
Channel ParseChannel(const MechanismSpec& spec, const LinearizedMechanism& lin, const std::string& name,
                     const std::string& where);

/// φ_c (1 × n_b, nodal dofs in the global frame, fixed ones included): measured value = φ_c · db.
Eigen::RowVectorXd ChannelRow(const LinearizedMechanism& lin, const Channel& c);

/// T of eq. (5.7) (n_b × n): the nodal displacements db = T z of the model coordinates z; the rows
/// of fixed dofs are 0.
Eigen::MatrixXd NodalFromModel(const LinearizedMechanism& lin);

/// Eq. (5.13) to first order: z = [db_in − S_in Δq; Δq] with Δq = S_0⁻¹ db_0 (db: n_b nodal dofs
/// in the global frame; its fixed entries are ignored).
Eigen::VectorXd ModelFromNodal(const LinearizedMechanism& lin, const Eigen::VectorXd& db);

/// The least-squares map from measured channels to model coordinates: z = fit · y.
struct ChannelFit {
  Eigen::MatrixXd observe;  // Φ T: channels × n (model coordinates → channels)
  Eigen::MatrixXd fit;      // n × channels, (Φ T)† when rank = n
  long rank = 0;
};
/// Throws InputError at `where` when the channels do not determine all n model coordinates
/// (naming how many they determine).
///
/// `inextensible`: the fit assumes links that do not stretch (the axial elongation of every
/// element is 0, one linear constraint each): z = N w over the null space N of those rows. A few
/// transverse sensors then determine the shape (thesis B figure 5.5 has 2 axial readings of 21,
/// which cannot determine the axial dofs of 9 elements otherwise), and reading noise no longer
/// enters the axial stiffness E·A/l, 4 orders above the bending one (E·J/l³), where it swamps the
/// energy terms of eq. (5.20). The true modes stretch a little, so exact data are then fitted
/// with a small error (docs/validation_notes/updating_fourbar.md).
ChannelFit FitChannels(const LinearizedMechanism& lin, const std::vector<Channel>& channels, const std::string& where,
                       bool inextensible = false);

}  // namespace ew::mechanism
