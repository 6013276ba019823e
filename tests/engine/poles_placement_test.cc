// Receptance partial pole placement with the free poles in LMI regions (thesis B ch. 6) on the
// 5-dof system of Table 7.1 and a cantilever beam: random self-conjugate targets assigned exactly
// (relative characteristic residuals ≤ 1e-8), free poles in a sector ∩ half-plane, checked by an
// independent route (generalized eigenvalues of the companion pencil, no M⁻¹ and no balancing);
// infeasible specifications end with ok = false and the reason.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/input_error.h"
#include "poles/pole_placement.h"
#include "poles_systems.h"

namespace ew::poles {
namespace {

using Complex = std::complex<double>;
using test::Beam;
using test::FiveDof;

// Moves the `pairs` lowest open-loop pairs to random frequencies (±20 %) and damping 5–20 %.
CVec RandomTargets(const SecondOrderSystem& s, int pairs, unsigned seed) {
  CVec ol = OpenLoopPoles(s);
  std::vector<Complex> upper;
  for (int i = 0; i < ol.size(); ++i)
    if (ol(i).imag() > 0) upper.push_back(ol(i));
  std::sort(upper.begin(), upper.end(), [](Complex a, Complex b) { return std::abs(a) < std::abs(b); });
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> df(0.8, 1.2), dz(0.05, 0.2);
  CVec t(2 * pairs);
  for (int i = 0; i < pairs; ++i) {
    const double w = std::abs(upper[i]) * df(rng), z = dz(rng);
    t(2 * i) = Complex(-z * w, w * std::sqrt(1 - z * z));
    t(2 * i + 1) = std::conj(t(2 * i));
  }
  return t;
}

// Independent check: eigenvalues of the pencil [−(C + b fᵀ) −(K + b gᵀ); I 0] − λ [M 0; 0 I].
CVec CompanionPencilPoles(const SecondOrderSystem& s, const Eigen::VectorXd& f,
                          const Eigen::VectorXd& g) {
  const int n = s.dofs();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n), E = Eigen::MatrixXd::Identity(2 * n, 2 * n);
  A.topLeftCorner(n, n) = -(s.C + s.b * f.transpose());
  A.topRightCorner(n, n) = -(s.K + s.b * g.transpose());
  A.bottomLeftCorner(n, n).setIdentity();
  E.topLeftCorner(n, n) = s.M;
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(A, E, false);
  return ges.eigenvalues();
}

void CheckPlacement(const SecondOrderSystem& s, const CVec& targets, const RegionSpec& region) {
  const PlacementResult r = PlacePoles(s, targets, region);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.free_poles.size(), 2 * s.dofs() - targets.size());
  EXPECT_LE(r.assigned_residual_max, 1e-8) << r.message;
  EXPECT_TRUE(r.free_poles_in_region);
  EXPECT_GT(r.free_pole_margin_min, 0.0);
  EXPECT_GT(r.sdp_iterations, 0);
  // Independent route: match targets among the pencil's eigenvalues, the rest in the region.
  const CVec all = CompanionPencilPoles(s, r.f, r.g);
  ASSERT_EQ(all.size(), 2 * s.dofs());
  std::vector<bool> taken(all.size(), false);
  for (int i = 0; i < targets.size(); ++i) {
    int best = -1;
    for (int j = 0; j < all.size(); ++j)
      if (!taken[j] && (best < 0 || std::abs(all(j) - targets(i)) < std::abs(all(best) - targets(i))))
        best = j;
    taken[best] = true;
    EXPECT_LE(std::abs(all(best) - targets(i)), 1e-6 * std::abs(targets(i)))
        << "target " << targets(i) << " pencil " << all(best);
  }
  for (int j = 0; j < all.size(); ++j) {
    if (taken[j]) continue;
    // The free poles of the pencil match those of the reduced matrix and lie in the region.
    double nearest = 1e300;
    for (int i = 0; i < r.free_poles.size(); ++i)
      nearest = std::min(nearest, std::abs(all(j) - r.free_poles(i)));
    EXPECT_LE(nearest, 1e-6 * std::abs(all(j))) << all(j);
    EXPECT_GT(region.Margin(all(j)), 0.0) << all(j);
  }
}

TEST(PolesPlacement, FiveDofRandomTargetsSectorAndHalfPlane) {
  const SecondOrderSystem s = FiveDof();
  RegionSpec region{{LmiRegion::Sector(0.1), LmiRegion::HalfPlane(20.0)}};
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    CheckPlacement(s, RandomTargets(s, 3, seed), region);  // p = 6, 4 free
  }
}

TEST(PolesPlacement, FiveDofTwoAssignedEightFree) {
  const SecondOrderSystem s = FiveDof();
  RegionSpec region{{LmiRegion::Sector(0.05), LmiRegion::HalfPlane(10.0)}};
  CheckPlacement(s, RandomTargets(s, 1, 7), region);
}

TEST(PolesPlacement, CantileverRandomTargetsSectorAndHalfPlane) {
  const SecondOrderSystem s = Beam();
  RegionSpec region{{LmiRegion::Sector(0.05), LmiRegion::HalfPlane(0.5)}};
  for (unsigned seed : {11u, 12u}) {
    SCOPED_TRACE(seed);
    CheckPlacement(s, RandomTargets(s, 2, seed), region);  // p = 4, 12 free
  }
}

TEST(PolesPlacement, CompleteAssignmentNeedsNoSdp) {
  const SecondOrderSystem s = FiveDof();
  const CVec t = RandomTargets(s, 5, 5);
  const PlacementResult r = PlacePoles(s, t, RegionSpec{});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.free_poles.size(), 0);
  EXPECT_LE(r.assigned_residual_max, 1e-8);
  EXPECT_EQ(r.sdp_iterations, 0);
}

TEST(PolesPlacement, MinimumNormGainIsThePseudoInverseSolution) {
  const SecondOrderSystem s = FiveDof();
  const CVec t = RandomTargets(s, 2, 9);
  const PlacementResult r = PlacePoles(s, t, RegionSpec{});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LE((r.f - r.f0).norm(), 0.0);
  EXPECT_LE(r.assigned_residual_max, 1e-8);
}

TEST(PolesPlacement, UncontrollablePoleIsAnError) {
  SecondOrderSystem s;
  s.M = Eigen::MatrixXd::Identity(2, 2);
  s.K = Eigen::Vector2d(100.0, 400.0).asDiagonal();
  s.C = 0.1 * s.M;
  s.b = Eigen::Vector2d(1.0, 0.0);
  CVec t(2);
  t << Complex(-1, 10), Complex(-1, -10);
  const PlacementResult r = PlacePoles(s, t, RegionSpec{{LmiRegion::HalfPlane(0.01)}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("uncontrollable"), std::string::npos) << r.message;
  EXPECT_LT(r.controllability.minCoeff(), 1e-12);
}

TEST(PolesPlacement, EmptyRegionIsAnError) {
  const SecondOrderSystem s = FiveDof();
  RegionSpec region{{LmiRegion::HalfPlane(10.0), LmiRegion::Disk(0.0, 1.0)}};
  const PlacementResult r = PlacePoles(s, RandomTargets(s, 3, 1), region);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("has no solution"), std::string::npos) << r.message;
}

TEST(PolesPlacement, NonSelfConjugateTargetsAreAnError) {
  const SecondOrderSystem s = FiveDof();
  CVec t(3);
  t << Complex(-10, 300), Complex(-10, -300), Complex(-5, 500);
  const PlacementResult r = PlacePoles(s, t, RegionSpec{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message,
            "targets are not self-conjugate: pole_placement.targets[2] = -5+500i has no conjugate "
            "among the targets");
}

TEST(PolesPlacement, RepeatedTargetIsAnError) {
  const SecondOrderSystem s = FiveDof();
  CVec t(2);
  t << Complex(-50, 0), Complex(-50, 0);
  const PlacementResult r = PlacePoles(s, t, RegionSpec{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("rank < p"), std::string::npos) << r.message;
}

TEST(PolesPlacement, BadSystemNamesTheField) {
  SecondOrderSystem s = FiveDof();
  s.b = Eigen::VectorXd::Zero(4);
  try {
    PlacePoles(s, CVec::Zero(0), RegionSpec{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "pole_placement.system.b: expected 5 entries, got 4");
  }
}

TEST(PolesRegions, MarginsAreDistancesToTheBoundary) {
  EXPECT_NEAR(LmiRegion::HalfPlane(1000.0).Margin(Complex(-1500, 7)), 500.0, 1e-9);
  EXPECT_NEAR(LmiRegion::HalfPlane(1000.0).Margin(Complex(-900, 7)), -100.0, 1e-9);
  EXPECT_NEAR(LmiRegion::Disk(-5.0, 2.0).Margin(Complex(-5.5, 0)), 1.5, 1e-12);
  EXPECT_NEAR(LmiRegion::Strip(3.0).Margin(Complex(-1, -2)), 1.0, 1e-12);
  // Sector ζ ≥ cos(5π/12) (aperture 5π/6, eq. (6.24)): a pole with damping ratio ζ at |z| = 1
  // lies sin(acos ζ_min − acos ζ) from the boundary line.
  const double zmin = std::cos(5 * M_PI / 12);
  const LmiRegion sec = LmiRegion::Sector(zmin);
  const double z = 0.5;
  EXPECT_NEAR(sec.Margin(Complex(-z, std::sqrt(1 - z * z))),
              std::sin(std::acos(zmin) - std::acos(z)), 1e-12);
  EXPECT_LT(sec.Margin(Complex(-0.1, 0.99)), 0.0);
  // (6.24): S has sin ϑ/2 on the diagonal and −cos ϑ/2, cos ϑ/2 off it.
  EXPECT_NEAR(sec.S(0, 0), std::sin(5 * M_PI / 12), 1e-15);
  EXPECT_NEAR(sec.S(0, 1), -std::cos(5 * M_PI / 12), 1e-15);
}

}  // namespace
}  // namespace ew::poles
