// The frequency-assignment panel (ui/views/spillover_panel.cc) driven like a user in the
// workbench, on the 10-mass network of thesis B §4.3.2 (spillover_lumped10.json): Run plots the
// flow live (F(P(t)) and the eigenvalues, one sample per accepted step, the flow's progress) and
// ends with the eigenvalue comparison of Table 4.4; Cancel stops the flow; ticking an eigenvalue
// adds it to the assigned ones (one undo step), and a target that reorders the spectrum is
// refused with the reason while the project keeps its target.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "renderer.h"
#include "support/paths.h"
#include "views/readouts.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");
const std::string kProject = kAssets + "/examples/spillover_lumped10.json";
constexpr int kEnter = 13;  // GLFW key code, as the runners' backend
constexpr const char* kPanel = "Frequency assignment";

ImVec2 Centre(const ui::App& app, const std::string& item) {
  const auto& items = app.automation_items();
  auto it = items.find(std::string(kPanel) + ">" + item);
  if (it == items.end()) return ImVec2(-1, -1);
  return ImVec2(0.5f * (it->second.first.x + it->second.second.x), 0.5f * (it->second.first.y + it->second.second.y));
}

bool Has(const ui::App& app, const std::string& item) {
  return app.automation_items().count(std::string(kPanel) + ">" + item) > 0;
}

std::string Readout(const std::string& key) {
  auto it = ui::Readouts().find(std::string(kPanel) + ">" + key);
  return it == ui::Readouts().end() ? "" : it->second;
}

// Frame f: a click on `item` when f == at (pointer moves at `at`, button down at at + 1).
void ClickAt(int f, int at, ui::App& app, ImGuiIO& io, const std::string& item) {
  if (f == at) io.MousePos = Centre(app, item);
  io.MouseDown[0] = io.MouseDown[0] || f == at + 1;
}

// While the panel says the flow runs, give the job's thread time (the frame never blocks on it).
void WaitWhileRunning() {
  if (Readout("status").rfind("running", 0) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(150));
}

TEST(HeadlessSpilloverPanel, RunPlotsTheFlowLiveAndEndsWithTheComparison) {
  std::set<std::string> live_while_running;
  std::string done, live_done, last;
  bool plots = false, comparison = false, ran = false;
  headless::DriveWorkbench(kProject, 1500, 1400, kAssets, {{kPanel, true}, {"Bode plot", false}}, 60,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             io.MouseDown[0] = false;
                             ClickAt(f, 3, app, io, "run");
                             const std::string status = Readout("status");
                             if (status.rfind("running", 0) == 0) {
                               ran = true;
                               if (!Readout("live").empty()) live_while_running.insert(Readout("live"));
                             }
                             if (ran && status.rfind("done", 0) == 0 && done.empty()) {
                               done = status;
                               live_done = Readout("live");
                             }
                             plots = plots || (Has(app, "plot F") && Has(app, "plot eigenvalues"));
                             comparison = comparison || Has(app, "comparison");
                             WaitWhileRunning();
                             last = status;
                           });
  EXPECT_TRUE(ran) << last;
  // The live plots grew while the flow ran (at least two different states seen).
  EXPECT_GE(live_while_running.size(), 2u);
  EXPECT_TRUE(plots);
  // Table 4.4: both eigenvalues assigned and none moved, to 4 decimals of a percent.
  ASSERT_EQ(done.rfind("done: assigned: max error ", 0), 0u) << done << " / last status: " << last;
  EXPECT_NE(done.find("(gradient below tolerance)"), std::string::npos) << done;
  const double assigned = std::stod(done.substr(std::string("done: assigned: max error ").size()));
  EXPECT_LT(assigned, 5e-5);
  const double others = std::stod(done.substr(done.find("others (spill-over): max ") + 25));
  EXPECT_LT(others, 5e-5);
  EXPECT_TRUE(comparison);
  // The live view holds every accepted step: 482 for this network (its F falls to ~2e-16).
  EXPECT_EQ(live_done.rfind("482 steps, t = 18.98", 0), 0u) << live_done;
}

TEST(HeadlessSpilloverPanel, CancelStopsTheFlow) {
  std::string status;
  bool ran = false;
  headless::DriveWorkbench(kProject, 1500, 1400, kAssets, {{kPanel, true}, {"Bode plot", false}}, 30,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             io.MouseDown[0] = false;
                             ClickAt(f, 3, app, io, "run");
                             if (f == 8) ran = Readout("status").rfind("running", 0) == 0;
                             ClickAt(f, 8, app, io, "cancel");
                             if (f > 10) WaitWhileRunning();
                             status = Readout("status");
                           });
  EXPECT_TRUE(ran);
  EXPECT_EQ(status, "cancelled: cancelled");
}

TEST(HeadlessSpilloverPanel, TickingAnEigenvalueAssignsItAndAReorderingTargetIsRefused) {
  size_t assigned_after_tick = 0, undo_steps = 0;
  double target_kept = 0;
  std::string message;
  headless::DriveWorkbench(
      kProject, 1500, 1400, kAssets, {{kPanel, true}, {"Bode plot", false}}, 30, [&](int f, ui::App& app, ImGuiIO& io) {
        io.KeyMap[ImGuiKey_Enter] = kEnter;
        io.KeyMap[ImGuiKey_A] = 'A';
        io.KeysDown[kEnter] = io.KeysDown['A'] = false;
        io.KeyCtrl = false;
        io.MouseDown[0] = false;
        const io::Json& as = app.project()->FindStudy("spillover")->settings["assigned"];
        ClickAt(f, 3, app, io, "move 3");
        if (f == 8) {
          assigned_after_tick = as.size();
          undo_steps = app.history().undo_steps();
          app.Undo();
        }
        // Mode 2's target above lambda_3 = 14929: typed, applied with Enter, refused.
        ClickAt(f, 12, app, io, "target 2");
        if (f == 15) io.KeyCtrl = true, io.KeysDown['A'] = true;
        if (f == 16)
          for (char c : std::string("20000")) io.AddInputCharacter(c);
        if (f == 17) io.KeysDown[kEnter] = true;
        if (f == 26) {
          target_kept = as[1]["target"].get<double>();
          message = Readout("message");
        }
      });
  EXPECT_EQ(assigned_after_tick, 3u);
  EXPECT_EQ(undo_steps, 1u);
  EXPECT_EQ(target_kept, 12118.0);
  EXPECT_NE(message.find("studies[0].settings.assigned[1].target"), std::string::npos) << message;
  EXPECT_NE(message.find("may not be reordered"), std::string::npos) << message;
}

}  // namespace
}  // namespace ew
