// The workbench's habits of a desktop program (issue 14, item 5), driven offscreen: undo/redo of
// more than 50 project edits across the model (structure editor, JSON editor) and the study
// settings (settings form, CSO panel), a structure-editor edit undone and redone with Ctrl+Z /
// Ctrl+Shift+Z, the unsaved-edits question (cancel, discard, save) before another project opens,
// File > Recent keeping the last ten, F1 opening Help, Esc closing a menu, and File > Export
// figure writing a PNG of the chosen size.
#include <gtest/gtest.h>

#include <filesystem>

#include "edit_history.h"
#include "io/project.h"
#include "recent_projects.h"
#include "renderer.h"
#include "support/paths.h"

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

namespace ew {
namespace {

namespace fs = std::filesystem;
const std::string kAssets = ew_test::SourcePath("/assets");
const std::string kBode = kAssets + "/examples/statespace_bode.json";
constexpr int kEnter = 13, kEscape = 256, kF1 = 290;  // GLFW key codes, as the runners' backend

// The model edit of step i (the JSON editor's and the structure editor's path) and the settings
// edit of step i (the settings form's and the CSO panel's path), alternating so no two merge.
void Edit(ui::App& app, int i) {
  if (i % 2 == 0) {
    io::Json doc = app.project()->document;
    doc["model"]["A"][1][1] = -1.708 - 0.001 * (i + 1);
    ASSERT_EQ(app.ApplyProjectText(doc.dump()), "");
  } else {
    io::Json settings = app.project()->FindStudy("bode")->settings;
    settings["points"] = 401 + i;
    ASSERT_EQ(app.ApplyStudySettings("bode", settings), "");
  }
}

TEST(EditHistory, BoundedMergesTheSameFieldAndTracksTheSavedState) {
  ui::EditHistory h(3, 1.0);
  EXPECT_FALSE(h.Dirty());
  h.Record("a", "/x", 0.0);
  h.Record("b", "/x", 0.5);  // the same field within a second: one step
  EXPECT_EQ(h.undo_steps(), 1u);
  EXPECT_TRUE(h.Dirty());
  h.Record("c", "/y", 0.6);
  h.Record("d", "/x", 0.7);
  h.Record("e", "/y", 5.0);
  EXPECT_EQ(h.undo_steps(), 3u);  // bounded: "a" dropped
  EXPECT_EQ(*h.Undo("f"), "e");
  h.MarkSaved();  // saved at "e"
  EXPECT_FALSE(h.Dirty());
  EXPECT_EQ(*h.Undo("e"), "d");
  EXPECT_TRUE(h.Dirty());
  EXPECT_EQ(*h.Redo("d"), "e");
  EXPECT_FALSE(h.Dirty());
  h.Record("e", "/z", 6.0);  // a new edit clears redo
  EXPECT_FALSE(h.CanRedo());
  EXPECT_EQ(ui::EditKey(R"({"a": 1, "b": [1, 2]})", R"({"a": 1, "b": [1, 3]})"), "/b/1");
}

TEST(RecentProjects, KeepsTheNewestTenAndRoundTrips) {
  ui::RecentProjects r;
  for (int i = 0; i < 12; ++i) r.Touch({"id" + std::to_string(i), "p" + std::to_string(i), "f.json", 1000.0 * i, "{}"});
  r.Touch({"id5", "p5 edited", "f.json", 99000.0, "{\"x\": 1}"});
  ASSERT_EQ(r.items().size(), 10u);
  EXPECT_EQ(r.items()[0].name, "p5 edited");
  EXPECT_EQ(r.items()[1].name, "p11");
  ui::RecentProjects back;
  back.FromJson(r.ToJson().dump());
  ASSERT_EQ(back.items().size(), 10u);
  EXPECT_EQ(back.items()[0].text, "{\"x\": 1}");
  EXPECT_EQ(back.items()[0].time_ms, 99000.0);
  back.FromJson("not json");
  EXPECT_TRUE(back.items().empty());
}

TEST(HabitsUi, SixtyEditsOfModelAndSettingsUndoAndRedoStepByStep) {
  std::string original, final_text;
  bool checked = false;
  headless::DriveWorkbench(kBode, 1200, 800, kAssets, {}, 3, [&](int f, ui::App& app, ImGuiIO&) {
    if (f != 1) return;
    original = app.ProjectText();
    EXPECT_FALSE(app.Dirty());
    std::vector<std::string> states{original};
    for (int i = 0; i < 60; ++i) {
      Edit(app, i);
      states.push_back(app.ProjectText());
    }
    final_text = app.ProjectText();
    EXPECT_TRUE(app.Dirty());
    EXPECT_EQ(app.history().undo_steps(), 60u);
    for (int i = 59; i >= 0; --i) {
      ASSERT_TRUE(app.Undo());
      ASSERT_EQ(app.ProjectText(), states[i]) << "after undoing step " << i;
    }
    EXPECT_FALSE(app.Undo());
    EXPECT_FALSE(app.Dirty());  // back at the opened project
    for (int i = 1; i <= 60; ++i) {
      ASSERT_TRUE(app.Redo());
      ASSERT_EQ(app.ProjectText(), states[i]) << "after redoing step " << i;
    }
    EXPECT_FALSE(app.Redo());
    ASSERT_TRUE(app.Undo());
    Edit(app, 100);  // a new edit after an undo: nothing left to redo
    EXPECT_FALSE(app.history().CanRedo());
    for (int i = 0; i < 150; ++i) Edit(app, i);
    EXPECT_EQ(app.history().undo_steps(), app.history().capacity());  // bounded, >= 50
    EXPECT_GE(app.history().capacity(), 50u);
    checked = true;
  });
  EXPECT_TRUE(checked);
}

TEST(HabitsUi, ConsecutiveEditsOfOneFieldAreOneStep) {
  size_t steps = 0;
  headless::DriveWorkbench(kBode, 1200, 800, kAssets, {}, 3, [&](int f, ui::App& app, ImGuiIO&) {
    if (f != 1) return;
    for (int n : {410, 420, 430}) {  // e.g. the +/- buttons of one field, within a second
      io::Json settings = app.project()->FindStudy("bode")->settings;
      settings["points"] = n;
      ASSERT_EQ(app.ApplyStudySettings("bode", settings), "");
    }
    steps = app.history().undo_steps();
    ASSERT_TRUE(app.Undo());
    EXPECT_EQ(app.project()->FindStudy("bode")->settings["points"], 400);
  });
  EXPECT_EQ(steps, 1u);
}

std::string WriteCoarseBlock() {
  io::Json doc = io::Json::parse(io::ReadTextFile(kAssets + "/examples/block_with_hole.json"));
  doc["model"]["block"]["nx"] = 13;
  doc["model"]["block"]["ny"] = 11;
  doc["model"]["block"]["Hy_percent"] = 20;
  doc["studies"].erase(1);
  const fs::path file = fs::temp_directory_path() / "eigenwork_habits_block.json";
  io::WriteFileAtomic(file.string(), doc.dump(2));
  return file.string();
}

// Hy typed in the structure editor (applied with Enter), then Ctrl+Z and Ctrl+Shift+Z as keys.
TEST(HabitsUi, StructureEditorEditIsUndoneAndRedoneWithTheKeys) {
  std::vector<double> hy(20, -1), form(20, -1);
  headless::DriveWorkbench(WriteCoarseBlock(), 1400, 900, kAssets, {{"Structure editor", true}, {"Bode plot", false}}, 20,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             io.KeyMap[ImGuiKey_Enter] = kEnter;
                             io.KeyMap[ImGuiKey_Z] = 'Z';
                             io.KeyMap[ImGuiKey_Y] = 'Y';
                             io.KeysDown[kEnter] = io.KeysDown['Z'] = false;
                             io.KeyCtrl = io.KeyShift = false;
                             io.MouseDown[0] = f == 4;
                             hy[f] = app.project()->document["model"]["block"]["Hy_percent"].get<double>();
                             const io::Json& m = app.structure_editor().model();
                             if (m.is_object() && m.contains("block")) form[f] = m["block"].value("Hy_percent", -1.0);
                             ImVec2 a, b;
                             if (f == 3 && app.structure_editor().FieldRect("model.block.Hy_percent", &a, &b))
                               io.MousePos = ImVec2(a.x + 12, 0.5f * (a.y + b.y));
                             if (f == 6) io.AddInputCharacter('4'), io.AddInputCharacter('0');
                             if (f == 8) io.KeysDown[kEnter] = true;
                             if (f == 11) io.KeyCtrl = true, io.KeysDown['Z'] = true;
                             if (f == 15) io.KeyCtrl = io.KeyShift = true, io.KeysDown['Z'] = true;
                           });
  EXPECT_EQ(hy[3], 20.0);
  EXPECT_EQ(hy[10], 40.0);   // applied when the field was left
  EXPECT_EQ(hy[13], 20.0);   // Ctrl+Z
  EXPECT_EQ(form[14], 20.0);  // the editor's form shows the restored model
  EXPECT_EQ(hy[18], 40.0);   // Ctrl+Shift+Z
  EXPECT_EQ(form[19], 40.0);
}

TEST(HabitsUi, OpeningOverUnsavedEditsAsksSaveDiscardOrCancel) {
  const fs::path copy = fs::temp_directory_path() / "eigenwork_habits_bode.json";
  fs::copy_file(kBode, copy, fs::copy_options::overwrite_existing);
  const std::string other = kAssets + "/examples/two_mass.json";
  std::string after_cancel, after_discard, after_save;
  bool prompt_shown = false, dirty_after_save = true;
  headless::DriveWorkbench(copy.string(), 1200, 800, kAssets, {}, 16, [&](int f, ui::App& app, ImGuiIO& io) {
    io.MouseDown[0] = false;
    if (f == 1) {
      EXPECT_TRUE(app.RequestOpenFile(other));  // nothing edited: opens at once
      EXPECT_TRUE(app.OpenProjectFile(copy.string()));
      Edit(app, 0);
      EXPECT_FALSE(app.RequestOpenFile(other));
      EXPECT_TRUE(app.UnsavedPromptOpen());
    }
    if (f == 3) {
      prompt_shown = app.automation_items().count("Unsaved>Discard") > 0;
      app.ResolveUnsaved(ui::App::UnsavedChoice::kCancel);
      after_cancel = app.project()->name;
      EXPECT_TRUE(app.Dirty());
      app.RequestOpenFile(other);
    }
    if (f == 5) {  // Discard clicked in the modal
      const auto& r = app.automation_items().at("Unsaved>Discard");
      io.MousePos = ImVec2(0.5f * (r.first.x + r.second.x), 0.5f * (r.first.y + r.second.y));
    }
    if (f == 6) io.MouseDown[0] = true;
    if (f == 9) {
      after_discard = app.project()->name;
      EXPECT_FALSE(app.UnsavedPromptOpen());
      EXPECT_TRUE(app.OpenProjectFile(copy.string()));
      Edit(app, 0);
      app.RequestOpenFile(other);
      app.ResolveUnsaved(ui::App::UnsavedChoice::kSave);  // has a file: written, then the other opens
      after_save = app.project()->name;
      dirty_after_save = app.Dirty();
    }
  });
  EXPECT_TRUE(prompt_shown);
  EXPECT_EQ(after_cancel, "Two-mode flexible structure");
  EXPECT_NE(after_discard, "Two-mode flexible structure");
  EXPECT_NE(after_save, "Two-mode flexible structure");
  EXPECT_FALSE(dirty_after_save);
  const io::Json saved = io::Json::parse(io::ReadTextFile(copy.string()));
  EXPECT_NEAR(saved["model"]["A"][1][1].get<double>(), -1.709, 1e-12);  // the edit was saved before the other opened
}

TEST(HabitsUi, RecentKeepsTheLastTenProjectsNewestFirst) {
  std::vector<std::string> names;
  headless::DriveWorkbench(
      kBode, 1200, 800, kAssets, {}, 3,
      [&](int f, ui::App& app, ImGuiIO&) {
        if (f != 1) return;
        io::Json doc = io::Json::parse(io::ReadTextFile(kBode));
        for (int i = 0; i < 12; ++i) {
          doc["name"] = "project " + std::to_string(i);
          ASSERT_TRUE(app.RequestOpenText(doc.dump(), "p" + std::to_string(i) + ".json"));
        }
        Edit(app, 0);  // an edit updates the entry of the open project, not a new one
        for (const auto& r : app.recent().items()) names.push_back(r.name + " " + r.file);
      },
      false);
  ASSERT_EQ(names.size(), 10u);
  EXPECT_EQ(names[0], "project 11 p11.json");
  EXPECT_EQ(names[9], "project 2 p2.json");
}

TEST(HabitsUi, F1OpensHelpAndEscClosesAMenu) {
  bool menu_open = false, menu_closed = false, help = false;
  headless::DriveWorkbench(kBode, 1200, 800, kAssets, {}, 14, [&](int f, ui::App& app, ImGuiIO& io) {
    io.KeyMap[ImGuiKey_Escape] = kEscape;
    io.KeysDown[kEscape] = io.KeysDown[kF1] = false;
    io.MouseDown[0] = f == 3;
    if (f == 2) {
      const auto& r = app.automation_items().at("File");
      io.MousePos = ImVec2(0.5f * (r.first.x + r.second.x), 0.5f * (r.first.y + r.second.y));
    }
    if (f == 6) menu_open = app.automation_items().count("File>Save") > 0;
    if (f == 6) io.KeysDown[kEscape] = true;
    if (f == 9) menu_closed = app.automation_items().count("File>Save") == 0;
    if (f == 10) io.KeysDown[kF1] = true;
    if (f == 13) {
      const auto w = app.OpenWindows();
      help = std::find(w.begin(), w.end(), "Help") != w.end();
    }
  });
  EXPECT_TRUE(menu_open);
  EXPECT_TRUE(menu_closed);
  EXPECT_TRUE(help);
}

TEST(HabitsUi, ExportFigureWritesAPngOfTheChosenSize) {
  const fs::path out = fs::temp_directory_path() / "eigenwork_habits_export.png";
  const fs::path big = fs::temp_directory_path() / "eigenwork_habits_export_x2.png";
  fs::remove(out);
  fs::remove(big);
  headless::DriveWorkbench(kBode, 800, 600, kAssets, {}, 5, [&](int f, ui::App& app, ImGuiIO&) {
    if (f == 1) {
      ASSERT_NE(app.RunStudyNow("bode"), nullptr);
      app.RequestFigureExport("bode", "bode", 1500, 1000, 1.0f, out.string());  // larger than the window
    }
    if (f == 3) app.RequestFigureExport("bode", "bode", 1000, 700, 2.0f, big.string());
  });
  for (const auto& [file, w, h] : {std::tuple{out, 1500, 1000}, std::tuple{big, 1000, 700}}) {
    int iw = 0, ih = 0, n = 0;
    unsigned char* px = stbi_load(file.string().c_str(), &iw, &ih, &n, 3);
    ASSERT_NE(px, nullptr) << file;
    EXPECT_EQ(iw, w);
    EXPECT_EQ(ih, h);
    // Drawn, not blank: dark text and curves over the white background, and in the bottom
    // right quarter as well (the whole figure fills the image, not just the window's part).
    int dark = 0, dark_corner = 0;
    for (int y = 0; y < ih; ++y)
      for (int x = 0; x < iw; ++x) {
        const unsigned char* p = px + 3 * ((size_t)y * iw + x);
        const bool d = p[0] + p[1] + p[2] < 300;
        dark += d;
        dark_corner += d && x > iw / 2 && y > ih / 2;
      }
    EXPECT_GT(dark, iw * ih / 500) << file;
    EXPECT_GT(dark_corner, 100) << file;
    stbi_image_free(px);
  }
}

}  // namespace
}  // namespace ew
