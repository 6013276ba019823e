// Study "pdss": the example studies' plumbing (quantities, tables, figures, log), the block study
// on a coarse mesh, cancel, and settings errors that name the field.
#include <gtest/gtest.h>

#include <atomic>

#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

bool HasLog(const StudyResult& r, const std::string& text) {
  for (const auto& l : r.log)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

TEST(PdssStudy, TwoMassExampleWritesTheTable41QuantitiesMaskAndFigures) {
  io::Project p = ew::LoadProjectFile(kExamples + "two_mass.json");
  const StudySpec* spec = p.FindStudy("pdss");
  ASSERT_NE(spec, nullptr);
  StudyResult r = RunStudy(p, *spec, {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  for (int mo = 1; mo <= 5; ++mo)
    for (const char* q : {"r2_mo", "Etot_mo", "Evg_inf_mo", "Evg_2_mo"})
      EXPECT_NE(r.Find(q + std::to_string(mo)), nullptr) << q << mo;
  EXPECT_TRUE(HasLog(r, "varying elements (eq. (4-20)): A: [8 16], B: [3 4], C: []"));
  EXPECT_TRUE(HasLog(r, "mo = 4: underdetermined least squares (eq. (4-13))"));
  EXPECT_FALSE(HasLog(r, "mo = 3: underdetermined"));
  // The mask table of eq. (4-21): 5 rows of Q, "*" for varying entries, fixed values otherwise.
  const Table* mask = nullptr;
  for (const auto& [name, t] : r.tables)
    if (name == "mask") mask = &t;
  ASSERT_NE(mask, nullptr);
  ASSERT_EQ(mask->rows.size(), 5u);
  EXPECT_EQ(mask->columns, (std::vector<std::string>{"x1", "x2", "x3", "x4", "u1"}));
  EXPECT_EQ(mask->rows[3][1], io::Json("*"));
  EXPECT_EQ(mask->rows[3][3], io::Json("*"));
  EXPECT_EQ(mask->rows[2][4], io::Json("*"));
  EXPECT_EQ(mask->rows[4][0], io::Json(1.0));
  EXPECT_EQ(mask->rows[4][1], io::Json(-1.0));
  EXPECT_EQ(mask->rows[0][2], io::Json(1.0));
  for (const char* f :
       {"elements_A", "elements_B", "elements_C", "mask", "validation", "error", "eigenfrequency"})
    EXPECT_NE(r.FindFigure(f), nullptr) << f;
  // Figures 4-2 / 4-3: one panel per varying entry (A: 2, B: 2); C has none, so its two fixed
  // nonzero entries are drawn (figure 3-4).
  EXPECT_EQ(r.FindFigure("elements_A")->panels.size(), 2u);
  EXPECT_EQ(r.FindFigure("elements_B")->panels.size(), 2u);
  EXPECT_EQ(r.FindFigure("elements_C")->panels.size(), 2u);
  const Panel& a8 = r.FindFigure("elements_A")->panels[0];
  EXPECT_NE(a8.title.find("A(4,2), element 8"), std::string::npos) << a8.title;
  ASSERT_EQ(a8.series.size(), 3u);
  EXPECT_EQ(a8.series[2].x.size(), 4u);    // the samples
  EXPECT_EQ(a8.series[1].x.size(), 500u);  // PDSS on the validation grid
  // The mask picture: 25 entries, 4 of them varying.
  const Panel& mp = r.FindFigure("mask")->panels[0];
  EXPECT_EQ(mp.series[0].x.size() + mp.series[1].x.size() + mp.series[2].x.size(), 25u);
  EXPECT_EQ(mp.series[0].x.size(), 4u);
  // Figure 4-4: the selected error curves plus the envelope; the gap per order.
  EXPECT_EQ(r.FindFigure("error")->panels[0].series.size(), 26u);
  EXPECT_EQ(r.FindFigure("error")->panels[1].series.size(), 5u);
  // The validation figure shows the references of the study's validation block beside ours.
  const Panel& vp = r.FindFigure("validation")->panels[2];
  ASSERT_EQ(vp.series.size(), 2u);
  EXPECT_EQ(vp.series[1].x.size(), 4u);  // E_vg_inf references for mo = 1 … 4
}

io::Json CoarseBlockProject(int points) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kExamples + "block_with_hole.json"));
  io::Json study = {
      {"name", "pdss"},
      {"type", "pdss"},
      {"settings",
       {{"parameters", {{{"name", "Hy_percent"}, {"values", {5, 32, 59, 85}}}}},
        {"orders", {1, 3}},
        {"ordering", "shape"},
        {"modes", 4},
        {"mesh", {21, 201}},
        {"validation",
         {{"points", points}, {"w_min", 5e3}, {"w_max", 5e4}, {"frequencies", 100}}}}}};
  doc["studies"] = io::Json::array({study});
  return doc;
}

TEST(PdssStudy, BlockOnACoarseMeshWithTheShapeOrdering) {
  io::Project p = ew::ParseProject(CoarseBlockProject(9).dump(), "coarse block");
  std::vector<double> fractions;
  RunControl c;
  c.progress = [&](double f, const std::string&) { fractions.push_back(f); };
  StudyResult r = RunStudy(p, p.studies[0], c);
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  EXPECT_EQ(*r.Find("validation_models"), 9.0);
  EXPECT_EQ(*r.Find("varying_A"), 6.0);  // eq. (6-7)
  EXPECT_EQ(*r.Find("varying_B"), 4.0);
  EXPECT_EQ(*r.Find("varying_C"), 4.0);
  EXPECT_LT(*r.Find("Evg_inf_mo3"), *r.Find("Evg_inf_mo1"));
  EXPECT_EQ(r.Find("r2_mo2"), nullptr);  // only the listed orders
  EXPECT_TRUE(HasLog(r, "shape ordering at sample 3: frequency positions 1 3 2 4"));
  ASSERT_FALSE(fractions.empty());
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  for (size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1] - 1e-12);
}

TEST(PdssStudy, CancelStopsTheStudy) {
  io::Project p = ew::ParseProject(CoarseBlockProject(17).dump(), "coarse block");
  std::atomic<bool> cancel{false};
  RunControl c;
  c.cancel = &cancel;
  c.progress = [&](double f, const std::string&) {
    if (f > 0.1) cancel = true;
  };
  StudyResult r = RunStudy(p, p.studies[0], c);
  EXPECT_EQ(r.status, StudyStatus::kCancelled) << r.message;
}

TEST(PdssStudy, TwoParametersOnATensorGrid) {
  // Two masses given by two plain parameters: 3 × 3 samples, mo = 2 has j_max = 9 = N (full rank,
  // an interpolant), mo = 1 a least-squares fit; 4 × 4 validation models.
  const char* text = R"({"eigenwork": 1, "name": "two parameters", "model": {"type": "lumped",
      "network": {"parameters": [{"name": "ma", "value": 1}, {"name": "mb", "value": 1}],
                  "masses": [{"mass": "ma"}, {"mass": "mb"}], "springs": [{"i": 0, "j": 1, "k": 900}]},
      "modal": {"solver": {"num_modes": 2}, "damping": [0, 0.02], "actuators": [0], "sensors": [{"dof": 1}]}},
    "studies": [{"name": "p", "type": "pdss", "settings": {
      "parameters": [{"name": "ma", "from": 0.5, "to": 1.5, "samples": 3}, {"name": "mb", "values": [0.5, 1, 1.5]}],
      "orders": [1, 2], "validation": {"points": 4, "w_min": 10, "w_max": 100, "frequencies": 50}}}]})";
  io::Project p = ew::ParseProject(text, "two parameters");
  StudyResult r = RunStudy(p, p.studies[0], {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  EXPECT_EQ(*r.Find("samples"), 9.0);
  EXPECT_EQ(*r.Find("validation_models"), 16.0);
  EXPECT_LT(*r.Find("r2_mo2"), 1e-9);  // 9 samples, 9 coefficients
  EXPECT_GT(*r.Find("r2_mo1"), 1e-3);
  EXPECT_FALSE(HasLog(r, "underdetermined"));
  EXPECT_EQ(r.FindFigure("error")->panels[1].series[0].kind, SeriesKind::kMarkers);
}

std::string ParseError(io::Json settings, const std::string& model = "two_mass.json") {
  io::Json doc = io::Json::parse(io::ReadTextFile(kExamples + model));
  doc["studies"] = io::Json::array({{{"name", "p"}, {"type", "pdss"}, {"settings", settings}}});
  try {
    ew::ParseProject(doc.dump(), "t");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PdssStudy, SettingsErrorsNameTheField) {
  const io::Json m = {{{"name", "m"}, {"values", {0.35, 0.7, 1.05, 1.4}}}};
  EXPECT_NE(
      ParseError({{"orders", {3}}})
          .find("studies[0].settings.parameters: expected a value (required field is missing)"),
      std::string::npos);
  EXPECT_EQ(ParseError({{"parameters", {{{"name", "k"}, {"values", {1, 2}}}}}}),
            "studies[0].settings.parameters[0].name: expected a plain parameter (\"k\" is derived "
            "from \"m\" and follows it)");
  EXPECT_EQ(ParseError({{"parameters", {{{"name", "q"}, {"values", {1, 2}}}}}}),
            "studies[0].settings.parameters[0].name: expected a parameter of the network (\"m\"), "
            "not \"q\"");
  EXPECT_NE(ParseError({{"parameters", {{{"name", "m"}, {"values", {0.5, 0.4}}}}}})
                .find("studies[0].settings.parameters[0].values[1]: expected a value larger than "
                      "the previous one"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", {{{"name", "m"}, {"values", {-1, 1}}}}}})
                .find("studies[0].settings.parameters: expected parameter values for which the "
                      "network is valid"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", m}, {"ordering", "size"}})
                .find("studies[0].settings.ordering: expected one of"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", m}, {"modes", 3}})
                .find("studies[0].settings.modes: expected an integer in [1, 2]"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", m}, {"orders", {3, 3}}})
                .find("studies[0].settings.orders[1]: expected an order not listed before"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", m}, {"figure_order", 2}, {"orders", {1, 3}}})
                .find("studies[0].settings.figure_order: expected one of the fitted orders"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", m}, {"classification", {{"sigma", 1}}}})
                .find("studies[0].settings.classification.sigma: unknown field"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", m}, {"validation", {{"w_min", 100}, {"w_max", 10}}}})
                .find("studies[0].settings.validation.w_max: expected a number larger than w_min"),
            std::string::npos);
  EXPECT_NE(ParseError({{"parameters", m}, {"mesh", {21, 201}}})
                .find("studies[0].settings.mesh: expected no mesh"),
            std::string::npos);
  EXPECT_NE(
      ParseError(
          {{"parameters", {{{"name", "Hy_percent"}, {"values", {5, 32.5}}}}}, {"mesh", {21, 41}}},
          "block_with_hole.json")
          .find("studies[0].settings.parameters.Hy_percent: expected a hole size on the grid"),
      std::string::npos);
  EXPECT_EQ(ParseError({{"parameters", m}, {"underdetermined", "basic"}, {"orders", {1, 5}}}),
            "no error");
}

}  // namespace
}  // namespace ew
