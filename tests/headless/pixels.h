// Pixel helpers of the headless figure tests: colour of one pixel of a rendered image, a
// per-channel colour comparison and the count of drawn pixels inside a plot area.
#pragma once

#include <cstdlib>

#include "renderer.h"

namespace ew::test {

struct Rgb {
  int r, g, b;
};

inline Rgb PixelAt(const headless::Image& img, int x, int y) {
  const unsigned char* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
  return {p[0], p[1], p[2]};
}

inline bool NearColor(Rgb a, Rgb b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

/// Pixels inside the plot area of `plot` (2 px in from its edges, so the frame is not counted)
/// that are not white: how much the plot draws.
inline int ColouredPixels(const headless::Image& img, const plot::PlotInfo& plot) {
  int n = 0;
  for (int y = (int)plot.area_min.y + 2; y < (int)plot.area_max.y - 2; ++y)
    for (int x = (int)plot.area_min.x + 2; x < (int)plot.area_max.x - 2; ++x)
      if (!NearColor(PixelAt(img, x, y), {255, 255, 255}, 10)) ++n;
  return n;
}

}  // namespace ew::test
