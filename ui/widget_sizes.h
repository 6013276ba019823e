// Widths of widgets measured from their text at the current font, so that they keep fitting at
// every device scale (a fixed pixel width cut "displacement" to "displac" at scale 2, issue 14).
#pragma once

#include <string>
#include <vector>

namespace ew::ui {

/// The width a combo needs to show the longest of `items` in full: the text, the frame padding
/// on both sides and the arrow button (a square of the frame height), as ImGui 1.86 lays it out.
float ComboWidth(const std::vector<std::string>& items);
float ComboWidth(const char* const* items, int count);

}  // namespace ew::ui
