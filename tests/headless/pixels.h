// Pixel helpers of the headless figure tests: colour of one pixel of a rendered image and a
// per-channel colour comparison.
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

}  // namespace ew::test
