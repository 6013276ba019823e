// Draws an engine Figure (panels stacked vertically) with the plot layer. The same function
// serves the interactive views and the headless PNG renderer.
#pragma once

#include <imgui.h>

#include <vector>

#include "plot/plot.h"
#include "study/figure.h"

namespace ew::ui {

/// Linked x range and a pending re-fit, kept per open figure by the caller.
struct FigureViewState {
  double link_x[2] = {0.0 / 0.0, 0.0 / 0.0};
  bool fit = true;
};

/// Draws `fig` into a region of `size` (<= 0: fill the available space). Returns the PlotInfo of
/// each panel (data area and ranges on screen).
std::vector<plot::PlotInfo> DrawFigure(const Figure& fig, ImVec2 size, bool interactive,
                                       FigureViewState* state);

}  // namespace ew::ui
