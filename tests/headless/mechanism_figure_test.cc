// The modal study's `mode_shapes` figure of the four-bar (thesis B §6.3): the linkage drawn in
// its equilibrium configuration (red, undeformed: the ground pivots A, D and joint C above the
// frame where the closure puts it) and deformed by each mode (blue), rendered offscreen.
#include <gtest/gtest.h>

#include <cmath>

#include "io/project.h"
#include "mechanism/mechanism.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

bool ReddishNear(const headless::Image& img, ImVec2 p, int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      test::Rgb c = test::PixelAt(img, (int)std::lround(p.x) + dx, (int)std::lround(p.y) + dy);
      if (c.r > 200 && c.r - c.g > 50 && std::abs(c.g - c.b) < 30) return true;
    }
  return false;
}

TEST(HeadlessMechanism, FourBarModeShapesDrawTheLinkageAtEquilibriumAndDeformed) {
  const io::Project p = LoadProjectFile(kAssets + "/examples/fourbar.json");
  const StudyResult r = RunStudy(p, *p.FindStudy("modal"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("mode_shapes");
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 8u);
  const headless::Image img = headless::RenderFigure(*fig, 1000, 700, kAssets);
  ASSERT_EQ(img.plots.size(), 8u);
  const mechanism::LinearizedMechanism lin = mechanism::Linearize(mechanism::FourBarTable61());
  const Eigen::Vector2d c = lin.config.P.row(2).transpose();
  for (size_t k = 0; k < img.plots.size(); ++k) {
    const plot::PlotInfo& pi = img.plots[k];
    // The undeformed linkage at the middle of the crank AB, the coupler BC and the follower DC:
    // red, or covered by the blue deformed shape where a mode hardly moves that link; in the
    // rigid-body panel every link moves, so the red is visible at all three.
    for (const ImVec2 at : {pi.DataToPixel(0.18, 0.0), pi.DataToPixel(0.5 * (c.x() + 0.36), 0.5 * c.y()),
                            pi.DataToPixel(0.5 * (c.x() + 0.632), 0.5 * c.y())}) {
      if (k == 0) EXPECT_TRUE(ReddishNear(img, at, 3));
      bool blue_near = false;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
          blue_near |= test::NearColor(test::PixelAt(img, (int)std::lround(at.x) + dx, (int)std::lround(at.y) + dy),
                                       test::Rgb{31, 119, 180}, 60);
      EXPECT_TRUE(k == 0 || ReddishNear(img, at, 3) || blue_near) << k;
    }
    // Blue deformed pixels in every panel.
    int blue = 0;
    for (int y = (int)pi.area_min.y; y < (int)pi.area_max.y; ++y)
      for (int x = (int)pi.area_min.x; x < (int)pi.area_max.x; ++x)
        blue += test::NearColor(test::PixelAt(img, x, y), test::Rgb{31, 119, 180}, 60);
    EXPECT_GT(blue, 50) << k;
  }
}

}  // namespace
}  // namespace ew
