// Browser wheel deltas to notches (ui/wheel_input.h): one notch of each browser convention is one
// native notch with the native sign (GLFW: +1 = wheel up), and no event exceeds the clamp.
#include <gtest/gtest.h>

#include "wheel_input.h"

namespace ew::ui {
namespace {

constexpr int kPixel = 0, kLine = 1, kPage = 2;

TEST(WheelInput, ChromiumPixelNotchIsOneNativeNotch) {
  // Chromium: one notch down = deltaY +100 px; native GLFW reports -1 for it.
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, 100, kPixel).y, -1.0f);
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, -100, kPixel).y, 1.0f);
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, 100, kPixel).x, 0.0f);
}

TEST(WheelInput, FirefoxLineNotchIsOneNativeNotch) {
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, 3, kLine).y, -1.0f);
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, -3, kLine).y, 1.0f);
}

TEST(WheelInput, TouchpadPixelsGiveFractions) {
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, 4, kPixel).y, -0.04f);
  // Horizontal: browser +deltaX scrolls right, ImGui's MouseWheelH +1 scrolls left.
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(50, 0, kPixel).x, -0.5f);
}

TEST(WheelInput, PagesAndFastSpinsAreClamped) {
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, 1, kPage).y, -1.0f);
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, 10, kPage).y, -(float)kMaxNotchesPerEvent);
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, -5000, kPixel).y, (float)kMaxNotchesPerEvent);
  EXPECT_FLOAT_EQ(BrowserWheelToNotches(0, -100, 7).y, 1.0f);  // unknown mode: pixels
}

}  // namespace
}  // namespace ew::ui
