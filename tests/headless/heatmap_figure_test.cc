// Headless heat map and bar chart (study/presentation.h drawn by ui/figure_view and ui/plot): the
// cells land where the axis mapping says, in the colours of their values, row 1 at the top; the
// colour bar is drawn beside the data area; bars fill from 0 to their value.
#include <gtest/gtest.h>

#include "pixels.h"
#include "plot/plot.h"
#include "renderer.h"
#include "study/presentation.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

using test::NearColor;
using test::PixelAt;
using test::Rgb;

Rgb ToRgb(ImU32 c) { return {int(c & 0xFF), int((c >> 8) & 0xFF), int((c >> 16) & 0xFF)}; }

TEST(HeadlessHeatMap, CellsHaveTheColoursOfTheirValuesRowOneOnTop) {
  Eigen::MatrixXd mac(2, 3);
  mac << 1.0, 0.0, 0.5,  //
      0.0, 1.0, 0.25;
  Figure fig;
  fig.name = "mac";
  fig.title = "MAC";
  fig.panels.push_back(HeatMapPanel(mac, {"a 1", "a 2"}, {"b 1", "b 2", "b 3"}, 0.0, 1.0));
  fig.panels[0].heat_map->show_values = false;  // keep the cells one colour for the check
  const headless::Image img = headless::RenderFigure(fig, 600, 400, kAssets);
  ASSERT_EQ(img.plots.size(), 1u);
  const plot::PlotInfo& p = img.plots[0];
  EXPECT_DOUBLE_EQ(p.x_min, 0.5);
  EXPECT_DOUBLE_EQ(p.x_max, 3.5);
  EXPECT_DOUBLE_EQ(p.y_min, 0.5);
  EXPECT_DOUBLE_EQ(p.y_max, 2.5);
  for (long i = 0; i < 2; ++i)
    for (long j = 0; j < 3; ++j) {
      const ImVec2 c = p.DataToPixel(j + 1.0, 2.0 - i);  // centre of cell (i, j)
      const Rgb want = ToRgb(plot::HeatmapColor(mac(i, j)));
      EXPECT_TRUE(NearColor(PixelAt(img, (int)c.x, (int)c.y), want, 12))
          << "cell (" << i << ", " << j << ")";
    }
  // The extremes of the map are far apart (dark for 0, light for 1).
  const Rgb lo = ToRgb(plot::HeatmapColor(0.0)), hi = ToRgb(plot::HeatmapColor(1.0));
  EXPECT_GT(hi.r + hi.g + hi.b, lo.r + lo.g + lo.b + 300);
  // Colour bar right of the data area: its top has the colour of scale_max, its bottom scale_min.
  const int bar_x = (int)p.area_max.x + 12;
  EXPECT_TRUE(NearColor(PixelAt(img, bar_x, (int)p.area_min.y + 3), hi, 20));
  EXPECT_TRUE(NearColor(PixelAt(img, bar_x, (int)p.area_max.y - 3), lo, 20));
}

TEST(HeadlessHeatMap, BarsFillFromZeroToTheirValue) {
  Figure fig;
  fig.name = "bars";
  Panel bars = BarChart({"r2", "E_tot", "E_vg_inf"}, {1.0, 3.0, 2.0});
  bars.y_limits = std::make_pair(0.0, 4.0);
  fig.panels.push_back(std::move(bars));
  const headless::Image img = headless::RenderFigure(fig, 500, 360, kAssets);
  ASSERT_EQ(img.plots.size(), 1u);
  const plot::PlotInfo& p = img.plots[0];
  const Rgb blue{31, 119, 180};  // palette 0
  for (int k = 0; k < 3; ++k) {
    const double v = k == 0 ? 1.0 : k == 1 ? 3.0 : 2.0;
    const ImVec2 inside = p.DataToPixel(k + 1.0, 0.5 * v), above = p.DataToPixel(k + 1.0, v + 0.4);
    EXPECT_TRUE(NearColor(PixelAt(img, (int)inside.x, (int)inside.y), blue, 30)) << "bar " << k;
    EXPECT_FALSE(NearColor(PixelAt(img, (int)above.x, (int)above.y), blue, 30)) << "above bar " << k;
  }
  // Between the bars (0.8 wide at 1, 2, 3): background.
  const ImVec2 gap = p.DataToPixel(1.5, 0.5);
  EXPECT_FALSE(NearColor(PixelAt(img, (int)gap.x, (int)gap.y), blue, 30));
}

}  // namespace
}  // namespace ew
