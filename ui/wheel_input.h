// Mouse-wheel deltas as ImGui expects them: notches, positive = wheel up (away from the user) or
// left, as the native GLFW build delivers them (X11: ±1 per notch of a wheel, fractions from a
// touchpad). The browser reports a WheelEvent's delta in pixels, lines or pages (deltaMode) with
// the opposite sign (positive = content moves up, i.e. the page scrolls down); emscripten 3.1.6's
// GLFW passes those raw deltas on as if they were notches (library_glfw.js, onMouseWheel), so one
// notch of Chromium (deltaY = 100 px) became 100 notches of the wrong sign.
#pragma once

namespace ew::ui {

/// WheelEvent.deltaMode.
enum class WheelDeltaMode { kPixel = 0, kLine = 1, kPage = 2 };

struct WheelNotches {
  float x = 0.0f;  // ImGui's io.MouseWheelH: positive scrolls left
  float y = 0.0f;  // ImGui's io.MouseWheel: positive scrolls up / zooms in
};

/// Browsers' own conventions for one notch: Chromium reports 100 px, Firefox 3 lines; a page
/// counts as one notch. One event yields at most this many notches (a fast spin that the browser
/// coalesced, or a "page" event), so that no single event throws a view to its end.
constexpr double kPixelsPerNotch = 100.0, kLinesPerNotch = 3.0, kMaxNotchesPerEvent = 3.0;

/// Converts a WheelEvent's (deltaX, deltaY, deltaMode) into notches with the native sign.
/// An unknown mode is taken as pixels.
WheelNotches BrowserWheelToNotches(double delta_x, double delta_y, int delta_mode);

}  // namespace ew::ui
