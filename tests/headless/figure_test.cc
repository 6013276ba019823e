// Headless figures: the Bode PNG of the example has the requested size, a non-blank plot area,
// and its magnitude curve passes through the pixels that the data and the axis mapping predict.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/project.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

using test::ColouredPixels;
using test::NearColor;
using test::PixelAt;
using test::Rgb;

StudyResult RunExample() {
  io::Project p = ew::LoadProjectFile(kAssets + "/examples/statespace_bode.json");
  return RunStudy(p, *p.FindStudy("bode"), {});
}

TEST(HeadlessFigure, BodePngHasSizeContentAndCurveWhereDataSaysSo) {
  StudyResult r = RunExample();
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* fig = r.FindFigure("bode");
  ASSERT_NE(fig, nullptr);
  headless::Image img = headless::RenderFigure(*fig, 900, 640, kAssets);
  ASSERT_EQ(img.width, 900);
  ASSERT_EQ(img.height, 640);
  ASSERT_EQ(img.plots.size(), 2u);

  // Plot area not blank: many distinct non-white pixels inside the magnitude panel.
  const plot::PlotInfo& mag = img.plots[0];
  EXPECT_GT(ColouredPixels(img, mag), 1500);

  // The curve colour (palette 0: 31,119,180) within 2 px of the predicted position of samples
  // along the magnitude series, excluding the steep flanks of the resonances where a 2 px
  // neighbourhood is not enough.
  const Series& s = fig->panels[0].series[0];
  int checked = 0, hit = 0;
  for (size_t i = 0; i < s.x.size(); i += 7) {
    if (i > 0 && std::fabs(s.y[i] - s.y[i - 1]) > 0.5) continue;
    ImVec2 p = mag.DataToPixel(s.x[i], s.y[i]);
    if (p.x < mag.area_min.x + 3 || p.x > mag.area_max.x - 3) continue;
    ++checked;
    bool found = false;
    for (int dy = -2; dy <= 2 && !found; ++dy)
      for (int dx = -2; dx <= 2 && !found; ++dx)
        found = NearColor(PixelAt(img, (int)std::lround(p.x) + dx, (int)std::lround(p.y) + dy), {31, 119, 180}, 60);
    hit += found;
  }
  EXPECT_GT(checked, 30);
  EXPECT_EQ(hit, checked) << "curve pixels missing at predicted positions";

  // Away from the curve (top-left corner of the area, far above the 0 dB plateau) is background.
  EXPECT_FALSE(NearColor(PixelAt(img, (int)mag.area_min.x + 10, (int)mag.area_min.y + 10), {31, 119, 180}, 60));
}

TEST(HeadlessCli, RunWritesResultsJsonAndPng) {
  namespace fs = std::filesystem;
  fs::path out = fs::temp_directory_path() / "eigenwork_cli_test";
  fs::remove_all(out);
  std::string cmd = ew_test::HeadlessBin() + " run " + kAssets +
                    "/examples/statespace_bode.json --study bode --out " + out.string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out / "results.json");
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["study"], "bode");
  EXPECT_TRUE(j["quantities"].contains("peak_gain_db"));
  EXPECT_TRUE(j["quantities"].contains("peak_frequency_rad_s"));
  EXPECT_EQ(j["figures"][0], "bode.png");
  EXPECT_GT(fs::file_size(out / "bode.png"), 10000u);
}

TEST(HeadlessCli, BadInputExitsNonZeroWithTheJsonPath) {
  namespace fs = std::filesystem;
  fs::path bad = fs::temp_directory_path() / "eigenwork_bad_mass.json";
  std::ofstream(bad) << R"({"eigenwork": 1, "name": "x", "model": {"type": "statespace",
    "A": [[0, 1], [-1, -0.1]], "B": [[0], [1]], "C": [[1, 0, 3]]}})";
  std::string cmd = ew_test::HeadlessBin() + " run " + bad.string() + " --out /tmp/ew_bad 2> " +
                    (fs::temp_directory_path() / "ew_bad_err.txt").string();
  int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, 0);
  std::ifstream err(fs::temp_directory_path() / "ew_bad_err.txt");
  std::string msg((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(msg.find("model.C"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 numbers"), std::string::npos) << msg;
}

}  // namespace
}  // namespace ew
