// The hybrid studies' figures rendered by the headless figure path (thesis B ch. 7): the
// pipelines of Table 7.5 side by side, the cosines before and after, the mode-shape comparison,
// the N_B sweep (figure 7.2, on a short sweep), and the result tab registered for both types.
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

TEST(HeadlessHybridFigure, PipelinesCosinesAndModeShapesRender) {
  const io::Project p = ew::LoadProjectFile(kAssets + "/examples/hybrid_5dof.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("hybrid"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* pip = r.FindFigure("pipelines");
  ASSERT_NE(pip, nullptr);
  ASSERT_EQ(pip->panels.size(), 2u);
  ASSERT_EQ(pip->panels[0].series.size(), 2u);          // one bar series per target
  EXPECT_EQ(pip->panels[0].series[0].y.size(), 6u);     // one bar per pipeline
  EXPECT_EQ(pip->panels[0].x_ticks.size(), 6u);
  const Figure* cos = r.FindFigure("cosines");
  ASSERT_NE(cos, nullptr);
  EXPECT_NEAR(cos->panels[0].series[0].y[0], 0.0447, 5e-5);  // before: the 39 Hz target
  const Figure* shapes = r.FindFigure("mode_shapes");
  ASSERT_NE(shapes, nullptr);
  EXPECT_EQ(shapes->panels.size(), 2u);
  for (const Figure* f : {pip, cos, shapes}) {
    const headless::Image img = headless::RenderFigure(*f, 800, 560, kAssets);
    ASSERT_EQ(img.width, 800);
    ASSERT_EQ(img.plots.size(), f->panels.size());
    for (const auto& plot : img.plots) EXPECT_GT(test::ColouredPixels(img, plot), 300) << f->name;
  }
  ASSERT_NE(r.FindTable("pipelines"), nullptr);
  ASSERT_NE(r.FindTable("alg2_G"), nullptr);
  EXPECT_EQ(r.FindTable("alg2_G")->rows.size(), 5u);
  const auto views = ui::MakeStudyViews();
  for (const char* type : {"hybrid", "hybrid_sweep"})
    EXPECT_TRUE(std::any_of(views.begin(), views.end(), [type](const auto& v) {
      return v->Serves(type) && v->result_tab() && std::string(v->result_tab()) == "Hybrid";
    })) << type;
}

TEST(HeadlessHybridFigure, SweepRendersCosineAndTime) {
  // The 30-dof project with a short sweep (N_B = 2, 3): figure 7.2's two panels.
  io::Project p = ew::LoadProjectFile(kAssets + "/examples/hybrid_30dof.json");
  StudySpec spec = *p.FindStudy("nb_sweep");
  spec.settings["nb_values"] = io::Json::array({2, 3});
  const StudyResult r = RunStudy(p, spec, {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* f = r.FindFigure("nb_sweep");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->panels.size(), 2u);
  EXPECT_EQ(f->panels[0].series.size(), 3u);
  EXPECT_EQ(f->panels[0].series[1].x.size(), 2u);
  EXPECT_GE(*r.Find("cos_alg2_nb3"), *r.Find("cos_open_nb3"));
  const headless::Image img = headless::RenderFigure(*f, 800, 560, kAssets);
  ASSERT_EQ(img.plots.size(), 2u);
  EXPECT_GT(test::ColouredPixels(img, img.plots[0]), 300);
}

}  // namespace
}  // namespace ew
