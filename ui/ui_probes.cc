#include "ui_probes.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>

#include "plot/plot.h"

namespace ew::ui {

io::Json PlotProbes() {
  io::Json out = io::Json::array();
  for (const plot::PlotInfo& p : plot::FramePlots())
    out.push_back({{"title", p.title},
                   {"area", {p.area_min.x, p.area_min.y, p.area_max.x, p.area_max.y}},
                   {"x", {p.x_min, p.x_max}},
                   {"y", {p.y_min, p.y_max}},
                   {"x_log", p.x_scale == plot::Scale::kLog10},
                   {"y_log", p.y_scale == plot::Scale::kLog10}});
  return out;
}

io::Json ScrollProbes() {
  io::Json windows = io::Json::object();
  ImGuiContext* g = ImGui::GetCurrentContext();
  if (!g) return {{"windows", windows}, {"line_height", 0}};
  for (ImGuiWindow* w : g->Windows) {
    if (!w->WasActive || w->ScrollMax.y <= 0.0f) continue;
    const float step = std::floor(std::min(5 * w->FontWindowScale * g->FontBaseSize, w->InnerRect.GetHeight() * 0.67f));
    windows[w->Name] = {{"rect", {w->Rect().Min.x, w->Rect().Min.y, w->Rect().Max.x, w->Rect().Max.y}},
                        {"scroll_y", w->Scroll.y},
                        {"scroll_max_y", w->ScrollMax.y},
                        {"wheel_step", step}};
  }
  return {{"windows", windows}, {"line_height", g->FontBaseSize + g->Style.ItemSpacing.y}};
}

}  // namespace ew::ui
