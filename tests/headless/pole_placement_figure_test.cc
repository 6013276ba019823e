// The pole_placement study's pole map (thesis B figure 6.4: open-loop, desired and closed-loop
// poles, the LMI region shaded) rendered by the headless figure path, and its result tab
// registered for the workbench.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
  ASSERT_EQ(panel.series.size(), 3u);  // open loop, closed loop, desired (drawn last)
  EXPECT_EQ(panel.series[0].x.size(), 10u);
  EXPECT_EQ(panel.series[1].x.size(), 10u);
  EXPECT_EQ(panel.series[2].x.size(), 6u);
  EXPECT_EQ(panel.series[2].marker, MarkerShape::kRing);
  ASSERT_EQ(panel.regions.size(), 1u);
  // The shaded band lies left of Re = -10 and opens as the sector widens to the left.
  const ShadedRegion& reg = panel.regions[0];
  ASSERT_FALSE(reg.x.empty());
  for (size_t i = 0; i < reg.x.size(); ++i) {
    EXPECT_LT(reg.x[i], -10.0);
    EXPECT_GT(reg.y_high[i], 0.0);
    // Symmetric about the real axis, cut at the bottom of the view (the top leaves room for the
    // legend above the poles).
    EXPECT_EQ(reg.y_low[i], std::max(panel.y_limits->first, -reg.y_high[i]));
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

test::Rgb Palette(int i) {
  const ImU32 c = plot::PaletteColor(i);
  return {int(c & 0xFF), int((c >> 8) & 0xFF), int((c >> 16) & 0xFF)};
}

// Whether a pixel within `r` px of (x, y) has colour `c` (anti-aliased edges: tolerance 60).
bool ColourNear(const headless::Image& img, ImVec2 p, float r, test::Rgb c) {
  for (int dy = -1; dy <= 1; ++dy)
    for (float a = 0; a < 6.2832f; a += 0.2f) {
      const int x = int(std::lround(p.x + r * std::cos(a))), y = int(std::lround(p.y + r * std::sin(a))) + dy;
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && test::NearColor(test::PixelAt(img, x, y), c, 60))
        return true;
    }
  return false;
}

// Every example's pole map: each desired pole's ring is visible around the closed-loop diamond
// it is assigned to, and no pole is hidden by the legend (corner with the fewest points) or by
// another series: the marker colour is found at each pole that has no other pole within 16 px.
TEST(HeadlessPolePlacementFigure, DesiredPolesStayVisibleAndTheLegendCoversNoPole) {
  for (const char* example : {"pole_placement_5dof.json", "pole_placement_beam.json", "pole_placement_fourbar.json"}) {
    SCOPED_TRACE(example);
    const io::Project p = ew::LoadProjectFile(kAssets + "/examples/" + example);
    const StudyResult r = RunStudy(p, p.studies[0], {});
    ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
    const Figure* fig = r.FindFigure("pole_map");
    ASSERT_NE(fig, nullptr);
    const headless::Image img = headless::RenderFigure(*fig, 1000, 700, kAssets);
    ASSERT_EQ(img.plots.size(), 1u);
    const plot::PlotInfo& info = img.plots[0];
    const Panel& panel = fig->panels[0];
    std::vector<std::pair<ImVec2, int>> all;  // pixel, series
    for (int k = 0; k < 3; ++k)
      for (size_t i = 0; i < panel.series[k].x.size(); ++i)
        all.push_back({info.DataToPixel(panel.series[k].x[i], panel.series[k].y[i]), k});
    int checked = 0;
    for (size_t a = 0; a < all.size(); ++a) {
      const auto [pa, ka] = all[a];
      if (pa.x < info.area_min.x + 10 || pa.x > info.area_max.x - 10 || pa.y < info.area_min.y + 10 ||
          pa.y > info.area_max.y - 10)
        continue;
      bool isolated = true;
      for (size_t b = 0; b < all.size() && isolated; ++b) {
        if (b == a) continue;
        const float d = std::hypot(all[b].first.x - pa.x, all[b].first.y - pa.y);
        // An assigned pole's closed-loop diamond sits inside its ring: that pair is the point.
        const bool pair = (ka == 2 && all[b].second == 1) || (ka == 1 && all[b].second == 2);
        if (d < 16.0f && !(pair && d < 2.0f)) isolated = false;
      }
      if (!isolated) continue;
      ++checked;
      const int colour = ka == 0 ? 0 : ka == 1 ? 3 : 1;
      if (ka == 2) {
        EXPECT_TRUE(ColourNear(img, pa, 7.5f, Palette(1))) << "desired ring at " << pa.x << ", " << pa.y;
        EXPECT_TRUE(ColourNear(img, pa, 1.0f, Palette(3))) << "closed-loop diamond inside the ring";
      } else {
        EXPECT_TRUE(ColourNear(img, pa, ka == 0 ? 3.0f : 1.0f, Palette(colour))) << "series " << ka << " at " << pa.x << ", " << pa.y;
      }
    }
    EXPECT_GE(checked, 10) << example;
  }
}

}  // namespace
}  // namespace ew
