// What the browser tests read about the view state of the last frame (window.ewStatus() in
// web/main.cc): the plots' data ranges and the windows' scroll positions, so that a test checks
// wheel zoom and scrolling by values rather than by guessing from pixels.
#pragma once

#include "core/json_reader.h"

namespace ew::ui {

/// The plots of the last frame: [{title, area: [x0, y0, x1, y1] (framebuffer pixels),
/// x: [min, max], y: [min, max], x_log, y_log}].
io::Json PlotProbes();

/// The windows of the last frame that can scroll vertically, by ImGui name (child windows as
/// "Parent/##child_ID"): {rect: [x0, y0, x1, y1], scroll_y, scroll_max_y, wheel_step} where
/// wheel_step is what ImGui 1.86 scrolls per notch there (min(5 font sizes, 0.67 of the inner
/// height), imgui.cpp UpdateMouseWheel); plus "line_height" (text line with item spacing).
io::Json ScrollProbes();

}  // namespace ew::ui
