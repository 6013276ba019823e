// The modal study's `mode_shapes` figure rendered offscreen (thesis A figure 6-5 on a coarse
// mesh): 8 panels in rows, equal axis scales, the frequency in each title, and the
// rigid-body mode drawn where the axis mapping puts it (the deformed block in blue shifted right
// of the red undeformed outline by the amplitude); the workbench's mode-shape viewer and the
// CLI's PNG.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "io/project.h"
#include "plot/plot.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

using test::NearColor;
using test::PixelAt;
using test::Rgb;
// Whether a pixel of colour c lies within `radius` px of p.
bool ColorNear(const headless::Image& img, ImVec2 p, Rgb c, int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx)
      if (NearColor(PixelAt(img, (int)std::lround(p.x) + dx, (int)std::lround(p.y) + dy), c, 60)) return true;
  return false;
}
const Rgb kBlue{31, 119, 180};
// The thin red undeformed outline (214, 39, 40) antialiased over white: red clearly above green
// and blue, whatever the coverage of the pixel.
bool ReddishNear(const headless::Image& img, ImVec2 p, int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      Rgb c = PixelAt(img, (int)std::lround(p.x) + dx, (int)std::lround(p.y) + dy);
      if (c.r > 200 && c.r - c.g > 50 && std::abs(c.g - c.b) < 30) return true;
    }
  return false;
}

StudyResult CoarseBlockModal() {
  io::Json doc = io::Json::parse(io::ReadTextFile(kAssets + "/examples/block_with_hole.json"));
  doc["model"]["block"]["nx"] = 41;  // 40 x 80 elements of 15 x 3.75 mm; Hy = 5 % is 4 rows
  doc["model"]["block"]["ny"] = 81;
  io::Project p = ew::ParseProject(doc.dump(), "coarse block");
  return RunStudy(p, *p.FindStudy("modal"), {});
}

const Series* FindSeries(const Panel& p, const std::string& label) {
  for (const auto& s : p.series)
    if (s.label == label) return &s;
  return nullptr;
}

TEST(HeadlessModeShapes, BlockFigureHasEightEqualAspectPanelsAndTheRigidBodyShift) {
  StudyResult r = CoarseBlockModal();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("mode_shapes");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 8u);
  headless::Image img = headless::RenderFigure(*fig, 1000, 700, kAssets);
  ASSERT_EQ(img.plots.size(), 8u);

  // Rows of `columns` panels, left to right (3 x 3 fits the 0.6 x 0.3 m block best in 1000 x 700).
  const int cols = fig->columns;
  EXPECT_EQ(cols, 3);
  for (int k = 0; k < 8; ++k) {
    const plot::PlotInfo& q = img.plots[k];
    EXPECT_NEAR(q.area_min.y, img.plots[k - k % cols].area_min.y, 0.5f) << k;
    if (k % cols)
      EXPECT_GT(q.area_min.x, img.plots[k - 1].area_max.x) << k;
    else if (k > 0)
      EXPECT_GT(q.area_min.y, img.plots[k - cols].area_max.y) << k;
    // Equal scales: metres per pixel alike on both axes.
    const double ux = (q.x_max - q.x_min) / (q.area_max.x - q.area_min.x);
    const double uy = (q.y_max - q.y_min) / (q.area_max.y - q.area_min.y);
    EXPECT_NEAR(ux / uy, 1.0, 1e-6) << k;
    EXPECT_EQ(q.title.rfind("mode " + std::to_string(k + 1) + ": ", 0), 0u) << q.title;
  }
  EXPECT_EQ(img.plots[0].title, "mode 1: rigid body");
  EXPECT_NE(img.plots[1].title.find(" rad/s ("), std::string::npos) << img.plots[1].title;
  EXPECT_NE(img.plots[1].title.find(" Hz)"), std::string::npos) << img.plots[1].title;

  // Mode 1 (rigid body in x): every point moves by amplitude × 0.6 m = 0.048 m to the right.
  const Panel& p0 = fig->panels[0];
  const Series* und = FindSeries(p0, "undeformed##u_outline");
  const Series* def = FindSeries(p0, "deformed##d_outline");
  ASSERT_TRUE(und && def);
  ASSERT_EQ(und->x.size(), def->x.size());
  for (size_t k = 0; k < und->x.size(); ++k) {
    if (std::isnan(und->x[k])) continue;
    EXPECT_NEAR(def->x[k] - und->x[k], 0.048, 1e-9);
    EXPECT_NEAR(def->y[k] - und->y[k], 0.0, 1e-9);
  }
  const plot::PlotInfo& q0 = img.plots[0];
  // The actuator and sensor markers sit on the outline and cover it there.
  std::vector<ImVec2> markers;
  for (const char* label : {"actuator##d_actuator", "sensor##d_sensor"}) {
    const Series* m = FindSeries(p0, label);
    ASSERT_TRUE(m && m->x.size() == 1) << label;
    markers.push_back(q0.DataToPixel(m->x[0], m->y[0]));
  }
  auto under_marker = [&](ImVec2 p) {
    for (ImVec2 m : markers)
      if (std::hypot(p.x - m.x, p.y - m.y) < 9.0f) return true;
    return false;
  };
  int checked = 0, blue_hits = 0, red_checked = 0, red_hits = 0, blue_at_undeformed_left = 0;
  for (size_t k = 0; k < def->x.size(); ++k) {
    if (std::isnan(def->x[k]) || under_marker(q0.DataToPixel(def->x[k], def->y[k]))) continue;
    ++checked;
    blue_hits += ColorNear(img, q0.DataToPixel(def->x[k], def->y[k]), kBlue, 2);
    // The red outline shows except where the shifted block covers it (its right half).
    if (und->x[k] < 0.04) {
      ++red_checked;
      red_hits += ReddishNear(img, q0.DataToPixel(und->x[k], und->y[k]), 1);
      // At the undeformed left edge (mid height) nothing blue: the block moved away from it.
      if (und->y[k] > 0.05 && und->y[k] < 0.25)
        blue_at_undeformed_left += ColorNear(img, q0.DataToPixel(und->x[k], und->y[k]), kBlue, 1);
    }
  }
  EXPECT_GT(checked, 40);
  EXPECT_EQ(blue_hits, checked) << "deformed outline missing at predicted pixels";
  EXPECT_GT(red_checked, 20);
  EXPECT_EQ(red_hits, red_checked) << "undeformed outline missing at predicted pixels";
  EXPECT_EQ(blue_at_undeformed_left, 0);

  // A flexible mode: the panel is not blank (the mesh lines and outline in blue).
  const plot::PlotInfo& q5 = img.plots[5];
  int blue = 0;
  for (int y = (int)q5.area_min.y + 2; y < (int)q5.area_max.y - 2; ++y)
    for (int x = (int)q5.area_min.x + 2; x < (int)q5.area_max.x - 2; ++x)
      blue += NearColor(PixelAt(img, x, y), kBlue, 60);
  EXPECT_GT(blue, 800);
}

TEST(HeadlessModeShapes, WorkbenchViewerDrawsOnePanelPerMode) {
  headless::Image img = headless::RenderWorkbench(kAssets + "/examples/cantilever_3el.json", 1400, 800, kAssets,
                                                  {{"Mode shapes", true}, {"Bode plot", false}});
  ASSERT_EQ(img.width, 1400);
  std::vector<std::string> titles;
  for (const auto& q : plot::FramePlots())
    if (q.title.rfind("mode ", 0) == 0) titles.push_back(q.title);
  ASSERT_EQ(titles.size(), 6u);  // the cantilever's 6 modes, all shown by default
  EXPECT_EQ(titles[0], "mode 1: 0.19065 rad/s (0.03034 Hz)");
  EXPECT_EQ(titles[5].rfind("mode 6: 28.615 rad/s", 0), 0u) << titles[5];
}

TEST(HeadlessModeShapes, InteractiveViewerComputesOffTheFrameAndAnimates) {
  // Not the screenshot layout: the modes are computed on a thread while frames go on.
  int first_frame_with_shapes = -1;
  std::vector<double> tip;  // mode 1's deformed free-end deflection, frame by frame
  headless::DriveWorkbench(
      kAssets + "/examples/cantilever_3el.json", 1400, 800, kAssets, {{"Mode shapes", true}, {"Bode plot", false}}, 40,
      [&](int f, ui::App& app, ImGuiIO& io) {
        io.DeltaTime = 0.1f;  // 0.5 Hz viewing rate: a 20-frame period
        if (app.mode_shape_view().shapes() && first_frame_with_shapes < 0) first_frame_with_shapes = f;
        if (first_frame_with_shapes < 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const Figure& fig = app.mode_shape_view().last_figure();
        if (!fig.panels.empty())
          for (const Series& s : fig.panels[0].series)
            if (s.label == "deformed##d_beam") tip.push_back(s.y.front());
      },
      /*fixed_layout=*/false);
  EXPECT_GT(first_frame_with_shapes, 0);  // frame 0 shows "computing modes..."
  EXPECT_LT(first_frame_with_shapes, 30);
  // The free end swings as 0.15 x 9 m x sin(2 pi 0.5 Hz t): both signs, never beyond 1.35 m.
  ASSERT_GE(tip.size(), 10u);
  double lo = 0, hi = 0;
  for (double y : tip) lo = std::min(lo, y), hi = std::max(hi, y);
  EXPECT_LE(std::max(-lo, hi), 1.35 + 1e-6);  // the slider holds a float
  EXPECT_GT(hi, 0.9 * 1.35);
  EXPECT_LT(lo, -0.9 * 1.35);
}

TEST(HeadlessModeShapes, UnknownWindowTitleIsAnInputError) {
  try {
    headless::RenderWorkbench(kAssets + "/examples/two_mass.json", 400, 300, kAssets, {{"Mode shape", true}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--show: expected a window title", 0), 0u) << e.what();
  }
}

TEST(HeadlessModeShapes, RunWritesTheModeShapesPng) {
  namespace fs = std::filesystem;
  fs::path out = fs::temp_directory_path() / "eigenwork_mode_shapes_test";
  fs::remove_all(out);
  std::string cmd = ew_test::HeadlessBin() + " run " + kAssets + "/examples/five_dof.json --study modal --out " +
                    out.string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out / "results.json");
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["figures"], nlohmann::json::array({"frequencies.png", "mode_shapes.png"}));
  EXPECT_GT(fs::file_size(out / "mode_shapes.png"), 10000u);
}

}  // namespace
}  // namespace ew
