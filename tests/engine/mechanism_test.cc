// Flexible-link mechanisms (thesis B §5.2, the four-bar of §6.3 Table 6.1): closure, sensitivities,
// linearized matrices, mesh convergence, gravity and springs against independent checks, bad input.
#include "mechanism/mechanism.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/input_error.h"
#include "io/project.h"
#include "model/model_kind.h"
#include "study/mode_shapes.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew::mechanism {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

Eigen::VectorXd Q(double angle) { return Eigen::VectorXd::Constant(1, angle); }

double MaxAbs(const Eigen::MatrixXd& A) { return A.cwiseAbs().maxCoeff(); }

// The message of the InputError `f` throws ("" if it does not).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string FourBarJson(const std::string& crank_angle_deg, const std::string& zeroed = "crank@A.th",
                        const std::string& extra_link = "") {
  return R"({"joints": [{"name": "A", "ground": true, "position": [0, 0], "inertia": 5e-4},
                        {"name": "B", "mass": 0.07},
                        {"name": "C", "mass": 0.07, "branch": {"of": ["B", "D"], "side": "left"}},
                        {"name": "D", "ground": true, "position": [0.632, 0]}],
             "links": [{"name": "crank", "joints": ["A", "B"], "length": 0.36},
                       {"name": "coupler", "joints": ["B", "C"], "length": 0.39, "elements": 2},
                       {"name": "follower", "joints": ["D", "C"], "length": 0.535, "elements": 2})" +
         extra_link + R"(],
             "actuated": [{"link": "crank", "joint": "A", "angle_deg": )" +
         crank_angle_deg + R"(, "zeroed": ")" + zeroed + R"("}], "gravity": true})";
}

MechanismSpec Parse(const std::string& text) {
  const Json j = ParseJsonText(text, "test");
  return ParseMechanism(JsonReader(j, "model.mechanism"));
}

TEST(MechanismKinematics, ClosureResidualAndSensitivitiesAlongACrankRotation) {
  const MechanismSpec s = FourBarTable61();
  const double h = 1e-6;
  for (double deg = -130; deg <= 130; deg += 10) {
    const double q = deg * M_PI / 180;
    const Configuration c = SolveConfiguration(s, Q(q));
    EXPECT_LT(c.closure_residual, 1e-12) << deg;
    // Lengths by hand.
    EXPECT_NEAR((c.P.row(1) - c.P.row(0)).norm(), 0.360, 1e-12);
    EXPECT_NEAR((c.P.row(2) - c.P.row(1)).norm(), 0.390, 1e-12);
    EXPECT_NEAR((c.P.row(2) - c.P.row(3)).norm(), 0.535, 1e-12);
    // C stays on its branch (left of B → D).
    const Eigen::Vector2d bd = (c.P.row(3) - c.P.row(1)).transpose(), bc = (c.P.row(2) - c.P.row(1)).transpose();
    EXPECT_GT(bd.x() * bc.y() - bd.y() * bc.x(), 0.0);
    // S (eq. (5.3)) and its derivative against central differences of the closure.
    const Configuration p = SolveConfiguration(s, Q(q + h)), m = SolveConfiguration(s, Q(q - h));
    EXPECT_LT(MaxAbs(c.dP[0] - (p.P - m.P) / (2 * h)), 1e-8) << deg;
    EXPECT_LT(MaxAbs(c.d2P[0] - (p.dP[0] - m.dP[0]) / (2 * h)), 1e-7) << deg;
    // S_0 (the crank rotation at A) is 1 along the whole motion: [I S] square and regular.
    MechanismSpec at = s;
    at.actuated[0].angle = q;
    const LinearizedMechanism lin = Linearize(at);
    EXPECT_NEAR(lin.S(lin.zeroed[0], 0), 1.0, 1e-14);
    EXPECT_GT(lin.s0_condition, 1e-3);
  }
}

TEST(MechanismLinearized, FourBarTable61HasSixteenDofsSymmetricMatricesAndOneRigidBodyMode) {
  const LinearizedMechanism lin = Linearize(FourBarTable61(1.1102e-10, false));
  ASSERT_EQ(lin.size(), 16);  // §6.3: N = 16
  EXPECT_EQ(lin.n_elastic, 15);
  EXPECT_EQ(lin.dof_names.back(), "q:crank");
  EXPECT_EQ(lin.full_names[lin.zeroed[0]], "crank@A.th");
  EXPECT_LT(MaxAbs(lin.M - lin.M.transpose()), 1e-14 * MaxAbs(lin.M));
  EXPECT_LT(MaxAbs(lin.K - lin.K.transpose()), 1e-14 * MaxAbs(lin.K));
  const Eigen::VectorXd em = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(lin.M).eigenvalues();
  EXPECT_GT(em(0), 0.0);
  const Eigen::VectorXd ek = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(lin.K).eigenvalues();
  const double tol = 1e-12 * ek(ek.size() - 1);
  int zero = 0;
  for (long i = 0; i < ek.size(); ++i) {
    EXPECT_GT(ek(i), -tol);
    zero += std::abs(ek(i)) <= tol;
  }
  EXPECT_EQ(zero, 1);  // the ERLS coordinate: no gravity, no springs
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> g(lin.K, lin.M);
  EXPECT_LT(std::abs(g.eigenvalues()(0)), 1e-12 * g.eigenvalues().maxCoeff());
  EXPECT_GT(g.eigenvalues()(1), 1e4);  // first elastic ω² (ω ≈ 343 rad/s)
  // Masses: three links of 0.272 kg/m and two 70 g joints.
  EXPECT_NEAR(lin.total_mass, 0.272 * (0.36 + 0.39 + 0.535) + 0.14, 1e-12);
  // The rigid-body part of M: Sᵀ Me S is the kinetic energy of the rigid linkage per q'².
  EXPECT_NEAR(lin.M(15, 15), (lin.S.transpose() * lin.Me * lin.S)(0, 0), 1e-15);
}

TEST(MechanismLinearized, FrequenciesConvergeUnderMeshRefinement) {
  std::vector<Eigen::VectorXd> w;
  for (int f : {1, 2, 4, 8}) {
    MechanismSpec s = FourBarTable61(1.1102e-10, false);
    for (auto& l : s.links) l.elements *= f;
    const LinearizedMechanism lin = Linearize(s);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> g(lin.K, lin.M);
    w.push_back(g.eigenvalues().segment(1, 4).cwiseSqrt());
  }
  for (long r = 0; r < 4; ++r) {
    for (size_t k = 1; k < w.size(); ++k) EXPECT_LE(w[k](r), w[k - 1](r) * (1 + 1e-12)) << r;  // consistent mass: from above
    const double d1 = w[1](r) - w[2](r), d2 = w[2](r) - w[3](r);
    EXPECT_LT(d2, 0.3 * d1 + 1e-9 * w[3](r)) << r;  // at least O(h²) (axial, linear); O(h⁴) in bending
    EXPECT_LT(d2 / w[3](r), 1e-3) << r;
  }
}

TEST(MechanismGravity, GravityStiffnessAndTorqueMatchThePotentialEnergy) {
  const MechanismSpec on = FourBarTable61(1.1102e-10, true), off = FourBarTable61(1.1102e-10, false);
  for (double deg : {-40.0, 0.0, 25.0, 90.0}) {
    MechanismSpec a = on, b = off;
    a.actuated[0].angle = b.actuated[0].angle = deg * M_PI / 180;
    const LinearizedMechanism la = Linearize(a), lb = Linearize(b);
    // Gravity changes K only in the (q, q) entry (eq. (5.10)); M and C are unchanged.
    Eigen::MatrixXd dK = la.K - lb.K;
    const double kqq = dK(15, 15);
    dK(15, 15) = 0;
    EXPECT_EQ(MaxAbs(dK), 0.0);
    EXPECT_EQ(MaxAbs(la.M - lb.M), 0.0);
    // Independent static check: V(q) of the rigid linkage from its geometry (centroids of the links,
    // joint masses), differentiated by central differences.
    const double q = a.actuated[0].angle, h = 1e-4;
    const double vp = PotentialEnergy(a, Q(q + h)), v0 = PotentialEnergy(a, Q(q)), vm = PotentialEnergy(a, Q(q - h));
    EXPECT_NEAR(kqq, (vp - 2 * v0 + vm) / (h * h), 1e-5 * std::max(1.0, std::abs(kqq))) << deg;
    EXPECT_NEAR(la.generalized_gravity(0), -(vp - vm) / (2 * h), 1e-7) << deg;
    EXPECT_NEAR(la.static_torque(0), (vp - vm) / (2 * h), 1e-7) << deg;
    // And −d(Sᵀ Me g)/dq literally, from meshes assembled at q ± h.
    const double hq = 1e-6;
    const double lit = -(GeneralizedGravity(a, Q(q + hq))(0) - GeneralizedGravity(a, Q(q - hq))(0)) / (2 * hq);
    EXPECT_NEAR(kqq, lit, 1e-6 * std::max(1.0, std::abs(kqq))) << deg;
  }
}

TEST(MechanismGravity, ConsistentLoadNeedsTheFixedNodesTranslations) {
  // Me g with the columns of the ground joints' translations dropped loses part of the load of
  // the free nodes next to them (the crank's B end gets 54/420 less of ρAl g than ρAl/2).
  const LinearizedMechanism lin = Linearize(FourBarTable61());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(lin.Me.rows());
  for (const Node& n : lin.nodes) g(n.y) = -9.81;
  Eigen::VectorXd g_free = g;
  for (int c : {0, 1, 6, 7}) g_free(c) = 0.0;  // A, D translations
  const Eigen::VectorXd full = lin.Me * g, dropped = lin.Me * g_free;
  EXPECT_NEAR(full(lin.FullDof("B.y")), -9.81 * (0.272 * 0.36 / 2 + 0.272 * 0.195 / 2 + 0.07), 1e-12);
  EXPECT_GT(std::abs(full(lin.FullDof("B.y")) - dropped(lin.FullDof("B.y"))), 0.01);
  EXPECT_NEAR(lin.gravity_load(lin.FullDof("B.y")), full(lin.FullDof("B.y")), 1e-15);
}

TEST(MechanismSprings, SpringStiffnessMatchesThePotentialAndCanBalanceGravity) {
  MechanismSpec s = FourBarTable61();
  Spring sp;
  sp.joint = 1;  // B
  sp.anchor = Eigen::Vector2d(0.2, 0.5);
  sp.k = 120.0;
  sp.free_length = 0.1;
  s.springs.push_back(sp);
  const LinearizedMechanism lin = Linearize(s);
  EXPECT_LT(MaxAbs(lin.K - lin.K.transpose()), 1e-12 * MaxAbs(lin.K));
  const double h = 1e-4;
  const double vp = PotentialEnergy(s, Q(h)), v0 = PotentialEnergy(s, Q(0)), vm = PotentialEnergy(s, Q(-h));
  EXPECT_NEAR(lin.K(15, 15), (vp - 2 * v0 + vm) / (h * h), 1e-5 * std::abs(lin.K(15, 15)));
  EXPECT_NEAR(lin.static_torque(0), (vp - vm) / (2 * h), 1e-7);
  // The spring couples the elastic translation of B with q: K(B.y, q) = e_yᵀ K_s S_B.
  EXPECT_NE(lin.K(lin.full_to_free[lin.FullDof("B.y")], 15), 0.0);
  // A stiff spring above B makes the gravity-unstable configuration statically stable: K of
  // (K, M) goes from one negative eigenvalue to none.
  auto lowest = [](const LinearizedMechanism& l) {
    return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(l.K, l.M).eigenvalues()(0);
  };
  EXPECT_LT(lowest(Linearize(FourBarTable61())), -1.0);
  s.springs[0].anchor = Eigen::Vector2d(0.36, 0.3);
  s.springs[0].k = 400;
  EXPECT_GT(lowest(Linearize(s)), 1.0);
}

TEST(MechanismLinearized, InputMatrixMapsNodalForcesThroughS) {
  const LinearizedMechanism lin = Linearize(FourBarTable61());
  const long q = lin.FullDof("q:crank"), cy = lin.FullDof("C.y"), ath = lin.FullDof("crank@A.th");
  const Eigen::MatrixXd B = lin.InputMatrix({q, cy, ath});
  EXPECT_EQ(B.col(0), Eigen::VectorXd::Unit(16, 15));
  EXPECT_EQ(B(lin.full_to_free[cy], 1), 1.0);
  EXPECT_EQ(B(15, 1), lin.S(cy, 0));
  EXPECT_EQ(B.col(2), B.col(0));  // a torque at the zeroed motor rotation acts on q only (S_0 = 1)
  EXPECT_NE(ErrorOf([&] { lin.InputMatrix({lin.FullDof("A.x")}); }).find("fixed dof A.x"), std::string::npos);
}

TEST(MechanismTable62, OpenLoopPolesOfTheTextFitRayleighWithAnotherBeta) {
  // Table 6.2's open-loop elastic poles (re, im). For Rayleigh damping −Re λ = (α + β|λ|²)/2:
  // with α = 0.085 of Table 6.1 every pole gives β = 4.53e-5, not Table 6.1's 2e-5.
  const double poles[15][2] = {{-1.2, 226.2},      {-2.4, 322.2},      {-5.3, 483.1},       {-20.9, 958.4},
                               {-46.2, 1427.4},    {-58.5, 1605.2},    {-121.1, 2308.9},    {-287.6, 3551.7},
                               {-390.7, 4134.8},   {-946.9, 6396.1},   {-1819.9, 8777.4},   {-3440.7, 11834.8},
                               {-6348.2, 15490.7}, {-23417.4, 22032.6}, {-40747.3, 11773.9}};
  double num = 0, den = 0;
  for (const auto& p : poles) {
    const double w2 = p[0] * p[0] + p[1] * p[1];
    num += (-2 * p[0] - 0.085) * w2;
    den += w2 * w2;
  }
  const double beta = num / den;
  EXPECT_NEAR(beta, 4.53e-5, 0.01e-5);
  for (const auto& p : poles) {  // every pole on that line, the first ones within their printed digits
    const double w2 = p[0] * p[0] + p[1] * p[1];
    EXPECT_NEAR(-p[0], (0.085 + beta * w2) / 2, 0.06 + 2e-4 * std::abs(p[0]));
  }
  // The model's damping is Rayleigh on the elastic part: with β of the fit its first poles sit on
  // the same line (the coupling with q makes it approximate).
  MechanismSpec s = FourBarTable61();
  s.beta = beta;
  const Eigen::VectorXcd mp = Linearize(s).Poles();
  int checked = 0;
  for (long i = 0; i < mp.size() && checked < 4; ++i) {
    if (mp(i).imag() <= 1.0) continue;
    EXPECT_NEAR(-mp(i).real(), (0.085 + beta * std::norm(mp(i))) / 2, 0.02 * -mp(i).real());
    ++checked;
  }
}

TEST(MechanismInput, InfeasibleGeometryAndSingularChoicesAreRefusedWithThePath) {
  EXPECT_NO_THROW(Parse(FourBarJson("0")));
  // Crank horizontal away from D: |BD| = 0.992 m > 0.39 + 0.535 m.
  const std::string away = ErrorOf([] { Parse(FourBarJson("180")); });
  EXPECT_NE(away.find("model.mechanism.joints[2]: the linkage cannot close at joint C: |BD| = 0.992 m"), std::string::npos) << away;
  // The dead point (coupler and follower aligned): singular or just unable to close.
  const double dead = std::acos((0.36 * 0.36 + 0.632 * 0.632 - 0.925 * 0.925) / (2 * 0.36 * 0.632)) * 180 / M_PI;
  char dead_text[32];
  std::snprintf(dead_text, sizeof dead_text, "%.17g", dead);
  const std::string dp = ErrorOf([&] { Parse(FourBarJson(dead_text)); });
  EXPECT_TRUE(dp.find("singular") != std::string::npos || dp.find("cannot close") != std::string::npos) << dp;
  // Zeroing B.x with the crank horizontal: S_0 = ∂x_B/∂q = 0, [I S] singular (eq. (5.7)).
  const std::string bx = ErrorOf([] { Parse(FourBarJson("0", "B.x")); });
  EXPECT_NE(bx.find("model.mechanism.actuated: the zeroed dofs make [I S] singular"), std::string::npos) << bx;
  EXPECT_NO_THROW(Parse(FourBarJson("30", "B.x")));  // regular there
  const std::string ax = ErrorOf([] { Parse(FourBarJson("0", "A.x")); });
  EXPECT_NE(ax.find("model.mechanism.actuated[0].zeroed: expected an elastic dof that is not fixed"), std::string::npos) << ax;
  const std::string unk = ErrorOf([] { Parse(FourBarJson("0", "Z.th")); });
  EXPECT_NE(unk.find("model.mechanism.actuated[0].zeroed"), std::string::npos) << unk;
  // Over-constrained: a fifth link B–D leaves no mobility for the actuated crank.
  const std::string over = ErrorOf([] {
    Parse(FourBarJson("0", "crank@A.th", R"(, {"name": "brace", "joints": ["B", "D"], "length": 0.272})"));
  });
  EXPECT_NE(over.find("degrees of freedom"), std::string::npos) << over;
  const std::string frame = ErrorOf([] {
    Parse(FourBarJson("0", "crank@A.th", R"(, {"name": "frame", "joints": ["A", "D"], "length": 0.632})"));
  });
  EXPECT_NE(frame.find("model.mechanism.links[3].joints: a link between two ground joints is the frame"), std::string::npos) << frame;
  std::string t = FourBarJson("0");
  t.replace(t.find("\"length\": 0.39"), 14, "\"length\": -0.39");
  EXPECT_NE(ErrorOf([&] { Parse(t); }).find("model.mechanism.links[1].length"), std::string::npos);
  t = FourBarJson("0");
  t.replace(t.find("\"of\": [\"B\", \"D\"]"), 16, "\"of\": [\"B\", \"A\"]");
  EXPECT_NE(ErrorOf([&] { Parse(t); }).find("model.mechanism.joints[2].branch.of[1]: expected a joint linked to C"),
            std::string::npos);
}

TEST(MechanismProject, FourBarExampleRunsTheModalStudyAndDrawsTheLinkage) {
  const io::Project p = LoadProjectFile(kExamples + "fourbar.json");
  ASSERT_EQ(p.model.kind, ModelKind::kMechanism);
  const model::StructuralAnalysis& a = p.model.Analysis();
  ASSERT_TRUE(a.mechanism);
  EXPECT_EQ(a.free_dofs, 16);
  // The project and the C++ four-bar are the same model.
  const LinearizedMechanism ref = Linearize(FourBarTable61());
  EXPECT_LT(MaxAbs(Eigen::MatrixXd(a.matrices.M) - ref.M), 1e-15);
  EXPECT_LT(MaxAbs(Eigen::MatrixXd(a.matrices.K) - ref.K), 1e-15 * MaxAbs(ref.K));
  EXPECT_LT(MaxAbs(Eigen::MatrixXd(a.matrices.C) - ref.C), 1e-15 * MaxAbs(ref.C));
  // State space = physical first-order form: its eigenvalues are the poles, one unstable (gravity).
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(a.state_space.A).eigenvalues();
  int unstable = 0;
  for (long i = 0; i < ev.size(); ++i) unstable += ev(i).real() > 1e-6;
  EXPECT_EQ(unstable, 1);
  EXPECT_EQ(a.state_space.inputs(), 1);
  EXPECT_EQ(a.state_space.outputs(), 2);
  const StudyResult r = RunStudy(p, *p.FindStudy("modal"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  EXPECT_LT(*r.Find("closure_residual"), 1e-12);
  EXPECT_GT(*r.Find("pole_1_re"), 2.0);  // +2.41: the gravity-unstable rigid-body pole
  EXPECT_LT(*r.Find("pole_2_re"), -2.0);  // and its stable mirror (Table 6.2: ±3.16)
  EXPECT_NEAR(*r.Find("pole_3_im"), 343.47, 0.05);
  // Mode shapes: the linkage at equilibrium (C from the closure) and its deformation.
  const ModeShapeSet shapes = ComputeModeShapes(*p.model.structure, a);
  const ShapeLayer* links = shapes.Find(ShapeLayer::Role::kOutline);
  ASSERT_NE(links, nullptr);
  const Eigen::Vector2d c = ref.config.P.row(2).transpose();
  bool found_c = false;
  for (size_t k = 0; k < links->x.size(); ++k) found_c |= std::hypot(links->x[k] - c.x(), links->y[k] - c.y()) < 1e-12;
  EXPECT_TRUE(found_c);
  EXPECT_GT(c.y(), 0.0);  // above the frame
  double peak = 0;
  for (size_t k = 0; k < links->x.size(); ++k)
    if (!std::isnan(links->x[k])) peak = std::max(peak, std::hypot(links->dx[1][k], links->dy[1][k]));
  EXPECT_NEAR(peak, 1.0, 1e-12);  // normalized deformation of the first elastic mode
  ASSERT_NE(shapes.Find(ShapeLayer::Role::kSupports), nullptr);
  EXPECT_EQ(shapes.Find(ShapeLayer::Role::kSupports)->x.size(), 2u);  // A and D
}

TEST(MechanismProject, ModalDampingIsRefusedForAMechanism) {
  Json j = ParseJsonText(R"({"eigenwork": 1, "name": "x", "model": {"type": "mechanism", "mechanism": )" + FourBarJson("0") +
                             R"(, "modal": {"damping": 0.01, "actuators": [20], "sensors": [{"dof": 20}]}}, "studies": []})",
                         "test");
  const std::string e = ErrorOf([&] { ParseProject(j.dump(), "test"); });
  EXPECT_NE(e.find("model.modal.damping: a mechanism is damped by Rayleigh"), std::string::npos) << e;
  j["model"]["modal"].erase("damping");
  j["model"]["modal"]["sensors"][0]["dof"] = 8;  // crank@A.th: zeroed
  const std::string z = ErrorOf([&] { ParseProject(j.dump(), "test"); });
  EXPECT_NE(z.find("model.modal.sensors[0].dof: expected a model coordinate (not fixed or zeroed), not crank@A.th"),
            std::string::npos) << z;
}

}  // namespace
}  // namespace ew::mechanism
