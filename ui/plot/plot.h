// A small plotting layer on ImDrawList with an ImPlot-like immediate-mode API:
//
//   if (plot::BeginPlot("Magnitude##bode", size)) {
//     plot::SetupAxis(plot::Axis::kX, "Frequency [rad/s]", plot::Scale::kLog10);
//     plot::SetupAxis(plot::Axis::kY, "Magnitude [dB]", plot::Scale::kLinear, plot::Unit::kDecibel);
//     plot::PlotLine("G", w.data(), mag.data(), (int)w.size());
//     plot::EndPlot();
//   }
//
// Items are buffered between Begin and End (their data must stay alive until EndPlot), so the
// first frame is already fitted: headless renders are deterministic. In interactive mode the
// mouse wheel zooms about the cursor, left-drag pans, right-drag zooms to a box, double-click
// re-fits, hovering shows the nearest data point and clicking a legend entry hides its item.
#pragma once

#include <imgui.h>
#include <imgui_internal.h>  // ImRect

#include <string>
#include <vector>

namespace ew::plot {

enum class Axis { kX, kY };
enum class Scale { kLinear, kLog10 };
/// Tick-label convention of an axis: plain numbers, dB (ticks at multiples of 10 dB where that
/// fits), degrees (ticks at multiples of 15°, 30°, 45°, 90° or 180°) or integers (mode numbers,
/// iterations: ticks only at whole numbers).
enum class Unit { kPlain, kDecibel, kDegree, kInteger };
enum class LineStyle { kSolid, kDashed, kDotted };
enum class Marker { kNone, kCircle, kSquare, kDiamond, kCross, kRing };  // kRing: hollow circle

enum PlotFlags_ {
  kPlotFlags_None = 0,
  kPlotFlags_NoInteraction = 1 << 0,  // static figure: no zoom/pan/hover (headless, export)
  kPlotFlags_NoLegend = 1 << 1,
  kPlotFlags_NoTitle = 1 << 2,
};

/// Per-item style, passed in one struct (ImPlot's "spec" idea).
struct ItemSpec {
  int color = -1;  // palette index; -1 = next palette color of this plot
  float line_width = 2.0f;
  LineStyle style = LineStyle::kSolid;
  Marker marker = Marker::kNone;
  float marker_size = 4.0f;
  float fill_alpha = 0.25f;  // shaded regions
};

/// Where a finished plot landed on screen and which data range it shows; tests and the figure
/// export use it to map data to pixels.
struct PlotInfo {
  std::string title;
  ImVec2 area_min, area_max;  // the data area (inside the axes), screen pixels
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  Scale x_scale = Scale::kLinear, y_scale = Scale::kLinear;
  ImVec2 DataToPixel(double x, double y) const;
};

bool BeginPlot(const char* title_id, ImVec2 size = ImVec2(-1, 0), int flags = kPlotFlags_None);
void SetupAxis(Axis axis, const char* label, Scale scale = Scale::kLinear, Unit unit = Unit::kPlain);
/// Sets the axis range. Without `always` it only initializes (the user can zoom away from it).
void SetupAxisLimits(Axis axis, double min, double max, bool always = false);
/// Links this plot's x range to external storage shared by several plots (zoom one, zoom all).
/// The storage holds {min, max}; a NaN min means "not set yet" and is filled by the first fit.
void SetupLinkX(double* range2);
/// Re-fit the axes to the data this frame (e.g. after new results arrived).
void SetupFit();
void SetupLegend(bool show);
/// One data unit spans as many pixels on x as on y (drawings of a structure): whichever range is
/// too short for the data area's shape is widened about its centre. Linear axes only.
void SetupEqualAspect();

/// Labelled ticks at the given values instead of the automatic ones (matrix rows and columns,
/// bar labels); the labels are copied.
void SetupAxisTicks(Axis axis, const double* values, const std::string* labels, int n);

void PlotLine(const char* label, const double* xs, const double* ys, int n, const ItemSpec& spec = {});
void PlotScatter(const char* label, const double* xs, const double* ys, int n, const ItemSpec& spec = {});
/// Shaded band between y_low and y_high along xs.
void PlotShaded(const char* label, const double* xs, const double* y_low, const double* y_high, int n,
                const ItemSpec& spec = {});
/// Vertical lines across the plot height at each x (crossovers, mode switches). `notes`, if
/// given, holds n short texts written beside the bottom of each line, clear of the legend
/// (empty ones are skipped; notes that would overlap are moved up a row).
void PlotVLines(const char* label, const double* xs, int n, const ItemSpec& spec = {},
                const std::string* notes = nullptr);
/// Bars from 0 (the axis bottom on a log axis) to ys at xs, `width` x-units wide.
void PlotBars(const char* label, const double* xs, const double* ys, int n, double width = 0.8,
              const ItemSpec& spec = {});
/// A rows × cols matrix (`values` row by row) as coloured cells: cell (i, j) spans x in
/// [j + 0.5, j + 1.5] and y in [rows − i − 0.5, rows − i + 0.5] (row 1 at the top), coloured by
/// HeatmapColor over [scale_min, scale_max]; with `show_values`, its value is written in the
/// cell where it fits. A colour bar with the scale's ends is drawn at the data area's right.
void PlotHeatmap(const char* label, const double* values, int rows, int cols, double scale_min,
                 double scale_max, bool show_values = true);
/// The heat-map colour of t in [0, 1] (clamped): dark blue through green to yellow, a
/// piecewise-linear approximation of matplotlib's viridis (readable in grey scale too).
ImU32 HeatmapColor(double t);
void EndPlot();

/// The hover read-out of this frame ("<curve>: x = 41.24 rad/s, y = -180 deg", units from the
/// axis labels' "[unit]"), empty when nothing is hovered; kept until the next NewFrame.
const std::string& HoverText();

/// The legend's box inside a data area: the corner (top right, top left, bottom right, bottom
/// left, in that order of preference) whose box of `size` covers the fewest of `points` (pixel
/// positions of the drawn data); `pad` from the area's edges. Exposed for tests.
ImRect LegendPlacement(const ImRect& area, ImVec2 size, float pad, const std::vector<ImVec2>& points);

/// The information of the plots drawn in the previous frame (and this frame so far).
const std::vector<PlotInfo>& FramePlots();
/// Call once per frame before the first BeginPlot (the App does): starts a new FramePlots list.
void NewFrame();

ImU32 PaletteColor(int index, float alpha = 1.0f);

/// Tick positions and labels for an axis range; exposed for tests.
struct Tick {
  double value;
  bool major;
  std::string label;  // empty for minor ticks
};
std::vector<Tick> ComputeTicks(double min, double max, Scale scale, Unit unit, float pixels);

}  // namespace ew::plot
