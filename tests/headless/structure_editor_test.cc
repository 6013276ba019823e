// The structure editor driven like a user (scripted mouse and keys, offscreen): a hole height off
// the grid is reported at its field as it is typed and the project keeps its value; a valid one
// is applied when the field is left; a click on the mesh preview moves the sensor to that node;
// a dragged lumped mass keeps its new drawing position in the project.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/project.h"
#include "renderer.h"
#include "support/paths.h"

namespace ew {
namespace {

namespace fs = std::filesystem;
const std::string kAssets = ew_test::SourcePath("/assets");

std::string WriteCoarseBlock() {
  io::Json doc = io::Json::parse(io::ReadTextFile(kAssets + "/examples/block_with_hole.json"));
  doc["model"]["block"]["nx"] = 13;  // 12 x 10 elements of 0.05 x 0.03 m: Hy in steps of 20 %
  doc["model"]["block"]["ny"] = 11;
  doc["model"]["block"]["Hy_percent"] = 20;
  doc["studies"].erase(1);
  const fs::path file = fs::temp_directory_path() / "eigenwork_editor_block.json";
  io::WriteFileAtomic(file.string(), doc.dump(2));
  return file.string();
}

ImVec2 InsideField(const ui::App& app, const std::string& path) {
  ImVec2 a, b;
  EXPECT_TRUE(app.structure_editor().FieldRect(path, &a, &b)) << path;
  return ImVec2(a.x + 12, 0.5f * (a.y + b.y));  // the input box starts at the left
}

const io::Json& Block(const ui::App& app) { return app.project()->document["model"]["block"]; }

TEST(StructureEditorUi, BlockFieldsAreValidatedAsTypedAndTheSensorIsPickedOnThePreview) {
  const std::string file = WriteCoarseBlock();
  constexpr int kEnter = 13;
  std::string error_at_7, error_path_at_7;
  double hy_kept = -1, hy_applied = -1;
  bool picked_checked = false;
  headless::DriveWorkbench(file, 1400, 900, kAssets, {{"Structure editor", true}, {"Bode plot", false}}, 22,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             io.KeyMap[ImGuiKey_Enter] = kEnter;
                             io.KeysDown[kEnter] = false;
                             io.MouseDown[0] = false;
                             const auto& ed = app.structure_editor();
                             switch (f) {
                               case 3:
                                 io.MousePos = InsideField(app, "model.block.Hy_percent");
                                 break;
                               case 4:
                                 io.MouseDown[0] = true;
                                 break;  // click: the field selects its text
                               case 6:
                                 io.AddInputCharacter('7');
                                 break;
                               case 7:  // 7 % is not a multiple of 20 % on 10 elements: said at once, nothing applied
                                 error_at_7 = ed.error();
                                 error_path_at_7 = ed.error_path();
                                 break;
                               case 8:
                                 io.KeysDown[kEnter] = true;
                                 break;
                               case 10:
                                 hy_kept = Block(app)["Hy_percent"].get<double>();
                                 io.MousePos = InsideField(app, "model.block.Hy_percent");
                                 break;
                               case 11:
                                 io.MouseDown[0] = true;
                                 break;
                               case 13:
                                 io.AddInputCharacter('4'), io.AddInputCharacter('0');
                                 break;
                               case 14:
                                 io.KeysDown[kEnter] = true;
                                 break;
                               case 16:
                                 hy_applied = Block(app)["Hy_percent"].get<double>();
                                 EXPECT_EQ(ed.error(), "");
                                 io.MousePos = ed.drawing().ToScreen(0.6, 0.15);  // right edge, mid height
                                 break;
                               case 17:
                                 io.MouseDown[0] = true;
                                 break;
                               case 20:
                                 EXPECT_EQ(Block(app)["sensor"], "node");
                                 EXPECT_EQ(Block(app)["sensor_at"], io::Json::array({0.6, 0.15}));
                                 picked_checked = true;
                                 break;
                             }
                           });
  if (const char* dump = std::getenv("EW_DUMP_EDITOR")) {  // the form with the error, for a look
    headless::Image img = headless::DriveWorkbench(
        file, 1400, 900, kAssets, {{"Structure editor", true}, {"Mode shapes", true}, {"Bode plot", false}}, 9,
        [&](int f, ui::App& app, ImGuiIO& io) {
          io.MouseDown[0] = f == 4;
          if (f == 3) io.MousePos = InsideField(app, "model.block.Hy_percent");
          if (f == 6) io.AddInputCharacter('7');
        });
    headless::WritePng(img, dump);
  }
  EXPECT_EQ(error_path_at_7, "model.block.Hy_percent");
  EXPECT_NE(error_at_7.find("a centred hole must be a multiple of 20 %"), std::string::npos) << error_at_7;
  EXPECT_NE(error_at_7.find("got 7 %"), std::string::npos) << error_at_7;
  EXPECT_EQ(hy_kept, 20.0);     // the project kept its valid value while the form shows 7
  EXPECT_EQ(hy_applied, 40.0);  // applied when the field was left with Enter
  EXPECT_TRUE(picked_checked);
}

TEST(StructureEditorUi, DraggedMassKeepsItsDrawingPosition) {
  io::Json position;
  ImVec2 from, to;
  headless::DriveWorkbench(
      kAssets + "/examples/five_dof.json", 1400, 900, kAssets, {{"Structure editor", true}, {"Bode plot", false}}, 12,
      [&](int f, ui::App& app, ImGuiIO& io) {
        const auto& ed = app.structure_editor();
        io.MouseDown[0] = f >= 4 && f <= 7;
        if (f == 3) {
          from = ed.drawing().ToScreen(2.0, 0.0);  // m3 on the default line
          to = ed.drawing().ToScreen(2.0, 0.5);
          io.MousePos = from;
        }
        if (f == 5) io.MousePos = ImVec2(from.x, 0.5f * (from.y + to.y));
        if (f == 6) io.MousePos = to;
        if (f == 10) position = app.project()->document["model"]["network"]["masses"][2].value("position", io::Json());
      });
  EXPECT_EQ(position, io::Json::array({2.0, 0.5}));
}

}  // namespace
}  // namespace ew
