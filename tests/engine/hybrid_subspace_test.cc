#include <gtest/gtest.h>

#include "core/input_error.h"
#include "hybrid/allowable_subspace.h"

namespace {

// A 3-mass chain fixed at one end, force on mass 3.
struct Chain {
  Eigen::MatrixXd M = Eigen::Vector3d(1.0, 2.0, 1.5).asDiagonal();
  Eigen::MatrixXd K{{3000, -1000, 0}, {-1000, 3000, -2000}, {0, -2000, 2000}};
  Eigen::MatrixXd B = Eigen::Vector3d(0, 0, 1);
};

TEST(HybridSubspace, VectorOfTheSubspaceHasCosineOne) {
  const Chain c;
  const double omega = 20.0;
  const Eigen::MatrixXd HB = ew::hybrid::ReceptanceTimesB(c.M, c.K, c.B, omega);
  // Residual of the solve: (K − ω²M) HB = B.
  EXPECT_LT(((c.K - omega * omega * c.M) * HB - c.B).norm(), 1e-12);
  const Eigen::MatrixXd Q = ew::hybrid::AllowableBasis(c.M, c.K, c.B, omega);
  ASSERT_EQ(Q.cols(), 1);
  const auto p = ew::hybrid::ProjectOnto(Q, -3.0 * HB.col(0));
  EXPECT_NEAR(p.cosine, 1.0, 1e-14);
}

TEST(HybridSubspace, CosineIsTheAngleToTheSubspace) {
  const Chain c;
  const Eigen::MatrixXd Q = ew::hybrid::AllowableBasis(c.M, c.K, c.B, 20.0);
  const Eigen::Vector3d h = Q.col(0);
  // A unit vector orthogonal to h, and u at 60 degrees from h: cosine 1/2.
  Eigen::Vector3d w = Eigen::Vector3d::UnitX() - h * h.x();
  w.normalize();
  const Eigen::Vector3d u = 0.5 * h + std::sqrt(3.0) / 2 * w;
  const auto p = ew::hybrid::ProjectOnto(Q, u);
  EXPECT_NEAR(p.cosine, 0.5, 1e-14);
  EXPECT_NEAR((p.projected - 0.5 * h).norm(), 0.0, 1e-14);
  EXPECT_NEAR(ew::hybrid::ProjectOnto(Q, w).cosine, 0.0, 1e-14);
}

TEST(HybridSubspace, RankDeficientInputGivesItsRank) {
  Eigen::MatrixXd L(3, 2);
  L << 1, 2, 1, 2, 0, 0;
  EXPECT_EQ(ew::hybrid::OrthonormalBasis(L).cols(), 1);
  EXPECT_EQ(ew::hybrid::OrthonormalBasis(Eigen::MatrixXd::Zero(3, 2)).cols(), 0);
}

TEST(HybridSubspace, BadInputIsRefusedWithTheReason) {
  const Chain c;
  // ω at an eigenfrequency: the receptance does not exist.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(c.K, c.M);
  const double w1 = std::sqrt(eig.eigenvalues()(0));
  try {
    ew::hybrid::ReceptanceTimesB(c.M, c.K, c.B, w1, "targets[0].omega");
    FAIL() << "singular K - w^2 M accepted";
  } catch (const ew::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("targets[0].omega"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ew::hybrid::ReceptanceTimesB(c.M, c.K, Eigen::MatrixXd::Ones(2, 1), 1.0),
               ew::InputError);
  const Eigen::MatrixXd Q = ew::hybrid::AllowableBasis(c.M, c.K, c.B, 20.0);
  EXPECT_THROW(ew::hybrid::ProjectOnto(Q, Eigen::Vector2d(1, 0)), ew::InputError);
  EXPECT_THROW(ew::hybrid::ProjectOnto(Q, Eigen::Vector3d::Zero()), ew::InputError);
}

}  // namespace
