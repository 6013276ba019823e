// The cso study's figures (thesis A figure 5-7 right: |Wp S| at the optima against 1; the Bode of
// L = CG; the nested line search of figures 5-5, 5-6) rendered by the headless figure path.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/project.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

using test::ColouredPixels;

TEST(HeadlessCsoFigure, SensitivityOpenLoopAndLineSearchRender) {
  // Two methods of the example's study keep the test short; the figures are the same kind.
  io::Json doc = io::Json::parse(io::ReadTextFile(kAssets + "/examples/two_mass.json"));
  for (auto& s : doc["studies"])
    if (s["type"] == "cso") {
      s["settings"]["methods"] = {"integrated", "nested_half"};
      s.erase("validation");
    }
  const io::Project p = ew::ParseProject(doc.dump(), "two_mass.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("cso"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  for (const char* name : {"sensitivity", "open_loop", "line_search"}) {
    SCOPED_TRACE(name);
    const Figure* fig = r.FindFigure(name);
    ASSERT_NE(fig, nullptr);
    const headless::Image img = headless::RenderFigure(*fig, 800, 560, kAssets);
    ASSERT_EQ(img.width, 800);
    ASSERT_EQ(img.plots.size(), fig->panels.size());
    const plot::PlotInfo& a = img.plots[0];
    EXPECT_GT(ColouredPixels(img, a), 300);
  }
  // |Wp S| of each optimum stays below the bound 1 and touches it (the constraint is active).
  const Figure* s = r.FindFigure("sensitivity");
  for (const Series& c : s->panels[0].series) {
    if (c.label == "bound 1") continue;
    const double peak = *std::max_element(c.y.begin(), c.y.end());
    EXPECT_LE(peak, 1.0 + 1e-9) << c.label;
    EXPECT_GT(peak, 0.99) << c.label;
  }
}

}  // namespace
}  // namespace ew
