#include "plot/plot_readout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ew::plot {

namespace detail {

std::string AxisUnitText(const std::string& label, Unit unit) {
  const size_t a = label.rfind('['), b = label.rfind(']');
  if (a != std::string::npos && b != std::string::npos && b > a + 1) return label.substr(a + 1, b - a - 1);
  if (unit == Unit::kDecibel) return "dB";
  if (unit == Unit::kDegree) return "deg";
  return "";
}

std::string ReadoutValue(double v, const std::string& unit_text, Unit unit) {
  char buf[48];
  if (unit == Unit::kInteger && std::fabs(v - std::round(v)) < 1e-9) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.5g", v);
  return unit_text.empty() ? std::string(buf) : std::string(buf) + " " + unit_text;
}

}  // namespace detail

ImRect LegendPlacement(const ImRect& area, ImVec2 size, float pad, const std::vector<ImVec2>& points) {
  const ImVec2 corners[4] = {ImVec2(area.Max.x - pad - size.x, area.Min.y + pad),
                             ImVec2(area.Min.x + pad, area.Min.y + pad),
                             ImVec2(area.Max.x - pad - size.x, area.Max.y - pad - size.y),
                             ImVec2(area.Min.x + pad, area.Max.y - pad - size.y)};
  ImRect best;
  long best_count = -1;
  for (const ImVec2& c : corners) {
    const ImRect r(c, ImVec2(c.x + size.x, c.y + size.y));
    long count = 0;
    for (const ImVec2& p : points) count += r.Contains(p);
    if (best_count < 0 || count < best_count) best = r, best_count = count;
  }
  return best;
}

}  // namespace ew::plot
