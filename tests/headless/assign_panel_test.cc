// The assignment panel (ui/views/assign_panel.cc) driven like a user in the workbench: a target
// frequency typed and applied with Enter is one undo step of the project; an impossible value is
// refused with the reason under its row while the form keeps it; a structure element marked
// modifiable becomes an element of the specification with bounds; after a run, the panel and the
// Study results window's Assignment tab say what was obtained and the progress over lambda.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "renderer.h"
#include "support/paths.h"
#include "views/readouts.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");
constexpr int kEnter = 13;  // GLFW key code, as the runners' backend
constexpr const char* kPanel = "Assignment specification";

ImVec2 Centre(const ui::App& app, const std::string& item) {
  const auto& items = app.automation_items();
  auto it = items.find(std::string(kPanel) + ">" + item);
  if (it == items.end()) return ImVec2(-1, -1);
  return ImVec2(0.5f * (it->second.first.x + it->second.second.x), 0.5f * (it->second.first.y + it->second.second.y));
}

double Frequency(const ui::App& app) {
  return app.project()->FindStudy("partial")->settings["targets"][0]["frequency_hz"].get<double>();
}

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

TEST(HeadlessAssignPanel, TargetFrequencyEditIsAppliedUndoneAndABadValueIsRefusedUnderItsRow) {
  std::vector<double> freq(40, -1);
  std::vector<std::string> form(40);
  size_t steps_after_edit = 0;
  bool message_shown = false, undone = false;
  headless::DriveWorkbench(
      kAssets + "/examples/partial_5dof.json", 1500, 1000, kAssets, {{kPanel, true}, {"Bode plot", false}}, 34,
      [&](int f, ui::App& app, ImGuiIO& io) {
        io.KeyMap[ImGuiKey_Enter] = kEnter;
        io.KeyMap[ImGuiKey_A] = 'A';
        io.KeysDown[kEnter] = io.KeysDown['A'] = false;
        io.KeyCtrl = false;
        io.MouseDown[0] = false;
        freq[f] = Frequency(app);
        form[f] = Readout("targets");
        TypeInto(f, 3, app, io, "targets[0].frequency_hz", "52");
        if (f == 11) steps_after_edit = app.history().undo_steps();
        if (f == 12) undone = app.Undo();
        TypeInto(f, 16, app, io, "targets[0].frequency_hz", "-5");
        if (f == 26) message_shown = app.automation_items().count(std::string(kPanel) + ">message") > 0;
      });
  EXPECT_EQ(freq[2], 50.0);
  EXPECT_EQ(form[2], "mode 1: 50 Hz; mode 2: 60 Hz");
  EXPECT_EQ(freq[11], 52.0);  // applied with Enter
  EXPECT_EQ(form[11], "mode 1: 52 Hz; mode 2: 60 Hz");
  EXPECT_EQ(steps_after_edit, 1u);
  EXPECT_TRUE(undone);
  EXPECT_EQ(freq[14], 50.0);
  EXPECT_EQ(form[15], "mode 1: 50 Hz; mode 2: 60 Hz");  // the form follows the undo
  EXPECT_EQ(freq[30], 50.0);  // -5 Hz refused: the project keeps 50
  EXPECT_EQ(form[30], "mode 1: -5 Hz; mode 2: 60 Hz");  // the form keeps the edit
  EXPECT_TRUE(message_shown);
}

TEST(HeadlessAssignPanel, MarkingAStructureSpringModifiableAddsAnElementWithBounds) {
  size_t before = 0, after = 0;
  io::Json added;
  headless::DriveWorkbench(kAssets + "/examples/partial_5dof.json", 1500, 1400, kAssets,
                           {{kPanel, true}, {"Bode plot", false}}, 10, [&](int f, ui::App& app, ImGuiIO& io) {
                             io.MouseDown[0] = f == 4;
                             const io::Json& el = app.project()->FindStudy("partial")->settings["elements"];
                             if (f == 2) before = el.size();
                             if (f == 3) io.MousePos = Centre(app, "structure>k m1-m2");
                             if (f == 8) {
                               after = el.size();
                               if (!el.empty()) added = el.back();
                             }
                           });
  EXPECT_EQ(before, 10u);
  ASSERT_EQ(after, 11u);
  EXPECT_EQ(added["spring"], io::Json::array({0, 1}));
  EXPECT_EQ(added["bounds"], io::Json::array({0.0, 75140.0}));  // up to the physical value
  EXPECT_EQ(added["original"], 75140.0);
}

TEST(HeadlessAssignPanel, AfterARunThePanelAndTheAssignmentTabReadTheResultAndItsProgress) {
  std::string tab, panel;
  headless::DriveWorkbench(kAssets + "/examples/partial_5dof.json", 1500, 1000, kAssets,
                           {{kPanel, true}, {"Study results", true}, {"Bode plot", false}}, 12,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             io.MouseDown[0] = f == 5;
                             if (f == 1) ASSERT_NE(app.RunStudyNow("partial"), nullptr);
                             if (f == 4) {
                               const auto& items = app.automation_items();
                               auto it = items.find("Study results>Assignment");
                               ASSERT_NE(it, items.end());
                               io.MousePos = ImVec2(0.5f * (it->second.first.x + it->second.second.x),
                                                    0.5f * (it->second.first.y + it->second.second.y));
                             }
                             if (f == 10) {
                               tab = ui::Readouts().count("Assignment") ? ui::Readouts().at("Assignment") : "";
                               panel = Readout("result");
                             }
                           },
                           /*fixed_layout=*/false);  // the results window is drawn interactively only
  // Thesis B Table 2.3: 50.00 and 60.00 Hz assigned, cosines 1.0000; 11 homotopy steps (N_lambda).
  EXPECT_EQ(tab, "target 1: 50.0000 Hz, cosine 1.00000; target 2: 60.0000 Hz, cosine 1.00000; "
                 "progress: 11 homotopy steps, last: start 1 of 1: homotopy lambda = 1.000, cost " +
                     tab.substr(tab.rfind("cost ") + 5));
  EXPECT_NE(panel.find("target 1: 50.0000 Hz"), std::string::npos) << panel;
  EXPECT_NE(panel.find("cosine 1.00000"), std::string::npos) << panel;
}

}  // namespace
}  // namespace ew
