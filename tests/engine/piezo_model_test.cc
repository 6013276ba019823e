// The piezo-actuated beam of thesis B ch. 8: model (8.1)–(8.7) on the geometry of the
// model_updating example (updating_beam.json), and the refusal of bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "io/project.h"
#include "piezo/piezo_beam.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

using Eigen::VectorXd;

const std::string kExample = ew_test::SourcePath("/assets/examples/piezo_beam.json");

piezo::PiezoBeamSpec ExampleSpec() {
  const io::Project p = LoadProjectFile(kExample);
  piezo::PiezoBeamSpec s;
  s.beam = std::get<structure::BeamModel>(p.model.structure->spec);
  return s;
}

TEST(PiezoModel, SameBeamAsTheUpdatingExample) {
  const io::Project a = LoadProjectFile(kExample);
  const io::Project b = LoadProjectFile(ew_test::SourcePath("/assets/examples/updating_beam.json"));
  const auto& ea = std::get<structure::BeamModel>(a.model.structure->spec).elements;
  const auto& eb = std::get<structure::BeamModel>(b.model.structure->spec).elements;
  ASSERT_EQ(ea.size(), 8u);
  ASSERT_EQ(ea.size(), eb.size());
  for (size_t e = 0; e < ea.size(); ++e) {
    EXPECT_EQ(ea[e].length, eb[e].length);
    EXPECT_EQ(ea[e].rhoA, eb[e].rhoA);
    EXPECT_EQ(ea[e].EJ, eb[e].EJ);
  }
}

TEST(PiezoModel, OriginalSecondModeNearFigure85) {
  // Figure 8.5: the original mode closest to 50 Hz is the second, at 79.95 Hz. Ours (8 equal
  // elements, patch smeared on element 6) is 80.41 Hz: 0.6 % (the element lengths are only in
  // figure 8.1).
  const piezo::PiezoPlant p = piezo::BuildPlant(ExampleSpec(), {});
  const piezo::Modes m = piezo::UndampedModes(p.M, p.K);
  EXPECT_NEAR(m.hz[1], 79.95, 0.01 * 79.95);
  EXPECT_EQ(p.dofs(), 16);
}

TEST(PiezoModel, ActuatorBaseInputAndRayleigh) {
  const piezo::PiezoBeamSpec s = ExampleSpec();
  const piezo::PiezoPlant p = piezo::BuildPlant(s, {});
  // Two opposite torques of 0.034 N m/V at the ends (nodes 5, 6) of element 6 (figure 8.2).
  EXPECT_DOUBLE_EQ(p.b[piezo::PiezoPlant::Theta(5)], -0.034);
  EXPECT_DOUBLE_EQ(p.b[piezo::PiezoPlant::Theta(6)], 0.034);
  EXPECT_DOUBLE_EQ(p.b.cwiseAbs().sum(), 0.068);
  // M S (8.4)-(8.5): S = {1, 0, 1, 0, ...}; Sᵀ M S is the beam's mass without the clamped node's share.
  VectorXd S = VectorXd::Zero(16);
  for (int n = 1; n <= 8; ++n) S[piezo::PiezoPlant::W(n)] = 1;
  EXPECT_NEAR((p.MS - p.M * S).norm(), 0.0, 1e-15);
  // ρA L + the patch (7.2 g over 61 mm, smeared on 61.875 mm) less the clamped node's share of
  // element 1 (consistent mass: 1 − 156/420 of it).
  const double l = 0.495 / 8;
  EXPECT_NEAR(S.dot(p.MS), 0.384 * 0.495 + 0.0072 * l / 0.061 - 0.384 * l * 264 / 420, 1e-9);
  EXPECT_NEAR((p.C - 1.05 * p.M - 25e-6 * p.K).norm(), 0.0, 1e-12 * p.C.norm());
}

TEST(PiezoModel, CurvatureRowIsTheHermiteSecondDerivative) {
  // (8.7) is exact for a cubic deflection: z = x² (θ = 2x) has curvature 2 everywhere, z = x³
  // (θ = 3x²) has 6x.
  const piezo::PiezoBeamSpec s = ExampleSpec();
  const piezo::PiezoPlant p = piezo::BuildPlant(s, {});
  const double xg = 0.495 - 0.175;
  EXPECT_EQ(p.gauge_element, 5);  // element 6: 309.4-371.3 mm from the clamp
  EXPECT_NEAR(p.node_x[p.gauge_element] + p.gauge_s, xg, 1e-12);
  VectorXd q2(16), q3(16);
  for (int n = 1; n <= 8; ++n) {
    const double x = p.node_x[n];
    q2[piezo::PiezoPlant::W(n)] = x * x, q2[piezo::PiezoPlant::Theta(n)] = 2 * x;
    q3[piezo::PiezoPlant::W(n)] = x * x * x, q3[piezo::PiezoPlant::Theta(n)] = 3 * x * x;
  }
  EXPECT_NEAR(p.c_curv.dot(q2), 2.0, 1e-9);
  EXPECT_NEAR(p.c_curv.dot(q3), 6.0 * xg, 1e-9);
  EXPECT_DOUBLE_EQ(p.c_vel[piezo::PiezoPlant::W(8)], 1.0);
}

TEST(PiezoModel, DesiredShapeConfinedToTheOuterHalf) {
  double hz = 0;
  const VectorXd u = piezo::ConfinedDesiredShape(ExampleSpec(), 4, &hz);
  EXPECT_NEAR(u.norm(), 1.0, 1e-12);
  EXPECT_EQ(u.head(8).norm(), 0.0);  // nodes 1-4 at rest
  EXPECT_GT(u[piezo::PiezoPlant::W(8)], 0.0);
  EXPECT_NEAR(hz, 52.28, 0.05);  // the outer 247.5 mm as a cantilever (patch included)
}

TEST(PiezoModel, BadInputNamesTheFieldAndTheReason) {
  piezo::PiezoBeamSpec s = ExampleSpec();
  const VectorXd u = piezo::ConfinedDesiredShape(s, 4);
  piezo::MassDesignOptions o;
  auto message = [&](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { piezo::DesignAddedMasses(s, VectorXd::Ones(15), 2 * M_PI * 50, o, "s"); }),
            "s.desired: expected a vector of length 16 (z, theta of nodes 1..8), got length 15");
  o.lower = 0.1, o.upper = 0.05;
  EXPECT_EQ(message([&] { piezo::DesignAddedMasses(s, u, 2 * M_PI * 50, o, "s"); }),
            "s.mass_bounds: expected [lower, upper] with 0 <= lower <= upper, got [0.1, 0.05]");
  o = {};
  s.mass_nodes = {8, 0};
  EXPECT_EQ(message([&] { piezo::DesignAddedMasses(s, u, 2 * M_PI * 50, o, "s"); }),
            "s.mass_nodes[1]: expected a mass on a free node, got the clamped node 0");
  s = ExampleSpec();
  s.patch_element = 8;
  EXPECT_EQ(message([&] { s.Validate("s"); }), "s.patch_element: expected an element 1..8, got 9");
  s = ExampleSpec();
  s.velocity_node = 0;
  EXPECT_EQ(message([&] { s.Validate("s"); }),
            "s.velocity_node: expected a free node (the clamped node does not move), got 0");
}

TEST(PiezoModel, StudySettingsRefusedWithPath) {
  io::Project p = LoadProjectFile(kExample);
  auto refuse = [&](const io::Json& settings) {
    StudySpec st = *p.FindStudy("ch8");
    st.settings = settings;
    const StudyResult r = RunStudy(p, st, {});  // RunStudy turns the InputError into the message
    return r.status == StudyStatus::kError ? r.message : std::string("no error");
  };
  EXPECT_NE(refuse({{"mass_bounds", {0.2, 0.1}}}).find("studies[0].settings.mass_bounds"), std::string::npos);
  EXPECT_NE(refuse({{"desired", {{"shape", {1.0, 2.0}}}}}).find("settings.desired.shape: expected a vector of length 16"),
            std::string::npos);
  EXPECT_NE(refuse({{"mass_nodes", {8, 0}}}).find("settings.mass_nodes[1]: expected a mass on a free node"), std::string::npos);
}

}  // namespace
}  // namespace ew
