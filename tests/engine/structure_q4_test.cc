// Plane-strain Q4 elements and the block with a hole against thesis A appendix A/B and §6-1.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "structure/block_with_hole.h"
#include "structure/plane_strain_q4.h"

namespace ew::structure {
namespace {

// Thesis A eq., in units of 1e11 N/m, printed to two decimals.
const double kA4[12][12] = {
    {3.54, 0.58, -3.42, 0.19, 0, 0, 1.65, -0.19, -1.77, -0.58, 0, 0},
    {0.58, 1.19, -0.19, -0.72, 0, 0, 0.19, 0.13, -0.58, -0.59, 0, 0},
    {-3.42, -0.19, 7.07, 0, -3.42, 0.19, -1.77, 0.58, 3.30, 0, -1.77, -0.58},
    {0.19, -0.72, 0, 2.38, -0.19, -0.72, 0.58, -0.59, 0, 0.25, -0.58, -0.59},
    {0, 0, -3.42, -0.19, 3.54, -0.58, 0, 0, -1.77, 0.58, 1.65, 0.19},
    {0, 0, 0.19, -0.72, -0.58, 1.19, 0, 0, 0.58, -0.59, -0.19, 0.13},
    {1.65, 0.19, -1.77, 0.58, 0, 0, 3.54, -0.58, -3.42, -0.19, 0, 0},
    {-0.19, 0.13, 0.58, -0.59, 0, 0, -0.58, 1.19, 0.19, -0.72, 0, 0},
    {-1.77, -0.58, 3.30, 0, -1.77, 0.58, -3.42, 0.19, 7.07, 0, -3.42, -0.19},
    {-0.58, -0.59, 0, 0.25, 0.58, -0.59, -0.19, -0.72, 0, 2.38, 0.19, -0.72},
    {0, 0, -1.77, -0.58, 1.65, -0.19, 0, 0, -3.42, 0.19, 3.54, 0.58},
    {0, 0, -0.58, -0.59, 0.19, 0.13, 0, 0, -0.19, -0.72, 0.58, 1.19}};

// Thesis A eq., kg, printed to integers.
const double kA5[12][12] = {
    {233, 0, 117, 0, 0, 0, 117, 0, 58, 0, 0, 0},
    {0, 233, 0, 117, 0, 0, 0, 117, 0, 58, 0, 0},
    {117, 0, 467, 0, 117, 0, 58, 0, 233, 0, 58, 0},
    {0, 117, 0, 467, 0, 117, 0, 58, 0, 233, 0, 58},
    {0, 0, 117, 0, 233, 0, 0, 0, 58, 0, 117, 0},
    {0, 0, 0, 117, 0, 233, 0, 0, 0, 58, 0, 117},
    {117, 0, 58, 0, 0, 0, 233, 0, 117, 0, 0, 0},
    {0, 117, 0, 58, 0, 0, 0, 233, 0, 117, 0, 0},
    {58, 0, 233, 0, 58, 0, 117, 0, 467, 0, 117, 0},
    {0, 58, 0, 233, 0, 58, 0, 117, 0, 467, 0, 117},
    {0, 0, 58, 0, 117, 0, 0, 0, 117, 0, 233, 0},
    {0, 0, 0, 58, 0, 117, 0, 0, 0, 117, 0, 233}};

// Thesis A eq. (B-32), 1e11 N/m.
const double kB32[8][8] = {
    {3.54, 0.58, -3.42, 0.19, 1.65, -0.19, -1.77, -0.58},
    {0.58, 1.19, -0.19, -0.72, 0.19, 0.13, -0.58, -0.59},
    {-3.42, -0.19, 3.54, -0.58, -1.77, 0.58, 1.65, 0.19},
    {0.19, -0.72, -0.58, 1.19, 0.58, -0.59, -0.19, 0.13},
    {1.65, 0.19, -1.77, 0.58, 3.54, -0.58, -3.42, -0.19},
    {-0.19, 0.13, 0.58, -0.59, -0.58, 1.19, 0.19, -0.72},
    {-1.77, -0.58, 1.65, -0.19, -3.42, 0.19, 3.54, 0.58},
    {-0.58, -0.59, 0.19, 0.13, -0.19, -0.72, 0.58, 1.19}};

// Thesis A eq. (B-33), kg. Entry (1,3) is printed 1167; the symmetric matrix needs 116.67, i.e.
// 117 at the printed precision (FINDINGS.md), so it is corrected here.
const double kB33[8][8] = {
    {233, 0, 117 /* printed 1167 */, 0, 117, 0, 58, 0},
    {0, 233, 0, 117, 0, 117, 0, 58},
    {117, 0, 233, 0, 58, 0, 117, 0},
    {0, 117, 0, 233, 0, 58, 0, 117},
    {117, 0, 58, 0, 233, 0, 117, 0},
    {0, 117, 0, 58, 0, 233, 0, 117},
    {58, 0, 117, 0, 117, 0, 233, 0},
    {0, 58, 0, 117, 0, 117, 0, 233}};

// "To the printed digits": |computed − printed| ≤ half a unit of the last printed digit.
template <int R, int C>
void ExpectPrinted(const Eigen::MatrixXd& X, const double (&printed)[R][C], double scale,
                   double half_unit) {
  ASSERT_EQ(X.rows(), R);
  ASSERT_EQ(X.cols(), C);
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c)
      EXPECT_LE(std::fabs(X(r, c) / scale - printed[r][c]), half_unit * (1 + 1e-9))
          << "entry (" << r + 1 << "," << c + 1 << ") = " << X(r, c) / scale;
}

const ElasticMaterial kSteel{210e9, 0.33, 7000};

TEST(PlaneStrainQ4, ElementMatricesMatchB32AndB33) {
  Q4Matrices el = PlaneStrainQ4(0.3, 1.0, 1.0, kSteel);
  ExpectPrinted(el.K, kB32, 1e11, 0.005);
  ExpectPrinted(el.M, kB33, 1.0, 0.5);
  // The misprint itself: the (1,3) entry is 116.67 = 2/36 of the element mass, not 1167.
  EXPECT_NEAR(el.M(0, 2), 2100.0 * 2 / 36, 1e-9);
}

TEST(PlaneStrainQ4, ElementPropertiesOfAppendixC) {
  Q4Matrices el = PlaneStrainQ4(0.02, 0.05, 0.6, kSteel);
  Eigen::Matrix<double, 8, 1> ux, uy, rot;
  const double xs[4] = {-0.01, 0.01, -0.01, 0.01}, ys[4] = {-0.025, -0.025, 0.025, 0.025};
  for (int n = 0; n < 4; ++n) {
    ux.segment<2>(2 * n) << 1, 0;
    uy.segment<2>(2 * n) << 0, 1;
    rot.segment<2>(2 * n) << -ys[n], xs[n];
  }
  const double mass = 7000 * 0.02 * 0.05 * 0.6;
  EXPECT_NEAR(ux.dot(el.M * ux), mass, 1e-12 * mass);  // eq. (C-1): rigid motion gives the mass
  EXPECT_NEAR(uy.dot(el.M * uy), mass, 1e-12 * mass);
  const double scale = el.K.norm();
  EXPECT_LT((el.K * ux).norm(), 1e-12 * scale);  // eq. (C-2): no strain energy in rigid motion
  EXPECT_LT((el.K * uy).norm(), 1e-12 * scale);
  EXPECT_LT((el.K * rot).norm(), 1e-12 * scale);
  EXPECT_LT((el.K - el.K.transpose()).norm(), 1e-14 * scale);
}

TEST(PlaneStrainQ4, AppendixAReferenceMatchesA4AndA5) {
  AppendixAModel ref = BuildAppendixAReference();
  ExpectPrinted(ref.K, kA4, 1e11, 0.005);
  ExpectPrinted(ref.M, kA5, 1.0, 0.5);
}

BlockWithHoleSpec Spec(int nx, int ny, double hy) {
  BlockWithHoleSpec s;
  s.nx = nx;
  s.ny = ny;
  s.Hy_percent = hy;
  return s;
}

TEST(BlockWithHole, MassesOfTheText) {
  // Thesis A §6-4: ≈ 737 kg at Hy = 5 %, ≈ 624 kg at 35 %, ≈ 435 kg at 85 %; FINDINGS.md: exactly
  // 756 (1 − 0.5 Hy/100) kg when whole elements are removed. A 21 × 41 mesh represents Hy in
  // steps of 10 %, so 35 % and 85 % need ny = 201 (1 % steps); assembly only, no eigensolve.
  for (double hy : {5.0, 35.0, 85.0}) {
    BlockWithHoleModel m = BuildBlockWithHole(Spec(101, 201, hy));
    EXPECT_NEAR(m.fe.mass, 756.0 * (1 - 0.5 * hy / 100), 1e-9) << "Hy = " << hy;
    // The same mass from the assembled matrix: a unit rigid motion in x.
    Eigen::VectorXd ux = Eigen::VectorXd::Zero(m.fe.size());
    for (long f = 0; f < m.fe.size(); ++f)
      if (m.fe.free_dofs[f] % 2 == 0) ux(f) = 1.0;
    EXPECT_NEAR(ux.dot(m.fe.M * ux), m.fe.mass, 1e-9 * m.fe.mass);
  }
  EXPECT_NEAR(BuildBlockWithHole(Spec(101, 201, 5)).fe.mass, 737.1, 1e-9);
  EXPECT_NEAR(BuildBlockWithHole(Spec(101, 201, 35)).fe.mass, 623.7, 1e-9);
  EXPECT_NEAR(BuildBlockWithHole(Spec(101, 201, 85)).fe.mass, 434.7, 1e-9);
}

TEST(BlockWithHole, ConstraintsActuatorAndSensors) {
  BlockWithHoleModel m = BuildBlockWithHole(Spec(21, 41, 50));
  // 21 × 41 nodes, hole 10 × 20 elements leaves 9 × 19 interior nodes without an element; the
  // 21 bottom v dofs are on rollers.
  EXPECT_EQ(m.fe.size(), 2 * 21 * 41 - 2 * 9 * 19 - 21);
  EXPECT_EQ(m.actuator_node, 20 * 21);
  EXPECT_TRUE(m.NodePosition(m.actuator_node).isApprox(Eigen::Vector2d(0, 0.15)));
  EXPECT_EQ(m.fe.free_dofs[m.actuator_dof], 2L * m.actuator_node);  // u, in x
  EXPECT_TRUE(m.NodePosition(m.sensor_node).isApprox(Eigen::Vector2d(0.6, 0.3)));
  for (int i = 0; i < 21; ++i) {
    EXPECT_EQ(m.fe.FreeIndex(2 * i + 1), -1);  // v fixed
    EXPECT_GE(m.fe.FreeIndex(2 * i), 0);       // u free: the rigid-body mode of figure 6-5
  }
  // Figure 6-8: right edge, 0.051 m above the bottom (17 % of Ly) is a node row on 101 × 201.
  BlockWithHoleSpec s = Spec(101, 201, 5);
  s.sensor = BlockSensor::kRightEdgeHeight;
  BlockWithHoleModel b = BuildBlockWithHole(s);
  EXPECT_TRUE(b.NodePosition(b.sensor_node).isApprox(Eigen::Vector2d(0.6, 0.051)));
  EXPECT_EQ(b.fe.free_dofs[b.sensor_dof], 2L * b.sensor_node);
  // Outer boundary: 2 (nx + ny) − 4 nodes, two dofs each except the 101 fixed bottom v.
  EXPECT_EQ(static_cast<long>(b.outer_boundary_dofs.size()), 2 * (2 * (101 + 201) - 4) - 101);
}

TEST(BlockWithHole, StiffnessIsSymmetricWithOneRigidBodyMode) {
  BlockWithHoleModel m = BuildBlockWithHole(Spec(21, 21, 50));
  Eigen::MatrixXd K(m.fe.K), M(m.fe.M);
  EXPECT_LT((K - K.transpose()).norm(), 1e-14 * K.norm());
  Eigen::VectorXd ux = Eigen::VectorXd::Zero(m.fe.size());
  for (long f = 0; f < m.fe.size(); ++f)
    if (m.fe.free_dofs[f] % 2 == 0) ux(f) = 1.0;
  EXPECT_LT((K * ux).norm(), 1e-12 * K.norm());
}

TEST(BlockWithHole, DirectAssemblyEqualsTheTripletSumBitForBit) {
  // The element triplets in element order, summed by setFromTriplets (the assembly before
  // AssembleIdenticalElements): same pattern, same values to the last bit.
  BlockWithHoleModel m = BuildBlockWithHole(Spec(21, 41, 30));
  const Q4Matrices el = PlaneStrainQ4(0.6 / 20, 0.3 / 40, 0.6, ElasticMaterial{});
  Triplets K, M;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 20; ++i) {
      if (!m.solid[j * 20 + i]) continue;
      long d[8];
      int n = 0;
      for (int node : {j * 21 + i, j * 21 + i + 1, (j + 1) * 21 + i, (j + 1) * 21 + i + 1}) {
        d[n++] = m.fe.full_to_free[2 * node];
        d[n++] = m.fe.full_to_free[2 * node + 1];
      }
      for (int c = 0; c < 8; ++c)
        for (int r = 0; r < 8; ++r) {
          if (d[r] < 0 || d[c] < 0) continue;
          K.emplace_back(static_cast<int>(d[r]), static_cast<int>(d[c]), el.K(r, c));
          if (el.M(r, c) != 0.0) M.emplace_back(static_cast<int>(d[r]), static_cast<int>(d[c]), el.M(r, c));
        }
    }
  SparseMatrix Kt(m.fe.size(), m.fe.size()), Mt(m.fe.size(), m.fe.size());
  Kt.setFromTriplets(K.begin(), K.end());
  Mt.setFromTriplets(M.begin(), M.end());
  EXPECT_EQ(m.fe.K.nonZeros(), Kt.nonZeros());
  EXPECT_EQ(m.fe.M.nonZeros(), Mt.nonZeros());
  EXPECT_EQ((m.fe.K - Kt).cwiseAbs().sum(), 0.0);
  EXPECT_EQ((m.fe.M - Mt).cwiseAbs().sum(), 0.0);
}

void ExpectInputError(const BlockWithHoleSpec& s, const std::string& text) {
  try {
    s.Validate("block");
    ADD_FAILURE() << "no error for " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), text);
  }
}

TEST(BlockWithHole, RejectsWhatTheGridCannotRepresent) {
  ExpectInputError(Spec(200, 401, 5),
                   "block.nx: expected an odd number of nodes >= 3 (thesis A §6-2: symmetric "
                   "mesh), got 200");
  ExpectInputError(Spec(201, 401, 5.25),
                   "block.Hy_percent: expected a hole size on the grid: with ny = 401 nodes (400 "
                   "elements) a centred hole must be a multiple of 0.5 % (thesis A eq. "
                   "(6-3)-(6-6)), got 5.25 %");
  ExpectInputError(Spec(21, 41, 7.5),
                   "block.Hy_percent: expected a hole size on the grid: with ny = 41 nodes (40 "
                   "elements) a centred hole must be a multiple of 5 % (thesis A eq. "
                   "(6-3)-(6-6)), got 7.5 %");
  BlockWithHoleSpec s = Spec(21, 41, 10);
  s.sensor = BlockSensor::kRightEdgeHeight;
  ExpectInputError(s,
                   "block.sensor_height: expected a height in [0, Ly] on a node row (multiple "
                   "of 0.0075 m), got 0.051");
  EXPECT_NO_THROW(Spec(21, 41, 10).Validate("block"));
  EXPECT_DOUBLE_EQ(Spec(201, 401, 5).HyResolution(), 0.5);  // §6-2: rs = 0.5 % needs ny = 401
}

}  // namespace
}  // namespace ew::structure
