// The model_updating study on its example projects: the synthetic chain recovers its
// perturbation, the noisy one improves the model, every published reference of the examples
// passes, and bad settings are refused naming the field.
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

void ExpectReferences(const std::string& file) {
  io::Project p = ew::LoadProjectFile(kExamples + file);
  for (const auto& s : p.studies) {
    StudyResult r = RunStudy(p, s, {});
    ASSERT_EQ(r.status, StudyStatus::kOk) << file << " / " << s.name << ": " << r.message;
    ASSERT_EQ(r.checks.size(), s.references.size());
    for (const auto& c : r.checks)
      EXPECT_TRUE(c.pass) << file << " / " << s.name << " / " << c.reference.quantity << ": " << c.value << " vs "
                          << c.reference.value << " ± " << c.reference.tolerance;
  }
}

TEST(UpdateStudy, ChainExampleReferences) { ExpectReferences("updating_chain.json"); }
// Chapter 8's beam: the original-model frequencies of Table 8.5 are reproduced within 3 % by the
// assumed mesh; the updated model (eq. (5.24), frequency-only data) is closer to the measurements
// than the nominal one but not equal to the thesis's updated model (docs/validation_notes/updating_beam.md).
TEST(UpdateStudy, BeamChapter8TowardsTable85) {
  io::Project p = ew::LoadProjectFile(kExamples + "updating_beam.json");
  const StudyResult r = RunStudy(p, p.studies[0], {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  for (const auto& c : r.checks)
    if (c.reference.quantity.rfind("frequency_hz_before_", 0) == 0) EXPECT_TRUE(c.pass) << c.reference.quantity << ": " << c.value;
  EXPECT_LT(*r.Find("freq_error_mean_after"), 0.7 * *r.Find("freq_error_mean_before"));  // 4.17 % -> 2.48 %
  EXPECT_NEAR(*r.Find("updated_E"), 66.59e9, 0.01e9);
  EXPECT_NEAR(*r.Find("updated_rho"), 2800.0, 1e-6);  // at its upper bound
  EXPECT_EQ(*r.Find("iterations"), 3.0);
}

TEST(UpdateStudy, NoisyChainImprovesTheModel) {
  io::Project p = ew::LoadProjectFile(kExamples + "updating_chain.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("noisy"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  EXPECT_LT(*r.Find("freq_error_mean_after"), *r.Find("freq_error_mean_before"));
  EXPECT_GE(*r.Find("mass_after"), 0.98 * 10.8 - 1e-9);
  EXPECT_LE(*r.Find("mass_after"), 1.02 * 10.8 + 1e-9);
}

TEST(UpdateStudy, BadSettingsNameTheField) {
  std::string text = io::ReadTextFile(kExamples + "updating_chain.json");
  io::Json doc = io::Json::parse(text);
  doc["studies"][0]["settings"]["parameters"][0]["of"] = "nope";
  try {
    ew::ParseProject(doc.dump(), "bad.json");
    ADD_FAILURE() << "accepted an unknown model parameter";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("studies[0].settings.parameters[0].of"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"nope\""), std::string::npos) << e.what();
  }
  doc = io::Json::parse(text);
  doc["studies"][0]["settings"]["measured"] = "frequency_hz,x1,x2\n10,1\n";
  try {
    ew::ParseProject(doc.dump(), "bad.json");
    ADD_FAILURE() << "accepted both measured and synthetic";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exactly one of"), std::string::npos) << e.what();
  }
  doc["studies"][0]["settings"].erase("synthetic");
  try {
    ew::ParseProject(doc.dump(), "bad.json");
    ADD_FAILURE() << "accepted a short row";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("measured: row 2: expected 3 columns"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ew
