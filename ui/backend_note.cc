#include "backend_note.h"

#include <imgui.h>

namespace ew::ui {

void MissingBackendNote(const MissingBackend& m) {
  ImGui::TextColored(ImVec4(0.75f, 0.42f, 0.0f, 1), "needs %s", m.backend.c_str());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s.\nPress \"%s\" to run it with %s instead (the project keeps the change).",
                      m.reason.c_str(), UseAlternativeLabel(m).c_str(), m.alternative.c_str());
}

std::string UseAlternativeLabel(const MissingBackend& m) { return "Use " + m.alternative; }

bool UseAlternativeButton(const MissingBackend& m) {
  const bool pressed = ImGui::SmallButton(UseAlternativeLabel(m).c_str());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Sets the study's %s to %s and runs it", m.setting.c_str(), m.alternative.c_str());
  return pressed;
}

}  // namespace ew::ui
