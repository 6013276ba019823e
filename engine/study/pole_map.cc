#include "study/pole_map.h"

#include <algorithm>
#include <cmath>

namespace ew {

namespace {

// The y-interval of the region at abscissa x (empty: lo > hi); custom parts are not shaded.
std::pair<double, double> RegionSlice(const poles::RegionSpec& region, double x, double ymin, double ymax) {
  double lo = ymin, hi = ymax;
  for (const auto& part : region.parts) {
    if (part.name == "half_plane") {
      if (!(x < -0.5 * part.R(0, 0))) return {1, -1};
    } else if (part.name == "sector") {
      const double sphi = part.S(0, 0), cphi = part.S(1, 0);
      if (!(x < 0)) return {1, -1};
      const double w = -x * sphi / cphi;
      lo = std::max(lo, -w);
      hi = std::min(hi, w);
    } else if (part.name == "strip") {
      const double w = -0.5 * part.R(0, 0);
      lo = std::max(lo, -w);
      hi = std::min(hi, w);
    } else if (part.name == "disk") {
      const double r = -part.R(0, 0), c = -part.R(0, 1);
      const double h = r * r - (x - c) * (x - c);
      if (h <= 0) return {1, -1};
      lo = std::max(lo, -std::sqrt(h));
      hi = std::min(hi, std::sqrt(h));
    }
  }
  return {lo, hi};
}

}  // namespace

Figure PoleMapFigure(const poles::CVec& open_loop, const poles::CVec& desired, const poles::CVec& closed_loop,
                     const poles::RegionSpec& region) {
  Figure f;
  f.name = "pole_map";
  f.title = "Open-loop, desired and closed-loop poles (thesis B figure 6.4)";
  if (!region.parts.empty()) f.title += ", region: " + region.Describe();
  Panel panel;
  panel.x_label = "Re [rad/s]";
  panel.y_label = "Im [rad/s]";
  auto series = [](const poles::CVec& z, const char* label, MarkerShape m, int color) {
    Series s;
    s.label = label;
    s.kind = SeriesKind::kMarkers;
    s.marker = m;
    s.color = color;
    for (long i = 0; i < z.size(); ++i) s.x.push_back(z[i].real()), s.y.push_back(z[i].imag());
    return s;
  };
  double xmin = 0, xmax = 0, ymax = 1;
  for (const poles::CVec* z : {&open_loop, &desired, &closed_loop})
    for (long i = 0; i < z->size(); ++i) {
      xmin = std::min(xmin, (*z)[i].real());
      xmax = std::max(xmax, (*z)[i].real());
      ymax = std::max(ymax, std::abs((*z)[i].imag()));
    }
  const double span = std::max(xmax - xmin, 1e-3 * ymax);
  xmin -= 0.1 * span;
  xmax += 0.1 * span;
  ymax *= 1.1;
  // A band above the poles for the legend (it goes to the corner covering the fewest poles; with
  // poles in all four corners it would hide one): a fifth of the height.
  const double ytop = ymax + 0.5 * ymax;
  if (!region.parts.empty()) {
    ShadedRegion sh;
    sh.label = "LMI region";  // short: a long legend box covers poles (the region is in the title)
    sh.color = 2;
    const int steps = 400;
    for (int i = 0; i <= steps; ++i) {
      const double x = xmin + (xmax - xmin) * i / steps;
      const auto [lo, hi] = RegionSlice(region, x, -ymax, ytop);
      if (lo > hi) continue;  // LMI regions are convex: the shaded abscissae are one interval
      sh.x.push_back(x);
      sh.y_low.push_back(lo);
      sh.y_high.push_back(hi);
    }
    if (!sh.x.empty()) panel.regions.push_back(std::move(sh));
  }
  // Drawn in this order: the desired poles' hollow rings last, around the closed-loop diamonds
  // that sit on them (an assigned pole shows both); the legend goes to the corner covering the
  // fewest poles (plot layer, LegendPlacement).
  panel.series.push_back(series(open_loop, "open loop", MarkerShape::kCross, 0));
  panel.series.push_back(series(closed_loop, "closed loop", MarkerShape::kDiamond, 3));
  panel.series.push_back(series(desired, "desired", MarkerShape::kRing, 1));
  panel.x_limits = std::make_pair(xmin, xmax);
  panel.y_limits = std::make_pair(-ymax, ytop);
  f.panels.push_back(std::move(panel));
  return f;
}

}  // namespace ew
