// What the structure editor validates when (ui/structure_editor.h): an edit validates the model
// alone, and the whole project (every study against the new model) is validated when the edit is
// applied. A model that is valid on its own but breaks a study (a Bode study of input 2 when the
// second force is removed) is refused on apply with the whole project's own message, and the
// project keeps its model.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/model_edits.h"
#include "io/project.h"
#include "renderer.h"
#include "support/paths.h"

namespace ew {
namespace {

namespace fs = std::filesystem;
const std::string kAssets = ew_test::SourcePath("/assets");

TEST(StructureEditorValidation, AModelThatBreaksAStudyIsRefusedOnApplyWithTheProjectsMessage) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kAssets + "/examples/five_dof.json"));
  ASSERT_EQ(doc["model"]["modal"]["actuators"], io::Json::array({0, 1}));
  doc["studies"] = io::Json::array({{{"name", "bode_of_force_2"}, {"type", "bode"}, {"settings", {{"input", 1}}}}});
  const fs::path file = fs::temp_directory_path() / "eigenwork_editor_validation.json";
  io::WriteFileAtomic(file.string(), doc.dump(2));

  // What the whole project says about the model without the second force.
  io::Json broken = doc;
  io::SetLumpedActuator(broken["model"], 1, false);  // what the editor's checkbox does
  std::string expected;
  try {
    ew::ParseProject(broken.dump(), "test");
  } catch (const std::exception& e) {
    expected = e.what();
  }
  ASSERT_NE(expected.find("studies[0].settings.input"), std::string::npos) << expected;

  std::string model_error = "not read", apply_error;
  io::Json actuators;
  bool clicked = false;
  headless::DriveWorkbench(file.string(), 1400, 900, kAssets, {{"Structure editor", true}, {"Bode plot", false}}, 10,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             const auto& ed = app.structure_editor();
                             io.MouseDown[0] = f == 4;
                             if (f == 3) {
                               ImVec2 a, b;
                               ASSERT_TRUE(ed.FieldRect("model.network.masses[1].force", &a, &b));
                               io.MousePos = ImVec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
                               clicked = true;
                             }
                             if (f == 8) {
                               model_error = ed.error();
                               apply_error = ed.apply_error();
                               actuators = app.project()->document["model"]["modal"]["actuators"];
                             }
                           });
  ASSERT_TRUE(clicked);
  EXPECT_EQ(model_error, "");         // the model alone is valid
  EXPECT_EQ(apply_error, expected);   // the whole project's message, as it gives it
  EXPECT_EQ(actuators, io::Json::array({0, 1}));  // the project keeps its model
}

}  // namespace
}  // namespace ew
