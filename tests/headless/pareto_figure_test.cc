// The pareto study's figures (thesis A figures 6-6, 6-7, 6-12, 6-15 and the optimum's Bode,
// sensitivity and step responses) rendered by the headless figure path, and the CSO panel drawn
// in the workbench with the study's result against its references.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "io/project.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

namespace fs = std::filesystem;
const std::string kAssets = ew_test::SourcePath("/assets");

using test::ColouredPixels;

// The example's study on a few values around the 35 -> 36 % switch (the example runs all 81).
io::Json ShortParetoProject() {
  io::Json doc = io::Json::parse(io::ReadTextFile(kAssets + "/examples/block_with_hole.json"));
  io::Json study;
  for (auto& s : doc["studies"])
    if (s["name"] == "pareto") study = s;
  study["settings"]["values"] = {30, 34, 35, 36, 40, 85};
  study["settings"]["orderings"] = {"shape"};
  study["settings"].erase("true_model");
  study["validation"] = {{"Hy_opt_percent", {{"value", 35.5}, {"tolerance", 0.5}, {"source", "thesis A Table 6-4"}}}};
  doc["studies"] = io::Json::array({study});
  return doc;
}

TEST(HeadlessParetoFigure, FrontAlphaContourOptimumAndFixedControllerRender) {
  const io::Project p = ew::ParseProject(ShortParetoProject().dump(), "block_with_hole.json");
  const StudyResult r = RunStudy(p, p.studies[0], {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  for (const char* name : {"pareto", "alpha_sweep", "contour", "optimum_loop", "optimum_sensitivity",
                           "optimum_step", "fixed_controller"}) {
    SCOPED_TRACE(name);
    const Figure* fig = r.FindFigure(name);
    ASSERT_NE(fig, nullptr);
    const headless::Image img = headless::RenderFigure(*fig, 800, 560, kAssets);
    ASSERT_EQ(img.plots.size(), fig->panels.size());
    const plot::PlotInfo& a = img.plots[0];
    EXPECT_GT(ColouredPixels(img, a), 300);
  }
  // Figure 6-6: the front peaks at 35 %, with the 2 <-> 3 switches of the PDSS model between 34
  // and 35 % and (the values jump from 40 to 85 %) between 40 and 85 % as vertical lines at the
  // mass halfway.
  const Panel& front = r.FindFigure("pareto")->panels[0];
  ASSERT_EQ(front.marker_lines.size(), 2u);
  EXPECT_NEAR(front.marker_lines[1].x, 756.0 * (1 - 0.5 * 0.625), 1e-9);
  EXPECT_EQ(front.marker_lines[0].note, "2<->3");
  EXPECT_NEAR(front.marker_lines[0].x, 756.0 * (1 - 0.5 * 0.345), 1e-9);
  const Series& s = front.series[0];
  const size_t peak = std::max_element(s.y.begin(), s.y.end()) - s.y.begin();
  EXPECT_NEAR(s.x[peak], 756.0 * (1 - 0.5 * 0.35), 1e-9);
  // The optimum's |Wp S| touches 1 and stays below it.
  for (const Series& c : r.FindFigure("optimum_sensitivity")->panels[0].series)
    if (c.label == "|Wp S|") {
      const double mx = *std::max_element(c.y.begin(), c.y.end());
      EXPECT_LE(mx, 1.0 + 1e-9);
      EXPECT_GT(mx, 0.98);
    }
}

TEST(HeadlessParetoFigure, CsoPanelShowsTheResultAgainstTheThesis) {
  const fs::path file = fs::temp_directory_path() / "eigenwork_pareto_panel.json";
  io::WriteFileAtomic(file.string(), ShortParetoProject().dump(2));
  bool ran = false, open = false;
  std::string why;
  headless::DriveWorkbench(file.string(), 1400, 900, kAssets, {{"CSO panel", true}}, 4,
                           [&](int f, ui::App& app, ImGuiIO&) {
                             if (f == 1) {
                               const StudyResult* r = app.RunStudyNow("pareto");
                               ran = r && r->status == StudyStatus::kOk && r->checks.size() == 1 &&
                                     r->checks[0].pass;
                               why = !r ? "no result: " + (app.log().empty() ? std::string() : app.log().back().text)
                                        : r->message + " (" + std::to_string(r->checks.size()) + " checks)";
                             }
                             if (f == 3) {
                               const auto w = app.OpenWindows();
                               open = std::find(w.begin(), w.end(), "CSO panel") != w.end();
                             }
                           });
  EXPECT_TRUE(ran) << why;
  EXPECT_TRUE(open);
}

}  // namespace
}  // namespace ew
