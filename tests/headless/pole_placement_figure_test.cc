// The pole_placement study's pole map (thesis B figure 6.4: open-loop, desired and closed-loop
// poles, the LMI region shaded) rendered by the headless figure path, and its result tab
// registered for the workbench.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/project.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"
#include "views/study_view.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

TEST(HeadlessPolePlacementFigure, PoleMapRendersWithTheRegionShaded) {
  const io::Project p = ew::LoadProjectFile(kAssets + "/examples/pole_placement_5dof.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("placement"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("pole_map");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 1u);
  const Panel& panel = fig->panels[0];
  ASSERT_EQ(panel.series.size(), 3u);  // open loop, desired, closed loop
  EXPECT_EQ(panel.series[0].x.size(), 10u);
  EXPECT_EQ(panel.series[1].x.size(), 6u);
  EXPECT_EQ(panel.series[2].x.size(), 10u);
  ASSERT_EQ(panel.regions.size(), 1u);
  // The shaded band lies left of Re = -10 and opens as the sector widens to the left.
  const ShadedRegion& reg = panel.regions[0];
  ASSERT_FALSE(reg.x.empty());
  for (size_t i = 0; i < reg.x.size(); ++i) {
    EXPECT_LT(reg.x[i], -10.0);
    EXPECT_GT(reg.y_high[i], 0.0);
    EXPECT_EQ(reg.y_low[i], -reg.y_high[i]);
  }
  EXPECT_GT(reg.y_high.front(), reg.y_high.back());
  const headless::Image img = headless::RenderFigure(*fig, 800, 560, kAssets);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.plots.size(), 1u);
  EXPECT_GT(test::ColouredPixels(img, img.plots[0]), 300);
  const auto views = ui::MakeStudyViews();
  EXPECT_TRUE(std::any_of(views.begin(), views.end(), [](const auto& v) {
    return v->Serves("pole_placement") && v->result_tab() && std::string(v->result_tab()) == "Poles";
  }));
}

}  // namespace
}  // namespace ew
