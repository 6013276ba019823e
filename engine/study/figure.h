// Figures as data: what a study wants drawn, independent of any renderer. The UI's plot layer
// draws them interactively; the headless runner draws the same description to PNG.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ew {

enum class AxisScale { kLinear, kLog10 };
/// How tick labels are written: plain numbers, decibels or degrees (degree axes tick at
/// multiples of 15/30/45/90/180 where that fits).
enum class AxisUnit { kPlain, kDecibel, kDegree };
enum class SeriesKind { kLine, kMarkers, kLineMarkers };
enum class LineStyle { kSolid, kDashed, kDotted };
/// Marker of kMarkers / kLineMarkers series (a pole–zero map draws poles as crosses, zeros as
/// circles).
enum class MarkerShape { kCircle, kSquare, kDiamond, kCross };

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
};

struct Figure {
  std::string name;   // file stem: `bode` -> bode.png
  std::string title;
  std::vector<Panel> panels;  // stacked vertically, or in a grid of `columns` row by row
  bool link_x = true;         // panels share the x range (zoom one, zoom all)
  int columns = 1;            // panels side by side (e.g. one per mode, thesis A figure 6-5)
};

}  // namespace ew
