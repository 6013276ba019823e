// The assign_passive study's FRF figure (thesis B figure 2.2: |H_i,5| before and after the
// modification, the targets marked) rendered by the headless figure path, and its result tab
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

TEST(HeadlessAssignFigure, FrfBeforeAndAfterRendersWithTheTargetsMarked) {
  const io::Project p = ew::LoadProjectFile(kAssets + "/examples/partial_5dof.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("partial"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("frf");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 1u);
  const Panel& panel = fig->panels[0];
  ASSERT_EQ(panel.marker_lines.size(), 2u);
  EXPECT_EQ(panel.marker_lines[0].x, 50.0);
  EXPECT_EQ(panel.marker_lines[1].x, 60.0);
  EXPECT_EQ(panel.series.size(), 10u);  // 5 dofs, before and after
  for (const Series& s : panel.series)
    EXPECT_TRUE(std::all_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v) && v > 0; })) << s.label;
  const headless::Image img = headless::RenderFigure(*fig, 800, 560, kAssets);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.plots.size(), 1u);
  EXPECT_GT(test::ColouredPixels(img, img.plots[0]), 300);
  const auto views = ui::MakeStudyViews();
  EXPECT_TRUE(std::any_of(views.begin(), views.end(), [](const auto& v) {
    return v->Serves("assign_passive") && v->result_tab() && std::string(v->result_tab()) == "Assignment";
  }));
}

}  // namespace
}  // namespace ew
