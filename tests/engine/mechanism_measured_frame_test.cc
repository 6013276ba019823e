// Measured mode shapes of the four-bar brought from the physical frame into the ERLS coordinates
// (thesis B §5.3.2, eq. (5.11)–(5.13)) and expanded from translations by the beam shape functions
// (§5.5.2): against the rigid-body kinematics of the linkage (an independent route), round trips,
// noise smoothing and bad channel names.
#include "mechanism/measured_frame.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace ew::mechanism {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Sensors as in thesis B figure 5.5: mostly normal to the links (Y), two axial (X) per link; 36
// readings for the 16 coordinates (a redundant set, §5.5.2).
std::vector<std::string> SensorNames() {
  std::vector<std::string> names;
  const std::vector<std::pair<std::string, double>> links = {{"crank", 0.36}, {"coupler", 0.39}, {"follower", 0.535}};
  for (const auto& [name, L] : links) {
    for (int k = 0; k < 10; ++k) names.push_back(name + ":" + std::to_string((0.05 + 0.1 * k) * L) + ":Y");
    for (double f : {0.25, 0.75}) names.push_back(name + ":" + std::to_string(f * L) + ":X");
  }
  return names;
}

std::vector<Channel> Channels(const MechanismSpec& s, const LinearizedMechanism& lin, const std::vector<std::string>& names) {
  std::vector<Channel> c;
  for (const auto& n : names) c.push_back(ParseChannel(s, lin, n, "test"));
  return c;
}

// Displacement of the point at s on link l between two configurations, in the link's frame at
// the first (the sensor's physical frame, fixed in the static configuration q_e).
Eigen::Vector2d PointMotion(const MechanismSpec& s, const Configuration& c0, const Configuration& c1, int l, double sl,
                            char dir) {
  auto point = [&](const Configuration& c) {
    const Eigen::Vector2d a = c.P.row(s.links[l].a).transpose(), b = c.P.row(s.links[l].b).transpose();
    return Eigen::Vector2d(a + sl / s.links[l].length * (b - a));
  };
  const Eigen::Vector2d d = point(c1) - point(c0);
  const Eigen::Vector2d ab = (c0.P.row(s.links[l].b) - c0.P.row(s.links[l].a)).transpose().normalized();
  const Eigen::Vector2d n(-ab.y(), ab.x());
  if (dir == 'X') return {ab.dot(d), 0};
  if (dir == 'Y') return {n.dot(d), 0};
  return {dir == 'x' ? d.x() : d.y(), 0};
}

TEST(MechanismMeasuredFrame, TransformationOfEq513IsTheInverseOfEq57) {
  const MechanismSpec s = FourBarTable61();
  const LinearizedMechanism lin = Linearize(s);
  const MatrixXd T = NodalFromModel(lin);
  ASSERT_EQ(T.cols(), 16);
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 5; ++trial) {
    VectorXd z(16);
    for (long i = 0; i < 16; ++i) z[i] = n01(rng);
    const VectorXd db = T * z;
    EXPECT_LT((ModelFromNodal(lin, db) - z).cwiseAbs().maxCoeff(), 1e-12);
    // The zeroed dof (the crank's rotation at A) moves only with the ERLS: db_0 = S_0 Δq.
    EXPECT_NEAR(db[lin.zeroed[0]], lin.S(lin.zeroed[0], 0) * z[15], 1e-14);
  }
  // A pure ERLS motion (u = 0): the absolute nodal displacements are S Δq (eq. (5.12)), and the
  // transformation gives back Δq with no elastic part.
  VectorXd db = lin.S.col(0) * 1e-3;
  const VectorXd z = ModelFromNodal(lin, db);
  EXPECT_LT(z.head(15).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(z[15], 1e-3, 1e-18);
}

// The physical route: the linkage turned rigidly by a small Δq, the sensors' readings computed
// from the closure of the linkage (positions, not S), in the links' frames at q_e (eq. (5.11)),
// then transformed and expanded: z = [0; Δq] to second order in Δq.
TEST(MechanismMeasuredFrame, RigidMotionMeasuredInLinkFramesGivesTheErlsCoordinate) {
  const MechanismSpec s = FourBarTable61();
  const LinearizedMechanism lin = Linearize(s);
  const std::vector<std::string> names = SensorNames();
  const std::vector<Channel> ch = Channels(s, lin, names);
  const ChannelFit fit = FitChannels(lin, ch, "test");
  EXPECT_EQ(fit.rank, 16);
  const double dq = 1e-6;
  VectorXd q1(1);
  q1[0] = s.actuated[0].angle + dq;
  const Configuration c1 = SolveConfiguration(s, q1);
  VectorXd y(static_cast<long>(ch.size()));
  for (size_t i = 0; i < ch.size(); ++i) y[static_cast<long>(i)] = PointMotion(s, lin.config, c1, ch[i].link, ch[i].s, ch[i].direction)[0];
  const VectorXd z = fit.fit * y;
  EXPECT_LT(z.head(15).cwiseAbs().maxCoeff(), 1e-10);  // O(Δq²) = 1e-12 times the link lengths
  EXPECT_NEAR(z[15] / dq, 1.0, 1e-5);
  // Each channel row reads the same rigid motion from S alone (linear kinematics).
  for (size_t i = 0; i < ch.size(); ++i) EXPECT_NEAR(ChannelRow(lin, ch[i]).dot(lin.S.col(0)) * dq, y[static_cast<long>(i)], 1e-11) << names[i];
}

// Model mode shapes observed by the sensors and fitted back: the exact shapes are recovered, the
// joints and link frames agree, and 1 % noise on the readings is smoothed by the least squares.
TEST(MechanismMeasuredFrame, ModeShapesRoundTripAndNoiseIsSmoothed) {
  const MechanismSpec s = FourBarTable61();
  const LinearizedMechanism lin = Linearize(s);
  const std::vector<Channel> ch = Channels(s, lin, SensorNames());
  const ChannelFit fit = FitChannels(lin, ch, "test");
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(lin.K, lin.M);
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  double raw = 0, fitted = 0;
  for (long k = 0; k < 7; ++k) {
    const VectorXd eta = es.eigenvectors().col(k);
    const VectorXd y = fit.observe * eta;
    EXPECT_LT((fit.fit * y - eta).norm(), 1e-10 * eta.norm()) << k;
    VectorXd noise(y.size());
    for (long i = 0; i < y.size(); ++i) noise[i] = 0.01 * y.cwiseAbs().maxCoeff() * n01(rng);
    const VectorXd zn = fit.fit * (y + noise);
    raw += noise.norm() / y.norm();
    fitted += (fit.observe * zn - y).norm() / y.norm();  // what is left of the noise at the sensors
  }
  EXPECT_LT(fitted, 0.8 * raw);  // 36 readings, 16 unknowns: about sqrt(16/36) = 0.67 of the noise is left
  // Joint B is shared by crank and coupler: their end readings agree (global and link frames).
  const Channel a = ParseChannel(s, lin, "crank:0.36:x", "t"), b = ParseChannel(s, lin, "coupler:0:x", "t"),
                bx = ParseChannel(s, lin, "B.x", "t");
  EXPECT_LT((ChannelRow(lin, a) - ChannelRow(lin, b)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((ChannelRow(lin, a) - ChannelRow(lin, bx)).cwiseAbs().maxCoeff(), 1e-15);
  // Link frame against the global one: Y = −sin(θ) x + cos(θ) y with θ the link's angle at q_e.
  const Eigen::Vector2d d = (lin.config.P.row(2) - lin.config.P.row(1)).transpose();
  const double th = std::atan2(d.y(), d.x());
  const Eigen::RowVectorXd Y = ChannelRow(lin, ParseChannel(s, lin, "coupler:0.1:Y", "t"));
  const Eigen::RowVectorXd gx = ChannelRow(lin, ParseChannel(s, lin, "coupler:0.1:x", "t"));
  const Eigen::RowVectorXd gy = ChannelRow(lin, ParseChannel(s, lin, "coupler:0.1:y", "t"));
  EXPECT_LT((Y - (-std::sin(th) * gx + std::cos(th) * gy)).cwiseAbs().maxCoeff(), 1e-15);
}

// The beam shape functions: a transverse reading inside an element interpolates the Hermite
// cubic of its end translations and rotations (an end reading is the end's translation).
TEST(MechanismMeasuredFrame, TransverseReadingFollowsTheHermiteCubic) {
  const MechanismSpec s = FourBarTable61();
  const LinearizedMechanism lin = Linearize(s);
  const double l = 0.39 / 2, xi = 0.3;
  const Eigen::RowVectorXd r = ChannelRow(lin, ParseChannel(s, lin, "coupler:" + std::to_string(xi * l) + ":Y", "t"));
  const long th_b = lin.FullDof("coupler@B.th"), th_1 = lin.FullDof("coupler#1.th");
  EXPECT_NEAR(r[th_b], l * (xi - 2 * xi * xi + xi * xi * xi), 1e-15);
  EXPECT_NEAR(r[th_1], l * (xi * xi * xi - xi * xi), 1e-15);
  // A rigid rotation of the element by ε about B (v = ε x, θ = ε) reads ε · s.
  VectorXd db = VectorXd::Zero(r.size());
  const Eigen::Vector2d d = (lin.config.P.row(2) - lin.config.P.row(1)).transpose().normalized();
  const Eigen::Vector2d nrm(-d.y(), d.x());
  db[lin.FullDof("coupler#1.x")] = l * nrm.x();
  db[lin.FullDof("coupler#1.y")] = l * nrm.y();
  db[th_b] = db[th_1] = 1.0;
  EXPECT_NEAR(r.dot(db), xi * l, 1e-15);
}

TEST(MechanismMeasuredFrame, BadChannelsAreRefusedWithTheReason) {
  const MechanismSpec s = FourBarTable61();
  const LinearizedMechanism lin = Linearize(s);
  EXPECT_NE(ErrorOf([&] { ParseChannel(s, lin, "rocker:0.1:Y", "m.csv: dofs"); }).find("the name of a link"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseChannel(s, lin, "crank:0.5:Y", "m.csv: dofs"); }).find("s in [0, 0.36] m"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseChannel(s, lin, "crank:0.1:Z", "m.csv: dofs"); }).find("X|Y|x|y"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseChannel(s, lin, "crank:abc:Y", "m.csv: dofs"); }).find("a distance in metres"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseChannel(s, lin, "A.x", "m.csv: dofs"); }).find("fixed (a ground joint)"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseChannel(s, lin, "q:crank", "m.csv: dofs"); }).find("equivalent rigid-link system"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ParseChannel(s, lin, "E.x", "m.csv: dofs"); }).find("unknown dof \"E.x\""), std::string::npos);
  const std::vector<Channel> few = Channels(s, lin, {"crank:0.1:Y", "coupler:0.2:Y", "follower:0.3:Y"});
  const std::string e = ErrorOf([&] { FitChannels(lin, few, "m.csv: dofs"); });
  EXPECT_NE(e.find("m.csv: dofs"), std::string::npos) << e;
  EXPECT_NE(e.find("3 channels determining 3"), std::string::npos) << e;
}

}  // namespace
}  // namespace ew::mechanism
