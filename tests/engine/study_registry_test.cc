// The study-type registry: a new study type is one file. This test file is that file for a tiny
// "static_gain" study (the DC gain G(0) = D − C A⁻¹ B of one channel of a state-space model): it
// registers the type here, and nothing else in the tree names it, yet projects validate, run and
// check it like any engine study.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "study/registry.h"
#include "support/paths.h"

namespace ew {
namespace {

struct StaticGainSettings {
  long input = 0, output = 0;
};

const SettingsSchema& StaticGainSchema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("input", SettingKind::kChannel).Default(0).Doc("input of the channel");
    s.Add("output", SettingKind::kChannel).Output().Default(0).Doc("output of the channel");
    return s;
  }();
  return schema;
}

StaticGainSettings ReadStaticGainSettings(const io::Project& p, const io::JsonReader& s) {
  if (p.model.IsStructural())
    s.FailMessage("a state-space model for a static_gain study, got a structural model");
  const StudySettings in(StaticGainSchema(), s, &p.model);
  return {in.Channel("input"), in.Channel("output")};
}

int g_static_gain_runs = 0;      // computations, to see RunStudy's cache at work
int g_static_gain_presents = 0;

StudyResult RunStaticGain(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  ++g_static_gain_runs;
  control.Report(0.5, "solve A x = B");
  const StaticGainSettings g =
      ReadStaticGainSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  const lti::StateSpace& sys = p.model.System();
  StudyResult r;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(sys.A);
  if (!lu.isInvertible()) {
    r.status = StudyStatus::kError;
    r.message = "A is singular: the model has a pole at s = 0 and no static gain";
    return r;
  }
  const Eigen::VectorXd x = lu.solve(sys.B.col(g.input));
  r.Set("static_gain", sys.D(g.output, g.input) - sys.C.row(g.output).dot(x));
  control.ReportIteration(1, *r.Find("static_gain"), 0.0);
  return r;
}

StudyType StaticGainStudyType() {
  StudyType t;
  t.type = "static_gain";
  t.description = "Static (DC) gain D - C A^-1 B of one channel of a state-space model";
  t.settings = StaticGainSchema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadStaticGainSettings(p, s); };
  t.run = RunStaticGain;
  // Kept for the session like the long studies (a real static gain is too cheap to keep).
  t.cache_model_key = [](const io::Project& p, const StudySpec&) {
    return p.document.contains("model") ? p.document["model"].dump() : std::string();
  };
  t.present = [](const io::Project&, const StudySpec&, StudyResult& r) {
    ++g_static_gain_presents;
    r.Set("presented", 1.0);
  };
  return t;
}
EW_REGISTER_STUDY_TYPE(StaticGainStudyType);

// The two-mode example with a static_gain study in place of its studies: mode 1 contributes
// 1823.29 / 1823.29 = 1, mode 2 −3240 / 32400 = −0.1, so G(0) = 0.9.
io::Json TwoModeProjectWith(const io::Json& study) {
  io::Json doc =
      io::Json::parse(io::ReadTextFile(ew_test::SourcePath("/assets/examples/statespace_bode.json")));
  doc["studies"] = io::Json::array({study});
  return doc;
}

TEST(StudyRegistry, ATypeRegisteredInItsOwnFileRunsLikeTheEngineTypes) {
  const StudyType* t = FindStudyType("static_gain");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->settings_keys, (std::vector<std::string>{"input", "output"}));
  const io::Json study = {{"name", "dc"},
                          {"type", "static_gain"},
                          {"settings", {{"output", "displacement"}}},
                          {"validation",
                           {{"static_gain",
                             {{"value", 0.9}, {"tolerance", 1e-12}, {"source", "closed form"}}}}}};
  const io::Project p = ew::ParseProject(TwoModeProjectWith(study).dump(), "static_gain.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("dc"), RunControl{});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const double* gain = r.Find("static_gain");
  ASSERT_NE(gain, nullptr);
  EXPECT_NEAR(*gain, 0.9, 1e-12);
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_TRUE(r.checks[0].pass);
}

TEST(StudyRegistry, RunStudyKeepsResultsByModelAndSettings) {
  const auto project_with = [](const io::Json& settings, double d) {
    io::Json doc = TwoModeProjectWith({{"name", "dc"}, {"type", "static_gain"}, {"settings", settings}});
    doc["model"]["D"] = {{d}};
    return ew::ParseProject(doc.dump(), "static_gain.json");
  };
  const auto run = [](const io::Project& p) { return RunStudy(p, *p.FindStudy("dc"), RunControl{}); };
  const io::Project a = project_with({{"input", 0}}, 0.25);
  const int runs = g_static_gain_runs, presents = g_static_gain_presents;
  const StudyResult first = run(a);
  ASSERT_EQ(first.status, StudyStatus::kOk) << first.message;
  EXPECT_NEAR(*first.Find("static_gain"), 1.15, 1e-12);
  const StudyResult again = run(a);
  EXPECT_EQ(g_static_gain_runs, runs + 1) << "the same model and settings are served from the cache";
  EXPECT_EQ(*again.Find("static_gain"), *first.Find("static_gain"));
  ASSERT_FALSE(again.log.empty());
  EXPECT_NE(again.log.back().find("stored result"), std::string::npos);
  EXPECT_EQ(g_static_gain_presents, presents + 2) << "present runs after the computation and after a hit";
  EXPECT_EQ(*again.Find("presented"), 1.0);
  // The stored result carries the history of the run that computed it.
  ASSERT_EQ(again.history.progress.size(), 1u);
  EXPECT_EQ(again.history.progress[0].second, "solve A x = B");
  ASSERT_EQ(again.history.iterations.size(), 1u);
  EXPECT_NEAR(again.history.iterations[0].cost, 1.15, 1e-12);
  // Settings that mean the same (a default written out) are the same key.
  run(project_with({{"input", 0}, {"output", 0}}, 0.25));
  EXPECT_EQ(g_static_gain_runs, runs + 1);
  // Another model computes again.
  const StudyResult other_model = run(project_with({{"input", 0}}, 0.5));
  EXPECT_NEAR(*other_model.Find("static_gain"), 1.4, 1e-12);
  EXPECT_EQ(g_static_gain_runs, runs + 2);
}

TEST(StudyRegistry, ResultsJsonCarriesTheRunsHistory) {
  io::Json doc = TwoModeProjectWith({{"name", "dc"}, {"type", "static_gain"}, {"settings", io::Json::object()}});
  doc["model"]["D"] = {{0.125}};  // a model no other test runs: computed, not stored
  const io::Project p = ParseProject(doc.dump(), "static_gain.json");
  int reports = 0;
  RunControl control;
  control.progress = [&](double, const std::string&) { ++reports; };
  const io::Json j = RunStudy(p, *p.FindStudy("dc"), control).ToJson({});
  EXPECT_EQ(j["history"]["progress"].size(), 1u);
  EXPECT_EQ(j["history"]["iterations"][0][0], 1);
  EXPECT_EQ(j["history"]["dropped_iterations"], 0);
  EXPECT_EQ(reports, 1) << "the caller's control still sees every report";
}

TEST(StudyRegistry, ItsSettingsAreValidatedWhenTheProjectIsRead) {
  const io::Json study = {{"name", "dc"}, {"type", "static_gain"}, {"settings", {{"input", 3}}}};
  try {
    ew::ParseProject(TwoModeProjectWith(study).dump(), "static_gain.json");
    FAIL() << "an input index out of range must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("studies[0].settings.input"), std::string::npos) << e.what();
  }
}

TEST(StudyRegistry, TypesAreListedOnceSortedByName) {
  const auto& types = StudyTypes();
  ASSERT_FALSE(types.empty());
  for (size_t i = 1; i < types.size(); ++i) EXPECT_LT(types[i - 1].type, types[i].type);
  for (const char* engine_type : {"bode", "cso", "loop_analysis", "modal", "modal_sweep",
                                  "optimization", "pareto", "pdss"})
    EXPECT_NE(FindStudyType(engine_type), nullptr) << engine_type;
}

}  // namespace
}  // namespace ew
