// Offscreen rendering through OSMesa: the same ImGui code and plot layer as the interactive
// runners, a fixed number of frames, then the pixels.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "app.h"
#include "plot/plot.h"
#include "study/figure.h"

namespace ew::headless {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // rows top to bottom
  std::vector<plot::PlotInfo> plots;  // where each panel's data area landed
};

/// Renders one figure to an image of w x h pixels. Throws std::runtime_error if no OSMesa
/// context can be created.
Image RenderFigure(const Figure& figure, int width, int height, const std::string& assets_dir);

/// Renders the whole workbench with `project_file` open (for the README screenshot).
/// `windows` opens (true) or closes (false) windows by title first, e.g. {"Mode shapes", true};
/// an unknown title throws ew::InputError.
Image RenderWorkbench(const std::string& project_file, int width, int height, const std::string& assets_dir,
                      const std::vector<std::pair<std::string, bool>>& windows = {});

/// Drives the workbench like a user: `project_file` open (its studies not run), `windows`
/// toggled, then `frames` frames; before each, `input(frame, app, io)` may move the mouse, press
/// buttons or type into ImGui's IO. Returns the last frame. For scripted UI tests.
/// `fixed_layout` false runs the workbench as interactively (computations on their threads).
Image DriveWorkbench(const std::string& project_file, int width, int height, const std::string& assets_dir,
                     const std::vector<std::pair<std::string, bool>>& windows, int frames,
                     const std::function<void(int frame, ui::App& app, ImGuiIO& io)>& input,
                     bool fixed_layout = true);

/// Writes an image as PNG; throws ew::InputError naming the file when it cannot.
void WritePng(const Image& image, const std::string& file);

}  // namespace ew::headless
