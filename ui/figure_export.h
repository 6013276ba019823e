// File > Export figure: a study's figure rendered offscreen at a chosen size, not read back from
// the screen, so that it can be larger than the window and is drawn whole with its legend.
// A second ImGui context (own font atlas at the export's scale) lays the figure out; the host
// context's OpenGL3 backend draws it into a framebuffer object of the export's size.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "study/figure.h"

namespace ew::ui {

struct FigureImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // rows top to bottom
  std::string error;          // why nothing was rendered ("" when rendered)
};

/// The largest export edge in pixels (and GL_MAX_RENDERBUFFER_SIZE where that is smaller).
constexpr int kMaxExportEdge = 8192;

/// Renders `figure` at width x height pixels, text and lines scaled by `scale` (1: the screen's
/// 15 px font). Needs the host's GL context current and its OpenGL3 backend initialized (call it
/// after a rendered frame); the host ImGui context is current again on return.
FigureImage RenderFigureOffscreen(const Figure& figure, int width, int height, float scale,
                                  const std::string& font_file);

}  // namespace ew::ui
