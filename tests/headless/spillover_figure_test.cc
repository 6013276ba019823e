// The frequency_assignment study's figures (thesis B ch. 4) rendered by the headless figure path,
// on the 10-mass network of §4.3.2 (spillover_lumped10.json, about 1 s): F(P(t)) along the flow,
// the projected system's eigenvalue errors along the flow (assigned solid, others dashed), and
// the eigenvalue comparison of Table 4.4; the result tab registered for the workbench; the live
// progress of the flow (stage per accepted step, one iteration per step with F) and its cancel.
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

const StudyResult& Lumped10() {
  static const StudyResult r = [] {
    const io::Project p = ew::LoadProjectFile(kAssets + "/examples/spillover_lumped10.json");
    return RunStudy(p, *p.FindStudy("spillover"), {});
  }();
  return r;
}

// Pixels within `radius` of `at` of colour `c`.
int PixelsNear(const headless::Image& img, ImVec2 at, int radius, test::Rgb c, int tol = 40) {
  int n = 0;
  for (int y = int(at.y) - radius; y <= int(at.y) + radius; ++y)
    for (int x = int(at.x) - radius; x <= int(at.x) + radius; ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && test::NearColor(test::PixelAt(img, x, y), c, tol)) ++n;
  return n;
}

// Index of the sample of `s` nearest to the fraction `f` of its time span (away from the stiff
// start at t = 0, which the axis frame hides).
size_t At(const Series& s, double f) {
  const double t = s.x.front() + f * (s.x.back() - s.x.front());
  size_t k = 0;
  while (k + 1 < s.x.size() && s.x[k] < t) ++k;
  return k;
}

constexpr test::Rgb kBlue{31, 119, 180}, kOrange{255, 127, 14}, kGreen{44, 160, 44};  // palette 0, 1, 2

TEST(HeadlessSpilloverFigure, FlowDistanceFallsOnALogAxis) {
  const StudyResult& r = Lumped10();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("flow_distance");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 1u);
  const Panel& panel = fig->panels[0];
  EXPECT_EQ(panel.y_scale, AxisScale::kLog10);
  ASSERT_EQ(panel.series.size(), 1u);
  const Series& F = panel.series[0];
  ASSERT_GE(F.x.size(), 20u);
  EXPECT_EQ(F.x.front(), 0.0);
  EXPECT_NEAR(F.y.front(), *r.Find("distance_initial"), 1e-12 * F.y.front());
  for (size_t k = 1; k < F.y.size(); ++k) {
    EXPECT_GT(F.x[k], F.x[k - 1]);
    EXPECT_LE(F.y[k], F.y[k - 1] * (1 + 1e-9)) << "F rises at t = " << F.x[k];
    EXPECT_GT(F.y[k], 0.0);
  }
  EXPECT_LT(F.y.back(), 1e-10 * F.y.front());  // §4.3.2: the flow reaches the feasible space
  const headless::Image img = headless::RenderFigure(*fig, 800, 480, kAssets);
  ASSERT_EQ(img.plots.size(), 1u);
  const plot::PlotInfo& info = img.plots[0];
  EXPECT_GT(test::ColouredPixels(img, info), 200);
  // The curve (palette 0) passes through its samples at a quarter, half and 90 % of the time span.
  for (double f : {0.25, 0.5, 0.9}) {
    const size_t k = At(F, f);
    EXPECT_GT(PixelsNear(img, info.DataToPixel(F.x[k], F.y[k]), 3, kBlue), 2) << "t = " << F.x[k];
  }
}

TEST(HeadlessSpilloverFigure, EigenvaluesAlongTheFlowAssignedSolidOthersDashed) {
  const StudyResult& r = Lumped10();
  const Figure* fig = r.FindFigure("flow_eigenvalues");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 1u);
  const Panel& panel = fig->panels[0];
  ASSERT_EQ(panel.series.size(), 10u);  // one per eigenvalue
  for (size_t i = 0; i < 10; ++i) {
    const Series& s = panel.series[i];
    const bool assigned = i < 2;
    EXPECT_EQ(s.label, "lambda_" + std::to_string(i + 1) + (assigned ? " (assigned)" : ""));
    EXPECT_EQ(s.style, assigned ? LineStyle::kSolid : LineStyle::kDashed);
    ASSERT_FALSE(s.y.empty());
    EXPECT_TRUE(std::all_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v) && v > 0; })) << s.label;
    EXPECT_LT(s.y.back(), 5e-5) << s.label;  // Table 4.4's (M, K): 0.0000 % for every eigenvalue
  }
  // At t = 0 the projection (4.20) of (Ms, Ks) onto the feasible space already moves the assigned
  // eigenvalues part of the way (original errors 29.70, 20.92 %); the flow takes them to zero.
  const Table* ev = r.FindTable("eigenvalues");
  ASSERT_NE(ev, nullptr);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(panel.series[i].y.front(), 1.0) << "lambda_" << i + 1;
    EXPECT_LT(panel.series[i].y.front(), ev->rows[i][5].get<double>()) << "lambda_" << i + 1;
  }
  const headless::Image img = headless::RenderFigure(*fig, 800, 480, kAssets);
  ASSERT_EQ(img.plots.size(), 1u);
  const plot::PlotInfo& info = img.plots[0];
  EXPECT_GT(test::ColouredPixels(img, info), 300);
  const Series& l1 = panel.series[0];
  const Series& l2 = panel.series[1];
  for (double f : {0.3, 0.7}) {
    EXPECT_GT(PixelsNear(img, info.DataToPixel(l1.x[At(l1, f)], l1.y[At(l1, f)]), 3, kBlue), 2) << "lambda_1 " << f;
    EXPECT_GT(PixelsNear(img, info.DataToPixel(l2.x[At(l2, f)], l2.y[At(l2, f)]), 3, kOrange), 2) << "lambda_2 " << f;
  }
}

TEST(HeadlessSpilloverFigure, EigenvalueComparisonOfTable44) {
  const StudyResult& r = Lumped10();
  const Figure* fig = r.FindFigure("eigenvalue_comparison");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 1u);
  const Panel& panel = fig->panels[0];
  ASSERT_EQ(panel.series.size(), 3u);
  EXPECT_EQ(panel.series[0].label, "(M0, K0)");
  EXPECT_EQ(panel.series[1].label, "(Ms, Ks)");
  EXPECT_EQ(panel.series[2].label, "(M, K)");
  const Table* ev = r.FindTable("eigenvalues");
  ASSERT_NE(ev, nullptr);
  for (int c = 0; c < 3; ++c) {
    const Series& s = panel.series[c];
    EXPECT_EQ(s.kind, SeriesKind::kMarkers);
    ASSERT_EQ(s.y.size(), 10u);
    for (int i = 0; i < 10; ++i) {
      EXPECT_EQ(s.x[i], i + 1.0);
      EXPECT_EQ(s.y[i], std::max(ev->rows[i][5 + c].get<double>(), 1e-8)) << s.label << " mode " << i + 1;
    }
  }
  // The original errors of the assigned modes are large, the others (floored at 1e-8 %) tiny.
  EXPECT_GT(panel.series[0].y[0], 20.0);
  EXPECT_GT(panel.series[0].y[1], 20.0);
  EXPECT_EQ(panel.series[0].y[5], 1e-8);
  const headless::Image img = headless::RenderFigure(*fig, 800, 480, kAssets);
  ASSERT_EQ(img.plots.size(), 1u);
  const plot::PlotInfo& info = img.plots[0];
  EXPECT_GT(PixelsNear(img, info.DataToPixel(1.0, panel.series[0].y[0]), 4, kBlue), 3) << "(M0, K0) mode 1";
  EXPECT_GT(PixelsNear(img, info.DataToPixel(2.0, panel.series[0].y[1]), 4, kBlue), 3) << "(M0, K0) mode 2";
  EXPECT_GT(PixelsNear(img, info.DataToPixel(1.0, panel.series[2].y[0]), 4, kGreen), 3) << "(M, K) mode 1";
  const auto views = ui::MakeStudyViews();
  EXPECT_TRUE(std::any_of(views.begin(), views.end(), [](const auto& v) {
    return v->Serves("frequency_assignment") && v->result_tab() && std::string(v->result_tab()) == "Frequency assignment";
  }));
}

// Every accepted step of the flow is reported (stage "isospectral flow, t = ...", one iteration
// with F), and a cancel between steps ends the run as cancelled.
TEST(HeadlessSpilloverFigure, ProgressPerFlowStepAndCancel) {
  const io::Project p = ew::LoadProjectFile(kAssets + "/examples/spillover_lumped10.json");
  const StudySpec& study = *p.FindStudy("spillover");
  std::vector<std::string> stages;
  std::vector<double> fraction, cost;
  RunControl control;
  control.progress = [&](double f, const std::string& what) {
    stages.push_back(what);
    fraction.push_back(f);
  };
  control.iteration = [&](int it, double F, double) {
    EXPECT_EQ(it, static_cast<int>(cost.size()) + 1);
    cost.push_back(F);
  };
  const StudyResult r = RunStudy(p, study, control);
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  EXPECT_EQ(static_cast<double>(cost.size()), *r.Find("steps"));
  for (size_t k = 1; k < cost.size(); ++k) EXPECT_LE(cost[k], cost[k - 1] * (1 + 1e-9));
  EXPECT_TRUE(std::is_sorted(fraction.begin(), fraction.end()));
  EXPECT_TRUE(std::any_of(stages.begin(), stages.end(),
                          [](const std::string& s) { return s.rfind("isospectral flow, t = ", 0) == 0; }));

  std::atomic<bool> cancel{false};
  RunControl stop;
  stop.cancel = &cancel;
  int seen = 0;
  stop.iteration = [&](int, double, double) {
    if (++seen == 20) cancel.store(true);
  };
  const StudyResult c = RunStudy(p, study, stop);
  EXPECT_EQ(c.status, StudyStatus::kCancelled) << c.message;
  EXPECT_EQ(seen, 20);
}

}  // namespace
}  // namespace ew
