#include "views/result_table.h"

#include <imgui.h>

#include <algorithm>

#include "study/readout.h"
#include "views/readouts.h"

namespace ew::ui {

namespace {

std::pair<ImVec2, ImVec2> CopyButton(const std::string& text) {
  const bool pressed = ImGui::SmallButton("Copy as text");
  const std::pair<ImVec2, ImVec2> rect{ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (pressed) {
    ImGui::SetClipboardText(text.c_str());
    PublishReadout("clipboard", text);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Tab-separated, %d significant digits, one header line", kCopyDigits);
  return rect;
}

// A header cell that shows the whole label in a tooltip when the column is too narrow for it.
void HeaderWithTooltip(const std::string& label) {
  ImGui::TableHeader(label.c_str());
  if (ImGui::IsItemHovered() && ImGui::CalcTextSize(label.c_str()).x > ImGui::GetItemRectSize().x)
    ImGui::SetTooltip("%s", label.c_str());
}

constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollY |
                                   ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingFixedFit;

}  // namespace

std::pair<ImVec2, ImVec2> DrawResultTable(const char* id, const Table& table) {
  ImGui::PushID(id);
  const auto button = CopyButton(TableAsText(table, kCopyDigits));
  const int cols = (int)std::max<size_t>(1, table.columns.size());
  if (ImGui::BeginTable("##table", cols, kFlags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const auto& c : table.columns) ImGui::TableSetupColumn(QuantityLabel(c).c_str());
    ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
    for (int j = 0; j < (int)table.columns.size(); ++j) {
      ImGui::TableSetColumnIndex(j);
      HeaderWithTooltip(QuantityLabel(table.columns[j]));
    }
    for (const auto& row : table.rows) {
      ImGui::TableNextRow();
      for (const auto& cell : row) {
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(FormatCell(cell, kShownDigits).c_str());
      }
    }
    ImGui::EndTable();
  }
  ImGui::PopID();
  return button;
}

std::pair<ImVec2, ImVec2> DrawQuantities(const std::vector<std::pair<std::string, double>>& quantities) {
  ImGui::PushID("quantities");
  const auto button = CopyButton(QuantitiesAsText(quantities, kCopyDigits));
  if (ImGui::BeginTable("##q", 2, kFlags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("quantity");
    ImGui::TableSetupColumn("value");
    ImGui::TableHeadersRow();
    for (const auto& [k, v] : quantities) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(QuantityLabel(k).c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", k.c_str());  // the key in results.json
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(FormatSignificant(v, kShownDigits).c_str());
    }
    ImGui::EndTable();
  }
  ImGui::PopID();
  return button;
}

void TabLabelTooltip(const std::string& label) {
  // A tab that shows its whole label is its label's width plus the frame padding on both sides.
  if (ImGui::IsItemHovered() && ImGui::CalcTextSize(label.c_str()).x + 2 * ImGui::GetStyle().FramePadding.x >
                                    ImGui::GetItemRectSize().x + 0.5f)
    ImGui::SetTooltip("%s", label.c_str());
}

}  // namespace ew::ui
