// The pole-placement panel (ui/views/pole_placement_panel.cc) driven like a user in the
// workbench on the 5-dof example: a target's real part typed and applied with Enter moves its
// conjugate with it in one undo step; a click on the pole map adds a conjugate pair at the clicked
// point; a region parameter out of range is refused with the reason while the form keeps it;
// after a run the panel reads the result and offers the closed-loop response figures.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "plot/plot.h"
#include "renderer.h"
#include "support/paths.h"
#include "views/readouts.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");
const std::string kExample = kAssets + "/examples/pole_placement_5dof.json";
constexpr int kEnter = 13;  // GLFW key code, as the runners' backend
constexpr const char* kPanel = "Pole placement";

bool Has(const ui::App& app, const std::string& item) {
  return app.automation_items().count(std::string(kPanel) + ">" + item) > 0;
}

ImVec2 Centre(const ui::App& app, const std::string& item) {
  const auto& items = app.automation_items();
  auto it = items.find(std::string(kPanel) + ">" + item);
  if (it == items.end()) return ImVec2(-1, -1);
  return ImVec2(0.5f * (it->second.first.x + it->second.second.x), 0.5f * (it->second.first.y + it->second.second.y));
}

const io::Json& Settings(const ui::App& app) { return app.project()->FindStudy("placement")->settings; }

std::string Readout(const std::string& key) {
  auto it = ui::Readouts().find(std::string(kPanel) + ">" + key);
  return it == ui::Readouts().end() ? "" : it->second;
}

// Clicks `item` at frame `at`, selects its text (Ctrl+A), types `text`, presses Enter.
void TypeInto(int f, int at, ui::App& app, ImGuiIO& io, const std::string& item, const std::string& text) {
  if (f == at) io.MousePos = Centre(app, item);
  io.MouseDown[0] = io.MouseDown[0] || f == at + 1;
  if (f == at + 3) io.KeyCtrl = true, io.KeysDown['A'] = true;
  if (f == at + 4)
    for (char c : text) io.AddInputCharacter(c);
  if (f == at + 5) io.KeysDown[kEnter] = true;
}

void ResetKeys(ImGuiIO& io) {
  io.KeyMap[ImGuiKey_Enter] = kEnter;
  io.KeyMap[ImGuiKey_A] = 'A';
  io.KeysDown[kEnter] = io.KeysDown['A'] = false;
  io.KeyCtrl = false;
  io.MouseDown[0] = false;
}

TEST(HeadlessPolePlacementPanel, TypedRealPartMovesTheConjugateInOneUndoStep) {
  std::vector<io::Json> targets(30);
  size_t steps = 0;
  bool undone = false;
  std::string form_after;
  headless::DriveWorkbench(kExample, 1500, 1200, kAssets, {{kPanel, true}, {"Bode plot", false}}, 24,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             ResetKeys(io);
                             targets[f] = Settings(app)["targets"];
                             TypeInto(f, 3, app, io, "targets[0].re", "-20");
                             if (f == 11) {
                               steps = app.history().undo_steps();
                               form_after = Readout("targets");
                             }
                             if (f == 12) undone = app.Undo();
                           });
  EXPECT_EQ(targets[2][0], io::Json::array({-15.0, 150.0}));
  EXPECT_EQ(targets[2][1], io::Json::array({-15.0, -150.0}));
  EXPECT_EQ(targets[11][0], io::Json::array({-20.0, 150.0}));
  EXPECT_EQ(targets[11][1], io::Json::array({-20.0, -150.0}));  // the conjugate followed
  EXPECT_EQ(steps, 1u);
  EXPECT_EQ(form_after.substr(0, 26), "-20+150i; -20-150i; -30+23");
  EXPECT_TRUE(undone);
  EXPECT_EQ(targets[15][0], io::Json::array({-15.0, 150.0}));
}

TEST(HeadlessPolePlacementPanel, AClickOnThePoleMapAddsAConjugatePairThere) {
  size_t before = 0;
  io::Json after;
  plot::PlotInfo map;
  ImVec2 click(-1, -1);
  headless::DriveWorkbench(kExample, 1500, 1400, kAssets, {{kPanel, true}, {"Bode plot", false}}, 10,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             ResetKeys(io);
                             if (f == 2) {
                               before = Settings(app)["targets"].size();
                               ASSERT_TRUE(Has(app, "map"));
                               // The panel's map: the plot whose data area is the marked item.
                               const auto& r = app.automation_items().at(std::string(kPanel) + ">map");
                               for (const plot::PlotInfo& p : plot::FramePlots())
                                 if (std::abs(p.area_min.x - r.first.x) < 1 && std::abs(p.area_min.y - r.first.y) < 1) map = p;
                               // A quarter from the left, a quarter from the top of the data area.
                               click = ImVec2(r.first.x + 0.25f * (r.second.x - r.first.x),
                                              r.first.y + 0.25f * (r.second.y - r.first.y));
                             }
                             if (f == 3) io.MousePos = click;
                             io.MouseDown[0] = f == 4;
                             if (f == 8) after = Settings(app)["targets"];
                           });
  ASSERT_GT(map.area_max.x, map.area_min.x) << "no plot at the map's rectangle";
  ASSERT_EQ(after.size(), before + 2);
  const double x = map.x_min + 0.25 * (map.x_max - map.x_min), y = map.y_max - 0.25 * (map.y_max - map.y_min);
  const double tol_x = 0.01 * (map.x_max - map.x_min), tol_y = 0.01 * (map.y_max - map.y_min);
  EXPECT_NEAR(after[before][0].get<double>(), x, tol_x);
  EXPECT_NEAR(after[before][1].get<double>(), y, tol_y);
  EXPECT_EQ(after[before + 1][0], after[before][0]);
  EXPECT_EQ(after[before + 1][1].get<double>(), -after[before][1].get<double>());
}

TEST(HeadlessPolePlacementPanel, ARegionParameterOutOfRangeIsRefusedWithTheReason) {
  double applied = -1;
  std::string shown;
  bool message = false;
  headless::DriveWorkbench(kExample, 1500, 1200, kAssets, {{kPanel, true}, {"Bode plot", false}}, 16,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             ResetKeys(io);
                             TypeInto(f, 3, app, io, "region[0].zeta_min", "1.5");
                             if (f == 12) {
                               applied = Settings(app)["region"][0]["zeta_min"].get<double>();
                               message = Has(app, "message");
                             }
                           });
  EXPECT_EQ(applied, 0.05);  // the project keeps its sector
  EXPECT_TRUE(message);
}

TEST(HeadlessPolePlacementPanel, AfterARunThePanelReadsTheResultAndOffersTheResponses) {
  std::string result;
  bool freq = false, impulse = false;
  headless::DriveWorkbench(kExample, 1500, 1400, kAssets, {{kPanel, true}, {"Bode plot", false}}, 8,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             ResetKeys(io);
                             if (f == 1) ASSERT_NE(app.RunStudyNow("placement"), nullptr);
                             if (f == 6) {
                               result = Readout("result");
                               freq = Has(app, "show>frequency_response");
                               impulse = Has(app, "show>impulse_response");
                             }
                           });
  EXPECT_NE(result.find("6 poles assigned"), std::string::npos) << result;
  EXPECT_NE(result.find("4 free poles in the region: yes"), std::string::npos) << result;
  EXPECT_NE(result.find("slowest closed-loop decay 15 1/s"), std::string::npos) << result;
  EXPECT_TRUE(freq);
  EXPECT_TRUE(impulse);
}

}  // namespace
}  // namespace ew
