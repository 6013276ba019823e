// The piezo_beam study's figures (thesis B figures 8.5-8.7 and 8.12: mode shapes; the design grid;
// figure 8.13: observer outputs; the closed-loop time response; figure 8.21: FRFs with and without
// control) rendered by the headless figure path, and its result tab registered for the workbench.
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

TEST(HeadlessPiezoFigure, ShapesObserverLoopAndFrfsRender) {
  const io::Project p = ew::LoadProjectFile(kAssets + "/examples/piezo_beam.json");
  StudySpec st = *p.FindStudy("ch8");
  st.settings["grid"] = 11;                      // a coarser design grid keeps the test short
  st.settings["simulation"] = {{"duration", 0.4}};
  const StudyResult r = RunStudy(p, st, {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* shapes = r.FindFigure("mode_shapes");
  ASSERT_NE(shapes, nullptr);
  ASSERT_EQ(shapes->panels.size(), 4u);
  const Figure* frf = r.FindFigure("frf");
  ASSERT_NE(frf, nullptr);
  ASSERT_EQ(frf->panels.size(), 2u);
  ASSERT_EQ(frf->panels[0].series.size(), 2u);
  for (const char* name : {"mode_shapes", "design_grid", "observer", "closed_loop", "frf"}) {
    const Figure* f = r.FindFigure(name);
    ASSERT_NE(f, nullptr) << name;
    const headless::Image img = headless::RenderFigure(*f, 800, 480, kAssets);
    ASSERT_EQ(img.width, 800);
    ASSERT_FALSE(img.plots.empty()) << name;
    EXPECT_GT(test::ColouredPixels(img, img.plots[0]), 200) << name;
  }
  const auto views = ui::MakeStudyViews();
  EXPECT_TRUE(std::any_of(views.begin(), views.end(), [](const auto& v) {
    return v->Serves("piezo_beam") && v->result_tab() && std::string(v->result_tab()) == "Piezo beam";
  }));
}

}  // namespace
}  // namespace ew
