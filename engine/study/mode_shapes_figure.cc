// The mode-shape figure: one panel per mode, shared axis limits, the layers in their colours.
#include <algorithm>
#include <cmath>

#include "study/mode_shapes.h"

namespace ew {

namespace {

// Axis limits of every panel: the undeformed drawing grown by the largest deformation.
struct Limits {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};
Limits DrawingLimits(const ModeShapeSet& shapes, double amplitude) {
  Limits b;
  for (const auto& l : shapes.layers)
    for (size_t k = 0; k < l.x.size(); ++k)
      if (!std::isnan(l.x[k])) {
        b.x0 = std::min(b.x0, l.x[k]);
        b.x1 = std::max(b.x1, l.x[k]);
        b.y0 = std::min(b.y0, l.y[k]);
        b.y1 = std::max(b.y1, l.y[k]);
      }
  if (b.x0 > b.x1) b = {0, 1, 0, 1};
  const double margin = 1.1 * std::fabs(amplitude * shapes.reference_length) + 0.02 * shapes.reference_length;
  return {b.x0 - margin, b.x1 + margin, b.y0 - margin, b.y1 + margin};
}

}  // namespace

int ModeShapeColumns(const ModeShapeSet& shapes, int panels, double amplitude, double width, double height) {
  if (panels <= 1) return 1;
  const Limits b = DrawingLimits(shapes, amplitude);
  const double dw = b.x1 - b.x0, dh = b.y1 - b.y0;
  int best = 1;
  double best_scale = -1;
  for (int c = 1; c <= panels; ++c) {
    const int rows = (panels + c - 1) / c;
    const double pw = width / c - 75.0, ph = height / rows - 70.0;
    if (pw <= 0 || ph <= 0) continue;
    const double scale = std::min(pw / dw, ph / dh);              // pixels per unit length
    if (scale > best_scale * 1.02) best = c, best_scale = scale;  // fewer columns on a near tie
  }
  return best;
}

Figure ModeShapesFigure(const ModeShapeSet& shapes, const std::string& title, const ModeShapeFigureOptions& o) {
  Figure fig;
  fig.name = "mode_shapes";
  fig.title = title;
  fig.link_x = false;
  std::vector<int> modes = o.modes;
  if (modes.empty())
    for (int r = 0; r < shapes.modes(); ++r) modes.push_back(r);
  const int n = (int)modes.size();
  fig.columns = o.columns > 0 ? o.columns : ModeShapeColumns(shapes, n, o.amplitude, 1000, 700);
  const double a = o.amplitude * shapes.reference_length;
  const Limits lim = DrawingLimits(shapes, o.amplitude);
  auto shown = [&](const ShapeLayer& l) {
    if (l.x.empty()) return false;
    if (l.role == ShapeLayer::Role::kMesh) return o.mesh;
    if (l.role == ShapeLayer::Role::kActuator || l.role == ShapeLayer::Role::kSensor) return o.io_points;
    return true;
  };
  for (int k = 0; k < n; ++k) {
    const int r = modes[k];
    if (r < 0 || r >= shapes.modes())
      throw InputError("mode shape figure", "mode numbers in [1, " + std::to_string(shapes.modes()) + "]",
                       std::to_string(r + 1));
    const double ar = a * (k < (int)o.factors.size() ? o.factors[k] : 1.0);
    Panel p;
    p.title = ModeTitle(shapes, r);
    p.x_label = shapes.x_label;
    p.y_label = shapes.y_label;
    p.equal_aspect = true;
    p.legend = false;  // a legend would hide part of the drawing; the figure title says it
    p.x_limits = std::make_pair(lim.x0, lim.x1);
    p.y_limits = std::make_pair(lim.y0, lim.y1);
    // Undeformed reference first (thesis A figure 6-5: red), then the deformed shape on top.
    for (const auto& l : shapes.layers) {
      if (!l.undeformed || !shown(l)) continue;
      if (!o.undeformed && l.role != ShapeLayer::Role::kSupports) continue;
      Series u;
      const bool named = l.role == ShapeLayer::Role::kOutline ||
                         (l.role == ShapeLayer::Role::kMasses && shapes.model_kind == ModelKind::kLumped);
      u.label = (named ? "undeformed" : "") + std::string("##u_") + l.name;
      u.x = l.x;
      u.y = l.y;
      u.color = 3;
      u.width = 1.0f;
      u.kind = l.points ? SeriesKind::kMarkers : SeriesKind::kLine;
      if (l.role == ShapeLayer::Role::kSupports) u.marker = MarkerShape::kSquare, u.color = 7;
      p.series.push_back(std::move(u));
    }
    for (const auto& l : shapes.layers) {
      if (!shown(l) || l.role == ShapeLayer::Role::kSupports) continue;
      Series d;
      d.x.resize(l.x.size());
      d.y.resize(l.x.size());
      for (size_t q = 0; q < l.x.size(); ++q) {
        d.x[q] = l.x[q] + ar * l.dx[r][q];
        d.y[q] = l.y[q] + ar * l.dy[r][q];
      }
      d.kind = l.points ? SeriesKind::kMarkers : SeriesKind::kLine;
      d.color = 0;
      d.width = l.role == ShapeLayer::Role::kMesh || l.role == ShapeLayer::Role::kSprings ? 1.0f : 2.0f;
      switch (l.role) {
        case ShapeLayer::Role::kOutline:
          d.label = "deformed";
          break;
        case ShapeLayer::Role::kSprings:
          d.label = "deformed";
          break;
        case ShapeLayer::Role::kActuator:
          d.label = "actuator";
          d.color = 1;
          d.marker = MarkerShape::kDiamond;
          break;
        case ShapeLayer::Role::kSensor:
          d.label = "sensor";
          d.color = 2;
          d.marker = MarkerShape::kDiamond;
          break;
        default:
          d.label = "";
      }
      d.label += "##d_" + l.name;
      p.series.push_back(std::move(d));
    }
    fig.panels.push_back(std::move(p));
  }
  return fig;
}

}  // namespace ew
