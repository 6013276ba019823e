#include "help_window.h"

#include <imgui.h>

#include "study/study.h"

namespace ew::ui {

const std::vector<ShortcutDoc>& ShortcutDocs() {
  static const std::vector<ShortcutDoc> docs = {
      {"Ctrl+O", "open a project (the browser: upload a file)"},
      {"Ctrl+S", "save the project (the browser: download it)"},
      {"Ctrl+Z", "undo the last project edit (50 steps and more)"},
      {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
      {"Tab, Shift+Tab", "next, previous field"},
      {"Enter", "accept a field (a valid edit is applied when the field is left)"},
      {"Esc", "close menus and popups, leave a field"},
      {"F1", "this help"},
  };
  return docs;
}

namespace {

void GettingStarted() {
  ImGui::TextWrapped(
      "eigenwork designs vibrating structures together with their controllers. A project (one JSON "
      "file) holds a model and a list of studies that compute something from it.");
  ImGui::Bullet();
  ImGui::TextWrapped("File > Open example opens a ready project; File > Recent the last ten you worked on "
                     "(they are kept automatically, with the time of their last change).");
  ImGui::Bullet();
  ImGui::TextWrapped("The Project panel lists the studies: select one to see its settings, press Run to "
                     "compute it. Results and figures open in the Study results window.");
  ImGui::Bullet();
  ImGui::TextWrapped("View > Structure editor edits the model; the Study settings panel edits the selected "
                     "study. Every edit can be undone (Edit > Undo, Ctrl+Z).");
  ImGui::Bullet();
  ImGui::TextWrapped("File > Save keeps the project, File > Export figure writes a figure as PNG at the "
                     "size you choose. Opening another project over unsaved edits asks first.");
}

void StudyTypesTable() {
  if (!ImGui::BeginTable("##study_types", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) return;
  ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("computes");
  ImGui::TableHeadersRow();
  for (const StudyType& t : StudyTypes()) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(t.type.c_str());
    ImGui::TableNextColumn();
    ImGui::TextWrapped("%s", t.description.c_str());
    if (!t.figures.empty()) {
      std::string figures;
      for (const auto& f : t.figures) figures += (figures.empty() ? "" : ", ") + f;
      ImGui::TextDisabled("figures: %s", figures.c_str());
    }
  }
  ImGui::EndTable();
}

}  // namespace

void DrawHelpWindow(bool* open, float ui_scale) {
  ImGui::SetNextWindowSize(ImVec2(620 * ui_scale, 560 * ui_scale), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.5f));
  if (!ImGui::Begin("Help", open)) {
    ImGui::End();
    return;
  }
  if (ImGui::CollapsingHeader("Getting started", ImGuiTreeNodeFlags_DefaultOpen)) GettingStarted();
  if (ImGui::CollapsingHeader("Study types", ImGuiTreeNodeFlags_DefaultOpen)) StudyTypesTable();
  if (ImGui::CollapsingHeader("Keyboard shortcuts", ImGuiTreeNodeFlags_DefaultOpen) &&
      ImGui::BeginTable("##shortcuts", 2, ImGuiTableFlags_RowBg)) {
    for (const auto& s : ShortcutDocs()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.keys);
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", s.action);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace ew::ui
