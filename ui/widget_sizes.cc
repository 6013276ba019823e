#include "widget_sizes.h"

#include <imgui.h>

#include <algorithm>

namespace ew::ui {

namespace {
float FrameAround(float text_width) {
  return text_width + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetFrameHeight();
}
}  // namespace

float ComboWidth(const std::vector<std::string>& items) {
  float w = 0;
  for (const auto& s : items) w = std::max(w, ImGui::CalcTextSize(s.c_str()).x);
  return FrameAround(w);
}

float ComboWidth(const char* const* items, int count) {
  float w = 0;
  for (int i = 0; i < count; ++i) w = std::max(w, ImGui::CalcTextSize(items[i]).x);
  return FrameAround(w);
}

float WithLabel(float item_width, const char* label) {
  const float text = ImGui::CalcTextSize(label, nullptr, true).x;
  return text > 0 ? item_width + ImGui::GetStyle().ItemInnerSpacing.x + text : item_width;
}

float ButtonWidth(const char* text) {
  return ImGui::CalcTextSize(text, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

void SameLineIfFits(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float x = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
  if (x + width <= right) ImGui::SameLine();
}

}  // namespace ew::ui
