// Lumped networks and Euler–Bernoulli beams against thesis A §2-6/§3-4 and thesis B §4.3.1, §7.4.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "modal/modal_analysis.h"
#include "structure/beam.h"
#include "structure/lumped.h"

namespace ew::structure {
namespace {

TEST(Lumped, TwoMassMatricesOfEq313) {
  const double m = 0.7, c = 0.3;
  LumpedMatrices mats = AssembleLumped(TwoMassSystem(m, c));
  const double k = 900 + 700 * (m - 1) - 1000 * (m - 1) * (m - 1);  // eq. (2-14)
  Eigen::Matrix2d K, C;
  K << k, -k, -k, k;
  C << c, -c, -c, c;
  EXPECT_TRUE(mats.M.isApprox(m * Eigen::Matrix2d::Identity()));
  EXPECT_TRUE(mats.K.isApprox(K));
  EXPECT_TRUE(mats.C.isApprox(C));
  EXPECT_DOUBLE_EQ(mats.total_mass, 2 * m);
  // Overriding m re-evaluates k(m).
  LumpedMatrices at1 = AssembleLumped(TwoMassSystem(), {{"m", 1.0}});
  EXPECT_DOUBLE_EQ(at1.K(0, 0), 900.0);
}

TEST(Lumped, RejectsBadInputWithItsPath) {
  LumpedNetwork net = TwoMassSystem();
  net.springs[0].j = 7;
  try {
    net.Validate("model");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "model.springs[0].j: expected a mass index in [0, 1] or ground, got 7");
  }
  LumpedNetwork neg = ThesisBTable71();
  neg.masses[3].mass = LumpedValue::Of(-2);
  EXPECT_THROW(neg.Validate("model"), InputError);
  EXPECT_THROW(AssembleLumped(TwoMassSystem(), {{"k", 3.0}}), InputError);  // derived parameter
}

// Thesis A eq. (2-15): maximizing ω1(m) = √(2k(m)/m) over m gives m ≈ 0.894 kg, k ≈ 815 N/m,
// ω1 ≈ 42.7 rad/s. Golden-section search on the eigenvalues of the assembled network.
TEST(Lumped, TwoMassOptimumOfEq215) {
  const LumpedNetwork net = TwoMassSystem();
  auto omega1 = [&](double m) {
    LumpedMatrices mats = AssembleLumped(net, {{"m", m}});
    modal::ModalResult r = modal::ComputeModes(mats.K, mats.M, {.num_modes = 2});
    EXPECT_NEAR(r.omega(1), std::sqrt(2 * mats.K(0, 0) / m), 1e-9 * r.omega(1));  // eq. (2-12)
    EXPECT_LT(std::fabs(r.eigenvalues(0)), 1e-9 * r.eigenvalues(1));  // rigid-body mode
    return r.omega(1);
  };
  double a = 0.35, b = 1.4;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    (omega1(x1) > omega1(x2) ? b : a) = (omega1(x1) > omega1(x2) ? x2 : x1);
  }
  const double m_opt = (a + b) / 2;
  const double k_opt = AssembleLumped(net, {{"m", m_opt}}).K(0, 0);
  EXPECT_NEAR(m_opt, std::sqrt(0.8), 1e-6);  // d(k/m)/dm = 0  ⇔  m² = 0.8
  EXPECT_NEAR(m_opt, 0.894, 0.0005);
  EXPECT_NEAR(k_opt, 815, 0.5);
  EXPECT_NEAR(omega1(m_opt), 42.7, 0.05);
}

// Thesis B Table 7.2: the 5-dof chain of Table 7.1 numbered as printed.
TEST(Lumped, FiveDofChainFrequenciesOfTable72) {
  LumpedMatrices mats = AssembleLumped(ThesisBTable71());
  modal::ModalResult r = modal::ComputeModes(mats.K, mats.M, {.num_modes = 5});
  ASSERT_TRUE(r.ok());
  const double f[5] = {22.28, 32.61, 42.92, 52.71, 64.57};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(r.omega(i) / (2 * M_PI), f[i], 0.005) << "mode " << i + 1;  // printed to 0.01 Hz
  // Shapes of Table 7.2, normalized to the largest entry = 1 as printed.
  const double u[5][5] = {{0.244, 0.460, 1.000, 0.673, 0.358},
                          {-0.222, -0.337, -0.417, 1.000, 0.737},
                          {0.983, 1.000, -0.218, 0.060, 0.094},
                          {-0.019, -0.008, 0.025, -0.235, 1.000},
                          {1.000, -0.482, 0.032, -0.004, 0.003}};
  for (int i = 0; i < 5; ++i) {
    Eigen::VectorXd phi = r.modes.col(i);
    Eigen::Index imax;
    phi.cwiseAbs().maxCoeff(&imax);
    phi /= phi(imax);
    for (int d = 0; d < 5; ++d)
      EXPECT_NEAR(phi(d), u[i][d], 0.0015) << "mode " << i + 1 << " dof " << d + 1;
  }
  EXPECT_NEAR(mats.total_mass, 1.34 + 2.61 + 8.21 + 5.12 + 1.73, 1e-12);
  // Table 3.4 is the same system numbered in reverse: same frequencies.
  LumpedMatrices rev = AssembleLumped(ThesisBTable34());
  modal::ModalResult rr = modal::ComputeModes(rev.K, rev.M, {.num_modes = 5});
  EXPECT_LT((rr.omega - r.omega).norm(), 1e-9 * r.omega.norm());
}

// Thesis B Tables 2.2 / 3.1 are one system; its modes 4 and 5 are Table 3.3's "Original system"
// columns (52.44 Hz with u1 = 1, 64.36 Hz with u5 = 1).
TEST(Lumped, Table22SystemGivesTable33OriginalColumns) {
  LumpedMatrices mats = AssembleLumped(ThesisBTable22());
  modal::ModalResult r = modal::ComputeModes(mats.K, mats.M, {.num_modes = 5});
  EXPECT_NEAR(r.omega(3) / (2 * M_PI), 52.44, 0.005);
  EXPECT_NEAR(r.omega(4) / (2 * M_PI), 64.36, 0.005);
  const double h1[5] = {1.0000, -0.2410, 0.0259, -0.0079, -0.0205};
  const double h2[5] = {0.0028, -0.0042, 0.0341, -0.4954, 1.0000};
  for (int d = 0; d < 5; ++d) {
    EXPECT_NEAR(r.modes(d, 3) / r.modes(0, 3), h1[d], 0.5e-4 * 1.0001) << "h = 1, dof " << d + 1;
    EXPECT_NEAR(r.modes(d, 4) / r.modes(4, 4), h2[d], 0.5e-4 * 1.0001) << "h = 2, dof " << d + 1;
  }
}

TEST(Beam, ThesisBCantileverMatricesOfEq427) {
  AssembledModel fe = AssembleBeam(ThesisBCantilever());
  Eigen::MatrixXd M0(6, 6), K0(6, 6);
  M0 << 1.56, 0.66, 0.54, -0.39, 0, 0,
        0.66, 0.36, 0.39, -0.27, 0, 0,
        0.54, 0.39, 3.12, 0, 0.54, -0.39,
        -0.39, -0.27, 0, 0.72, 0.39, -0.27,
        0, 0, 0.54, 0.39, 3.12, 0,
        0, 0, -0.39, -0.27, 0, 0.72;
  K0 << 12, 18, -12, 18, 0, 0,
        18, 36, -18, 18, 0, 0,
        -12, -18, 24, 0, -12, 18,
        18, 18, 0, 72, -18, 18,
        0, 0, -12, -18, 24, 0,
        0, 0, 18, 18, 0, 72;
  // With l = 3 m, ρA = 1.4, EJ = 27 the printed entries are exact (FINDINGS.md).
  EXPECT_LT((Eigen::MatrixXd(fe.M) - M0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((Eigen::MatrixXd(fe.K) - K0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(fe.mass, 3 * 3 * 1.4, 1e-12);
  // Element matrices M_1, K_1 of the text: l/420 [156 22l 54 −13l; …], 1/l³ [12 6l −12 6l; …].
  const BeamElement unit{2.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(BeamElementMass(unit)(0, 3), -2.0 / 420 * 13 * 2);
  EXPECT_DOUBLE_EQ(BeamElementStiffness(unit)(1, 3), 2 * 2 * 2 / 8.0);
}

TEST(Beam, ThesisBTable42FirstColumn) {
  AssembledModel fe = AssembleBeam(ThesisBCantilever());
  modal::ModalResult r = modal::ComputeModes(fe.K, fe.M, {.num_modes = 6});
  ASSERT_TRUE(r.ok());
  const double lambda[6] = {3.6346e-2, 1.4365e0, 1.1470e1, 5.8167e1, 2.0602e2, 8.1884e2};
  for (int i = 0; i < 6; ++i)  // five significant digits printed
    EXPECT_NEAR(r.eigenvalues(i), lambda[i], 0.5e-4 * lambda[i] * 1.0001) << "eigenvalue " << i + 1;
}

// Thesis B Table 4.1 modifications (ρA_3 + 0.8043, EJ_1 + 0.8227, EJ_2 + 0.6334, EJ_3 + 9.3940,
// element 1 at the free end) give eq. (4.29) and Table 4.2's third column. That column prints the
// first eigenvalue as 4.6117·10², a misprint for 10⁻²: its relative error to μ1 = 0.05 is the
// printed 7.7666 %.
TEST(Beam, ThesisBTable42ThirdColumnFromTable41) {
  BeamModel b = ThesisBCantilever();
  b.elements[2].rhoA += 0.8043;
  b.elements[0].EJ += 0.8227;
  b.elements[1].EJ += 0.6334;
  b.elements[2].EJ += 9.3940;
  AssembledModel fe = AssembleBeam(b);
  Eigen::MatrixXd M(fe.M), K(fe.K);
  // Eq. (4.29), 4 decimals printed; the modifications themselves are rounded to 4 decimals, so
  // allow 2e-4.
  EXPECT_NEAR(M(4, 4), 4.0162, 2e-4);
  EXPECT_NEAR(M(4, 5), 0.3792, 2e-4);
  EXPECT_NEAR(K(0, 0), 12.3657, 2e-4);
  EXPECT_NEAR(K(2, 3), -0.1262, 2e-4);
  EXPECT_NEAR(K(4, 4), 28.4567, 2e-4);
  EXPECT_NEAR(K(5, 5), 85.3700, 2e-4);
  modal::ModalResult r = modal::ComputeModes(fe.K, fe.M, {.num_modes = 6});
  const double lambda[6] = {4.6117e-2, 1.5004, 1.1021e1, 5.6863e1, 2.0151e2, 8.3430e2};
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(r.eigenvalues(i), lambda[i], 0.5e-4 * lambda[i] * 1.0001) << "eigenvalue " << i + 1;
  EXPECT_NEAR(std::fabs(r.eigenvalues(0) - 0.05) / 0.05 * 100, 7.7666, 1e-3);
  // The per-element basis of eq. (4.9) rebuilds the same matrices.
  BeamElementBasis basis = BeamElementMatrices(b);
  Eigen::MatrixXd Msum = Eigen::MatrixXd::Zero(6, 6), Ksum = Eigen::MatrixXd::Zero(6, 6);
  for (int e = 0; e < 3; ++e) {
    Msum += b.elements[e].rhoA * basis.M[e];
    Ksum += b.elements[e].EJ * basis.K[e];
  }
  EXPECT_LT((Msum - M).norm(), 1e-12);
  EXPECT_LT((Ksum - K).norm(), 1e-12);
  // M_3 of the text (the clamped element) keeps only dofs 5, 6: l/420 [156 22l; 22l 4l²].
  EXPECT_NEAR(basis.M[2](4, 4), 3.0 / 420 * 156, 1e-12);
  EXPECT_NEAR(basis.M[2](5, 5), 3.0 / 420 * 4 * 9, 1e-12);
  EXPECT_EQ(basis.M[2].topLeftCorner(4, 4).norm(), 0.0);
}

TEST(Beam, SupportsMassesAndSprings) {
  // A simply supported uniform beam: ω1 = π² √(EJ / (ρA L⁴)); 20 elements are within 1e-5.
  BeamModel b;
  b.elements.assign(20, BeamElement{0.05, 2.0, 3.0});
  b.supports = {{0, BeamSupport::kPinned}, {20, BeamSupport::kPinned}};
  AssembledModel fe = AssembleBeam(b);
  EXPECT_EQ(fe.size(), 42 - 2);
  modal::ModalResult r = modal::ComputeModes(fe.K, fe.M, {.num_modes = 1});
  EXPECT_NEAR(r.omega(0), M_PI * M_PI * std::sqrt(3.0 / 2.0), 1e-5 * r.omega(0));
  // A tip mass on a light cantilever: ω² = (3EJ/L³) / (m + 33/140 ρA L) (Rayleigh). The beam's
  // mass is 1e-6 of the tip mass, which makes M ill-conditioned (≈1e-10 rotational entries), so
  // the dense solve is good to ~1e-7 here, not to round-off.
  BeamModel c;
  c.elements.assign(4, BeamElement{0.25, 2e-6, 5.0});
  c.supports = {{0, BeamSupport::kClamped}};
  c.masses = {{4, 2.0, 0.0}};
  AssembledModel fc = AssembleBeam(c);
  modal::ModalResult rc = modal::ComputeModes(fc.K, fc.M, {.num_modes = 1});
  EXPECT_NEAR(rc.omega(0), std::sqrt(3 * 5.0 / (2.0 + 33.0 / 140 * 2e-6)), 1e-6 * rc.omega(0));
  EXPECT_NEAR(fc.mass, 2.0 + 2e-6, 1e-12);
  // A free-free beam on a translational spring: one rigid rotation remains (λ ≈ 0).
  BeamModel d;
  d.elements.assign(2, BeamElement{1.0, 1.0, 1.0});
  d.springs = {{1, 10.0, 0.0}};
  d.masses = {{0, 0.0, 0.0}};
  modal::ModalResult rd =
      modal::ComputeModes(AssembleBeam(d).K, AssembleBeam(d).M, {.num_modes = 2});
  EXPECT_NEAR(rd.eigenvalues(0), 0.0, 1e-9);
  EXPECT_GT(rd.eigenvalues(1), 1.0);
  BeamModel bad = b;
  bad.elements[3].EJ = -1;
  EXPECT_THROW(AssembleBeam(bad), InputError);
}

}  // namespace
}  // namespace ew::structure
