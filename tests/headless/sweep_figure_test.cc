// The modal sweep's eigenfrequency-versus-Hy figure (thesis A figure 6-3) on a coarse mesh: one
// dashed marker line per counted mode switch, halfway between the samples of the switch and
// noted with the modes that exchange places, drawn where the axis mapping puts it.
#include <gtest/gtest.h>

#include <cmath>

#include "io/project.h"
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

TEST(HeadlessSweepFigure, ModeSwitchesAreMarkedWhereTheTableSays) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kAssets + "/examples/block_with_hole.json"));
  doc["model"]["block"]["nx"] = 21;
  doc["model"]["block"]["ny"] = 41;
  doc["studies"][1]["settings"]["mesh"] = {21, 41};  // Hy resolution 5 %
  doc["studies"][1]["settings"]["hy_step"] = 5;
  doc["studies"][1].erase("validation");  // the thesis values hold on the 101 x 201 mesh
  io::Project p = ew::ParseProject(doc.dump(), "coarse sweep");
  StudyResult r = RunStudy(p, *p.FindStudy("modal_sweep"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("frequencies");
  ASSERT_NE(fig, nullptr);
  const Panel& panel = fig->panels[0];
  const Table* switches = nullptr;
  for (const auto& [name, t] : r.tables)
    if (name == "mode_switches") switches = &t;
  ASSERT_NE(switches, nullptr);
  // One marker per counted switch (within_kept_modes = 1), at the midpoint, with its modes.
  std::vector<const MarkerLine*> lines;
  for (const auto& m : panel.marker_lines) lines.push_back(&m);
  size_t k = 0;
  for (const auto& row : switches->rows) {
    if (row[5].get<int>() != 1) continue;
    ASSERT_LT(k, lines.size());
    EXPECT_DOUBLE_EQ(lines[k]->x, 0.5 * (row[0].get<double>() + row[1].get<double>()));
    EXPECT_EQ(lines[k]->note, std::to_string(row[2].get<int>()) + "<->" + std::to_string(row[3].get<int>()));
    ++k;
  }
  EXPECT_EQ(k, lines.size());
  EXPECT_EQ((double)k, *r.Find("mode_switches"));
  ASSERT_GT(k, 0u) << "the coarse sweep should switch modes somewhere between 5 and 85 %";
  EXPECT_EQ(lines[0]->label, "mode switch");  // one legend entry

  headless::Image img = headless::RenderFigure(*fig, 1000, 600, kAssets);
  ASSERT_EQ(img.plots.size(), 1u);
  const plot::PlotInfo& q = img.plots[0];
  const Rgb grey{127, 127, 127};
  for (const MarkerLine* m : lines) {
    const int px = (int)std::lround(q.DataToPixel(m->x, q.y_min).x);
    // The dashed line: grey pixels along its height (on at least a third of it).
    int on = 0, rows = 0;
    for (int y = (int)q.area_min.y + 2; y < (int)q.area_max.y - 40; ++y, ++rows) {
      bool found = false;
      for (int dx = -1; dx <= 1 && !found; ++dx) found = NearColor(PixelAt(img, px + dx, y), grey, 40);
      on += found;
    }
    EXPECT_GT(on, rows / 3) << "marker line at Hy = " << m->x;
    // Its note: grey text just right of the line, in the bottom rows of the plot area.
    int text = 0;
    for (int y = (int)q.area_max.y - 40; y < (int)q.area_max.y - 1; ++y)
      for (int x = px + 3; x < px + 40; ++x) text += NearColor(PixelAt(img, x, y), grey, 60);
    EXPECT_GT(text, 10) << "note of the marker line at Hy = " << m->x;
  }
}

}  // namespace
}  // namespace ew
