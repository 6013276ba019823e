// Read-outs of the plot layer as a MATLAB user reads them: whole-number ticks on integer axes
// (mode numbers), the legend in the corner where it hides the fewest data, and the hover read-out
// "<curve>: x = … rad/s, y = … deg" over the Bode plot of a plant with a rigid-body mode, whose
// phase starts at −180° (the double integrator), as MATLAB draws it.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>

#include "plot/plot.h"
#include "renderer.h"
#include "support/paths.h"
#include "views/readouts.h"

namespace ew {
namespace {

TEST(PlotIntegerAxis, TicksOnlyAtWholeNumbers) {
  // Four modes on [0.5, 4.5] over 600 px: a plain axis would tick at 0.5, 1.0, 1.5, …
  for (float pixels : {150.0f, 600.0f, 1200.0f}) {
    const auto t = plot::ComputeTicks(0.5, 4.5, plot::Scale::kLinear, plot::Unit::kInteger, pixels);
    ASSERT_FALSE(t.empty());
    for (const auto& x : t) {
      EXPECT_EQ(x.value, std::round(x.value)) << pixels;
      if (x.major) EXPECT_EQ(x.label, std::to_string((int)x.value)) << pixels;
    }
  }
  const auto plain = plot::ComputeTicks(0.5, 4.5, plot::Scale::kLinear, plot::Unit::kPlain, 600);
  bool fractional = false;
  for (const auto& x : plain) fractional |= x.value != std::round(x.value);
  EXPECT_TRUE(fractional);  // the difference the flag makes
  // 1 … 40 iterations: steps of 5 or 10, still whole numbers.
  for (const auto& x : plot::ComputeTicks(1, 40, plot::Scale::kLinear, plot::Unit::kInteger, 300))
    EXPECT_EQ(x.value, std::round(x.value));
}

TEST(PlotLegend, GoesToTheCornerCoveringTheFewestPoints) {
  const ImRect area(ImVec2(0, 0), ImVec2(400, 300));
  const ImVec2 box(100, 60);
  std::vector<ImVec2> pts;
  // A curve falling from the top left to the bottom right (a Bode magnitude with a rigid body):
  // the top right and bottom left are free; the top right is preferred.
  for (int i = 0; i <= 100; ++i) pts.push_back(ImVec2(4.0f * i, 3.0f * i));
  ImRect r = plot::LegendPlacement(area, box, 5, pts);
  EXPECT_EQ(r.Min.x, 295.0f);
  EXPECT_EQ(r.Min.y, 5.0f);
  // A resonance peak in the top right: the top left is free.
  pts.clear();
  for (int i = 0; i <= 100; ++i) pts.push_back(ImVec2(4.0f * i, i < 70 ? 250.0f : 20.0f));
  r = plot::LegendPlacement(area, box, 5, pts);
  EXPECT_EQ(r.Min.x, 5.0f);
  EXPECT_EQ(r.Min.y, 5.0f);
  // Data along the top: the bottom right.
  pts.clear();
  for (int i = 0; i <= 100; ++i) pts.push_back(ImVec2(4.0f * i, 30.0f));
  for (int i = 0; i <= 20; ++i) pts.push_back(ImVec2(2.0f * i, 280.0f));
  r = plot::LegendPlacement(area, box, 5, pts);
  EXPECT_EQ(r.Min.x, 295.0f);
  EXPECT_EQ(r.Min.y, 235.0f);
  EXPECT_EQ(r.GetWidth(), 100.0f);
  EXPECT_EQ(r.GetHeight(), 60.0f);
}

TEST(PlotHover, BodeReadoutNamesTheCurveAndUnitsAndStartsAtMinus180) {
  const std::string assets = ew_test::SourcePath("/assets");
  std::string hover, bode_readout;
  bool moved = false;
  const headless::Image img = headless::DriveWorkbench(
      assets + "/examples/two_mass.json", 1400, 900, assets, {{"Bode plot", true}, {"Study results", false}}, 120,
      [&](int, ui::App&, ImGuiIO& io) {
        if (moved && hover.empty()) hover = plot::HoverText();
        // The Bode window's phase panel: the plot whose range reaches below −300° (previous frame).
        for (const plot::PlotInfo& p : plot::FramePlots()) {
          if (!(p.y_min < -300 && p.y_max > -200) || p.x_scale != plot::Scale::kLog10) continue;
          // The phase at the lowest frequency, −180°: the first sample of the curve.
          io.MousePos = p.DataToPixel(p.x_min, -180.0);
          moved = true;
        }
        if (!moved) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const auto& r = ui::Readouts();
        if (auto it = r.find("bode"); it != r.end()) bode_readout = it->second;
      },
      /*fixed_layout=*/false);
  if (const char* dump = std::getenv("EW_DUMP_HOVER")) headless::WritePng(img, dump);
  ASSERT_TRUE(moved) << "no phase panel drawn";
  // "m = 0.77: x = 1 rad/s, y = -180 deg": the Bode window draws the project's overlay (study
  // bode_masses, the curves named by their mass) and the phase starts at -180 deg, MATLAB's start
  // of 1/s².
  const size_t colon = hover.find(": x = 1 rad/s, y = ");
  ASSERT_NE(colon, std::string::npos) << hover;
  EXPECT_EQ(hover.rfind("m = ", 0), 0u) << hover;
  const double y = std::atof(hover.c_str() + colon + std::string(": x = 1 rad/s, y = ").size());
  EXPECT_NEAR(y, -180.0, 0.01) << hover;
  EXPECT_EQ(hover.substr(hover.size() - 4), " deg") << hover;
  // The peak read-out is the resonance, and says that the gain is unbounded towards 0 rad/s.
  EXPECT_EQ(bode_readout.rfind("resonance peak ", 0), 0u) << bode_readout;
  EXPECT_NE(bode_readout.find(" dB at 42.6"), std::string::npos) << bode_readout;
  EXPECT_NE(bode_readout.find("gain unbounded towards 0 rad/s"), std::string::npos) << bode_readout;
}

}  // namespace
}  // namespace ew
