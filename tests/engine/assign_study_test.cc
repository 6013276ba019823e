// The assign_passive study reads its specification from the project: bad input is refused at
// load with the JSON path and the reason; the results carry the tables of the issue.
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

io::Json Example() {
  return io::Json::parse(io::ReadTextFile(ew_test::SourcePath("/assets/examples/partial_5dof.json")));
}

std::string LoadError(const io::Json& doc) {
  try {
    ParseProject(doc.dump(), "assign test");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(AssignStudy, BadSpecificationsNameThePath) {
  const std::string at = "studies[0].settings.";
  io::Json d = Example();
  EXPECT_EQ(LoadError(d), "accepted");
  d["studies"][0]["settings"]["targets"][0]["entries"][1]["value"] = -0.3;
  EXPECT_EQ(LoadError(d), at + "targets[0].entries[1]: an entry is either prescribed (\"value\") or an unknown "
                               "with \"bounds\", not both");
  d = Example();
  d["studies"][0]["settings"]["targets"][0]["entries"][1]["bounds"] = {-0.1, -0.5};
  EXPECT_EQ(LoadError(d), at + "targets[0].entries[1].bounds: expected [lower, upper] with lower <= upper, got [-0.1, -0.5]");
  d = Example();
  d["studies"][0]["settings"]["targets"][1]["entries"].erase(4);
  EXPECT_EQ(LoadError(d), at + "targets[1].entries: expected 5 entries (one per dof), got 4");
  d = Example();
  d["studies"][0]["settings"]["parameters"] = {{{"name", "p"}, {"bounds", {0, 1}}, {"dK", {{1, 0}, {0, 1}}}}};
  EXPECT_EQ(LoadError(d), at + "parameters[0].dK: expected a 5 x 5 matrix (one row per dof), got 2 x 2");
  d = Example();
  io::Json K = io::Json::array();
  for (int i = 0; i < 5; ++i) K.push_back({0, 0, 0, 0, 0});
  K[0][1] = 1.0;
  d["studies"][0]["settings"]["parameters"] = {{{"name", "p"}, {"bounds", {0, 1}}, {"dK", K}}};
  EXPECT_EQ(LoadError(d), at + "parameters[0].dK: expected a symmetric matrix, got an unsymmetric one");
  d = Example();
  d["studies"][0]["settings"]["elements"][0]["bounds"] = {2, 1};
  EXPECT_EQ(LoadError(d), at + "elements[0].bounds: expected [lower, upper] with lower <= upper, got [2, 1]");
  d = Example();
  d["studies"][0]["settings"]["elements"][0]["mass"] = 7;
  EXPECT_EQ(LoadError(d), at + "elements[0].mass: expected an integer in [0, 4], got 7");
}

TEST(AssignStudy, ConstraintsOnUnknownEntriesHold) {
  // Eq. (2.1) constrains [x; y]: u_{1,2} + u_{1,4} <= -0.5 (both unknown) moves Table 2.3's
  // unassigned entries, the assignment stays exact on dofs 1, 3, 5.
  io::Json d = Example();
  d["studies"][0]["settings"]["constraints"] = {
      {{"name", "entries"}, {"coefficients", {{"targets[0].entries[1]", 1.0}, {"targets[0].entries[3]", 1.0}}},
       {"upper", -0.5}}};
  d["studies"][0].erase("validation");
  const io::Project p = ParseProject(d.dump(), "assign test");
  const StudyResult r = RunStudy(p, p.studies[0], {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  EXPECT_LE(*r.Find("bounds_violation_max"), 1e-6);
  const Table* v = nullptr;
  for (const auto& [name, t] : r.tables)
    if (name == "eigenvectors") v = &t;
  ASSERT_NE(v, nullptr);
  // Column 2 is mode 1's obtained vector (scaled to the desired entries).
  EXPECT_LE(v->rows[1][2].get<double>() + v->rows[3][2].get<double>(), -0.5 + 1e-4);
  EXPECT_GT(*r.Find("cos_1"), 0.9999);
  d["studies"][0]["settings"]["constraints"][0]["coefficients"] = {{"targets[0].entries[0]", 1.0}};
  EXPECT_EQ(LoadError(d), "studies[0].settings.constraints[0].coefficients.targets[0].entries[0]: expected the name of "
                          "a modifiable parameter or \"targets[h].entries[j]\" of an unknown entry, got 1.0");
}

TEST(AssignStudy, ResultsCarryTheTablesAndMatrices) {
  const io::Project p = ParseProject(Example().dump(), "assign test");
  const StudyResult r = RunStudy(p, *p.FindStudy("partial"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  for (const char* q : {"freq_error_hz_1", "freq_error_hz_2", "cos_1", "cos_2", "residual", "homotopy_steps",
                        "bounds_violation_max"})
    EXPECT_NE(r.Find(q), nullptr) << q;
  std::map<std::string, const Table*> tables;
  for (const auto& [name, t] : r.tables) tables[name] = &t;
  ASSERT_TRUE(tables.count("parameters") && tables.count("eigenpairs") && tables.count("M") && tables.count("K"));
  EXPECT_EQ(tables["parameters"]->rows.size(), 10u);
  ASSERT_EQ(tables["M"]->rows.size(), 5u);
  // The modified M is the original diagonal plus the mass modifications of the parameters table.
  const double m1 = tables["M"]->rows[0][0].get<double>();
  EXPECT_NEAR(m1, 1.727 + tables["parameters"]->rows[0][3].get<double>(), 1e-12);
  EXPECT_EQ(tables["M"]->rows[0][1].get<double>(), 0.0);
  // K's row sums are the ground springs (original + modification).
  double row0 = 0;
  for (const auto& v : tables["K"]->rows[0]) row0 += v.get<double>();
  EXPECT_NEAR(row0, 94260 + tables["parameters"]->rows[5][3].get<double>(), 1e-6);
  ASSERT_NE(r.FindFigure("frf"), nullptr);
}

}  // namespace
}  // namespace ew
