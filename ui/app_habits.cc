// The workbench's habits of a desktop program (issue 14, item 5): no lost work (the unsaved-edits
// question before another project opens, undo/redo of every project edit, File > Recent), the
// keyboard shortcuts, Save as asking for a name in the browser, File > Export figure at a chosen
// size, and the Help window. App members, kept out of app.cc.
#include <imgui.h>
#include <imgui_internal.h>  // ClosePopupToLevel: Esc closes menus and popups
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app.h"
#include "figure_export.h"
#include "help_window.h"
#include "platform.h"

namespace ew::ui {

namespace fs = std::filesystem;

namespace {

// Key indices of ImGui 1.86's io.KeysDown are the backend's key codes; every runner uses GLFW's
// (letters are their ASCII capitals). io.KeyMap names the ones ImGui itself knows.
constexpr int kKeyO = 'O', kKeyS = 'S', kKeyF1 = 290, kGlfwEscape = 256;

int MappedKey(ImGuiKey_ key, int fallback) {
  const int k = ImGui::GetIO().KeyMap[key];
  return k >= 0 ? k : fallback;
}

bool Pressed(int key) {
  return key >= 0 && key < IM_ARRAYSIZE(ImGui::GetIO().KeysDown) && ImGui::IsKeyPressed(key, false);
}

bool EscapePressed() { return Pressed(MappedKey(ImGuiKey_Escape, kGlfwEscape)); }

void CenterNextWindow() {
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
}

std::string WithExtension(std::string name, const std::string& ext) {
  while (!name.empty() && std::isspace((unsigned char)name.back())) name.pop_back();
  while (!name.empty() && std::isspace((unsigned char)name.front())) name.erase(name.begin());
  if (name.empty()) return name;
  if (name.size() < ext.size() || name.compare(name.size() - ext.size(), ext.size(), ext) != 0) name += ext;
  return name;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Opening over unsaved edits

bool App::RequestOpenText(const std::string& text, const std::string& name, const std::string& path) {
  if (!Dirty()) return OpenProjectText(text, name, path);
  try {
    ew::ParseProject(text, name);
  } catch (const std::exception&) {
    return OpenProjectText(text, name, path);  // reports why, keeps the open project: nothing to ask
  }
  pending_open_ = [this, text, name, path] { OpenProjectText(text, name, path); };
  open_after_save_ = false;
  Log(LogLevel::kInfo, "the open project has unsaved edits: save, discard or cancel before " + name + " opens");
  return false;
}

bool App::RequestOpenFile(const std::string& path) {
  std::string text;
  try {
    text = io::ReadTextFile(path);
  } catch (const std::exception& e) {
    Log(LogLevel::kError, e.what());
    return false;
  }
  return RequestOpenText(text, fs::path(path).filename().string(), path);
}

void App::ResolveUnsaved(UnsavedChoice choice) {
  if (!pending_open_) return;
  std::function<void()> open = std::move(pending_open_);
  pending_open_ = nullptr;
  if (choice == UnsavedChoice::kCancel) {
    Log(LogLevel::kInfo, "not opened: the edits of " + project_name_ + " are kept");
    return;
  }
  if (choice == UnsavedChoice::kSave) {
    SaveProject(false);
    if (Dirty()) {  // natively without a file yet: the Save-as dialog asks for one first
      pending_open_ = std::move(open);
      open_after_save_ = true;
      return;
    }
  }
  open();
}

void App::UnsavedPrompt() {
  if (open_after_save_ && dialog_ == DialogMode::kNone) {  // the Save-as dialog was closed
    open_after_save_ = false;
    std::function<void()> open = std::move(pending_open_);
    pending_open_ = nullptr;
    if (Dirty()) Log(LogLevel::kInfo, "not opened: the project was not saved");
    else if (open) open();
  }
  if (!pending_open_ || open_after_save_) return;
  const char* title = "Unsaved edits";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  CenterNextWindow();
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("\"%s\" has edits that are not saved.", project_name_.c_str());
  ImGui::TextUnformatted("Save them before the other project opens?");
  std::optional<UnsavedChoice> choice;
  if (ImGui::Button(platform::IsBrowser() ? "Save (download)" : "Save")) choice = UnsavedChoice::kSave;
  Mark("Unsaved>Save");
  ImGui::SameLine();
  if (ImGui::Button("Discard edits")) choice = UnsavedChoice::kDiscard;
  Mark("Unsaved>Discard");
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || EscapePressed()) choice = UnsavedChoice::kCancel;
  Mark("Unsaved>Cancel");
  if (choice) {
    ImGui::CloseCurrentPopup();
    ResolveUnsaved(*choice);
  }
  ImGui::EndPopup();
}

// ---------------------------------------------------------------------------------------------
// Undo / redo

void App::RecordEdit(const std::string& before) {
  if (restoring_) return;
  const std::string after = ProjectText();
  if (after == before) return;
  history_.Record(before, EditKey(before, after), ImGui::GetCurrentContext() ? ImGui::GetTime() : 0.0);
}

void App::ProjectOpened() {
  history_.Reset();
  const std::string text = ProjectText();
  recent_id_.clear();
  for (const auto& r : recent_.items())
    if (r.text == text) recent_id_ = r.id;  // the same project again (a reload, File > Recent)
  static long opened = 0;  // ids stay unique within a millisecond
  if (recent_id_.empty()) recent_id_ = std::to_string((long long)NowMs()) + "-" + std::to_string(++opened);
}

void App::NoteRecent(const std::string& text) {
  recent_.Touch({recent_id_, project_->name, project_name_, NowMs(), text});
  try {
    platform::StoreRecent(options_.recent_file, recent_.ToJson().dump());
  } catch (const std::exception& e) {
    Log(LogLevel::kWarning, std::string("File > Recent not stored: ") + e.what());
  }
}

void App::RestoreText(const std::string& text, const char* what) {
  restoring_ = true;
  const std::string error = ApplyProjectText(text);
  restoring_ = false;
  if (error.empty())
    Log(LogLevel::kInfo, std::string(what) + " (" + std::to_string(history_.undo_steps()) + " to undo, " +
                             std::to_string(history_.redo_steps()) + " to redo)");
}

bool App::Undo() {
  if (!project_) return false;
  std::optional<std::string> text = history_.Undo(ProjectText());
  if (!text) return false;
  RestoreText(*text, "undo");
  return true;
}

bool App::Redo() {
  if (!project_) return false;
  std::optional<std::string> text = history_.Redo(ProjectText());
  if (!text) return false;
  RestoreText(*text, "redo");
  return true;
}

// ---------------------------------------------------------------------------------------------
// Shortcuts and menus

void App::HandleShortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (Pressed(kKeyF1)) show_help_ = true;
  if (EscapePressed() && !io.WantTextInput) {
    // Menus and popups close; a modal question answers Esc itself (Cancel).
    ImGuiContext& g = *ImGui::GetCurrentContext();
    if (g.OpenPopupStack.Size > 0) {
      ImGuiWindow* top = g.OpenPopupStack.back().Window;
      if (!top || !(top->Flags & ImGuiWindowFlags_Modal)) ImGui::ClosePopupToLevel(0, true);
    }
  }
  if (!(io.KeyCtrl || io.KeySuper)) return;  // Ctrl, or Cmd on a Mac
  if (Pressed(kKeyS)) SaveProject(io.KeyShift);
  if (Pressed(kKeyO)) {
    if (platform::IsBrowser()) platform::RequestUpload();
    else dialog_ = DialogMode::kOpen;
  }
  if (io.WantTextInput) return;  // a field being typed in keeps Ctrl+Z for its own text
  if (Pressed(MappedKey(ImGuiKey_Z, 'Z'))) io.KeyShift ? Redo() : Undo();
  if (Pressed(MappedKey(ImGuiKey_Y, 'Y'))) Redo();
}

void App::EditMenu() {
  if (!ImGui::BeginMenu("Edit")) {
    Mark("Edit");
    return;
  }
  if (ImGui::MenuItem("Undo", "Ctrl+Z", false, history_.CanUndo())) Undo();
  Mark("Edit>Undo");
  if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, history_.CanRedo())) Redo();
  Mark("Edit>Redo");
  ImGui::EndMenu();
}

void App::RecentMenu() {
  if (!ImGui::BeginMenu("Recent")) {
    Mark("File>Recent");
    return;
  }
  if (recent_.items().empty()) ImGui::TextDisabled("(none yet: projects are kept here as you work)");
  std::optional<RecentProject> chosen;
  for (size_t i = 0; i < recent_.items().size(); ++i) {
    const RecentProject& r = recent_.items()[i];
    const std::string label = r.name + "  (" + r.file + ", " + FormatLocalTime(r.time_ms) + ")##recent" +
                              std::to_string(i);
    if (ImGui::MenuItem(label.c_str())) chosen = r;
    Mark("File>Recent>" + std::to_string(i));
  }
  ImGui::EndMenu();
  if (chosen) RequestOpenText(chosen->text, chosen->file.empty() ? "recent project" : chosen->file);
}

void App::SaveAsPopup() {
  if (!save_as_popup_) return;
  const char* title = "Save as";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  CenterNextWindow();
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("File name of the download:");
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(360 * options_.ui_scale);
  const bool enter = ImGui::InputText("##save_as_name", &save_as_name_,
                                      ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  Mark("Save as>name");
  const std::string name = WithExtension(save_as_name_, ".json");
  ImGui::BeginDisabled(name.empty());
  const bool ok = ImGui::Button("Save") || (enter && !name.empty());
  ImGui::EndDisabled();
  Mark("Save as>Save");
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || (EscapePressed() && !ImGui::GetIO().WantTextInput);
  if (ok) {
    project_name_ = name;
    project_is_example_ = false;
    SaveProject(false);  // downloads under the new name
  }
  if (ok || cancel) {
    save_as_popup_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// ---------------------------------------------------------------------------------------------
// Export figure

void App::RequestFigureExport(const std::string& study, const std::string& figure, int width, int height,
                              float scale, const std::string& file) {
  figure_export_ = FigureExport{study, figure, file, width, height, scale};
}

void App::RunFigureExport() {
  if (!figure_export_) return;
  const FigureExport e = *figure_export_;
  figure_export_.reset();
  const StudyResult* r = ResultOf(e.study);
  const Figure* f = r ? r->FindFigure(e.figure) : nullptr;
  if (!f) {
    Log(LogLevel::kError, "export: study " + e.study + " has no figure " + e.figure + " (run it first)");
    return;
  }
  FigureImage img = RenderFigureOffscreen(*f, e.width, e.height, e.scale, options_.assets_dir + "/fonts/DejaVuSans.ttf");
  if (!img.error.empty()) {
    Log(LogLevel::kError, img.error);
    return;
  }
  try {
    platform::SaveBytes(e.file, "image/png", platform::EncodePng(img.rgba, img.width, img.height));
    Log(LogLevel::kInfo, "exported figure " + e.file + " (" + std::to_string(img.width) + " x " +
                             std::to_string(img.height) + " px)");
  } catch (const std::exception& ex) {
    Log(LogLevel::kError, ex.what());
  }
}

// The text box of the last number field (its left part, not its -/+ buttons), for browser tests.
void App::MarkTextBox(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  automation_[name] = {a, ImVec2(a.x + 40 * options_.ui_scale, b.y)};
}

void App::ExportDialog() {
  if (!export_dialog_) return;
  const char* title = "Export figure";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  CenterNextWindow();
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  // The figures on show: every result's (the Study results tabs) and the Bode window's.
  struct Choice {
    std::string study, figure, label;
  };
  std::vector<Choice> choices;
  for (const auto& [name, r] : results_) {
    if (name.rfind("__", 0) == 0 && name != "__bode_view") continue;  // the views' own helpers
    for (const Figure& f : r.figures)
      choices.push_back({name, f.name, (name == "__bode_view" ? std::string("Bode plot window") : name) + ": " +
                                           (f.title.empty() ? f.name : f.title)});
  }
  bool close = false;
  if (choices.empty()) {
    ImGui::TextDisabled("No figure is shown yet: run a study first.");
  } else {
    export_pick_ = std::clamp(export_pick_, 0, (int)choices.size() - 1);
    ImGui::SetNextItemWidth(420 * options_.ui_scale);
    if (ImGui::BeginCombo("figure", choices[export_pick_].label.c_str())) {
      for (int i = 0; i < (int)choices.size(); ++i) {
        if (ImGui::Selectable(choices[i].label.c_str(), i == export_pick_)) export_pick_ = i;
        Mark("Export figure>figure>" + choices[i].study + "/" + choices[i].figure);
      }
      ImGui::EndCombo();
    }
    Mark("Export figure>figure");
    ImGui::SetNextItemWidth(140 * options_.ui_scale);
    ImGui::InputInt("width (px)", &export_w_, 100);
    MarkTextBox("Export figure>width");
    ImGui::SetNextItemWidth(140 * options_.ui_scale);
    ImGui::InputInt("height (px)", &export_h_, 100);
    MarkTextBox("Export figure>height");
    ImGui::SetNextItemWidth(140 * options_.ui_scale);
    ImGui::InputFloat("scale", &export_scale_, 0.5f, 1.0f, "%.2f");
    MarkTextBox("Export figure>scale");
    export_w_ = std::clamp(export_w_, 16, kMaxExportEdge);
    export_h_ = std::clamp(export_h_, 16, kMaxExportEdge);
    export_scale_ = std::clamp(export_scale_, 0.25f, 8.0f);
    const int w = (int)std::lround(export_w_ * export_scale_), h = (int)std::lround(export_h_ * export_scale_);
    ImGui::TextDisabled("PNG of %d x %d px: the figure with its title and legends, text and lines x %.2f", w, h,
                        export_scale_);
    if (ImGui::Button("Export")) {
      const Choice& c = choices[export_pick_];
      std::string file = (c.study == "__bode_view" ? std::string("bode_view") : c.study) + "_" + c.figure + "_" +
                         std::to_string(w) + "x" + std::to_string(h) + ".png";
      if (!platform::IsBrowser()) file = (fs::path(dialog_dir_) / file).string();
      RequestFigureExport(c.study, c.figure, w, h, export_scale_, file);
      close = true;
    }
    Mark("Export figure>Export");
    ImGui::SameLine();
  }
  if (ImGui::Button("Cancel") || EscapePressed()) close = true;
  if (close) {
    export_dialog_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void App::HabitsFrame() {
  UnsavedPrompt();
  SaveAsPopup();
  ExportDialog();
  if (show_help_) DrawHelpWindow(&show_help_, options_.ui_scale);
}

}  // namespace ew::ui
