// The workbench's tiled layout (ui/layout.h) and the structure editor's messages (issue 14,
// items 2 and 3): tiles follow the work area and never overlap; the editor and the mode shapes
// open side by side, fully visible; a closed editor applies its pending edit; a field's message
// in a table is drawn under its row across the table; the block's hover hint says which study
// would refuse the node under the mouse, with the message the click then gets.
#include <gtest/gtest.h>

#include "candidate_check.h"
#include "io/project.h"
#include "layout.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");
using Rect = std::pair<ImVec2, ImVec2>;

bool Overlap(const Rect& a, const Rect& b) {
  return a.first.x < b.second.x && b.first.x < a.second.x && a.first.y < b.second.y && b.first.y < a.second.y;
}

TEST(Layout, TilesFillTheWorkAreaWithoutOverlapAndFollowItsSize) {
  using ui::Slot;
  std::vector<ui::TiledWindow> w = {{"Project", Slot::kLeft},         {"Bode plot", Slot::kCentre},
                                    {"Mode shapes", Slot::kCentre},   {"Structure editor", Slot::kRight},
                                    {"Log", Slot::kBottom},           {"About eigenwork", Slot::kFloating}};
  for (const ImVec2 size : {ImVec2(1280, 781), ImVec2(1920, 1061)}) {
    const auto t = ui::TileWindows(ImVec2(0, 19), size, 19.0f, 1.0f, w);
    ASSERT_EQ(t.size(), 5u);  // the floating window gets no tile
    double area = 0;
    for (const auto& [a, ta] : t) {
      area += (double)ta.size.x * ta.size.y;
      EXPECT_GE(ta.pos.x, 0.0f) << a;
      EXPECT_GE(ta.pos.y, 19.0f) << a;
      EXPECT_LE(ta.max().x, size.x) << a;
      EXPECT_LE(ta.max().y, 19.0f + size.y) << a;
      for (const auto& [b, tb] : t)
        if (a != b) EXPECT_FALSE(Overlap({ta.pos, ta.max()}, {tb.pos, tb.max()})) << a << " / " << b;
    }
    EXPECT_DOUBLE_EQ(area, (double)size.x * size.y);  // no gaps either
    // Left: 22 % of the width (at least 240 px); figures and panels halve the rest; the log 18 %.
    EXPECT_EQ(t.at("Project").size.x, std::floor(size.x * 0.22f));
    EXPECT_EQ(t.at("Structure editor").size.x, std::floor((size.x - std::floor(size.x * 0.22f)) * 0.5f));
    EXPECT_EQ(t.at("Log").size.y, std::floor(size.y * 0.18f));
    EXPECT_NEAR(t.at("Bode plot").size.y, t.at("Mode shapes").size.y, 1.0f);  // stacked, equal shares
  }
  // A collapsed log keeps its title bar; the columns above take the rest of the height.
  w[4].collapsed = true;
  const auto t = ui::TileWindows(ImVec2(0, 19), ImVec2(1280, 781), 19.0f, 1.0f, w);
  EXPECT_EQ(t.at("Log").size.y, 19.0f);
  EXPECT_EQ(t.at("Project").size.y, 781.0f - 19.0f);
  EXPECT_EQ(t.at("Structure editor").size.y, 781.0f - 19.0f);
}

// The editor and then the mode shapes opened on five_dof.json one after the other, as a user does
// (interactive layout): after each, every open window lies inside the screen and no two overlap
// (opening the editor on the right makes the Bode plot in the middle narrower).
void ExpectNoOverlap(const std::map<std::string, Rect>& windows, int width, int height, const char* when) {
  for (const auto& [a, ra] : windows) {
    EXPECT_GE(ra.first.x, 0.0f) << a << when;
    EXPECT_GE(ra.first.y, 0.0f) << a << when;
    EXPECT_LE(ra.second.x, (float)width) << a << when;
    EXPECT_LE(ra.second.y, (float)height) << a << when;
    EXPECT_GT(ra.second.x - ra.first.x, 200.0f) << a << when;  // not collapsed to a sliver
    EXPECT_GT(ra.second.y - ra.first.y, 100.0f) << a << when;
    for (const auto& [b, rb] : windows)
      if (a != b) EXPECT_FALSE(Overlap(ra, rb)) << a << " / " << b << " at " << width << "x" << height << when;
  }
}

void ExpectTiled(int width, int height) {
  std::map<std::string, Rect> editor_only, both;
  headless::DriveWorkbench(kAssets + "/examples/five_dof.json", width, height, kAssets, {}, 8,
                           [&](int f, ui::App& app, ImGuiIO&) {
                             auto& out = f == 4 ? editor_only : both;
                             if (f == 4 || f == 7)
                               for (const auto& [k, r] : app.automation_items())
                                 if (k.rfind("Window>", 0) == 0) out[k.substr(7)] = r;
                             if (f == 2) app.ShowWindow("Structure editor", true);
                             if (f == 5) app.ShowWindow("Mode shapes", true);
                           },
                           false);
  ASSERT_TRUE(editor_only.count("Structure editor") && editor_only.count("Bode plot")) << width << "x" << height;
  ASSERT_TRUE(both.count("Structure editor") && both.count("Mode shapes") && both.count("Bode plot"))
      << width << "x" << height;
  ExpectNoOverlap(editor_only, width, height, " (the editor opened)");
  ExpectNoOverlap(both, width, height, " (then the mode shapes)");
}

TEST(Layout, EditorAndModeShapesOpenSideBySideFullyVisible) {
  ExpectTiled(1280, 800);
  ExpectTiled(1920, 1080);
}

ImVec2 FieldPoint(const ui::App& app, const std::string& path, float from_left) {
  ImVec2 a, b;
  EXPECT_TRUE(app.structure_editor().FieldRect(path, &a, &b)) << path;
  return ImVec2(from_left >= 0 ? a.x + from_left : b.x + from_left, 0.5f * (a.y + b.y));
}

double Mass(const ui::App& app, int i) {
  return app.project()->document["model"]["network"]["masses"][i]["mass"].get<double>();
}

TEST(Layout, ClosingTheEditorAppliesItsPendingEdit) {
  double while_typing = 0, after_close = 0;
  std::vector<std::string> open_after;
  headless::DriveWorkbench(kAssets + "/examples/five_dof.json", 1280, 800, kAssets, {{"Structure editor", true}}, 12,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             io.MouseDown[0] = f == 4;
                             if (f == 3) io.MousePos = FieldPoint(app, "model.network.masses[0].mass", -4);
                             if (f == 6) io.AddInputCharacter('5');  // 1.34 -> 1.345, the field still active
                             if (f == 8) {
                               while_typing = Mass(app, 0);
                               app.ShowWindow("Structure editor", false);
                             }
                             if (f == 11) after_close = Mass(app, 0), open_after = app.OpenWindows();
                           });
  EXPECT_EQ(while_typing, 1.34);   // auto-apply waits for the field to be left...
  EXPECT_EQ(after_close, 1.345);   // ...and closing the window leaves it
  EXPECT_EQ(std::count(open_after.begin(), open_after.end(), "Structure editor"), 0);
}

TEST(StructureEditorMessages, AMassErrorIsDrawnUnderItsRowAcrossTheTable) {
  Rect msg{}, field0{}, field1{};
  bool shown = false;
  std::string error;
  const headless::Image img = headless::DriveWorkbench(
      kAssets + "/examples/five_dof.json", 1280, 800, kAssets, {{"Structure editor", true}}, 10,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             io.MouseDown[0] = f == 4;
                             if (f == 3) io.MousePos = FieldPoint(app, "model.network.masses[0].mass", 3);
                             if (f == 6) io.AddInputCharacter('-');  // 1.34 -> -1.34
                             if (f == 9) {
                               const auto& ed = app.structure_editor();
                               error = ed.error();
                               shown = ed.MessageRect(&msg.first, &msg.second);
                               ed.FieldRect("model.network.masses[0].mass", &field0.first, &field0.second);
                               ed.FieldRect("model.network.masses[1].mass", &field1.first, &field1.second);
                             }
                           });
  EXPECT_EQ(error, "model.network.masses[0].mass: expected a positive number, got -1.34");
  ASSERT_TRUE(shown);
  // Under row 0, above row 1, starting in the first column (left of the mass field) and on one
  // line ("expected a positive number, got -1.34" is about 260 px at 15 px), not 3 letters a line.
  EXPECT_GE(msg.first.y, field0.second.y);
  EXPECT_LE(msg.second.y, field1.first.y);
  EXPECT_LT(msg.first.x, field0.first.x - 50);
  EXPECT_GT(msg.second.x - msg.first.x, 200.0f);
  EXPECT_LT(msg.second.y - msg.first.y, 2 * 15.0f);
  // And it is drawn there: red text (the message colour 204, 26, 26) in that rectangle.
  long red = 0;
  for (int y = (int)msg.first.y; y < (int)msg.second.y; ++y)
    for (int x = (int)msg.first.x; x < (int)msg.second.x; ++x) {
      const unsigned char* p = &img.rgba[4 * ((size_t)y * img.width + x)];
      red += p[0] > 150 && p[1] < 100 && p[2] < 100;
    }
  EXPECT_GT(red, 100) << "red pixels in the message rectangle";
}

TEST(StructureEditorMessages, TheBlockHintSaysWhichStudyRefusesTheNodeAndWhy) {
  // Nodes are dy = 0.3 m / 400 = 0.75 mm apart, under a pixel of the preview (ImGui floors the
  // mouse position): the node under the mouse is the one near the point. Near (0.3, 0.2) m is
  // solid at Hy = 5 % and inside the hole at pdss_frequency's sample Hy = 85 % (y in [0.0225,
  // 0.2775] m); near (0.3, 0.29) m is solid at every sample.
  std::string refused_hint, accepted_hint, after_click;
  headless::DriveWorkbench(kAssets + "/examples/block_with_hole.json", 1280, 800, kAssets,
                           {{"Structure editor", true}}, 12, [&](int f, ui::App& app, ImGuiIO& io) {
                             const auto& ed = app.structure_editor();
                             io.MouseDown[0] = f == 9;
                             if (f == 3) io.MousePos = ed.drawing().ToScreen(0.3, 0.29);
                             if (f == 5) accepted_hint = ed.hint();
                             if (f == 6) io.MousePos = ed.drawing().ToScreen(0.3, 0.2);
                             if (f == 8) refused_hint = ed.hint();
                             if (f == 11) after_click = ed.apply_error();
                           });
  EXPECT_EQ(accepted_hint.rfind("node (100, 38", 0), 0u) << accepted_hint;
  EXPECT_EQ(accepted_hint.substr(accepted_hint.find('\n')), "\nclick: the sensor (u) goes here");
  const std::string refusal = "the sensor (u) cannot go here: study \"pdss_frequency\" (pdss) refuses it: ";
  const size_t at = refused_hint.find(refusal);
  ASSERT_NE(at, std::string::npos) << refused_hint;
  EXPECT_EQ(refused_hint.rfind("node (100, 26", 0), 0u) << refused_hint;
  const std::string message = refused_hint.substr(at + refusal.size());
  EXPECT_EQ(message.rfind("studies[2].settings.parameters.sensor_at: expected a node of the solid, not inside the "
                          "hole, got [0.3, 0.2", 0), 0u) << message;
  EXPECT_EQ(after_click, message);  // the click gets the message the hint gave
}

TEST(StructureEditorMessages, ACandidateIsCheckedOnceNotEveryFrame) {
  const io::Project p = ParseProject(io::ReadTextFile(kAssets + "/examples/block_with_hole.json"), "block");
  io::Json model = p.document["model"];
  model["block"]["sensor"] = "node";
  model["block"]["sensor_at"] = {0.3, 0.29025};
  ui::CandidateCheck check;
  for (int frame = 0; frame < 100; ++frame) EXPECT_EQ(check.Refusal(p, "sensor", model), "");
  EXPECT_EQ(check.parses(), 1);  // the mouse resting on a node for 100 frames parses once
  model["block"]["sensor_at"] = {0.3, 0.201};
  EXPECT_EQ(check.Refusal(p, "sensor", model).rfind("study \"pdss_frequency\" (pdss) refuses it: studies[2].", 0), 0u);
  EXPECT_EQ(check.parses(), 2);  // another node: asked again
}

}  // namespace
}  // namespace ew
