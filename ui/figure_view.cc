#include "figure_view.h"

#include <algorithm>
#include <string>

namespace ew::ui {

namespace {
plot::Scale ToScale(AxisScale s) { return s == AxisScale::kLog10 ? plot::Scale::kLog10 : plot::Scale::kLinear; }
plot::Unit ToUnit(AxisUnit u) {
  switch (u) {
    case AxisUnit::kDecibel: return plot::Unit::kDecibel;
    case AxisUnit::kDegree: return plot::Unit::kDegree;
    case AxisUnit::kInteger: return plot::Unit::kInteger;
    default: return plot::Unit::kPlain;
  }
}
plot::Marker ToMarker(MarkerShape m) {
  switch (m) {
    case MarkerShape::kSquare: return plot::Marker::kSquare;
    case MarkerShape::kDiamond: return plot::Marker::kDiamond;
    case MarkerShape::kCross: return plot::Marker::kCross;
    case MarkerShape::kRing: return plot::Marker::kRing;
    default: return plot::Marker::kCircle;
  }
}
plot::LineStyle ToStyle(LineStyle s) {
  switch (s) {
    case LineStyle::kDashed: return plot::LineStyle::kDashed;
    case LineStyle::kDotted: return plot::LineStyle::kDotted;
    default: return plot::LineStyle::kSolid;
  }
}
}  // namespace

std::vector<plot::PlotInfo> DrawFigure(const Figure& fig, ImVec2 size, bool interactive,
                                       FigureViewState* state) {
  std::vector<plot::PlotInfo> infos;
  ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = avail.x;
  if (size.y <= 0) size.y = avail.y;
  ImGui::PushID(fig.name.c_str());
  float title_h = 0.0f;
  if (!fig.title.empty()) {
    ImVec2 ts = ImGui::CalcTextSize(fig.title.c_str());
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + (size.x - ts.x) * 0.5f);
    ImGui::TextUnformatted(fig.title.c_str());
    title_h = ImGui::GetItemRectSize().y + ImGui::GetStyle().ItemSpacing.y;
  }
  const int n = (int)fig.panels.size();
  const int cols = std::clamp(fig.columns, 1, std::max(1, n));
  const int rows = (n + cols - 1) / cols;
  const float spacing_x = ImGui::GetStyle().ItemSpacing.x, spacing = ImGui::GetStyle().ItemSpacing.y;
  const float w = (size.x - spacing_x * (cols - 1)) / cols;
  const float h = rows > 0 ? (size.y - title_h - spacing * (rows - 1)) / rows : 0.0f;
  for (int k = 0; k < n; ++k) {
    const Panel& p = fig.panels[k];
    std::string id = (p.title.empty() ? std::string() : p.title) + "##panel" + std::to_string(k);
    int flags = interactive ? plot::kPlotFlags_None : plot::kPlotFlags_NoInteraction;
    if (!p.legend) flags |= plot::kPlotFlags_NoLegend;
    if (k % cols != 0) ImGui::SameLine();
    if (!plot::BeginPlot(id.c_str(), ImVec2(w, h), flags)) continue;
    if (p.equal_aspect) plot::SetupEqualAspect();
    plot::SetupAxis(plot::Axis::kX, p.x_label.c_str(), ToScale(p.x_scale), ToUnit(p.x_unit));
    plot::SetupAxis(plot::Axis::kY, p.y_label.c_str(), ToScale(p.y_scale), ToUnit(p.y_unit));
    if (p.x_limits) plot::SetupAxisLimits(plot::Axis::kX, p.x_limits->first, p.x_limits->second);
    if (p.y_limits) plot::SetupAxisLimits(plot::Axis::kY, p.y_limits->first, p.y_limits->second);
    if (state && fig.link_x) plot::SetupLinkX(state->link_x);
    if (state && state->fit) plot::SetupFit();
    for (const auto* t : {&p.x_ticks, &p.y_ticks}) {
      if (t->empty()) continue;
      std::vector<double> values;
      std::vector<std::string> labels;
      for (const AxisTick& a : *t) {
        values.push_back(a.value);
        labels.push_back(a.label);
      }
      plot::SetupAxisTicks(t == &p.x_ticks ? plot::Axis::kX : plot::Axis::kY, values.data(), labels.data(),
                           (int)values.size());
    }
    if (p.heat_map) {
      const HeatMap& h = *p.heat_map;
      const bool complete = h.rows >= 0 && h.cols >= 0 && h.values.size() == size_t(h.rows * h.cols);
      if (complete)
        plot::PlotHeatmap("##heatmap", h.values.data(), (int)h.rows, (int)h.cols, h.scale_min, h.scale_max,
                          h.show_values);
    }
    for (const ShadedRegion& r : p.regions) {
      plot::ItemSpec spec;
      spec.color = r.color;
      plot::PlotShaded(r.label.c_str(), r.x.data(), r.y_low.data(), r.y_high.data(), (int)r.x.size(), spec);
    }
    for (const Series& s : p.series) {
      plot::ItemSpec spec;
      spec.color = s.color;
      spec.line_width = s.width;
      spec.style = ToStyle(s.style);
      int count = (int)std::min(s.x.size(), s.y.size());
      if (s.kind == SeriesKind::kBars) {
        plot::PlotBars(s.label.c_str(), s.x.data(), s.y.data(), count, 0.8, spec);
      } else if (s.kind == SeriesKind::kMarkers) {
        spec.marker = ToMarker(s.marker);
        spec.marker_size = s.marker == MarkerShape::kCross ? 5.0f : s.marker == MarkerShape::kRing ? 7.5f : 4.0f;
        plot::PlotScatter(s.label.c_str(), s.x.data(), s.y.data(), count, spec);
      } else {
        if (s.kind == SeriesKind::kLineMarkers) spec.marker = ToMarker(s.marker);
        plot::PlotLine(s.label.c_str(), s.x.data(), s.y.data(), count, spec);
      }
    }
    for (size_t i = 0; i < p.marker_lines.size(); ++i) {
      const MarkerLine& m = p.marker_lines[i];
      plot::ItemSpec spec;
      spec.color = m.color;
      spec.style = plot::LineStyle::kDashed;
      std::string label = (k == 0 ? m.label : std::string()) + "##vline" + std::to_string(i);
      plot::PlotVLines(label.c_str(), &m.x, 1, spec, m.note.empty() ? nullptr : &m.note);
    }
    plot::EndPlot();
    infos.push_back(plot::FramePlots().back());
  }
  if (state) state->fit = false;
  ImGui::PopID();
  return infos;
}

}  // namespace ew::ui
