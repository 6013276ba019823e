// ν-gap of models with a rigid-body mode far below their flexible modes (the block with a hole of
// thesis A §6-4: |G| = 1/(m ω²) crosses 1 near 0.04 rad/s, its flexible modes start at 1.5e4
// rad/s). For two double integrators g_i/s², κ(ω) = |g1 − g2| u / √((1 + g1²u²)(1 + g2²u²)) with
// u = 1/ω², whose maximum over u (at u = 1/√(g1 g2)) is δν = |g1 − g2| / (g1 + g2).
#include <gtest/gtest.h>

#include <cmath>

#include "lti/nu_gap.h"

namespace ew::lti {
namespace {

// Rigid-body mode with residue g plus one flexible mode (ω, ζ, residue r): modal form (3-4).
StateSpace RigidPlusFlexible(double g, double omega, double zeta, double r) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(4, 4);
  s.A(0, 2) = s.A(1, 3) = 1.0;
  s.A(3, 1) = -omega * omega;
  s.A(3, 3) = -2 * zeta * omega;
  s.B = Eigen::MatrixXd::Zero(4, 1);
  s.B(2, 0) = std::sqrt(g);
  s.B(3, 0) = std::sqrt(r);
  s.C = Eigen::MatrixXd::Zero(1, 4);
  s.C(0, 0) = std::sqrt(g);
  s.C(0, 1) = std::sqrt(r);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

TEST(NuGapRigidBody, LowFrequencyPeakOfTheRigidBodyResidueIsFound) {
  const double g1 = 1.0 / 737.1, g2 = 1.0 / 740.0;  // 1/mass of two block samples
  const NuGapResult r =
      NuGap(RigidPlusFlexible(g1, 1.5e4, 0.005, g1), RigidPlusFlexible(g2, 1.5e4, 0.005, g1));
  ASSERT_TRUE(r.winding_condition) << r.message;
  EXPECT_NEAR(r.gap, (g1 - g2) / (g1 + g2), 1e-6 * (g1 - g2) / (g1 + g2));
  EXPECT_NEAR(r.peak_frequency, std::pow(g1 * g2, 0.25), 1e-3 * std::pow(g1 * g2, 0.25));
}

TEST(NuGapRigidBody, PureDoubleIntegratorsOfTheTwoMassSizeAgreeToo) {
  // 2-mass rigid-body residue 1/(2m): the peak lies near 1 rad/s, already inside the default grid.
  const double g1 = 1.0 / 0.7, g2 = 1.0 / 0.9;
  // The flexible mode (same in both, residue 0.1 g1 at 40 rad/s) adds 1e-4 of the rigid-body
  // response near the peak, hence the 1e-3 relative tolerance.
  const NuGapResult r =
      NuGap(RigidPlusFlexible(g1, 40, 0.02, 0.1 * g1), RigidPlusFlexible(g2, 40, 0.02, 0.1 * g1));
  ASSERT_TRUE(r.winding_condition) << r.message;
  EXPECT_NEAR(r.gap, (g1 - g2) / (g1 + g2), 1e-3 * (g1 - g2) / (g1 + g2));
}

}  // namespace
}  // namespace ew::lti
