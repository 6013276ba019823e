// The "loop_analysis" study on assets/examples/two_mass_loop.json: thesis A Table 5-1 "True model"
// column (2-mass plant of eq. (3-15) at m = 0.8944 kg, flexible-mode damping 0.02 per
// FINDINGS.md; Kp = 42.0825, ωc = 9.0586, ωb = 4.1530), and bad settings failing at parse time.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "io/project.h"
#include "lti/frequency_response.h"
#include "lti/two_mass_plant.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExample = ew_test::SourcePath("/assets/examples/two_mass_loop.json");

StudyResult RunExample() {
  io::Project p = ew::LoadProjectFile(kExample);
  const StudySpec* spec = p.FindStudy("loop_analysis");
  EXPECT_NE(spec, nullptr);
  return spec ? RunStudy(p, *spec, {}) : StudyResult();
}

double Get(const StudyResult& r, const std::string& name) {
  const double* v = r.Find(name);
  EXPECT_NE(v, nullptr) << name;
  return v ? *v : std::nan("");
}

TEST(LoopStudy, ExampleModelIsTheTwoMassPlant) {
  // The example's lumped network, reduced to mass-normalized modes, has the input-output behaviour
  // of the modal form (3-15) (whose states are scaled to a first entry of 1): same poles, same
  // frequency response.
  io::Project p = ew::LoadProjectFile(kExample);
  ASSERT_EQ(p.model.kind, ModelKind::kLumped);
  const lti::StateSpace G = lti::TwoMassPlant(0.8944, 0.02);
  const lti::StateSpace& s = p.model.System();
  ASSERT_EQ(s.A.rows(), 4);
  lti::FrequencyResponseEvaluator eg(G), es(s);
  for (double w : {0.3, 5.0, 40.0, 42.69, 45.0, 300.0}) {
    std::complex<double> a = eg.Evaluate(w)(0, 0), b = es.Evaluate(w)(0, 0);
    EXPECT_LT(std::abs(a - b), 1e-9 * std::abs(a)) << "w = " << w;
  }
}

TEST(LoopStudy, ReproducesTable5_1TrueModel) {
  StudyResult r = RunExample();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  // Tolerances as in the example's validation block (thesis A Table 5-1 prints 1 decimal).
  EXPECT_NEAR(Get(r, "pm_deg"), 42.9, 0.3);
  EXPECT_NEAR(Get(r, "gm_db"), 10.8, 0.2);
  EXPECT_NEAR(Get(r, "hinf_WpS"), 1.0, 0.01);
  EXPECT_EQ(Get(r, "closed_loop_stable"), 1.0);
  EXPECT_LT(Get(r, "ms"), 2.0);  // thesis A §5-1: Ms < 2 is the hard requirement (M = 2)
  EXPECT_LT(Get(r, "wc_gain_rad_s"), Get(r, "wc_phase_rad_s"));
  // The peak of |Wp S| is at the flexible mode (ω2 ≈ 42.7 rad/s, closed loop ≈ 40 rad/s).
  EXPECT_NEAR(Get(r, "hinf_WpS_frequency_rad_s"), 40.1, 0.5);
  // Delay margin: the smallest PM/ω over the crossovers; here the third one (43.8 rad/s,
  // PM 203.6°) is smaller than the first's PM/ω = 0.0918 s.
  EXPECT_LT(Get(r, "delay_margin_s"), Get(r, "pm_deg") * M_PI / 180 / Get(r, "wc_gain_rad_s"));
  EXPECT_NEAR(Get(r, "delay_margin_s"), 0.0811, 1e-4);
  EXPECT_GT(Get(r, "rise_time_s"), 0.0);
  EXPECT_GE(Get(r, "overshoot_pct"), 0.0);
  EXPECT_GT(Get(r, "settling_time_s"), Get(r, "rise_time_s"));
  for (const auto& q : r.quantities) EXPECT_TRUE(std::isfinite(q.second)) << q.first;
  ASSERT_EQ(r.checks.size(), 4u);
  for (const auto& c : r.checks) EXPECT_TRUE(c.pass) << c.reference.quantity << " = " << c.value;
  for (const auto& q : r.quantities) std::printf("  %s = %.6g\n", q.first.c_str(), q.second);
}

TEST(LoopStudy, QuantitiesAreTheDocumentedOnes) {
  StudyResult r = RunExample();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const std::vector<std::string> names = {"pm_deg",
                                          "gm_db",
                                          "wc_gain_rad_s",
                                          "wc_phase_rad_s",
                                          "ms",
                                          "hinf_WpS",
                                          "closed_loop_stable",
                                          "delay_margin_s",
                                          "hinf_WpS_frequency_rad_s",
                                          "rise_time_s",
                                          "overshoot_pct",
                                          "settling_time_s"};
  ASSERT_EQ(r.quantities.size(), names.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(r.quantities[i].first, names[i]);
}

TEST(LoopStudy, CrossoverTableListsEveryCrossover) {
  StudyResult r = RunExample();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Table* t = nullptr;
  for (const auto& [name, table] : r.tables)
    if (name == "crossovers") t = &table;
  ASSERT_NE(t, nullptr);
  // FINDINGS.md: three gain crossovers (rigid body near 8 rad/s, twice around the resonance) and
  // one phase crossover.
  int gain = 0, phase = 0;
  for (const auto& row : t->rows) {
    ASSERT_EQ(row.size(), t->columns.size());
    gain += row[0] == "gain";
    phase += row[0] == "phase";
  }
  EXPECT_EQ(gain, 3);
  EXPECT_EQ(phase, 1);
  // The first row is the headline crossover.
  EXPECT_EQ(t->rows[0][1].get<double>(), Get(r, "wc_gain_rad_s"));
  EXPECT_EQ(t->rows[0][2].get<double>(), Get(r, "pm_deg"));
  for (size_t i = 1; i < 3; ++i)
    EXPECT_GT(t->rows[i][1].get<double>(), t->rows[i - 1][1].get<double>());

  const Table* poles = nullptr;
  for (const auto& [name, table] : r.tables)
    if (name == "closed_loop_poles") poles = &table;
  ASSERT_NE(poles, nullptr);
  EXPECT_EQ(poles->rows.size(), 6u);  // 4 plant states + 2 controller states (lead, roll-off)
  for (const auto& row : poles->rows) EXPECT_LT(row[0].get<double>(), 0.0);
}

TEST(LoopStudy, FiguresArePresent) {
  StudyResult r = RunExample();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* ol = r.FindFigure("open_loop");
  const Figure* s = r.FindFigure("sensitivity");
  const Figure* st = r.FindFigure("step");
  ASSERT_TRUE(ol && s && st);
  ASSERT_EQ(ol->panels.size(), 2u);
  EXPECT_EQ(ol->panels[0].marker_lines.size(), 4u);  // 3 gain + 1 phase crossover
  EXPECT_EQ(ol->panels[0].x_scale, AxisScale::kLog10);
  ASSERT_EQ(s->panels.size(), 2u);
  ASSERT_GE(s->panels[0].series.size(), 2u);
  EXPECT_EQ(s->panels[0].series[0].label, "|S|");
  EXPECT_EQ(s->panels[0].series[1].label, "1/|Wp|");
  EXPECT_EQ(s->panels[1].series[0].label, "|Wp S|");
  // |S| stays below the bound 1/|Wp| on the whole grid (‖Wp S‖∞ ≤ 1, up to the 2e-5 of Table 5-1).
  const auto& S = s->panels[0].series[0].y;
  const auto& bound = s->panels[0].series[1].y;
  for (size_t i = 0; i < S.size(); ++i) EXPECT_LT(S[i], bound[i] + 1e-3) << i;
  ASSERT_EQ(st->panels.size(), 2u);
  const auto& y = st->panels[0].series[0].y;
  ASSERT_EQ(y.size(), 1001u);
  EXPECT_EQ(y.front(), 0.0);
  EXPECT_NEAR(y.back(), 1.0, 0.02);  // settled to the unit DC gain of T
  // Input-disturbance response of a plant with a double integrator under a lead controller
  // without integral action: settles at 1/Kp (G C → Kp G at low frequency).
  EXPECT_NEAR(st->panels[1].series[0].y.back(), 1.0 / 42.0825, 0.02 / 42.0825);
}

// Replaces the study's settings in the example and returns the parse error ("" if none).
std::string ParseErrorWithSettings(const std::string& settings) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kExample));
  doc["studies"][0]["settings"] = io::Json::parse(settings);
  try {
    ew::ParseProject(doc.dump(), "two_mass_loop.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kWeight = R"("weight": {"omega_b": 4.153})";

TEST(LoopStudy, BadSettingsFailAtParseWithTheJsonPath) {
  EXPECT_EQ(
      ParseErrorWithSettings(
          std::string(R"({"controller": {"type": "lead_rolloff", "Kp": -42, "omega_c": 9}, )") +
          kWeight + "}"),
      "studies[0].settings.controller.Kp: expected a positive number, got -42");
  EXPECT_EQ(
      ParseErrorWithSettings(
          std::string(R"({"controller": {"type": "lead_rolloff", "Kp": 42, "omega_c": 9}, )") +
          kWeight + R"(, "t_end": 3})"),
      "studies[0].settings.t_end: unknown field (allowed here: input, output, controller, "
      "weight, w_min, w_max, t_final)");
  EXPECT_EQ(
      ParseErrorWithSettings(
          std::string(R"({"controller": {"type": "lead_rolloff", "Kp": 42, "omega_c": 9}, )") +
          kWeight + R"(, "output": 1})"),
      "studies[0].settings.output: expected an integer in [0, 0], got 1");
  EXPECT_EQ(ParseErrorWithSettings(
                std::string(R"({"controller": {"type": "lead_rolloff", "Kp": 42, "wc": 9}, )") +
                kWeight + "}"),
            "studies[0].settings.controller.wc: unknown field (allowed here: type, Kp, omega_c)");
  EXPECT_EQ(ParseErrorWithSettings(
                std::string(R"({"controller": {"type": "pid", "Kp": 42, "omega_c": 9}, )") +
                kWeight + "}"),
            "studies[0].settings.controller.type: expected one of \"lead_rolloff\", got the string "
            "\"pid\"");
  EXPECT_EQ(ParseErrorWithSettings(
                R"({"controller": {"type": "lead_rolloff", "Kp": 42, "omega_c": 9},
                    "weight": {"omega_b": 4.153, "M": 0}})"),
            "studies[0].settings.weight.M: expected a positive number, got 0");
  EXPECT_EQ(ParseErrorWithSettings(R"({"weight": {"omega_b": 4.153}})"),
            "studies[0].settings.controller: expected a value (required field is missing), got "
            "nothing");
  EXPECT_EQ(
      ParseErrorWithSettings(
          std::string(R"({"controller": {"type": "lead_rolloff", "Kp": 42, "omega_c": 9}, )") +
          kWeight + R"(, "t_final": -1})"),
      "studies[0].settings.t_final: expected a positive number, got -1");
}

TEST(LoopStudy, UnstableLoopIsAnErrorWithoutNonFiniteQuantities) {
  // Kp far above the gain margin (10.8 dB ≈ ×3.5): the closed loop is unstable.
  io::Json doc = io::Json::parse(io::ReadTextFile(kExample));
  doc["studies"][0]["settings"]["controller"]["Kp"] = 42.0825 * 10;
  io::Project p = ew::ParseProject(doc.dump(), "unstable");
  StudyResult r = RunStudy(p, p.studies[0], {});
  EXPECT_EQ(r.status, StudyStatus::kError);
  EXPECT_NE(r.message.find("the closed loop is unstable"), std::string::npos) << r.message;
  EXPECT_EQ(Get(r, "closed_loop_stable"), 0.0);
  EXPECT_EQ(r.Find("pm_deg"), nullptr);
  for (const auto& q : r.quantities) EXPECT_TRUE(std::isfinite(q.second)) << q.first;
}

}  // namespace
}  // namespace ew
