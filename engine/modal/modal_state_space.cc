#include "modal/modal_state_space.h"

#include "core/input_error.h"

namespace ew::modal {

ModalBasis BasisFromResult(const ModalResult& result) {
  return {result.modes, result.omega, Eigen::VectorXd::Ones(result.modes.cols())};
}

ModalBasis ScaleFirstEntryToOne(const ModalBasis& basis) {
  ModalBasis out = basis;
  for (long r = 0; r < out.size(); ++r) {
    const double s = out.modes(FirstSignificantEntry(out.modes.col(r)), r);
    out.modes.col(r) /= s;
    out.modal_mass(r) /= s * s;
  }
  return out;
}

Eigen::MatrixXd UnitForces(long n, const std::vector<long>& dofs) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, static_cast<long>(dofs.size()));
  for (size_t j = 0; j < dofs.size(); ++j) {
    if (dofs[j] < 0 || dofs[j] >= n)
      throw InputError("actuators[" + std::to_string(j) + "]",
                       "a free dof index in [0, " + std::to_string(n - 1) + "]",
                       std::to_string(dofs[j]));
    L(dofs[j], static_cast<long>(j)) = 1.0;
  }
  return L;
}

lti::StateSpace BuildModalStateSpace(const ModalBasis& basis, const Eigen::VectorXd& zeta,
                                     const Eigen::MatrixXd& L,
                                     const std::vector<ModalSensor>& sensors) {
  const long n = basis.modes.rows(), k = basis.size();
  if (basis.omega.size() != k || basis.modal_mass.size() != k)
    throw InputError("modes", std::to_string(k) + " frequencies and modal masses",
                     std::to_string(basis.omega.size()) + " and " +
                         std::to_string(basis.modal_mass.size()));
  if (zeta.size() != 1 && zeta.size() != k)
    throw InputError("zeta", "1 or " + std::to_string(k) + " damping ratios",
                     std::to_string(zeta.size()));
  if (L.rows() != n)
    throw InputError("actuators", "an input matrix with " + std::to_string(n) + " rows",
                     std::to_string(L.rows()));
  if (sensors.empty()) throw InputError("sensors", "at least one sensor", "none");
  lti::StateSpace sys;
  sys.A = Eigen::MatrixXd::Zero(2 * k, 2 * k);
  sys.A.topRightCorner(k, k).setIdentity();
  for (long r = 0; r < k; ++r) {
    const double z = zeta.size() == 1 ? zeta(0) : zeta(r);
    sys.A(k + r, r) = -basis.omega(r) * basis.omega(r);   // −M̃⁻¹K̃ (eq. (3-4), (3-8))
    sys.A(k + r, k + r) = -2.0 * z * basis.omega(r);       // eq. (3-5)
  }
  sys.B = Eigen::MatrixXd::Zero(2 * k, L.cols());
  sys.B.bottomRows(k) = basis.modal_mass.cwiseInverse().asDiagonal() *
                        (basis.modes.transpose() * L);
  sys.C = Eigen::MatrixXd::Zero(static_cast<long>(sensors.size()), 2 * k);
  for (size_t i = 0; i < sensors.size(); ++i) {
    const long d = sensors[i].dof;
    if (d < 0 || d >= n)
      throw InputError("sensors[" + std::to_string(i) + "].dof",
                       "a free dof index in [0, " + std::to_string(n - 1) + "]",
                       std::to_string(d));
    const long offset = sensors[i].kind == SensorKind::kDisplacement ? 0 : k;  // eq. (3-7)
    sys.C.row(static_cast<long>(i)).segment(offset, k) = basis.modes.row(d);
  }
  sys.D = Eigen::MatrixXd::Zero(static_cast<long>(sensors.size()), L.cols());
  return sys;
}

Eigen::VectorXd ModalDampingRatios(const ModalBasis& basis, const Eigen::MatrixXd& D) {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(basis.size());
  for (long r = 0; r < basis.size(); ++r)
    if (basis.omega(r) > 0)
      z(r) = basis.modes.col(r).dot(D * basis.modes.col(r)) /
             (2.0 * basis.modal_mass(r) * basis.omega(r));
  return z;
}

}  // namespace ew::modal
