// Modal state-space models (thesis A eq. (3-4), (3-5), (3-7)) on the 2-mass system of §3-4.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/input_error.h"
#include "modal/modal_state_space.h"
#include "structure/block_with_hole.h"
#include "structure/lumped.h"

namespace ew::modal {
namespace {

std::complex<double> Evaluate(const lti::StateSpace& s, std::complex<double> p) {
  const long n = s.states();
  Eigen::MatrixXcd X = p * Eigen::MatrixXcd::Identity(n, n) - s.A.cast<std::complex<double>>();
  return (s.C.cast<std::complex<double>>() *
          X.partialPivLu().solve(s.B.cast<std::complex<double>>()))(0, 0);
}

struct TwoMass {
  double m = 0.8944, zeta = 0.005, k = 0, c = 0, w1 = 0;
  structure::LumpedMatrices mats;
  ModalResult modes;
  TwoMass() {
    k = 900 + 700 * (m - 1) - 1000 * (m - 1) * (m - 1);  // eq. (2-14)
    c = zeta * std::sqrt(2 * m * k);                     // eq. (2-13)
    w1 = std::sqrt(2 * k / m);                           // eq. (2-12)
    mats = structure::AssembleLumped(structure::TwoMassSystem(m, c));
    modes = ComputeModes(mats.K, mats.M, {.num_modes = 2});
  }
};

TEST(ModalStateSpace, TwoMassModalFormOfEq315) {
  TwoMass t;
  ASSERT_TRUE(t.modes.ok());
  EXPECT_EQ(t.modes.omega(0), 0.0);
  EXPECT_NEAR(t.modes.omega(1), t.w1, 1e-12 * t.w1);
  // Modes of eq. (3-14), scaled as the thesis writes them: η1 = [1 1], η2 = [1 −1], M̃ = 2m.
  ModalBasis basis = ScaleFirstEntryToOne(BasisFromResult(t.modes));
  EXPECT_TRUE(basis.modes.isApprox((Eigen::Matrix2d() << 1, 1, 1, -1).finished()));
  EXPECT_NEAR(basis.modal_mass(0), 2 * t.m, 1e-12);
  EXPECT_NEAR(basis.modal_mass(1), 2 * t.m, 1e-12);
  // ζ of the flexible mode from the physical damper: C̃ = diag(0, 4c) ⇒ ζ = c/(m ω1), eq. (2-13).
  Eigen::VectorXd zeta = ModalDampingRatios(basis, t.mats.C);
  EXPECT_EQ(zeta(0), 0.0);
  EXPECT_NEAR(zeta(1), t.zeta, 1e-12);
  lti::StateSpace s = BuildModalStateSpace(basis, zeta, UnitForces(2, {0}), {{1}});
  // Eq. (3-15). The thesis prints +ω2² in A(4,2); a stable oscillator needs −ω1² (FINDINGS.md),
  // and A(3,1) = −ω_rigid² = 0.
  Eigen::Matrix4d A;
  A << 0, 0, 1, 0,
       0, 0, 0, 1,
       0, 0, 0, 0,
       0, -t.w1 * t.w1, 0, -2 * t.c / t.m;
  EXPECT_LT((s.A - A).norm(), 1e-10 * A.norm());
  EXPECT_TRUE(s.B.isApprox((Eigen::Vector4d() << 0, 0, 1 / (2 * t.m), 1 / (2 * t.m)).finished()));
  EXPECT_TRUE(s.C.isApprox((Eigen::RowVector4d() << 1, -1, 0, 0).finished()));
  EXPECT_TRUE(s.D.isZero());
}

TEST(ModalStateSpace, MassNormalizedModelHasTheTransferFunctionOfEq211) {
  TwoMass t;
  ModalBasis basis = BasisFromResult(t.modes);
  Eigen::VectorXd zeta = Eigen::VectorXd::Constant(1, t.zeta);  // one ζ for all modes
  lti::StateSpace pos = BuildModalStateSpace(basis, zeta, UnitForces(2, {0}), {{1}});
  lti::StateSpace vel =
      BuildModalStateSpace(basis, zeta, UnitForces(2, {0}), {{1, SensorKind::kVelocity}});
  for (double w : {0.3, 10.0, 42.0, 42.69, 300.0}) {
    const std::complex<double> s(0, w);
    // Eq. (2-11): G(s) = 1/(2m) (c/k s + 1) / (s² ((s/ω1)² + 2ζ s/ω1 + 1)).
    const std::complex<double> G = 1 / (2 * t.m) * (t.c / t.k * s + 1.0) /
                                   (s * s * ((s / t.w1) * (s / t.w1) + 2 * t.zeta * s / t.w1 + 1.0));
    EXPECT_LT(std::abs(Evaluate(pos, s) - G), 1e-9 * std::abs(G)) << "w = " << w;
    EXPECT_LT(std::abs(Evaluate(vel, s) - s * G), 1e-9 * std::abs(s * G)) << "w = " << w;
  }
  EXPECT_EQ(pos.C.rightCols(2).norm(), 0.0);  // eq. (3-7): S_q̇ = 0 for a position sensor
  EXPECT_EQ(vel.C.leftCols(2).norm(), 0.0);
}

TEST(ModalStateSpace, BlockActuatorToSensor) {
  structure::BlockWithHoleSpec spec;
  spec.nx = 21;
  spec.ny = 41;
  spec.Hy_percent = 20;
  structure::BlockWithHoleModel m = structure::BuildBlockWithHole(spec);
  ModalResult r = ComputeModes(m.fe.K, m.fe.M, {.num_modes = 4});
  ASSERT_TRUE(r.ok());
  lti::StateSpace s = BuildModalStateSpace(BasisFromResult(r), Eigen::VectorXd::Constant(1, 0.005),
                                           UnitForces(m.fe.size(), {m.actuator_dof}),
                                           {{m.sensor_dof}});
  s.Validate("sys");
  EXPECT_EQ(s.states(), 8);
  // Low-frequency asymptote: the rigid-body mode alone, 1/(mass · s²) (φ = 1/√mass everywhere).
  const double w = 1.0;
  const std::complex<double> g = Evaluate(s, {0, w});
  EXPECT_NEAR(g.real(), -1 / (m.fe.mass * w * w), 1e-6 / (m.fe.mass * w * w));
  EXPECT_THROW(BuildModalStateSpace(BasisFromResult(r), Eigen::VectorXd::Zero(3),
                                    UnitForces(m.fe.size(), {0}), {{0}}),
               ew::InputError);
}

}  // namespace
}  // namespace ew::modal
