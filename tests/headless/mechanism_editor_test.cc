// The structure editor on a mechanism (issue 17), driven like a user offscreen: the crank-angle
// slider dragged to a quarter of its range sets −90° and the project takes it (the linkage closes
// there); the drawing of the linkage is laid out.
#include <gtest/gtest.h>

#include "io/project.h"
#include "renderer.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");

TEST(StructureEditorUi, MechanismCrankAngleSliderMovesTheLinkage) {
  double applied = 1e9;
  std::string error = "not run";
  float scale = 0;
  headless::DriveWorkbench(kAssets + "/examples/fourbar.json", 1400, 900, kAssets,
                           {{"Structure editor", true}, {"Bode plot", false}}, 14,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             const auto& ed = app.structure_editor();
                             ImVec2 a, b;
                             const bool have = ed.FieldRect("model.mechanism.actuated[0].angle_deg", &a, &b);
                             const ImVec2 at(a.x + 0.25f * 220.0f, 0.5f * (a.y + b.y));  // the slider frame is 220 px (the label follows)
                             io.MouseDown[0] = false;
                             if (f == 3) {
                               ASSERT_TRUE(have);
                               io.MousePos = at;
                             } else if (f >= 4 && f <= 6) {
                               io.MousePos = at;
                               io.MouseDown[0] = true;  // press and hold on the slider: the value jumps there
                             } else if (f == 12) {
                               applied = app.project()->document["model"]["mechanism"]["actuated"][0]["angle_deg"].get<double>();
                               error = ed.error();
                               scale = (float)ed.drawing().scale;
                             }
                           });
  EXPECT_NEAR(applied, -90.0, 10.0);  // a quarter of −180 … 180 (grab width and frame padding: a few degrees)
  EXPECT_EQ(error, "");
  EXPECT_GT(scale, 0.0f);
}

}  // namespace
}  // namespace ew
