#include "wheel_input.h"

#include <algorithm>

namespace ew::ui {

WheelNotches BrowserWheelToNotches(double delta_x, double delta_y, int delta_mode) {
  double per_notch = kPixelsPerNotch;
  if (delta_mode == (int)WheelDeltaMode::kLine) per_notch = kLinesPerNotch;
  if (delta_mode == (int)WheelDeltaMode::kPage) per_notch = 1.0;
  // Browser: positive deltaY scrolls down, positive deltaX right; native GLFW: the opposite.
  auto notches = [&](double d) {
    return (float)std::clamp(-d / per_notch, -kMaxNotchesPerEvent, kMaxNotchesPerEvent);
  };
  return {notches(delta_x), notches(delta_y)};
}

}  // namespace ew::ui
