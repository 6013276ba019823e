// Studies "hybrid" and "hybrid_sweep" (thesis B ch. 7): the 5-dof example meets its references
// (the designed pipelines all; the Table 7.4 rebuild all but the three values the note explains),
// the result carries the documented quantities and tables, and bad settings are refused with the
// JSON path and the reason.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

TEST(HybridStudy, FiveDofExampleMeetsItsReferences) {
  const io::Project p = ew::LoadProjectFile(kExamples + "hybrid_5dof.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("hybrid"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  ASSERT_EQ(r.checks.size(), p.FindStudy("hybrid")->references.size());
  for (const auto& c : r.checks)
    EXPECT_TRUE(c.pass) << c.reference.quantity << ": " << c.value << " vs " << c.reference.value;
  for (const char* pre : {"active_", "dsm_", "dsm_active_", "alg1_ig1_", "alg1_ig2_", "alg2_"}) {
    for (const char* q : {"freq_error_hz_1", "freq_error_hz_2", "cos_1", "cos_2", "norm_dM", "norm_dK", "norm_G"})
      EXPECT_NE(r.Find(std::string(pre) + q), nullptr) << pre << q;
    for (const char* m : {"M", "K", "B"}) EXPECT_NE(r.FindTable(std::string(pre) + m), nullptr) << pre << m;
  }
  EXPECT_EQ(r.FindTable("dsm_G"), nullptr);  // no controller in the passive pipeline
  ASSERT_NE(r.FindTable("alg1_ig1_G"), nullptr);
  EXPECT_EQ(r.FindTable("alg1_ig1_G")->rows.size(), 5u);
  EXPECT_EQ(r.FindTable("alg1_ig1_B")->rows[1][1], io::Json(1.0));  // unit force on m2
  EXPECT_EQ(r.FindTable("modifications")->rows.size(), 10u);
}

TEST(HybridStudy, Table74RebuildFailsOnlyWhereTheNoteSays) {
  const io::Project p = ew::LoadProjectFile(kExamples + "hybrid_5dof.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("table_7_4"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  std::set<std::string> failed;
  for (const auto& c : r.checks)
    if (!c.pass) failed.insert(c.reference.quantity);
  // docs/validation_notes/hybrid_5dof.md, "Not reproduced".
  EXPECT_EQ(failed, (std::set<std::string>{"dsm_freq_error_hz_1", "dsm_freq_error_hz_2", "dsm_active_cos_2"}));
  EXPECT_GT(r.checks.size(), 30u);
}

std::string Project(const std::string& settings) {
  return R"({"eigenwork": 1, "name": "t", "model": {"type": "lumped", "network": {"masses": [
    {"name": "m1", "mass": 1.34}, {"name": "m2", "mass": 2.61}, {"name": "m3", "mass": 8.21}],
    "springs": [{"i": 0, "j": 1, "k": 82100}, {"i": 1, "j": 2, "k": 73500}, {"i": 0, "j": "ground", "k": 98900},
    {"i": 1, "j": "ground", "k": 98900}, {"i": 2, "j": "ground", "k": 98900}]},
    "modal": {"solver": {"num_modes": 3}, "damping": 0.005, "actuators": [0], "sensors": [{"dof": 0}]}},
    "studies": [{"name": "s", "type": "hybrid", "settings": )" + settings + "}]}";
}

void ExpectRefused(const std::string& settings, const std::string& path, const std::string& reason) {
  try {
    ew::ParseProject(Project(settings), "t.json");
    ADD_FAILURE() << "accepted: " << settings;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(HybridStudy, BadSettingsAreRefusedWithThePathAndReason) {
  const std::string el = R"("elements": [{"name": "m3", "mass": 2, "bounds": [0, 2]}])";
  // The settings parse when consistent.
  EXPECT_NO_THROW(ew::ParseProject(
      Project("{" + el + R"(, "actuators": [0], "targets": [{"name": "a", "frequency_hz": 30, "entries": [1, 0.5, 0.2]}]})"),
      "t.json"));
  // A desired vector of the wrong length.
  ExpectRefused("{" + el + R"(, "actuators": [0], "targets": [{"name": "a", "frequency_hz": 30, "entries": [1, 0.5]}]})",
                "studies[0].settings.targets[0]", "3");
  // Bounds with lower > upper.
  ExpectRefused(R"({"elements": [{"name": "m3", "mass": 2, "bounds": [2, 0]}], "actuators": [0],
                    "targets": [{"name": "a", "frequency_hz": 30, "entries": [1, 0.5, 0.2]}]})",
                "studies[0].settings.elements[0].bounds", "");
  // An actuator on a clamped dof.
  ExpectRefused("{" + el + R"(, "actuators": [0, 1], "clamped": [1],
                    "targets": [{"name": "a", "frequency_hz": 30, "entries": [1, 0, 0.2]}]})",
                "studies[0].settings.actuators[1]", "dof 1 is clamped");
  // A desired vector that moves a clamped dof.
  ExpectRefused("{" + el + R"(, "actuators": [0], "clamped": [1],
                    "targets": [{"name": "a", "frequency_hz": 30, "entries": [1, 0.5, 0.2]}]})",
                "studies[0].settings.targets[0].entries[1]", "0 (dof 1 is clamped)");
  // A target entry that is not a number (hybrid needs the complete vector).
  ExpectRefused("{" + el + R"(, "actuators": [0],
                    "targets": [{"name": "a", "frequency_hz": 30, "entries": [1, {"bounds": [0, 1]}, 0.2]}]})",
                "studies[0].settings.targets[0].entries[1]", "complete desired vector");
  // given_modifications of the wrong length.
  ExpectRefused("{" + el + R"(, "actuators": [0], "given_modifications": {"alg2": [1, 2]},
                    "targets": [{"name": "a", "frequency_hz": 30, "entries": [1, 0.5, 0.2]}]})",
                "studies[0].settings.given_modifications.alg2", "1");
}

TEST(HybridStudy, SweepOnAShortRange) {
  io::Project p = ew::LoadProjectFile(kExamples + "hybrid_30dof.json");
  StudySpec spec = *p.FindStudy("nb_sweep");
  spec.settings["nb_values"] = io::Json::array({1, 2});
  spec.references.clear();
  const StudyResult r = RunStudy(p, spec, {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  ASSERT_NE(r.FindTable("sweep"), nullptr);
  EXPECT_EQ(r.FindTable("sweep")->rows.size(), 2u);
  EXPECT_GT(*r.Find("cos_alg1_nb1"), *r.Find("cos_open_nb1"));
  EXPECT_GT(*r.Find("cos_alg2_nb1"), *r.Find("cos_open_nb1"));
  EXPECT_GT(*r.Find("cos_alg2_nb2"), *r.Find("cos_open_nb2"));
  EXPECT_GE(*r.Find("seconds_alg2_total"), 0.0);
}

}  // namespace
}  // namespace ew
