// Result tables as a reader takes them in: column names with units (study/readout.h), numbers to
// five significant digits, and a "Copy as text" button that puts the table on the clipboard as
// tab-separated text at full precision (ten significant digits), ready for a spreadsheet or
// MATLAB's readtable (also published as the read-out "clipboard", views/readouts.h).
#pragma once

#include <imgui.h>

#include <string>
#include <utility>
#include <vector>

#include "study/study.h"

namespace ew::ui {

/// Significant digits shown in the tables (the copied text carries kCopyDigits).
inline constexpr int kShownDigits = 5;
inline constexpr int kCopyDigits = 10;

/// The table `table` under a "Copy as text" button; `id` keeps ImGui ids of several tables apart.
/// Both return the button's screen rectangle (for the browser tests' UI driver).
std::pair<ImVec2, ImVec2> DrawResultTable(const char* id, const Table& table);
/// The quantities of a result as a two-column table (label with unit, value) with the same button.
std::pair<ImVec2, ImVec2> DrawQuantities(const std::vector<std::pair<std::string, double>>& quantities);

/// A tab whose label may be cut (ImGui shortens tabs that do not fit): call right after
/// BeginTabItem (or its false return); shows the whole label in a tooltip while hovered.
void TabLabelTooltip(const std::string& label);

}  // namespace ew::ui
