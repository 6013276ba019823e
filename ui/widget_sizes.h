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

/// The width of a widget `item_width` wide followed by its label (ImGui draws labels to the right).
float WithLabel(float item_width, const char* label);
/// The width of a button (or small button: ImGui 1.86 only drops its vertical padding) showing `text`.
float ButtonWidth(const char* text);

/// Continues the current line if the next widget, `width` wide, still fits in the window's content
/// region; otherwise leaves the cursor on a new line. Toolbars wrap instead of drawing over each
/// other in a narrow tile.
void SameLineIfFits(float width);

}  // namespace ew::ui
