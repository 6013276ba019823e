// Plot layer: tick placement and labels, and a figure using every item kind (line styles,
// markers, scatter, shaded region, marker lines, legend) rendered offscreen, with the pixels of
// each item checked where the axis mapping says they must be.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "plot/plot.h"
#include "renderer.h"
#include "support/paths.h"

namespace ew {
namespace {

std::vector<std::string> MajorLabels(const std::vector<plot::Tick>& ticks) {
  std::vector<std::string> out;
  for (const auto& t : ticks)
    if (t.major && !t.label.empty()) out.push_back(t.label);
  return out;
}

TEST(PlotTicks, LogAxisLabelsDecades) {
  auto t = plot::ComputeTicks(1.0, 1e4, plot::Scale::kLog10, plot::Unit::kPlain, 800);
  EXPECT_EQ(MajorLabels(t), (std::vector<std::string>{"1", "10", "100", "1000", "10000"}));
  int minors = 0;
  for (const auto& x : t) minors += !x.major;
  EXPECT_EQ(minors, 4 * 8);  // 2..9 in each of the four decades
}

TEST(PlotTicks, LogAxisThinsCrowdedDecadesAndUsesExponents) {
  auto t = plot::ComputeTicks(1e-8, 1e8, plot::Scale::kLog10, plot::Unit::kPlain, 300);
  auto labels = MajorLabels(t);
  EXPECT_LE(labels.size(), 9u);
  EXPECT_EQ(labels.front(), "1e-8");
}

TEST(PlotTicks, LinearAxisUsesNiceSteps) {
  auto t = plot::ComputeTicks(-0.13, 0.97, plot::Scale::kLinear, plot::Unit::kPlain, 400);
  EXPECT_EQ(MajorLabels(t), (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8"}));
  for (const auto& x : t)
    if (x.major) EXPECT_NEAR(std::remainder(x.value, 0.2), 0.0, 1e-9) << x.value;
}

TEST(PlotTicks, DegreeAxisTicksAtMultiplesOf45Or90) {
  auto t = plot::ComputeTicks(-370, 10, plot::Scale::kLinear, plot::Unit::kDegree, 400);
  auto labels = MajorLabels(t);
  EXPECT_EQ(labels, (std::vector<std::string>{"-360", "-270", "-180", "-90", "0"}));
}

TEST(PlotTicks, DecibelAxisTicksAtMultiplesOfTen) {
  auto t = plot::ComputeTicks(-97, 31, plot::Scale::kLinear, plot::Unit::kDecibel, 300);
  for (const auto& x : t)
    if (x.major) EXPECT_NEAR(std::fmod(std::fabs(x.value), 10.0), 0.0, 1e-9) << x.value;
}

struct Rgb { int r, g, b; };
Rgb At(const headless::Image& img, ImVec2 p) {
  int x = (int)std::lround(p.x), y = (int)std::lround(p.y);
  const unsigned char* q = &img.rgba[((size_t)y * img.width + x) * 4];
  return {q[0], q[1], q[2]};
}
bool Near(Rgb a, Rgb b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

TEST(PlotRender, EveryItemKindLandsWhereTheDataSays) {
  Figure fig;
  fig.name = "gallery";
  fig.title = "Plot layer gallery";
  Panel p;
  p.x_label = "x";
  p.y_label = "y";
  Series line{"line", {0, 1, 2, 3, 4, 5}, {0, 1, 0, 1, 0, 1}};
  line.color = 0;
  Series dashed{"dashed", {0, 5}, {4, 4}};
  dashed.style = LineStyle::kDashed;
  dashed.color = 1;
  Series dots{"scatter", {1, 2, 3}, {3, 3, 3}};
  dots.kind = SeriesKind::kMarkers;
  dots.color = 2;
  ShadedRegion band{"band", {0, 5}, {1.5, 1.5}, {2.5, 2.5}};
  band.color = 3;
  p.series = {line, dashed, dots};
  p.regions = {band};
  p.marker_lines = {{4.5, "mark", 4}};
  p.x_limits = std::make_pair(0.0, 5.0);
  p.y_limits = std::make_pair(-0.5, 5.0);
  fig.panels = {p};
  headless::Image img = headless::RenderFigure(fig, 700, 500, ew_test::SourcePath("/assets"));
  if (const char* dump = std::getenv("EW_DUMP_GALLERY")) headless::WritePng(img, dump);
  ASSERT_EQ(img.plots.size(), 1u);
  const plot::PlotInfo& info = img.plots[0];
  EXPECT_DOUBLE_EQ(info.x_min, 0.0);
  EXPECT_DOUBLE_EQ(info.y_max, 5.0);
  // tab10 palette: 0 blue (31,119,180), 2 green (44,160,44), 3 red (214,39,40), 4 purple.
  EXPECT_TRUE(Near(At(img, info.DataToPixel(1.0, 1.0)), {31, 119, 180}, 40));   // line vertex
  EXPECT_TRUE(Near(At(img, info.DataToPixel(0.5, 0.5)), {31, 119, 180}, 60));   // line midpoint
  EXPECT_TRUE(Near(At(img, info.DataToPixel(2.0, 3.0)), {44, 160, 44}, 40));    // marker centre
  // Sample points off the grid lines (major at multiples of 0.5, minor at 0.1).
  Rgb band_px = At(img, info.DataToPixel(2.33, 1.83));                             // shaded, 25 % red on white
  EXPECT_TRUE(Near(band_px, {245, 201, 201}, 25)) << band_px.r << "," << band_px.g << "," << band_px.b;
  Rgb below_band = At(img, info.DataToPixel(3.33, 3.63));
  EXPECT_TRUE(Near(below_band, {255, 255, 255}, 10));                            // background
  // The dashed marker line: some pixels along it are purple, some are background.
  int on = 0, off = 0;
  for (double y = -0.4; y < 1.3; y += 0.01) {
    Rgb c = At(img, info.DataToPixel(4.5, y));
    if (Near(c, {148, 103, 189}, 60)) ++on;
    else if (!Near(c, {31, 119, 180}, 60)) ++off;  // a gap of the dash (not where the line crosses)
  }
  EXPECT_GT(on, 10);
  EXPECT_GT(off, 10);
}

}  // namespace
}  // namespace ew
