// Study "pole_placement" (thesis B ch. 6): the example projects meet their references, the result
// carries the documented quantities, tables and figure, and bad settings name their JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/input_error.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

void ExpectExample(const std::string& file) {
  io::Project p = ew::LoadProjectFile(kExamples + file);
  ASSERT_EQ(p.studies.size(), 1u);
  const StudyResult r = RunStudy(p, p.studies[0], {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << file << ": " << r.message;
  for (const auto& c : r.checks)
    EXPECT_TRUE(c.pass) << file << " / " << c.reference.quantity << ": " << c.value;
  for (const char* q : {"assigned_residual_max", "free_poles_in_region", "free_pole_margin_min", "gain_norm_f",
                        "gain_norm_g", "sdp_iterations"})
    EXPECT_NE(r.Find(q), nullptr) << q;
  EXPECT_LE(*r.Find("assigned_residual_max"), 1e-8);
  EXPECT_EQ(*r.Find("free_poles_in_region"), 1.0);
  EXPECT_GT(*r.Find("free_pole_margin_min"), 0.0);
  for (const char* t : {"poles", "f", "g", "M", "C", "K", "b"}) {
    bool found = false;
    for (const auto& [name, table] : r.tables) found = found || name == t;
    EXPECT_TRUE(found) << t;
  }
  ASSERT_NE(r.FindFigure("pole_map"), nullptr);
  EXPECT_EQ(r.FindFigure("pole_map")->panels[0].regions.size(), 1u);
  // Closed-loop responses (r through b, output q at output_dof): both routes agree, the
  // assigned damping lowers the peak, the time span is 8 time constants of the slowest pole.
  for (const char* name : {"frequency_response", "impulse_response"}) {
    ASSERT_NE(r.FindFigure(name), nullptr) << name;
    ASSERT_EQ(r.FindFigure(name)->panels.size(), 2u) << name;
  }
  EXPECT_LE(*r.Find("frf_check"), 1e-8);
  EXPECT_LT(*r.Find("frf_peak_closed"), *r.Find("frf_peak_open"));
  const Series& impulse = r.FindFigure("impulse_response")->panels[0].series[0];
  EXPECT_NEAR(impulse.x.back(), 8.0 / *r.Find("slowest_decay_rate"), 1e-9 * impulse.x.back());
  for (const auto& l : r.log) std::cout << file << ": " << l << "\n";
  std::cout << file << ": residual " << *r.Find("assigned_residual_max") << ", margin "
            << *r.Find("free_pole_margin_min") << ", |f| " << *r.Find("gain_norm_f") << ", |g| "
            << *r.Find("gain_norm_g") << ", min-norm " << *r.Find("gain_norm_min_norm_particular") << "\n";
}

TEST(PolesStudy, FiveDofExample) { ExpectExample("pole_placement_5dof.json"); }
TEST(PolesStudy, BeamExample) { ExpectExample("pole_placement_beam.json"); }

std::string Project(const std::string& settings) {
  return R"({"eigenwork": 1, "name": "t", "model": {"type": "lumped", "network": {"masses": [{"name": "a", "mass": 1},
    {"name": "b", "mass": 2}], "springs": [{"i": 0, "j": 1, "k": 100}, {"i": 0, "j": "ground", "k": 100}]},
    "modal": {"solver": {"num_modes": 2}, "damping": 0.01, "actuators": [0], "sensors": [{"dof": 0}]}}, "studies": [{"name": "s", "type": "pole_placement", "settings": )" + settings + "}]}";
}

TEST(PolesStudy, BadSettingsNameThePath) {
  auto message = [](const std::string& settings) {
    try {
      ew::ParseProject(Project(settings), "t.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"input_dof": 0})").find("studies[0].settings.targets"), std::string::npos)
      << message(R"({"input_dof": 0})");
  const std::string m2 = message(R"({"input_dof": 0, "targets": [[-1, 2], [-1, -2]], "region": [{"type": "cone"}]})");
  EXPECT_NE(m2.find("studies[0].settings.region[0].type"), std::string::npos) << m2;
  const std::string m3 = message(R"({"b": [1, 0, 0], "targets": [[-1, 2], [-1, -2]]})");
  EXPECT_NE(m3.find("studies[0].settings.b"), std::string::npos) << m3;
  const std::string m4 = message(R"({"input_dof": 0, "output_dof": 2, "targets": [[-1, 2], [-1, -2]]})");
  EXPECT_NE(m4.find("studies[0].settings.output_dof"), std::string::npos) << m4;
}

TEST(PolesStudy, NonSelfConjugateTargetsAreAnErrorStatus) {
  // Numerical infeasibility is a status with the reason, not an exception (engine cases:
  // tests/engine/poles_placement_test.cc).
  io::Project p = ew::ParseProject(Project(R"({"input_dof": 0, "targets": [[-1, 2]]})"), "t.json");
  const StudyResult r = RunStudy(p, p.studies[0], {});
  EXPECT_EQ(r.status, StudyStatus::kError);
  EXPECT_NE(r.message.find("not self-conjugate"), std::string::npos) << r.message;
}

TEST(PolesStudy, UncontrollablePoleIsAnErrorStatusWithTheReason) {
  // M = diag(1, 2), K = [200 -100; -100 100]: the mode of ω² = (500 - √170000)/4 is
  // φ = {1, (200 - ω²)/100}; a force b ⟂ φ cannot move its poles (rank test (6.2)).
  const double w2 = (500.0 - std::sqrt(170000.0)) / 4.0, phi2 = (200.0 - w2) / 100.0;
  char settings[200];
  std::snprintf(settings, sizeof settings, R"({"b": [%.17g, -1], "targets": [[-1, 20], [-1, -20]]})", phi2);
  io::Project p = ew::ParseProject(Project(settings), "t.json");
  const StudyResult r = RunStudy(p, p.studies[0], {});
  EXPECT_EQ(r.status, StudyStatus::kError);
  EXPECT_NE(r.message.find("is uncontrollable (rank condition (6.2) fails"), std::string::npos) << r.message;
}

TEST(PolesStudy, ARegionThatCannotHoldTheFreePolesIsAnErrorStatusWithTheReason) {
  // |z| < 1 and Re z < -10 have no point in common: the SDP (6.17)-(6.18) is infeasible.
  io::Project p = ew::ParseProject(
      Project(R"({"input_dof": 0, "targets": [[-1, 20], [-1, -20]], "region": [{"type": "disk", "center": 0, "radius": 1},
               {"type": "half_plane", "alpha": 10}]})"),
      "t.json");
  const StudyResult r = RunStudy(p, p.studies[0], {});
  EXPECT_EQ(r.status, StudyStatus::kError);
  EXPECT_NE(r.message.find("has no solution with X >= I for the region |z - 0| < 1 and Re(z) < -10"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("the free poles cannot be placed there"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace ew
