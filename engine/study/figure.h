// Figures as data: what a study wants drawn, independent of any renderer. The UI's plot layer
// draws them interactively; the headless runner draws the same description to PNG.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ew {

enum class AxisScale { kLinear, kLog10 };
/// How tick labels are written: plain numbers, decibels, degrees (degree axes tick at
/// multiples of 15/30/45/90/180 where that fits) or integers (mode numbers, iterations: ticks at
/// whole numbers only).
enum class AxisUnit { kPlain, kDecibel, kDegree, kInteger };
/// kBars: one bar per point from 0 (the axis bottom on a log axis) to y, 0.8 x-units wide.
enum class SeriesKind { kLine, kMarkers, kLineMarkers, kBars };
enum class LineStyle { kSolid, kDashed, kDotted };
/// Marker of kMarkers / kLineMarkers series (a pole–zero map draws poles as crosses, zeros as
/// circles). kRing is a hollow circle, larger than the filled markers: drawn after them it
/// leaves a marker at the same point visible (desired poles over the closed-loop ones).
enum class MarkerShape { kCircle, kSquare, kDiamond, kCross, kRing };

struct Series {
  std::string label;
  std::vector<double> x, y;
  SeriesKind kind = SeriesKind::kLine;
  LineStyle style = LineStyle::kSolid;
  int color = -1;  // palette index; -1 = next in order
  float width = 2.0f;
  MarkerShape marker = MarkerShape::kCircle;
};

/// A vertical line at x (for example a crossover or a mode switch), drawn over the plot height.
struct MarkerLine {
  double x = 0.0;
  std::string label;  // legend entry (the first panel's)
  int color = -1;
  std::string note;   // short text beside the line's foot, e.g. "2<->3" (empty: none)
};

/// A shaded region between y_low(x) and y_high(x).
struct ShadedRegion {
  std::string label;
  std::vector<double> x, y_low, y_high;
  int color = -1;
};

/// A matrix drawn as coloured cells: cell (i, j) spans x in [j + 0.5, j + 1.5] and y in
/// [rows − i − 0.5, rows − i + 0.5] (row 1 at the top), coloured by its value on [scale_min,
/// scale_max] (a viridis-like map; values outside are clamped) and, where the cell is large
/// enough, labelled with the value.
struct HeatMap {
  long rows = 0, cols = 0;
  std::vector<double> values;  // rows × cols, row by row
  double scale_min = 0.0, scale_max = 1.0;
  bool show_values = true;
  double At(long i, long j) const { return values[i * cols + j]; }
};

/// A labelled tick (a matrix row or column, a bar) instead of the automatic numeric ones.
struct AxisTick {
  double value = 0.0;
  std::string label;
};

struct Panel {
  std::string title;
  std::string x_label, y_label;
  AxisScale x_scale = AxisScale::kLinear;
  AxisScale y_scale = AxisScale::kLinear;
  AxisUnit x_unit = AxisUnit::kPlain;
  AxisUnit y_unit = AxisUnit::kPlain;
  std::optional<std::pair<double, double>> x_limits, y_limits;  // otherwise auto-fit
  std::vector<Series> series;
  std::vector<MarkerLine> marker_lines;
  std::vector<ShadedRegion> regions;
  bool legend = true;
  /// One data unit spans as many pixels on x as on y (drawings of a structure); the axis range
  /// that is too short for the panel's shape is widened about its centre. Linear axes only.
  bool equal_aspect = false;
  std::vector<AxisTick> x_ticks, y_ticks;  // empty: automatic ticks
  std::optional<HeatMap> heat_map;         // drawn below the series
};

struct Figure {
  std::string name;   // file stem: `bode` -> bode.png
  std::string title;
  std::vector<Panel> panels;  // stacked vertically, or in a grid of `columns` row by row
  bool link_x = true;         // panels share the x range (zoom one, zoom all)
  int columns = 1;            // panels side by side (e.g. one per mode, thesis A figure 6-5)
};

}  // namespace ew
