// The model_updating study's figures (thesis B figure 5.8: the MAC matrix as a heat map, the
// frequency errors before/after, the cost along the iterations) rendered by the headless figure
// path, and its result tab registered for the workbench.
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

TEST(HeadlessUpdateFigure, MacHeatMapErrorsAndCostRender) {
  const io::Project p = ew::LoadProjectFile(kAssets + "/examples/updating_chain.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("noisy"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* mac = r.FindFigure("mac");
  ASSERT_NE(mac, nullptr);
  ASSERT_EQ(mac->panels.size(), 2u);
  ASSERT_TRUE(mac->panels[1].heat_map.has_value());
  EXPECT_EQ(mac->panels[1].heat_map->rows, 7);
  for (long i = 0; i < 7; ++i) EXPECT_GT(mac->panels[1].heat_map->At(i, i), 0.9) << "mode " << i + 1;
  for (const char* name : {"mac", "frequency_errors", "cost"}) {
    const Figure* f = r.FindFigure(name);
    ASSERT_NE(f, nullptr) << name;
    const headless::Image img = headless::RenderFigure(*f, 800, 480, kAssets);
    ASSERT_EQ(img.width, 800);
    ASSERT_FALSE(img.plots.empty()) << name;
    EXPECT_GT(test::ColouredPixels(img, img.plots[0]), 200) << name;
  }
  const auto views = ui::MakeStudyViews();
  EXPECT_TRUE(std::any_of(views.begin(), views.end(), [](const auto& v) {
    return v->Serves("model_updating") && v->result_tab() && std::string(v->result_tab()) == "Updating";
  }));
}

}  // namespace
}  // namespace ew
