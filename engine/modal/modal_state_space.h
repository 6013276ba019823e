// Modal state-space models (thesis A eq. (3-4), (3-5), (3-7)):
//   x = [η; η'],  A = [0 I; −diag(ω²) −2 diag(ζ_r ω_r)],  B = [0; μ⁻¹ Φᵀ L],
//   C = [S_qᵀ Φ  S_q̇ᵀ Φ],  D = 0,
// with μ = diag(Φᵀ M Φ) the modal masses (1 for mass-normalized modes).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "lti/state_space.h"
#include "modal/modal_analysis.h"

namespace ew::modal {

/// A set of k modes: Φ (n × k), ω (rad/s), modal masses μ_r = φ_rᵀ M φ_r.
struct ModalBasis {
  Eigen::MatrixXd modes;
  Eigen::VectorXd omega;
  Eigen::VectorXd modal_mass;
  long size() const { return modes.cols(); }
};

/// Mass-normalized basis of a modal analysis (μ = 1).
ModalBasis BasisFromResult(const ModalResult& result);
/// The same modes scaled so that their first significant entry is 1 (μ_r changes accordingly):
/// the scaling in which thesis A writes eq. (3-14) and (3-15). The input–output behaviour is the
/// same as with mass-normalized modes; only the state coordinates are scaled.
ModalBasis ScaleFirstEntryToOne(const ModalBasis& basis);

enum class SensorKind { kDisplacement, kVelocity };

struct ModalSensor {
  long dof = 0;  // free-dof index
  SensorKind kind = SensorKind::kDisplacement;
};

/// Input matrix L (n × m) with a unit force on each listed free dof.
Eigen::MatrixXd UnitForces(long n, const std::vector<long>& dofs);

/// Eq. (3-4)/(3-5)/(3-7). `zeta` has one entry per mode, or a single entry for all modes; rigid-body
/// modes (ω = 0) get no damping whatever ζ says, since 2ζω = 0. Throws ew::InputError for shape
/// mismatches and dof indices out of range.
lti::StateSpace BuildModalStateSpace(const ModalBasis& basis, const Eigen::VectorXd& zeta,
                                     const Eigen::MatrixXd& L,
                                     const std::vector<ModalSensor>& sensors);

/// Modal damping ratios of a physical damping matrix D: ζ_r = φ_rᵀ D φ_r / (2 μ_r ω_r), the
/// diagonal of thesis A eq. (3-3) read as eq. (3-5); 0 for rigid-body modes.
Eigen::VectorXd ModalDampingRatios(const ModalBasis& basis, const Eigen::MatrixXd& D);

}  // namespace ew::modal
