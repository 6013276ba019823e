// The assign_passive study's figures rendered by the headless figure path: the FRFs (thesis B
// figure 2.2: |H_i,5| before and after the modification, the target frequencies marked and
// named), the mode-shape comparison (desired, original, obtained per target, scaled to the
// desired entries), its result tab registered for the workbench, and its live progress over λ
// (per homotopy step of every start) with cancel.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "io/project.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"
#include "views/study_view.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

const StudyResult& Partial5Dof() {
  static const StudyResult r = [] {
    const io::Project p = ew::LoadProjectFile(kAssets + "/examples/partial_5dof.json");
    return RunStudy(p, *p.FindStudy("partial"), {});
  }();
  return r;
}

// Pixels within `radius` of (x, y) of colour `c` (tolerance `tol` per channel).
int PixelsNear(const headless::Image& img, ImVec2 at, int radius, test::Rgb c, int tol = 40) {
  int n = 0;
  for (int y = int(at.y) - radius; y <= int(at.y) + radius; ++y)
    for (int x = int(at.x) - radius; x <= int(at.x) + radius; ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && test::NearColor(test::PixelAt(img, x, y), c, tol)) ++n;
  return n;
}

const Series* FindSeries(const Panel& p, const std::string& prefix) {
  for (const Series& s : p.series)
    if (s.label.compare(0, prefix.size(), prefix) == 0) return &s;
  return nullptr;
}

TEST(HeadlessAssignFigure, FrfBeforeAndAfterRendersWithTheTargetsMarked) {
  const StudyResult& r = Partial5Dof();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("frf");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 1u);
  const Panel& panel = fig->panels[0];
  ASSERT_EQ(panel.marker_lines.size(), 2u);
  EXPECT_EQ(panel.marker_lines[0].x, 50.0);
  EXPECT_EQ(panel.marker_lines[1].x, 60.0);
  EXPECT_EQ(panel.marker_lines[0].note, "mode 1: 50 Hz");  // named at the foot of the line
  EXPECT_EQ(panel.marker_lines[1].note, "mode 2: 60 Hz");
  EXPECT_EQ(panel.marker_lines[0].label, "target frequencies");  // one legend entry for both
  EXPECT_EQ(panel.series.size(), 10u);  // 5 dofs, before and after
  for (const Series& s : panel.series)
    EXPECT_TRUE(std::all_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v) && v > 0; })) << s.label;
  const headless::Image img = headless::RenderFigure(*fig, 800, 560, kAssets);
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.plots.size(), 1u);
  EXPECT_GT(test::ColouredPixels(img, img.plots[0]), 300);
  // The grey dashed target lines (palette 7) run over the plot height at 50 and 60 Hz.
  for (double hz : {50.0, 60.0}) {
    const plot::PlotInfo& info = img.plots[0];
    const float x = info.DataToPixel(hz, info.y_min).x;
    int grey = 0;
    for (int y = int(info.area_min.y) + 2; y < int(info.area_max.y) - 2; ++y)
      grey += PixelsNear(img, ImVec2(x, float(y)), 0, {127, 127, 127}, 30) ||
              PixelsNear(img, ImVec2(x + 1, float(y)), 0, {127, 127, 127}, 30);
    EXPECT_GT(grey, (info.area_max.y - info.area_min.y) * 0.3) << hz << " Hz";
  }
  const auto views = ui::MakeStudyViews();
  EXPECT_TRUE(std::any_of(views.begin(), views.end(), [](const auto& v) {
    return v->Serves("assign_passive") && v->result_tab() && std::string(v->result_tab()) == "Assignment";
  }));
}

// Thesis B Tables 2.2-2.3: entries 1, 3, 5 prescribed, 2 and 4 unknown in bounds; after the
// assignment (cosines 1.0000) the obtained vector scaled to the desired entries equals them,
// its unknown entries lie in their bounds, and the original mode does not match (cosine < 1).
TEST(HeadlessAssignFigure, ModeComparisonShowsDesiredOriginalAndObtainedScaledToTheDesiredEntries) {
  const StudyResult& r = Partial5Dof();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("mode_comparison");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 2u);  // one per target
  EXPECT_EQ(fig->columns, 2);
  const std::vector<std::vector<double>> desired = {{1.0, 0.0545, -0.0455}, {0.0048, 0.0571, 1.0}};
  const std::vector<std::vector<std::pair<double, double>>> bounds = {
      {{-0.5455, -0.1818}, {-0.0364, -0.0182}}, {{-0.019, -0.0019}, {-0.9524, -0.381}}};
  const int prescribed[] = {0, 2, 4}, unknown[] = {1, 3};
  for (int h = 0; h < 2; ++h) {
    const Panel& panel = fig->panels[h];
    EXPECT_NE(panel.title.find(h == 0 ? "50 Hz" : "60 Hz"), std::string::npos) << panel.title;
    ASSERT_EQ(panel.x_ticks.size(), 5u);
    EXPECT_EQ(panel.x_ticks[0].label, "m1");
    ASSERT_EQ(panel.series.size(), 3u);
    const Series* want = FindSeries(panel, "desired");
    const Series* before = FindSeries(panel, "original");
    const Series* after = FindSeries(panel, "obtained");
    ASSERT_TRUE(want && before && after);
    ASSERT_EQ(want->y.size(), 3u);
    ASSERT_EQ(after->y.size(), 5u);
    ASSERT_EQ(before->y.size(), 5u);
    double miss_before = 0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(want->x[k], prescribed[k] + 1.0);
      EXPECT_EQ(want->y[k], desired[h][k]);
      EXPECT_NEAR(after->y[prescribed[k]], desired[h][k], 2e-3) << "target " << h << " entry " << prescribed[k];
      miss_before = std::max(miss_before, std::abs(before->y[prescribed[k]] - desired[h][k]));
    }
    EXPECT_GT(miss_before, 0.02) << "the original mode differs from the desired one";
    ASSERT_EQ(panel.regions.size(), 2u);  // the bounds of the two unknowns
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(panel.regions[k].y_low[0], bounds[h][k].first);
      EXPECT_EQ(panel.regions[k].y_high[0], bounds[h][k].second);
      EXPECT_GE(after->y[unknown[k]], bounds[h][k].first - 1e-6);
      EXPECT_LE(after->y[unknown[k]], bounds[h][k].second + 1e-6);
    }
  }
  const headless::Image img = headless::RenderFigure(*fig, 900, 420, kAssets);
  ASSERT_EQ(img.plots.size(), 2u);
  for (int h = 0; h < 2; ++h) {
    const plot::PlotInfo& info = img.plots[h];
    const Series* before = FindSeries(fig->panels[h], "original");
    const Series* after = FindSeries(fig->panels[h], "obtained");
    // The obtained curve (palette 2, green) passes through its unknown entries; the original
    // (palette 1, orange) through its own points; the desired squares (palette 0, blue).
    for (int j : unknown)
      EXPECT_GT(PixelsNear(img, info.DataToPixel(j + 1.0, after->y[j]), 3, {44, 160, 44}), 3)
          << "obtained, target " << h << " dof " << j;
    EXPECT_GT(PixelsNear(img, info.DataToPixel(3.0, before->y[2]), 3, {255, 127, 14}), 3) << "original, target " << h;
    EXPECT_GT(PixelsNear(img, info.DataToPixel(1.0, desired[h][0]), 3, {31, 119, 180}), 3) << "desired, target " << h;
  }
}

// The run reports every homotopy step of every start (history and live progress, "start k of
// n"), and a cancel between steps ends the run as cancelled even when an earlier start succeeded.
TEST(HeadlessAssignFigure, ProgressOverLambdaPerStartAndCancel) {
  io::Project p = ew::LoadProjectFile(kAssets + "/examples/partial_5dof.json");
  StudySpec study = *p.FindStudy("partial");
  study.settings["starts"] = 2;
  study.settings["homotopy_steps"] = 5;
  std::vector<std::string> stages;
  std::vector<int> iterations;
  RunControl control;
  control.progress = [&](double, const std::string& what) { stages.push_back(what); };
  control.iteration = [&](int it, double cost, double) {
    iterations.push_back(it);
    EXPECT_TRUE(std::isfinite(cost));
  };
  const StudyResult r = RunStudy(p, study, control);
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  ASSERT_GE(iterations.size(), 10u);  // 5 steps per start (more when a step was halved)
  for (size_t k = 0; k < iterations.size(); ++k) EXPECT_EQ(iterations[k], int(k) + 1);
  const auto has = [&](const std::string& s) {
    return std::any_of(stages.begin(), stages.end(), [&](const std::string& t) { return t.find(s) != std::string::npos; });
  };
  EXPECT_TRUE(has("start 1 of 2: homotopy lambda = 0.000"));
  EXPECT_TRUE(has("start 2 of 2: homotopy lambda = 1.000"));
  EXPECT_EQ(r.history.iterations.size(), iterations.size());  // stored with the result

  std::atomic<bool> cancel{false};
  RunControl stop;
  stop.cancel = &cancel;
  int seen = 0;
  stop.iteration = [&](int, double, double) {
    if (++seen == 7) cancel.store(true);  // during the second start
  };
  const StudyResult c = RunStudy(p, study, stop);
  EXPECT_EQ(c.status, StudyStatus::kCancelled) << c.message;
  EXPECT_LE(seen, 8);
}

}  // namespace
}  // namespace ew
