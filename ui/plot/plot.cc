#include "plot/plot.h"
#include "plot/plot_readout.h"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace ew::plot {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Matplotlib's "tab10" cycle: readable on white, distinguishable in print.
constexpr ImU32 kPalette[] = {
    IM_COL32(31, 119, 180, 255), IM_COL32(255, 127, 14, 255), IM_COL32(44, 160, 44, 255),
    IM_COL32(214, 39, 40, 255),  IM_COL32(148, 103, 189, 255), IM_COL32(140, 86, 75, 255),
    IM_COL32(227, 119, 194, 255), IM_COL32(127, 127, 127, 255), IM_COL32(188, 189, 34, 255),
    IM_COL32(23, 190, 207, 255)};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

enum class ItemKind { kLine, kScatter, kShaded, kVLines, kBars, kHeatmap };

struct Item {
  ItemKind kind;
  std::string label;    // unique key (may carry a "##suffix")
  std::string display;  // what the legend and tooltip show: the label up to "##"
  const double* x = nullptr;
  const double* y = nullptr;
  const double* y2 = nullptr;
  int n = 0;
  ItemSpec spec;
  ImU32 color = 0;
  std::vector<std::string> notes;  // kVLines: text beside each line's top
  double bar_width = 0.8;          // kBars
  int rows = 0, cols = 0;          // kHeatmap: y holds rows × cols values
  double scale_min = 0.0, scale_max = 1.0;
  bool show_values = false;
};

struct AxisState {
  std::string label;
  Scale scale = Scale::kLinear;
  Unit unit = Unit::kPlain;
  double min = kNaN, max = kNaN;
};

// Persistent per-plot state (keyed by ImGui ID): ranges survive frames so zoom/pan stick.
struct PlotState {
  double x_min = kNaN, x_max = kNaN, y_min = kNaN, y_max = kNaN;
  bool fitted = false;
  std::unordered_map<std::string, bool> hidden;
  bool box_zooming = false;
  ImVec2 box_start;
};

struct Current {
  bool active = false;
  ImGuiID id = 0;
  std::string title;
  int flags = 0;
  ImRect frame;
  AxisState axis[2];
  bool x_limits_set = false, y_limits_set = false, x_limits_always = false, y_limits_always = false;
  double set_x[2] = {kNaN, kNaN}, set_y[2] = {kNaN, kNaN};
  double* link_x = nullptr;
  bool fit = false;
  bool legend = true;
  bool equal_aspect = false;
  std::vector<Item> items;
  int next_color = 0;
  bool custom_ticks[2] = {false, false};
  std::vector<Tick> ticks[2];
};

Current g;
std::unordered_map<ImGuiID, PlotState> g_states;
std::vector<PlotInfo> g_frame_plots;
std::string g_hover_text;


double Fwd(double v, Scale s) { return s == Scale::kLog10 ? std::log10(v) : v; }
double Inv(double t, Scale s) { return s == Scale::kLog10 ? std::pow(10.0, t) : t; }
bool Usable(double v, Scale s) { return std::isfinite(v) && (s == Scale::kLinear || v > 0); }

double NiceStep(double raw) {
  double p = std::pow(10.0, std::floor(std::log10(raw)));
  double f = raw / p;
  double nice = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 2.5 ? 2.5 : f <= 5.0 ? 5.0 : 10.0;
  return nice * p;
}

std::string FormatNumber(double v, double step) {
  char buf[64];
  if (std::fabs(v) < 1e-12 * std::max(1.0, std::fabs(step))) v = 0.0;
  double a = std::fabs(v);
  if (a != 0 && (a >= 1e6 || a < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    int decimals = std::max(0, (int)std::ceil(-std::log10(step) - 1e-9));
    decimals = std::min(decimals, 8);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

std::string FormatLog(double v) {
  char buf[32];
  double e = std::round(std::log10(v));
  if (e >= -3 && e <= 5) std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, e));
  else std::snprintf(buf, sizeof buf, "1e%d", (int)e);
  return buf;
}

void LinearTicks(double min, double max, Unit unit, float pixels, std::vector<Tick>& out,
                 Scale placement) {
  const double range = max - min;
  if (!(range > 0)) return;
  const double target = std::max(2.0, std::floor(pixels / 55.0));
  double step = NiceStep(range / target);
  if (unit == Unit::kInteger) step = std::max(1.0, std::floor(step));  // 0.5, 2.5 -> 1, 2
  if (unit == Unit::kDegree && range >= 20) {
    static const double kDeg[] = {15, 30, 45, 90, 180, 360, 720, 1440};
    step = kDeg[7];
    for (double d : kDeg)
      if (range / d <= target) { step = d; break; }
  } else if (unit == Unit::kDecibel && range >= 20) {
    static const double kDb[] = {10, 20, 40, 50, 100, 200, 500, 1000};
    step = kDb[7];
    for (double d : kDb)
      if (range / d <= target) { step = d; break; }
  }
  double first = std::ceil(min / step - 1e-9) * step;
  for (int i = 0; i < 200; ++i) {
    double v = first + i * step;
    if (v > max + 1e-9 * step) break;
    if (placement == Scale::kLog10 && v <= 0) continue;
    out.push_back({v, true, FormatNumber(v, step)});
  }
  // Minor ticks halfway (or at fifths for decimal steps) between majors.
  double minor = unit == Unit::kDegree ? step / 3.0 : step / 5.0;
  if (unit == Unit::kInteger) minor = step > 1.0 && step <= 10.0 ? 1.0 : step;  // whole numbers only
  if (minor < step && pixels / (range / minor) > 6.0) {
    double m0 = std::ceil(min / minor - 1e-9) * minor;
    for (int i = 0; i < 1000; ++i) {
      double v = m0 + i * minor;
      if (v > max) break;
      double r = std::fmod(std::fabs(v), step);
      if (r < 1e-9 * step || step - r < 1e-9 * step) continue;
      if (placement == Scale::kLog10 && v <= 0) continue;
      out.push_back({v, false, ""});
    }
  }
}

void AddDashedPolyline(ImDrawList* dl, const std::vector<ImVec2>& pts, ImU32 col, float w,
                       LineStyle style) {
  if (pts.size() < 2) return;
  if (style == LineStyle::kSolid) {
    dl->AddPolyline(pts.data(), (int)pts.size(), col, ImDrawFlags_None, w);
    return;
  }
  const float on = style == LineStyle::kDashed ? 7.0f * std::max(1.0f, w * 0.6f) : 1.5f * w;
  const float off = style == LineStyle::kDashed ? 4.0f * std::max(1.0f, w * 0.6f) : 2.5f * w;
  const float period = on + off;
  // Dashes are laid out along the arc length s of the whole polyline: dash k covers
  // [k·period, k·period + on]. Each segment draws the parts of the dashes it overlaps.
  double s0 = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const ImVec2 a = pts[i - 1], b = pts[i];
    const double len = std::sqrt((double)(b.x - a.x) * (b.x - a.x) + (double)(b.y - a.y) * (b.y - a.y));
    if (!(len > 0.0) || !std::isfinite(len)) continue;
    const double s1 = s0 + len;
    for (double k = std::floor(s0 / period); k * period < s1; k += 1.0) {
      double d0 = std::max(s0, k * period), d1 = std::min(s1, k * period + on);
      if (d1 <= d0) continue;
      float t0 = (float)((d0 - s0) / len), t1 = (float)((d1 - s0) / len);
      dl->AddLine(ImVec2(a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0),
                  ImVec2(a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1), col, w);
    }
    s0 = s1;
  }
}

void DrawMarker(ImDrawList* dl, ImVec2 p, Marker m, float s, ImU32 col) {
  switch (m) {
    case Marker::kNone: break;
    case Marker::kCircle: dl->AddCircleFilled(p, s, col, 12); break;
    case Marker::kSquare: dl->AddRectFilled(ImVec2(p.x - s, p.y - s), ImVec2(p.x + s, p.y + s), col); break;
    case Marker::kDiamond:
      dl->AddQuadFilled(ImVec2(p.x, p.y - s * 1.3f), ImVec2(p.x + s * 1.3f, p.y),
                        ImVec2(p.x, p.y + s * 1.3f), ImVec2(p.x - s * 1.3f, p.y), col);
      break;
    case Marker::kRing: dl->AddCircle(p, s, col, 16, 2.0f); break;
    case Marker::kCross:
      dl->AddLine(ImVec2(p.x - s, p.y - s), ImVec2(p.x + s, p.y + s), col, 1.5f);
      dl->AddLine(ImVec2(p.x - s, p.y + s), ImVec2(p.x + s, p.y - s), col, 1.5f);
      break;
  }
}

// Text rotated by 90° counter-clockwise (for the y-axis label). ImGui drops glyphs outside the
// clip rect before we could rotate them, so the text is laid out at `layout_pos` (inside the clip
// rect) and its vertices are then rotated and moved so that its centre lands on `center`.
void AddTextVertical(ImDrawList* dl, ImVec2 layout_pos, ImVec2 center, ImU32 col, const char* text) {
  ImVec2 size = ImGui::CalcTextSize(text);
  ImVec2 c0(layout_pos.x + size.x * 0.5f, layout_pos.y + size.y * 0.5f);
  int v0 = dl->VtxBuffer.Size;
  dl->AddText(layout_pos, col, text);
  for (int i = v0; i < dl->VtxBuffer.Size; ++i) {
    ImVec2& p = dl->VtxBuffer[i].pos;
    float dx = p.x - c0.x, dy = p.y - c0.y;
    p = ImVec2(center.x + dy, center.y - dx);
  }
}

struct Extents {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v, Scale s) {
    if (!Usable(v, s)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool Valid() const { return lo <= hi; }
};

void FitRange(Extents e, Scale s, bool pad, double& out_min, double& out_max) {
  if (!e.Valid()) { out_min = s == Scale::kLog10 ? 1 : 0; out_max = s == Scale::kLog10 ? 10 : 1; return; }
  double a = Fwd(e.lo, s), b = Fwd(e.hi, s);
  if (b - a < 1e-12 * std::max(1.0, std::fabs(a))) {
    double d = s == Scale::kLog10 ? 0.5 : std::max(1e-3, std::fabs(a) * 0.1);
    a -= d; b += d;
  } else if (pad) {
    double d = 0.05 * (b - a);
    a -= d; b += d;
  }
  out_min = Inv(a, s);
  out_max = Inv(b, s);
}

}  // namespace

ImVec2 PlotInfo::DataToPixel(double x, double y) const {
  double tx = (Fwd(x, x_scale) - Fwd(x_min, x_scale)) / (Fwd(x_max, x_scale) - Fwd(x_min, x_scale));
  double ty = (Fwd(y, y_scale) - Fwd(y_min, y_scale)) / (Fwd(y_max, y_scale) - Fwd(y_min, y_scale));
  auto clampf = [](double v) { return (float)std::clamp(v, -1e6, 1e6); };
  return ImVec2(clampf(area_min.x + tx * (area_max.x - area_min.x)),
                clampf(area_max.y - ty * (area_max.y - area_min.y)));
}

ImU32 PaletteColor(int index, float alpha) {
  ImU32 c = kPalette[((index % kPaletteSize) + kPaletteSize) % kPaletteSize];
  return (c & 0x00FFFFFFu) | ((ImU32)(std::clamp(alpha, 0.0f, 1.0f) * 255.0f) << 24);
}

std::vector<Tick> ComputeTicks(double min, double max, Scale scale, Unit unit, float pixels) {
  std::vector<Tick> out;
  if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) return out;
  if (scale == Scale::kLinear) {
    LinearTicks(min, max, unit, pixels, out, Scale::kLinear);
    return out;
  }
  if (min <= 0) return out;
  double d0 = std::log10(min), d1 = std::log10(max);
  if (d1 - d0 < 0.9) {  // less than a decade: nice linear values placed on the log axis
    LinearTicks(min, max, unit, pixels, out, Scale::kLog10);
    return out;
  }
  int e0 = (int)std::floor(d0), e1 = (int)std::ceil(d1);
  int decades = std::max(1, e1 - e0);
  int every = 1;  // label every decade unless they would crowd
  while (pixels / (decades / (double)every) < 45.0 && every < 100) every *= 2;
  bool minors = pixels / decades > 40.0;
  for (int e = e0; e <= e1; ++e) {
    double v = std::pow(10.0, e);
    if (v >= min * (1 - 1e-9) && v <= max * (1 + 1e-9)) {
      bool labelled = (e % every) == 0;
      out.push_back({v, labelled, labelled ? FormatLog(v) : ""});
    }
    if (minors)
      for (int k = 2; k <= 9; ++k) {
        double m = k * v;
        if (m > min && m < max) out.push_back({m, false, ""});
      }
  }
  return out;
}

void NewFrame() {
  g_frame_plots.clear();
  g_hover_text.clear();
}

const std::string& HoverText() { return g_hover_text; }



const std::vector<PlotInfo>& FramePlots() { return g_frame_plots; }

bool BeginPlot(const char* title_id, ImVec2 size, int flags) {
  IM_ASSERT(!g.active && "plot::BeginPlot: missing plot::EndPlot() for the previous plot");
  ImGuiWindow* window = ImGui::GetCurrentWindow();
  if (window->SkipItems) return false;
  g = Current();
  g.id = window->GetID(title_id);
  g.flags = flags;
  const char* end = ImGui::FindRenderedTextEnd(title_id);
  g.title.assign(title_id, end);
  ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = std::max(120.0f, avail.x + (size.x < 0 ? size.x + 1 : 0));
  if (size.y <= 0) size.y = std::max(100.0f, avail.y > 0 ? avail.y : 300.0f);
  ImVec2 pos = window->DC.CursorPos;
  g.frame = ImRect(pos, ImVec2(pos.x + size.x, pos.y + size.y));
  ImGui::ItemSize(g.frame);
  if (!ImGui::ItemAdd(g.frame, g.id)) return false;
  if (!(flags & kPlotFlags_NoInteraction)) {
    bool hovered = false, held = false;
    ImGui::ButtonBehavior(g.frame, g.id, &hovered, &held,
                          ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_PressedOnClick);
    if (hovered) ImGui::SetItemUsingMouseWheel();
  }
  g.active = true;
  return true;
}

void SetupAxis(Axis axis, const char* label, Scale scale, Unit unit) {
  IM_ASSERT(g.active && "plot::SetupAxis must be called between BeginPlot and EndPlot");
  AxisState& a = g.axis[axis == Axis::kX ? 0 : 1];
  a.label = label ? label : "";
  a.scale = scale;
  a.unit = unit;
}

void SetupAxisLimits(Axis axis, double min, double max, bool always) {
  IM_ASSERT(g.active && "plot::SetupAxisLimits must be called between BeginPlot and EndPlot");
  if (axis == Axis::kX) { g.set_x[0] = min; g.set_x[1] = max; g.x_limits_set = true; g.x_limits_always = always; }
  else { g.set_y[0] = min; g.set_y[1] = max; g.y_limits_set = true; g.y_limits_always = always; }
}

void SetupLinkX(double* range2) { g.link_x = range2; }
void SetupFit() { g.fit = true; }
void SetupLegend(bool show) { g.legend = show; }
void SetupEqualAspect() { g.equal_aspect = true; }
void SetupAxisTicks(Axis axis, const double* values, const std::string* labels, int n) {
  IM_ASSERT(g.active && "plot::SetupAxisTicks must be called between BeginPlot and EndPlot");
  const int a = axis == Axis::kX ? 0 : 1;
  g.custom_ticks[a] = true;
  g.ticks[a].clear();
  for (int i = 0; i < n; ++i) g.ticks[a].push_back({values[i], true, labels[i]});
}

ImU32 HeatmapColor(double t) {
  // viridis at t = 0, 0.25, 0.5, 0.75, 1
  static const float kStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const int k = std::min(3, (int)(t * 4));
  const float f = (float)(t * 4 - k);
  float c[3];
  for (int i = 0; i < 3; ++i) c[i] = kStops[k][i] + f * (kStops[k + 1][i] - kStops[k][i]);
  return IM_COL32((int)(c[0] + 0.5f), (int)(c[1] + 0.5f), (int)(c[2] + 0.5f), 255);
}

static void AddItem(ItemKind kind, const char* label, const double* x, const double* y,
                    const double* y2, int n, const ItemSpec& spec) {
  IM_ASSERT(g.active && "plot::Plot* must be called between BeginPlot and EndPlot");
  Item it;
  it.kind = kind;
  it.label = label ? label : "";
  it.display = it.label.substr(0, it.label.find("##"));
  it.x = x; it.y = y; it.y2 = y2; it.n = std::max(0, n);
  it.spec = spec;
  int c = spec.color >= 0 ? spec.color : g.next_color++;
  it.color = PaletteColor(c);
  g.items.push_back(std::move(it));
}

void PlotLine(const char* label, const double* xs, const double* ys, int n, const ItemSpec& spec) {
  AddItem(ItemKind::kLine, label, xs, ys, nullptr, n, spec);
}
void PlotScatter(const char* label, const double* xs, const double* ys, int n, const ItemSpec& spec) {
  ItemSpec s = spec;
  if (s.marker == Marker::kNone) s.marker = Marker::kCircle;
  AddItem(ItemKind::kScatter, label, xs, ys, nullptr, n, s);
}
void PlotShaded(const char* label, const double* xs, const double* lo, const double* hi, int n,
                const ItemSpec& spec) {
  AddItem(ItemKind::kShaded, label, xs, lo, hi, n, spec);
}
void PlotVLines(const char* label, const double* xs, int n, const ItemSpec& spec, const std::string* notes) {
  AddItem(ItemKind::kVLines, label, xs, nullptr, nullptr, n, spec);
  if (notes) g.items.back().notes.assign(notes, notes + std::max(0, n));
}

void PlotBars(const char* label, const double* xs, const double* ys, int n, double width,
              const ItemSpec& spec) {
  AddItem(ItemKind::kBars, label, xs, ys, nullptr, n, spec);
  g.items.back().bar_width = width;
}
void PlotHeatmap(const char* label, const double* values, int rows, int cols, double scale_min,
                 double scale_max, bool show_values) {
  AddItem(ItemKind::kHeatmap, label, nullptr, values, nullptr, 0, {});
  Item& it = g.items.back();
  it.rows = std::max(0, rows);
  it.cols = std::max(0, cols);
  it.scale_min = scale_min;
  it.scale_max = scale_max;
  it.show_values = show_values;
}

void EndPlot() {
  IM_ASSERT(g.active && "plot::EndPlot without a successful plot::BeginPlot");
  g.active = false;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImGuiIO& io = ImGui::GetIO();
  PlotState& st = g_states[g.id];
  const AxisState& ax = g.axis[0];
  const AxisState& ay = g.axis[1];
  const bool interactive = !(g.flags & kPlotFlags_NoInteraction);
  const float font = ImGui::GetFontSize();

  // ---- ranges: explicit limits, link, or fit to the visible items ----
  bool need_fit = g.fit || !st.fitted || !Usable(st.x_min, ax.scale) || !Usable(st.y_min, ay.scale) ||
                  !Usable(st.x_max, ax.scale) || !Usable(st.y_max, ay.scale);
  if (need_fit) {
    Extents ex, ey;
    bool lines_only_x = true;
    for (const Item& it : g.items) {
      if (st.hidden[it.label]) continue;
      if (it.kind == ItemKind::kHeatmap && it.rows > 0 && it.cols > 0) {
        ex.Add(0.5, ax.scale);
        ex.Add(it.cols + 0.5, ax.scale);
        ey.Add(0.5, ay.scale);
        ey.Add(it.rows + 0.5, ay.scale);
        lines_only_x = false;
        continue;
      }
      if (it.kind == ItemKind::kBars) {
        lines_only_x = false;
        if (ay.scale == Scale::kLinear && it.n > 0) ey.Add(0.0, ay.scale);
        for (int i = 0; i < it.n; ++i) {
          ex.Add(it.x[i] - 0.5 * it.bar_width, ax.scale);
          ex.Add(it.x[i] + 0.5 * it.bar_width, ax.scale);
        }
      }
      for (int i = 0; i < it.n; ++i) {
        ex.Add(it.x[i], ax.scale);
        if (it.kind == ItemKind::kVLines) continue;
        if (!Usable(it.x[i], ax.scale)) continue;
        ey.Add(it.y[i], ay.scale);
        if (it.y2) ey.Add(it.y2[i], ay.scale);
      }
      if (it.kind == ItemKind::kScatter) lines_only_x = false;
    }
    FitRange(ex, ax.scale, !lines_only_x, st.x_min, st.x_max);
    FitRange(ey, ay.scale, true, st.y_min, st.y_max);
    st.fitted = true;
  }
  if (g.x_limits_set && (g.x_limits_always || need_fit)) { st.x_min = g.set_x[0]; st.x_max = g.set_x[1]; }
  if (g.y_limits_set && (g.y_limits_always || need_fit)) { st.y_min = g.set_y[0]; st.y_max = g.set_y[1]; }
  if (g.link_x) {
    // A fit (or explicit limits) of this plot defines the shared range; otherwise follow it.
    if ((need_fit && (g.fit || std::isnan(g.link_x[0]))) || g.x_limits_always) {
      g.link_x[0] = st.x_min;
      g.link_x[1] = st.x_max;
    } else if (std::isfinite(g.link_x[0])) {
      st.x_min = g.link_x[0];
      st.x_max = g.link_x[1];
    }
  }

  // ---- layout: title, tick labels, axis labels ----
  const bool show_title = !(g.flags & kPlotFlags_NoTitle) && !g.title.empty();
  float top = g.frame.Min.y + (show_title ? font * 1.5f : font * 0.6f);
  float bottom = g.frame.Max.y - font * 1.5f - (ax.label.empty() ? 0.0f : font * 1.3f);
  auto ticks = [&](int a, double min, double max, float pixels) {
    const AxisState& as = g.axis[a];
    return g.custom_ticks[a] ? g.ticks[a] : ComputeTicks(min, max, as.scale, as.unit, pixels);
  };
  std::vector<Tick> yt = ticks(1, st.y_min, st.y_max, std::max(10.0f, bottom - top));
  // A common minimum width keeps the data areas of stacked panels aligned.
  float ylab_w = ImGui::CalcTextSize("-0000").x;
  for (const Tick& t : yt)
    if (!t.label.empty()) ylab_w = std::max(ylab_w, ImGui::CalcTextSize(t.label.c_str()).x);
  float left = g.frame.Min.x + ylab_w + font * 0.8f + (ay.label.empty() ? 0.0f : font * 1.4f);
  float right = g.frame.Max.x - font * 1.9f;  // room for half of the last x tick label
  bool heatmap = false;
  for (const Item& it : g.items) heatmap |= it.kind == ItemKind::kHeatmap;
  const float colorbar_w = font * 0.9f;
  if (heatmap) right -= colorbar_w + ImGui::CalcTextSize("-0.000").x + font * 0.6f;
  ImRect area(ImVec2(left, top), ImVec2(std::max(left + 10, right), std::max(top + 10, bottom)));
  if (g.equal_aspect && ax.scale == Scale::kLinear && ay.scale == Scale::kLinear) {
    const double ux = (st.x_max - st.x_min) / area.GetWidth(), uy = (st.y_max - st.y_min) / area.GetHeight();
    if (ux > uy) {
      const double c = 0.5 * (st.y_min + st.y_max), half = 0.5 * ux * area.GetHeight();
      st.y_min = c - half;
      st.y_max = c + half;
      yt = ticks(1, st.y_min, st.y_max, area.GetHeight());
    } else if (uy > ux) {
      const double c = 0.5 * (st.x_min + st.x_max), half = 0.5 * uy * area.GetWidth();
      st.x_min = c - half;
      st.x_max = c + half;
    }
  }

  PlotInfo info;
  info.title = g.title;
  info.area_min = area.Min;
  info.area_max = area.Max;
  info.x_min = st.x_min; info.x_max = st.x_max; info.y_min = st.y_min; info.y_max = st.y_max;
  info.x_scale = ax.scale; info.y_scale = ay.scale;

  // ---- interaction: wheel zoom, drag pan, box zoom, double-click fit ----
  const bool hovered = interactive && ImGui::IsItemHovered() && area.Contains(io.MousePos);
  if (interactive) {
    auto to_t = [&](double v, Scale s) { return Fwd(v, s); };
    double tx0 = to_t(st.x_min, ax.scale), tx1 = to_t(st.x_max, ax.scale);
    double ty0 = to_t(st.y_min, ay.scale), ty1 = to_t(st.y_max, ay.scale);
    double mx = tx0 + (io.MousePos.x - area.Min.x) / area.GetWidth() * (tx1 - tx0);
    double my = ty1 - (io.MousePos.y - area.Min.y) / area.GetHeight() * (ty1 - ty0);
    bool changed = false;
    if (hovered && io.MouseWheel != 0.0f) {
      double f = std::pow(0.85, io.MouseWheel);
      bool only_x = io.KeyShift, only_y = io.KeyCtrl;
      if (!only_y) { tx0 = mx + (tx0 - mx) * f; tx1 = mx + (tx1 - mx) * f; }
      if (!only_x) { ty0 = my + (ty0 - my) * f; ty1 = my + (ty1 - my) * f; }
      changed = true;
    }
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1.0f)) {
      double dx = -io.MouseDelta.x / area.GetWidth() * (tx1 - tx0);
      double dy = io.MouseDelta.y / area.GetHeight() * (ty1 - ty0);
      tx0 += dx; tx1 += dx; ty0 += dy; ty1 += dy;
      changed = true;
    }
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
      st.box_zooming = true;
      st.box_start = io.MousePos;
    }
    if (st.box_zooming) {
      ImVec2 a = st.box_start, b = io.MousePos;
      dl->AddRectFilled(ImMin(a, b), ImMax(a, b), IM_COL32(30, 120, 200, 40));
      dl->AddRect(ImMin(a, b), ImMax(a, b), IM_COL32(30, 120, 200, 200));
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        st.box_zooming = false;
        if (std::fabs(a.x - b.x) > 4 && std::fabs(a.y - b.y) > 4) {
          auto px_to_tx = [&](float px) { return tx0 + (px - area.Min.x) / area.GetWidth() * (tx1 - tx0); };
          auto px_to_ty = [&](float py) { return ty1 - (py - area.Min.y) / area.GetHeight() * (ty1 - ty0); };
          double nx0 = px_to_tx(std::min(a.x, b.x)), nx1 = px_to_tx(std::max(a.x, b.x));
          double ny0 = px_to_ty(std::max(a.y, b.y)), ny1 = px_to_ty(std::min(a.y, b.y));
          tx0 = nx0; tx1 = nx1; ty0 = ny0; ty1 = ny1;
          changed = true;
        }
      }
    }
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
      st.fitted = false;  // re-fit next frame
      if (g.link_x) g.link_x[0] = kNaN;
    }
    if (changed && tx1 - tx0 > 1e-12 && ty1 - ty0 > 1e-12 && std::fabs(tx0) < 300 && std::fabs(tx1) < 300) {
      st.x_min = Inv(tx0, ax.scale); st.x_max = Inv(tx1, ax.scale);
      st.y_min = Inv(ty0, ay.scale); st.y_max = Inv(ty1, ay.scale);
      if (g.link_x) { g.link_x[0] = st.x_min; g.link_x[1] = st.x_max; }
    }
  }

  // ---- frame, grid, ticks ----
  const ImU32 col_bg = IM_COL32(255, 255, 255, 255);
  const ImU32 col_grid = IM_COL32(0, 0, 0, 38);
  const ImU32 col_grid_minor = IM_COL32(0, 0, 0, 16);
  const ImU32 col_text = IM_COL32(20, 20, 20, 255);
  const ImU32 col_axis = IM_COL32(60, 60, 60, 255);
  dl->AddRectFilled(area.Min, area.Max, col_bg);
  std::vector<Tick> xt = ticks(0, st.x_min, st.x_max, area.GetWidth());
  for (const Tick& t : xt) {
    float px = info.DataToPixel(t.value, st.y_min).x;
    if (px < area.Min.x - 0.5f || px > area.Max.x + 0.5f) continue;
    dl->AddLine(ImVec2(px, area.Min.y), ImVec2(px, area.Max.y), t.major ? col_grid : col_grid_minor);
    dl->AddLine(ImVec2(px, area.Max.y), ImVec2(px, area.Max.y + (t.major ? 5.0f : 3.0f)), col_axis);
    if (!t.label.empty()) {
      ImVec2 ts = ImGui::CalcTextSize(t.label.c_str());
      dl->AddText(ImVec2(px - ts.x * 0.5f, area.Max.y + 6.0f), col_text, t.label.c_str());
    }
  }
  for (const Tick& t : yt) {
    float py = info.DataToPixel(st.x_min, t.value).y;
    if (py < area.Min.y - 0.5f || py > area.Max.y + 0.5f) continue;
    dl->AddLine(ImVec2(area.Min.x, py), ImVec2(area.Max.x, py), t.major ? col_grid : col_grid_minor);
    dl->AddLine(ImVec2(area.Min.x - (t.major ? 5.0f : 3.0f), py), ImVec2(area.Min.x, py), col_axis);
    if (!t.label.empty()) {
      ImVec2 ts = ImGui::CalcTextSize(t.label.c_str());
      dl->AddText(ImVec2(area.Min.x - 7.0f - ts.x, py - ts.y * 0.5f), col_text, t.label.c_str());
    }
  }
  if (show_title) {
    // Centred over the data area; a title wider than the plot's frame is cut with an ellipsis
    // (small multiples, e.g. mode shapes in a narrow tile, must not write over each other).
    ImVec2 ts = ImGui::CalcTextSize(g.title.c_str());
    const float y = g.frame.Min.y + font * 0.2f;
    if (ts.x <= g.frame.GetWidth()) {
      const float x = std::clamp(area.GetCenter().x - ts.x * 0.5f, g.frame.Min.x, g.frame.Max.x - ts.x);
      dl->AddText(ImVec2(x, y), col_text, g.title.c_str());
    } else {
      dl->PushClipRect(g.frame.Min, g.frame.Max, true);
      ImGui::RenderTextEllipsis(dl, ImVec2(g.frame.Min.x, y), ImVec2(g.frame.Max.x, y + ts.y), g.frame.Max.x,
                                g.frame.Max.x, g.title.c_str(), nullptr, &ts);
      dl->PopClipRect();
    }
  }
  if (!ax.label.empty()) {
    ImVec2 ts = ImGui::CalcTextSize(ax.label.c_str());
    dl->AddText(ImVec2(area.GetCenter().x - ts.x * 0.5f, area.Max.y + font * 1.45f), col_text, ax.label.c_str());
  }
  if (!ay.label.empty())
    AddTextVertical(dl, ImVec2(area.Min.x + 2.0f, area.Min.y + 2.0f),
                    ImVec2(g.frame.Min.x + font * 0.7f, area.GetCenter().y), col_text, ay.label.c_str());

  // ---- items, clipped to the data area ----
  dl->PushClipRect(area.Min, area.Max, true);
  std::vector<ImVec2> pts;
  for (const Item& it : g.items) {
    if (st.hidden[it.label]) continue;
    const ItemSpec& sp = it.spec;
    switch (it.kind) {
      case ItemKind::kShaded: {
        ImU32 fill = (it.color & 0x00FFFFFFu) | ((ImU32)(sp.fill_alpha * 255) << 24);
        for (int i = 1; i < it.n; ++i) {
          if (!Usable(it.x[i - 1], ax.scale) || !Usable(it.x[i], ax.scale) ||
              !Usable(it.y[i - 1], ay.scale) || !Usable(it.y[i], ay.scale) ||
              !Usable(it.y2[i - 1], ay.scale) || !Usable(it.y2[i], ay.scale))
            continue;
          dl->AddQuadFilled(info.DataToPixel(it.x[i - 1], it.y[i - 1]), info.DataToPixel(it.x[i - 1], it.y2[i - 1]),
                            info.DataToPixel(it.x[i], it.y2[i]), info.DataToPixel(it.x[i], it.y[i]), fill);
        }
        break;
      }
      case ItemKind::kVLines:
        for (int i = 0; i < it.n; ++i) {
          if (!Usable(it.x[i], ax.scale)) continue;
          float px = info.DataToPixel(it.x[i], st.y_min).x;
          AddDashedPolyline(dl, {ImVec2(px, area.Min.y), ImVec2(px, area.Max.y)}, it.color,
                            std::max(1.0f, sp.line_width * 0.75f), sp.style);
        }
        if (!it.notes.empty()) {
          std::vector<float> row_end;  // right end of the last note in each text row
          for (int i = 0; i < it.n; ++i) {
            if (it.notes[i].empty() || !Usable(it.x[i], ax.scale)) continue;
            const float px = info.DataToPixel(it.x[i], st.y_min).x + 3.0f;
            const float w = ImGui::CalcTextSize(it.notes[i].c_str()).x;
            size_t row = 0;
            while (row < row_end.size() && px < row_end[row] + 4.0f) ++row;
            if (row == row_end.size()) row_end.push_back(0.0f);
            row_end[row] = px + w;
            // At the bottom of the area (the legend avoids covering them, see LegendPlacement).
            dl->AddText(ImVec2(px, area.Max.y - font * (1.15f + row * 1.1f)), it.color, it.notes[i].c_str());
          }
        }
        break;
      case ItemKind::kBars:
        for (int i = 0; i < it.n; ++i) {
          if (!Usable(it.x[i], ax.scale) || !Usable(it.y[i], ay.scale)) continue;
          const double base = ay.scale == Scale::kLog10 ? st.y_min : 0.0;
          ImVec2 a = info.DataToPixel(it.x[i] - 0.5 * it.bar_width, base);
          ImVec2 b = info.DataToPixel(it.x[i] + 0.5 * it.bar_width, it.y[i]);
          dl->AddRectFilled(ImMin(a, b), ImMax(a, b), it.color);
        }
        break;
      case ItemKind::kHeatmap: {
        const double span = it.scale_max - it.scale_min;
        for (int i = 0; i < it.rows; ++i)
          for (int j = 0; j < it.cols; ++j) {
            const double v = it.y[(size_t)i * it.cols + j];
            const ImVec2 a = info.DataToPixel(j + 0.5, it.rows - i - 0.5);
            const ImVec2 b = info.DataToPixel(j + 1.5, it.rows - i + 0.5);
            const double t = span > 0 ? (v - it.scale_min) / span : 0.0;
            dl->AddRectFilled(ImMin(a, b), ImMax(a, b), std::isfinite(v) ? HeatmapColor(t) : IM_COL32(200, 200, 200, 255));
            if (!it.show_values || !std::isfinite(v)) continue;
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.2f", v);
            const ImVec2 ts = ImGui::CalcTextSize(buf);
            if (ts.x + 4 > std::fabs(b.x - a.x) || ts.y + 2 > std::fabs(b.y - a.y)) continue;
            const ImVec2 c((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
            dl->AddText(ImVec2(c.x - ts.x * 0.5f, c.y - ts.y * 0.5f),
                        t > 0.6 ? IM_COL32(20, 20, 20, 255) : IM_COL32(255, 255, 255, 255), buf);
          }
        break;
      }
      case ItemKind::kLine:
      case ItemKind::kScatter: {
        if (it.kind == ItemKind::kLine) {
          pts.clear();
          for (int i = 0; i < it.n; ++i) {
            if (!Usable(it.x[i], ax.scale) || !Usable(it.y[i], ay.scale)) {
              AddDashedPolyline(dl, pts, it.color, sp.line_width, sp.style);
              pts.clear();
              continue;
            }
            pts.push_back(info.DataToPixel(it.x[i], it.y[i]));
          }
          AddDashedPolyline(dl, pts, it.color, sp.line_width, sp.style);
        }
        if (sp.marker != Marker::kNone)
          for (int i = 0; i < it.n; ++i)
            if (Usable(it.x[i], ax.scale) && Usable(it.y[i], ay.scale))
              DrawMarker(dl, info.DataToPixel(it.x[i], it.y[i]), sp.marker, sp.marker_size, it.color);
        break;
      }
    }
  }

  // ---- hover read-out of the nearest point ----
  if (hovered && !st.box_zooming) {
    float best = 20.0f * 20.0f;
    const Item* best_item = nullptr;
    int best_i = -1;
    for (const Item& it : g.items) {
      if (st.hidden[it.label] || it.kind == ItemKind::kVLines || it.kind == ItemKind::kShaded) continue;
      for (int i = 0; i < it.n; ++i) {
        if (!Usable(it.x[i], ax.scale) || !Usable(it.y[i], ay.scale)) continue;
        ImVec2 p = info.DataToPixel(it.x[i], it.y[i]);
        float d = (p.x - io.MousePos.x) * (p.x - io.MousePos.x) + (p.y - io.MousePos.y) * (p.y - io.MousePos.y);
        if (d < best) { best = d; best_item = &it; best_i = i; }
      }
    }
    if (best_item) {
      ImVec2 p = info.DataToPixel(best_item->x[best_i], best_item->y[best_i]);
      dl->AddCircle(p, 5.0f, best_item->color, 12, 2.0f);
      // "<curve>: x = 41.239 rad/s, y = -180 deg", the units from the axis labels.
      const std::string name = best_item->display.empty() ? g.title : best_item->display;
      g_hover_text = (name.empty() ? std::string() : name + ": ") + "x = " +
                     detail::ReadoutValue(best_item->x[best_i], detail::AxisUnitText(ax.label, ax.unit), ax.unit) + ", y = " +
                     detail::ReadoutValue(best_item->y[best_i], detail::AxisUnitText(ay.label, ay.unit), ay.unit);
      ImGui::SetTooltip("%s", g_hover_text.c_str());
    }
  }
  dl->PopClipRect();
  dl->AddRect(area.Min, area.Max, col_axis);
  for (const Item& it : g.items) {
    if (it.kind != ItemKind::kHeatmap) continue;
    // Colour bar: the scale from scale_min (bottom) to scale_max (top), its ends labelled.
    const float x0 = area.Max.x + font * 0.5f, x1 = x0 + colorbar_w;
    constexpr int kSteps = 32;
    for (int k = 0; k < kSteps; ++k) {
      const float y0 = area.Max.y - (area.Max.y - area.Min.y) * (k + 1) / kSteps;
      const float y1 = area.Max.y - (area.Max.y - area.Min.y) * k / kSteps;
      dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), HeatmapColor((k + 0.5) / kSteps));
    }
    dl->AddRect(ImVec2(x0, area.Min.y), ImVec2(x1, area.Max.y), col_axis);
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%.3g", it.scale_min);
    std::snprintf(hi, sizeof hi, "%.3g", it.scale_max);
    dl->AddText(ImVec2(x1 + 3.0f, area.Max.y - font), col_text, lo);
    dl->AddText(ImVec2(x1 + 3.0f, area.Min.y), col_text, hi);
    break;
  }

  // ---- legend (inside, in the corner covering the least data); click an entry to hide/show its item ----
  if (g.legend && !(g.flags & kPlotFlags_NoLegend)) {
    std::vector<const Item*> entries;
    for (const Item& it : g.items)
      if (!it.display.empty()) entries.push_back(&it);
    if (!entries.empty()) {
      float w = 0.0f;
      for (const Item* it : entries) w = std::max(w, ImGui::CalcTextSize(it->display.c_str()).x);
      const float row = font * 1.25f, swatch = font * 1.6f, pad = font * 0.4f;
      // The corner where the box hides the fewest drawn points: the samples of every visible
      // curve (segments subdivided every few pixels) and the marker-line notes at the bottom.
      std::vector<ImVec2> drawn;
      for (const Item& it : g.items) {
        if (st.hidden[it.label]) continue;
        if (it.kind == ItemKind::kVLines) {
          for (int i = 0; i < it.n; ++i) {
            if (it.notes.empty() || it.notes[i].empty() || !Usable(it.x[i], ax.scale)) continue;
            const float px = info.DataToPixel(it.x[i], st.y_min).x;
            const float tw = ImGui::CalcTextSize(it.notes[i].c_str()).x;
            for (float dx = 0; dx <= tw; dx += 3.0f)  // a note weighs as much as its text is long
              drawn.push_back(ImVec2(px + 3.0f + dx, area.Max.y - font * 0.6f));
          }
          continue;
        }
        if (it.kind == ItemKind::kHeatmap || !it.y) continue;
        ImVec2 prev;
        bool have_prev = false;
        for (int i = 0; i < it.n; ++i) {
          if (!Usable(it.x[i], ax.scale) || !Usable(it.y[i], ay.scale)) { have_prev = false; continue; }
          const ImVec2 q = info.DataToPixel(it.x[i], it.y[i]);
          if (have_prev && it.kind == ItemKind::kLine) {
            const float len = std::hypot(q.x - prev.x, q.y - prev.y);
            const int steps = std::min(200, (int)(len / 4.0f));
            for (int k = 1; k < steps; ++k)
              drawn.push_back(ImVec2(prev.x + (q.x - prev.x) * k / steps, prev.y + (q.y - prev.y) * k / steps));
          }
          drawn.push_back(q);
          prev = q;
          have_prev = true;
        }
      }
      // Entries that do not fit the area's height go into further columns (11 overlaid
      // responses in a short panel stay readable instead of running off the area).
      const size_t per_col = std::max<size_t>(1, (size_t)((area.GetHeight() - 3 * pad) / row));
      const size_t ncols = (entries.size() + per_col - 1) / per_col;
      const size_t nrows = (entries.size() + ncols - 1) / ncols;
      const float col_w = w + swatch + 3 * pad;
      const ImVec2 box(col_w * ncols, row * nrows + pad);
      const ImRect placed = LegendPlacement(area, box, pad, drawn);
      ImVec2 bmin = placed.Min, bmax = placed.Max;
      dl->AddRectFilled(bmin, bmax, IM_COL32(255, 255, 255, 225));
      dl->AddRect(bmin, bmax, IM_COL32(0, 0, 0, 80));
      for (size_t k = 0; k < entries.size(); ++k) {
        const Item* it = entries[k];
        bool hidden = st.hidden[it->label];
        const float y = bmin.y + pad + row * (k % nrows + 0.5f), x0 = bmin.x + col_w * (k / nrows);
        ImVec2 a(x0 + pad, y), b(x0 + pad + swatch, y);
        ImU32 c = hidden ? IM_COL32(180, 180, 180, 255) : it->color;
        if (it->kind == ItemKind::kBars || it->kind == ItemKind::kHeatmap) {
          dl->AddRectFilled(ImVec2(a.x, y - row * 0.3f), ImVec2(b.x, y + row * 0.3f),
                            it->kind == ItemKind::kHeatmap ? HeatmapColor(0.5) : c);
        } else if (it->kind == ItemKind::kShaded) {
          dl->AddRectFilled(ImVec2(a.x, y - row * 0.3f), ImVec2(b.x, y + row * 0.3f),
                            (c & 0x00FFFFFFu) | ((ImU32)(it->spec.fill_alpha * 255) << 24));
        } else if (it->kind == ItemKind::kScatter) {
          DrawMarker(dl, ImVec2((a.x + b.x) * 0.5f, y), it->spec.marker, it->spec.marker_size, c);
        } else {
          AddDashedPolyline(dl, {a, b}, c, it->spec.line_width, it->spec.style);
          if (it->spec.marker != Marker::kNone)
            DrawMarker(dl, ImVec2((a.x + b.x) * 0.5f, y), it->spec.marker, it->spec.marker_size, c);
        }
        dl->AddText(ImVec2(b.x + pad, y - font * 0.5f), hidden ? IM_COL32(150, 150, 150, 255) : col_text,
                    it->display.c_str());
        ImRect hit(ImVec2(x0, y - row * 0.5f), ImVec2(x0 + col_w, y + row * 0.5f));
        if (interactive && hit.Contains(io.MousePos) && ImGui::IsMouseClicked(ImGuiMouseButton_Left))
          st.hidden[it->label] = !hidden;
      }
    }
  }
  g_frame_plots.push_back(info);
  g.items.clear();
}

}  // namespace ew::plot
