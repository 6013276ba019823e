#include "structure_editor.h"

#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/input_error.h"
#include "mechanism/mechanism.h"
#include "io/model_edits.h"
#include "structure/structure_json.h"
#include "study/study.h"
#include "widget_sizes.h"

namespace ew::ui {

namespace {

const ImVec4 kErrorColor(0.8f, 0.1f, 0.1f, 1.0f);
const ImVec4 kOkColor(0.1f, 0.5f, 0.1f, 1.0f);
constexpr ImU32 kSolidFill = IM_COL32(205, 214, 228, 255);
constexpr ImU32 kGridLine = IM_COL32(120, 135, 160, 110);
constexpr ImU32 kEdge = IM_COL32(40, 50, 70, 255);
constexpr ImU32 kActuator = IM_COL32(214, 39, 40, 255);  // figure 6-1: red dot
constexpr ImU32 kSensor = IM_COL32(44, 160, 44, 255);    // figure 6-1: green dot
constexpr ImU32 kSpring = IM_COL32(60, 60, 60, 255);
constexpr ImU32 kHighlight = IM_COL32(255, 127, 14, 255);
constexpr ImU32 kErrorMark = IM_COL32(204, 26, 26, 255);  // a node the project would refuse

// A heading over a group of fields (ImGui 1.86 has no SeparatorText).
void Section(const char* title) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.25f, 0.3f, 0.45f, 1.0f), "%s", title);
  ImGui::Separator();
}

// Members of a working copy that may hold anything the user typed: the fallback unless the
// member has the expected type (nlohmann's value() would throw on a type mismatch).
double Dbl(const io::Json& o, const char* key, double fallback) {
  return o.is_object() && o.contains(key) && o[key].is_number() ? o[key].get<double>() : fallback;
}
int Int(const io::Json& o, const char* key, int fallback) {
  return o.is_object() && o.contains(key) && o[key].is_number_integer() ? o[key].get<int>() : fallback;
}
std::string Str(const io::Json& o, const char* key, const std::string& fallback) {
  return o.is_object() && o.contains(key) && o[key].is_string() ? o[key].get<std::string>() : fallback;
}
io::Json Member(const io::Json& o, const char* key) { return o.is_object() && o.contains(key) ? o[key] : io::Json(); }

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The model without empty arrays and objects: the forms create empty lists to show (dampers,
// parameters), which do not make a model different from the project's.
io::Json Normalized(const io::Json& j) {
  if (j.is_object()) {
    io::Json out = io::Json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      io::Json v = Normalized(it.value());
      if ((v.is_array() || v.is_object()) && v.empty()) continue;
      out[it.key()] = std::move(v);
    }
    return out;
  }
  if (j.is_array()) {
    io::Json out = io::Json::array();
    for (const auto& v : j) out.push_back(Normalized(v));
    return out;
  }
  return j;
}
bool SameModel(const io::Json& a, const io::Json& b) { return Normalized(a) == Normalized(b); }

// An equal-scale map fitted into a rectangle.
struct Canvas : DrawingMap {
  static Canvas Fit(ImVec2 min, ImVec2 max, double xa, double xb, double ya, double yb, float margin) {
    Canvas c;
    c.min = min;
    c.max = max;
    const double w = std::max(1e-12, xb - xa), h = std::max(1e-12, yb - ya);
    const double sw = (max.x - min.x - 2 * margin) / w, sh = (max.y - min.y - 2 * margin) / h;
    c.scale = std::max(1e-9, std::min(sw, sh));
    // Centre the drawing.
    c.x0 = xa - ((max.x - min.x) / c.scale - w) * 0.5;
    c.y0 = ya - ((max.y - min.y) / c.scale - h) * 0.5;
    return c;
  }
  ImVec2 P(double x, double y) const { return ToScreen(x, y); }
};

void Zigzag(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 col, float amp) {
  const float len = std::hypot(b.x - a.x, b.y - a.y);
  if (len < 1e-3f) return;
  const ImVec2 t((b.x - a.x) / len, (b.y - a.y) / len), n(-t.y, t.x);
  constexpr int kTeeth = 8;
  std::vector<ImVec2> pts;
  const float lead = 0.15f * len;
  pts.push_back(a);
  pts.push_back(ImVec2(a.x + t.x * lead, a.y + t.y * lead));
  for (int k = 0; k < kTeeth; ++k) {
    const float s = lead + (len - 2 * lead) * (k + 0.5f) / kTeeth, o = (k % 2 ? -amp : amp);
    pts.push_back(ImVec2(a.x + t.x * s + n.x * o, a.y + t.y * s + n.y * o));
  }
  pts.push_back(ImVec2(b.x - t.x * lead, b.y - t.y * lead));
  pts.push_back(b);
  dl->AddPolyline(pts.data(), (int)pts.size(), col, ImDrawFlags_None, 1.5f);
}

// A dashpot: a line with a cup in its middle.
void Dashpot(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 col, float w) {
  const float len = std::hypot(b.x - a.x, b.y - a.y);
  if (len < 1e-3f) return;
  const ImVec2 t((b.x - a.x) / len, (b.y - a.y) / len), n(-t.y, t.x);
  const ImVec2 m0(a.x + t.x * len * 0.4f, a.y + t.y * len * 0.4f), m1(a.x + t.x * len * 0.6f, a.y + t.y * len * 0.6f);
  dl->AddLine(a, m1, col, 1.5f);
  dl->AddLine(ImVec2(m1.x + n.x * w * 0.6f, m1.y + n.y * w * 0.6f),
              ImVec2(m1.x - n.x * w * 0.6f, m1.y - n.y * w * 0.6f), col, 1.5f);
  const ImVec2 c0(m0.x + n.x * w, m0.y + n.y * w), c1(m0.x - n.x * w, m0.y - n.y * w);
  const ImVec2 e0(c0.x + t.x * len * 0.3f, c0.y + t.y * len * 0.3f),
      e1(c1.x + t.x * len * 0.3f, c1.y + t.y * len * 0.3f);
  dl->AddLine(e0, c0, col, 1.5f);
  dl->AddLine(c0, c1, col, 1.5f);
  dl->AddLine(c1, e1, col, 1.5f);
  dl->AddLine(ImVec2(m0.x + t.x * len * 0.3f, m0.y + t.y * len * 0.3f), b, col, 1.5f);
}

void Ground(ImDrawList* dl, ImVec2 p, float w) {
  dl->AddLine(ImVec2(p.x - w, p.y), ImVec2(p.x + w, p.y), kEdge, 2.0f);
  for (int k = 0; k < 5; ++k) {
    const float x = p.x - w + (2 * w) * (k + 0.5f) / 5;
    dl->AddLine(ImVec2(x, p.y), ImVec2(x - 5, p.y + 6), kEdge, 1.0f);
  }
}

void Arrow(ImDrawList* dl, ImVec2 from, ImVec2 to, ImU32 col) {
  dl->AddLine(from, to, col, 2.0f);
  const float len = std::hypot(to.x - from.x, to.y - from.y);
  if (len < 1) return;
  const ImVec2 t((to.x - from.x) / len, (to.y - from.y) / len), n(-t.y, t.x);
  dl->AddTriangleFilled(to, ImVec2(to.x - t.x * 9 + n.x * 5, to.y - t.y * 9 + n.y * 5),
                        ImVec2(to.x - t.x * 9 - n.x * 5, to.y - t.y * 9 - n.y * 5), col);
}

// The text of a value that is a number or a parameter name.
std::string ValueText(const io::Json& v) {
  if (v.is_number()) return Num(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.is_null() ? "" : v.dump();
}

// "1.34" -> number, "m" -> string (a parameter name), as the JSON schema has it.
io::Json ParseValueText(const std::string& text) {
  const char* s = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  while (end && *end == ' ') ++end;
  if (end != s && end && *end == '\0') return v;
  return text;
}

// "900, 700, -2000" -> [900, 700, -2000]; anything else stays text for the parser to reject.
io::Json ParseNumberList(const std::string& text) {
  io::Json out = io::Json::array();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    io::Json v = ParseValueText(item);
    if (!v.is_number()) return text;
    out.push_back(v);
  }
  return out;
}

std::string NumberListText(const io::Json& v) {
  if (!v.is_array()) return ValueText(v);
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + ValueText(v[i]);
  return s;
}

std::string Index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

// Position of lumped mass i in the drawing: its "position", or (i, 0).
ImVec2 MassPosition(const io::Json& masses, size_t i) {
  const io::Json& m = masses[i];
  if (m.contains("position") && m["position"].is_array() && m["position"].size() == 2 && m["position"][0].is_number() &&
      m["position"][1].is_number())
    return ImVec2(m["position"][0].get<float>(), m["position"][1].get<float>());
  return ImVec2((float)i, 0.0f);
}

// The drawing area of an editor: an invisible button over the rest of the window (at least
// 120 × 100 px), clipped to it; the caller draws into `dl` and pops the clip rectangle.
struct CanvasArea {
  ImVec2 a, b, size;
  bool hovered = false, clicked = false;
  ImDrawList* dl = nullptr;
};

// The form beside the drawing when the window is wide enough for both, else above it (a tile of
// the workbench's right column is narrow): the form gets 60 % of the height, the drawing the rest.
struct FormSplit {
  bool stacked = false;
  ImVec2 form;  // the size of the form's child window
};

FormSplit SplitForm(float form_w) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float min_drawing_w = 260.0f * std::max(1.0f, ImGui::GetFontSize() / 15.0f);
  if (avail.x >= form_w + min_drawing_w) return {false, ImVec2(form_w, 0)};
  return {true, ImVec2(0, std::floor(avail.y * 0.6f))};
}

CanvasArea BeginCanvasArea(const char* id) {
  CanvasArea c;
  c.a = ImGui::GetCursorScreenPos();
  c.size = ImGui::GetContentRegionAvail();
  c.size.x = std::max(c.size.x, 120.0f);
  c.size.y = std::max(c.size.y, 100.0f);
  ImGui::InvisibleButton(id, c.size);
  c.hovered = ImGui::IsItemHovered();
  c.clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  c.dl = ImGui::GetWindowDrawList();
  c.b = ImVec2(c.a.x + c.size.x, c.a.y + c.size.y);
  c.dl->PushClipRect(c.a, c.b, true);
  return c;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Working copy

void StructureEditor::Sync(const io::Project& project) {
  const io::Json& current = project.document.contains("model") ? project.document["model"] : io::Json();
  if (have_model_ && current == synced_) return;
  // The project changed outside the editor (opened, JSON editor): start from it.
  model_ = synced_ = current;
  have_model_ = true;
  error_.clear();
  error_path_.clear();
  apply_error_.clear();
  pending_ = false;
  have_block_ = false;
  selected_ = dragging_ = -1;
}

// An edit validates what it changed: the model, parsed by the project's own parser inside the
// project's header without its studies, so that every message about the model is the one the
// whole project gives (the model is read before the studies) and no study's settings validator
// runs per keystroke. What a study says about the new model (say, a parameter it varies that is
// gone) comes when the whole project is validated, on apply (ApplyNow), and shows in the same
// place ("Not applied: ...").
void StructureEditor::Validate() {
  io::Json doc = io::Json::object();
  for (const char* key : {"eigenwork", "name"})
    if (project_->document.contains(key)) doc[key] = project_->document[key];
  doc["model"] = model_;
  try {
    ew::ParseProject(doc.dump(), "structure editor");
    error_.clear();
    error_path_.clear();
  } catch (const InputError& e) {
    error_ = e.what();
    error_path_ = e.path();
  } catch (const std::exception& e) {
    error_ = e.what();
    error_path_.clear();
  }
}

void StructureEditor::Edited(bool finished) {
  Validate();
  pending_ = !SameModel(model_, synced_);
  if (!pending_) apply_error_.clear();  // back at the project's model: no failed apply stands
  if (finished && auto_apply_ && error_.empty() && pending_) ApplyNow();
}

void StructureEditor::ApplyNow() {
  if (!error_.empty() || !apply_ || !project_) return;
  io::Json doc = project_->document;
  doc["model"] = model_;
  apply_error_ = (*apply_)(io::PrettyJson(doc));
  if (apply_error_.empty()) {
    synced_ = model_;
    pending_ = false;
  }
}

void StructureEditor::ApplyPending(const io::Project* project, const ApplyFn& apply) {
  if (!project || !have_model_ || !auto_apply_ || !pending_ || !error_.empty()) return;
  // Only onto the model the edits started from (not onto a project opened since).
  if (!project->document.contains("model") || project->document["model"] != synced_) return;
  project_ = project;
  apply_ = &apply;
  ApplyNow();
  apply_ = nullptr;
}

bool StructureEditor::FieldRect(const std::string& path, ImVec2* min, ImVec2* max) const {
  auto it = field_rects_.find(path);
  if (it == field_rects_.end()) return false;
  *min = it->second.first;
  *max = it->second.second;
  return true;
}

bool StructureEditor::HasError(const std::string& path) const {
  if (error_path_.empty() || error_path_.compare(0, path.size(), path) != 0) return false;
  return error_path_.size() == path.size() || error_path_[path.size()] == '.' || error_path_[path.size()] == '[';
}

// The message of the field in error, once per frame: full width under the field, or in a table
// in a row of its own under the current row, across the whole table (1.86 tables have no cells
// that span columns: the row's height is reserved here and the text drawn by EndTable, outside
// the table's per-column clipping).
void StructureEditor::FieldError(const std::string& path) {
  if (message_shown_ || !HasError(path)) return;
  // The message without the path prefix (it is the field right above).
  std::string msg = error_;
  if (msg.compare(0, error_path_.size() + 2, error_path_ + ": ") == 0) msg = msg.substr(error_path_.size() + 2);
  message_shown_ = true;
  if (ImGuiTable* table = ImGui::GetCurrentTable()) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float wrap = std::max(1.0f, table->WorkRect.Max.x - at.x);
    const ImVec2 size = ImGui::CalcTextSize(msg.c_str(), nullptr, false, wrap);
    ImGui::Dummy(ImVec2(1.0f, size.y));  // the row's height, no column width
    row_message_ = {msg, at, wrap};
    message_rect_ = {at, ImVec2(at.x + size.x, at.y + size.y)};
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
  ImGui::PushTextWrapPos(0.0f);  // at the edge of the form
  ImGui::TextWrapped("%s", msg.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
  message_rect_ = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
}

void StructureEditor::EndTable() {
  ImGui::EndTable();
  if (row_message_.text.empty()) return;
  ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), row_message_.at,
                                      ImGui::GetColorU32(kErrorColor), row_message_.text.c_str(), nullptr,
                                      row_message_.wrap);
  row_message_ = {};
}

bool StructureEditor::MessageRect(ImVec2* min, ImVec2* max) const {
  if (!message_shown_) return false;
  *min = message_rect_.first;
  *max = message_rect_.second;
  return true;
}

void StructureEditor::StatusBar() {
  // The model's own error first; else why the whole project refused it when it was applied.
  const std::string& reason = error_.empty() ? apply_error_ : error_;
  if (!reason.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("Not applied: %s", reason.c_str());
    ImGui::PopStyleColor();
  } else if (pending_) {
    ImGui::TextColored(ImVec4(0.7f, 0.45f, 0.0f, 1), "Valid edits, not applied yet.");
  } else {
    ImGui::TextColored(kOkColor, "The project has these values.");
  }
  ImGui::Checkbox("apply valid edits when a field is left", &auto_apply_);
  ImGui::SameLine();
  ImGui::BeginDisabled(!pending_ || !error_.empty());
  if (ImGui::Button("Apply")) ApplyNow();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(SameModel(model_, synced_));
  if (ImGui::Button("Revert")) {
    model_ = synced_;
    Edited(false);
  }
  ImGui::EndDisabled();
  ImGui::Separator();
}

bool StructureEditor::Number(const char* label, const std::string& path, io::Json& obj, const char* key,
                             double fallback, const char* format, float width) {
  double v = obj.contains(key) && obj[key].is_number() ? obj[key].get<double>() : fallback;
  const bool bad = HasError(path);
  if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(1.0f, 0.82f, 0.82f, 1.0f));
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::InputDouble(label, &v, 0.0, 0.0, format);
  field_rects_[path] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (bad) ImGui::PopStyleColor();
  if (changed) {
    obj[key] = v;
    Edited(false);
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
  if (!ImGui::GetCurrentTable()) FieldError(path);  // in a table cell: under the row (its caller)
  return changed;
}

bool StructureEditor::Integer(const char* label, const std::string& path, io::Json& obj, const char* key, int fallback,
                              int step) {
  int v = obj.contains(key) && obj[key].is_number_integer() ? obj[key].get<int>() : fallback;
  const bool bad = HasError(path);
  if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(1.0f, 0.82f, 0.82f, 1.0f));
  ImGui::SetNextItemWidth(110);
  const bool changed = ImGui::InputInt(label, &v, step, step * 10);
  field_rects_[path] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (bad) ImGui::PopStyleColor();
  if (changed) {
    obj[key] = v;
    Edited(false);
    if (!ImGui::IsItemActive()) Edited(true);  // the +/- buttons: a finished edit
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
  if (!ImGui::GetCurrentTable()) FieldError(path);  // in a table cell: under the row (its caller)
  return changed;
}

bool StructureEditor::NumberOrName(const char* label, const std::string& path, io::Json& obj, const char* key) {
  // While the field is being typed in, its text lives here ("1." must not become 1).
  static std::map<ImGuiID, std::string> buffers;
  const ImGuiID id = ImGui::GetID(label);
  std::string& text = buffers[id];
  if (ImGui::GetActiveID() != id) text = ValueText(obj.contains(key) ? obj[key] : io::Json());
  const bool bad = HasError(path);
  if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(1.0f, 0.82f, 0.82f, 1.0f));
  ImGui::SetNextItemWidth(-FLT_MIN);
  const bool changed = ImGui::InputText(label, &text);
  field_rects_[path] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  if (bad) ImGui::PopStyleColor();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a number, or the name of a parameter");
  if (changed) {
    obj[key] = ParseValueText(text);
    Edited(false);
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
  return changed;
}

// ---------------------------------------------------------------------------------------------
// Window

void StructureEditor::Draw(const io::Project* project, bool* open, const ViewPlacement& placement,
                           const ApplyFn& apply) {
  ImGui::SetNextWindowPos(placement.pos, placement.cond);
  ImGui::SetNextWindowSize(placement.size, placement.cond);
  if (!ImGui::Begin("Structure editor", open)) {
    ImGui::End();
    return;
  }
  project_ = project;
  apply_ = &apply;
  fixed_layout_ = placement.fixed_layout;
  message_shown_ = false;
  hint_.clear();
  if (!project || !project->model.IsStructural()) {
    ImGui::TextDisabled(project ? "The model is not a structure (lumped, beam, block_with_hole or mechanism): edit it in the "
                                  "Project panel's JSON editor."
                                : "No project open.");
    have_model_ = false;
    ImGui::End();
    return;
  }
  Sync(*project);
  StatusBar();
  const std::optional<ModelKind> kind = ParseModelKind(Str(model_, "type", ""));
  if (kind == ModelKind::kBlockWithHole)
    BlockEditor();
  else if (kind == ModelKind::kLumped)
    LumpedEditor();
  else if (kind == ModelKind::kBeam)
    BeamEditor();
  else if (kind == ModelKind::kMechanism)
    MechanismEditor();
  ImGui::End();
  apply_ = nullptr;
}

// ---------------------------------------------------------------------------------------------
// Block with a hole

void StructureEditor::BlockEditor() {
  io::Json& b = model_["block"];
  if (!b.is_object()) b = io::Json::object();
  const std::string p = "model.block";
  // The preview shows the working copy when it is a valid block, else the last valid one.
  try {
    last_block_ = structure::ParseBlockWithHole(io::JsonReader(b, p));
    have_block_ = true;
  } catch (const std::exception&) {
  }
  const structure::BlockWithHoleSpec d;  // Table 6-1 defaults

  const float form_w = 330.0f * std::max(1.0f, ImGui::GetFontSize() / 15.0f);
  const FormSplit split = SplitForm(form_w);
  ImGui::BeginChild("##block_form", split.form, false);
  Section("Geometry");
  Number("Lx [m]", p + ".Lx", b, "Lx", d.Lx);
  Number("Ly [m]", p + ".Ly", b, "Ly", d.Ly);
  Number("depth [m]", p + ".depth", b, "depth", d.depth);
  Section("Hole (centred)");
  const int nx = b.contains("nx") && b["nx"].is_number_integer() ? b["nx"].get<int>() : d.nx;
  const int ny = b.contains("ny") && b["ny"].is_number_integer() ? b["ny"].get<int>() : d.ny;
  auto hole = [&](const char* label, const char* key, double fallback, int n) {
    const double rs = n > 1 ? 200.0 / (n - 1) : 0.0;  // eq. (6-6)
    ImGui::PushID(key);
    double v = b.contains(key) && b[key].is_number() ? b[key].get<double>() : fallback;
    if (ImGui::SmallButton("-")) {
      b[key] = std::max(0.0, std::round((v - rs) / rs) * rs);
      Edited(true);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("+")) {
      b[key] = std::round((v + rs) / rs) * rs;
      Edited(true);
    }
    ImGui::SameLine();
    ImGui::PopID();
    Number(label, p + "." + key, b, key, fallback, "%.6g", 90.0f);
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "Multiples of %.4g %% fall on the grid (thesis A eq. (6-3)-(6-6): 200 / (n - 1));\n"
          "-/+ step by that much.",
          rs);
  };
  hole("Hx [% of Lx]", "Hx_percent", d.Hx_percent, nx);
  hole("Hy [% of Ly]", "Hy_percent", d.Hy_percent, ny);
  Section("Mesh (odd numbers of nodes)");
  Integer("nx", p + ".nx", b, "nx", d.nx, 2);
  Integer("ny", p + ".ny", b, "ny", d.ny, 2);
  Section("Material");
  struct Preset {
    const char* name;
    double E, nu, rho;
  };
  static const Preset kPresets[] = {{"steel (thesis A Table 6-1)", 210e9, 0.33, 7000}, {"aluminium", 70e9, 0.33, 2700}};
  const double E = Dbl(b, "E", d.material.E), nu = Dbl(b, "nu", d.material.nu), rho = Dbl(b, "rho", d.material.rho);
  const char* current = "custom";
  for (const auto& pr : kPresets)
    if (pr.E == E && pr.nu == nu && pr.rho == rho) current = pr.name;
  ImGui::SetNextItemWidth(ComboWidth({kPresets[0].name, kPresets[1].name, "custom"}));
  if (ImGui::BeginCombo("##material", current)) {
    for (const auto& pr : kPresets)
      if (ImGui::Selectable(pr.name, current == pr.name)) {
        b["E"] = pr.E;
        b["nu"] = pr.nu;
        b["rho"] = pr.rho;
        Edited(true);
      }
    ImGui::EndCombo();
  }
  Number("E [Pa]", p + ".E", b, "E", d.material.E, "%.4g");
  Number("nu", p + ".nu", b, "nu", d.material.nu, "%.4g");
  Number("rho [kg/m3]", p + ".rho", b, "rho", d.material.rho, "%.6g");
  Section("Actuator (force in x) and sensor (u)");
  static const char* kSensors[] = {"top_right", "right_edge", "node"};
  static const char* kSensorText[] = {"top-right corner (figure 6-1)", "right edge at a height (figure 6-8)",
                                      "a node picked on the preview"};
  const std::string sensor = Str(b, "sensor", "top_right");
  int si = sensor == "right_edge" ? 1 : sensor == "node" ? 2 : 0;
  ImGui::SetNextItemWidth(ComboWidth(kSensorText, 3));
  if (ImGui::Combo("sensor", &si, kSensorText, 3)) {
    b["sensor"] = kSensors[si];
    if (si != 1) b.erase("sensor_height");
    if (si != 2) b.erase("sensor_at");
    if (si == 1 && !b.contains("sensor_height")) b["sensor_height"] = d.sensor_height;
    if (si == 2 && !b.contains("sensor_at") && have_block_) {
      const structure::BlockGrid g = structure::BlockWithHoleGrid(last_block_);
      const Eigen::Vector2d at = g.NodePosition(g.sensor_node);
      io::SetBlockSensorAt(model_, at.x(), at.y());
    }
    Edited(true);
  }
  FieldError(p + ".sensor");
  if (si == 1) Number("sensor height [m]", p + ".sensor_height", b, "sensor_height", d.sensor_height);
  if (si == 2) {
    ImGui::Text("sensor at %s", b.contains("sensor_at") ? b["sensor_at"].dump().c_str() : "?");
    FieldError(p + ".sensor_at");
  }
  ImGui::Text("actuator at %s",
              b.contains("actuator_at") ? b["actuator_at"].dump().c_str() : "the middle of the left edge (figure 6-1)");
  if (b.contains("actuator_at")) {
    ImGui::SameLine();
    if (ImGui::SmallButton("default")) {
      b.erase("actuator_at");
      Edited(true);
    }
  }
  FieldError(p + ".actuator_at");
  ImGui::TextDisabled("Pick on the preview:");
  ImGui::SameLine();
  ImGui::RadioButton("actuator", &pick_role_, 0);
  ImGui::SameLine();
  ImGui::RadioButton("sensor", &pick_role_, 1);
  if (have_block_) {
    const structure::BlockGrid g = structure::BlockWithHoleGrid(last_block_);
    const long solid = (long)(g.nx - 1) * (g.ny - 1) - (long)(g.hole_i1 - g.hole_i0) * (g.hole_j1 - g.hole_j0);
    const double mass = last_block_.material.rho * last_block_.depth * g.dx * g.dy * solid;
    Section("Model");
    ImGui::Text("%d x %d nodes, %ld solid elements of %.4g x %.4g mm", g.nx, g.ny, solid, g.dx * 1e3, g.dy * 1e3);
    ImGui::Text("mass %.6g kg, about %ld dofs", mass, 2L * g.nx * g.ny);
  }
  ImGui::EndChild();
  if (!split.stacked) ImGui::SameLine();
  ImGui::BeginChild("##block_preview", ImVec2(0, 0), true);
  if (have_block_)
    BlockPreview(last_block_, ImGui::GetContentRegionAvail());
  else
    ImGui::TextDisabled("No valid block yet: fix the fields on the left.");
  ImGui::EndChild();
}

void StructureEditor::BlockPreview(const structure::BlockWithHoleSpec& spec, ImVec2 size) {
  const structure::BlockGrid g = structure::BlockWithHoleGrid(spec);
  const bool stale = !error_.empty() && HasError("model.block");
  ImGui::TextDisabled(
      "%s", stale ? "Preview of the last valid values." : "Click a node to place the actuator or the sensor.");
  const CanvasArea area = BeginCanvasArea("##block_canvas");
  size = area.size;
  const ImVec2 a = area.a, b = area.b;
  const bool hovered = area.hovered;
  const bool clicked = area.clicked;
  ImDrawList* dl = area.dl;
  const Canvas c = Canvas::Fit(a, b, 0, spec.Lx, 0, spec.Ly, 28.0f);
  drawing_ = c;
  const double hx0 = g.hole_i0 * g.dx, hx1 = g.hole_i1 * g.dx, hy0 = g.hole_j0 * g.dy, hy1 = g.hole_j1 * g.dy;
  const bool has_hole = g.hole_i1 > g.hole_i0 && g.hole_j1 > g.hole_j0;
  dl->AddRectFilled(c.P(0, spec.Ly), c.P(spec.Lx, 0), kSolidFill);
  if (has_hole) dl->AddRectFilled(c.P(hx0, hy1), c.P(hx1, hy0), IM_COL32(255, 255, 255, 255));
  // A coarse preview of a large mesh: every k-th grid line (the hole edges are drawn exactly).
  const int kx = std::max(1, (g.nx - 1 + 79) / 80), ky = std::max(1, (g.ny - 1 + 79) / 80);
  for (int i = 0; i < g.nx; i += kx) {
    const double x = i * g.dx;
    if (has_hole && i > g.hole_i0 && i < g.hole_i1) {
      dl->AddLine(c.P(x, 0), c.P(x, hy0), kGridLine);
      dl->AddLine(c.P(x, hy1), c.P(x, spec.Ly), kGridLine);
    } else {
      dl->AddLine(c.P(x, 0), c.P(x, spec.Ly), kGridLine);
    }
  }
  for (int j = 0; j < g.ny; j += ky) {
    const double y = j * g.dy;
    if (has_hole && j > g.hole_j0 && j < g.hole_j1) {
      dl->AddLine(c.P(0, y), c.P(hx0, y), kGridLine);
      dl->AddLine(c.P(hx1, y), c.P(spec.Lx, y), kGridLine);
    } else {
      dl->AddLine(c.P(0, y), c.P(spec.Lx, y), kGridLine);
    }
  }
  dl->AddRect(c.P(0, spec.Ly), c.P(spec.Lx, 0), kEdge, 0.0f, 0, 2.0f);
  field_rects_["model.block"] = {c.P(0, spec.Ly), c.P(spec.Lx, 0)};  // the block's picture
  if (has_hole) dl->AddRect(c.P(hx0, hy1), c.P(hx1, hy0), kEdge, 0.0f, 0, 2.0f);
  // Rollers on the bottom nodes (figure 6-1's triangles): v = 0, x free.
  const int kr = std::max(1, (g.nx - 1) / 20);
  for (int i = 0; i < g.nx; i += kr) {
    const ImVec2 q = c.P(i * g.dx, 0);
    dl->AddTriangle(q, ImVec2(q.x - 5, q.y + 8), ImVec2(q.x + 5, q.y + 8), kEdge, 1.0f);
  }
  const ImVec2 act = c.P(g.NodePosition(g.actuator_node).x(), g.NodePosition(g.actuator_node).y());
  const ImVec2 sen = c.P(g.NodePosition(g.sensor_node).x(), g.NodePosition(g.sensor_node).y());
  Arrow(dl, ImVec2(act.x - 26, act.y), ImVec2(act.x - 5, act.y), kActuator);
  dl->AddCircleFilled(act, 5.0f, kActuator);
  dl->AddCircleFilled(sen, 5.0f, kSensor);
  if (kx > 1 || ky > 1) {
    char note[96];
    std::snprintf(note, sizeof note, "every %d-th / %d-th grid line of %d x %d nodes", kx, ky, g.nx, g.ny);
    dl->AddText(ImVec2(a.x + 4, b.y - ImGui::GetFontSize() - 2), IM_COL32(90, 90, 90, 255), note);
  }
  if (hovered) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const int n = g.NearestSolidNode(c.X(m.x), c.Y(m.y));
    if (n >= 0) {
      const Eigen::Vector2d at = g.NodePosition(n);
      auto place = [&](io::Json& model) {
        if (pick_role_ == 0)
          io::SetBlockActuatorAt(model, at.x(), at.y());
        else
          io::SetBlockSensorAt(model, at.x(), at.y());
      };
      // Whether the project's studies would take the click, asked before it (cached per node).
      std::string refusal;
      if (error_.empty() && project_) {
        io::Json candidate = model_;
        place(candidate);
        refusal = candidates_.Refusal(*project_, std::to_string(pick_role_), candidate);
      }
      dl->AddCircle(c.P(at.x(), at.y()), 7.0f, refusal.empty() ? kHighlight : kErrorMark, 16, 2.0f);
      char head[128];
      std::snprintf(head, sizeof head, "node (%d, %d) at x = %.6g m, y = %.6g m\n", n % g.nx, n / g.nx, at.x(), at.y());
      const std::string what = pick_role_ == 0 ? "actuator (force in x)" : "sensor (u)";
      hint_ = head + (refusal.empty() ? "click: the " + what + " goes here"
                                      : "the " + what + " cannot go here: " + refusal);
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f);
      ImGui::TextUnformatted(head);
      if (refusal.empty()) {
        ImGui::Text("click: the %s goes here", what.c_str());
      } else {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextWrapped("the %s cannot go here: %s", what.c_str(), refusal.c_str());
        ImGui::PopStyleColor();
      }
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
      if (clicked) {
        place(model_);
        Edited(true);
      }
    }
  }
  dl->PopClipRect();
}

// ---------------------------------------------------------------------------------------------
// Lumped network

void StructureEditor::LumpedLinks(const char* kind, const char* value_key, const char* unit) {
  io::Json& net = model_["network"];
  io::Json& masses = net["masses"];
  const int n = masses.is_array() ? (int)masses.size() : 0;
  const std::string path = "model.network." + std::string(kind);
  if (!net.contains(kind) || !net[kind].is_array()) net[kind] = io::Json::array();
  io::Json& links = net[kind];
  auto mass_label = [&](int i) {
    if (i < 0 || i >= n) return std::string("?");
    return std::to_string(i) + " " + Str(masses[i], "name", "m" + std::to_string(i + 1));
  };
  int remove = -1;
  const std::string table_id = std::string("##") + kind;
  if (ImGui::BeginTable(table_id.c_str(), 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("i", ImGuiTableColumnFlags_WidthFixed, 120);
    ImGui::TableSetupColumn("j", ImGuiTableColumnFlags_WidthFixed, 120);
    ImGui::TableSetupColumn(unit);
    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 24);
    ImGui::TableHeadersRow();
    for (size_t k = 0; k < links.size(); ++k) {
      io::Json& l = links[k];
      const std::string lp = Index(path, k);
      ImGui::PushID((int)k);
      ImGui::TableNextRow();
      for (const char* end : {"i", "j"}) {
        ImGui::TableNextColumn();
        const bool ground_ok = end[0] == 'j';
        const bool is_ground = l.contains(end) && l[end].is_string() && l[end] == "ground";
        const int cur = l.contains(end) && l[end].is_number_integer() ? l[end].get<int>() : -2;
        const std::string shown = is_ground ? "ground" : mass_label(cur);
        const bool bad = HasError(lp + "." + end);
        if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(1.0f, 0.82f, 0.82f, 1.0f));
        ImGui::SetNextItemWidth(-FLT_MIN);
        if (ImGui::BeginCombo(end[0] == 'i' ? "##i" : "##j", shown.c_str())) {
          for (int m = 0; m < n; ++m)
            if (ImGui::Selectable(mass_label(m).c_str(), m == cur)) l[end] = m, Edited(true);
          if (ground_ok && ImGui::Selectable("ground", is_ground)) l[end] = "ground", Edited(true);
          ImGui::EndCombo();
        }
        if (bad) ImGui::PopStyleColor();
      }
      ImGui::TableNextColumn();
      NumberOrName("##value", lp + "." + value_key, l, value_key);
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("x")) remove = (int)k;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("remove");
      ImGui::PopID();
      for (const char* f : {"i", "j", value_key}) FieldError(lp + "." + f);
    }
    EndTable();
  }
  if (remove >= 0) {
    io::RemoveLumpedLink(model_, kind, remove);
    Edited(true);
  }
  const std::string add = std::string("Add ") + (std::string(kind) == "springs" ? "spring" : "damper");
  if (ImGui::Button(add.c_str()) && n > 0) {
    io::AddLumpedLink(model_, kind, n > 1 ? n - 2 : 0, n > 1 ? n - 1 : -1,
                      std::string(kind) == "springs" ? 1000.0 : 1.0);
    Edited(true);
  }
}

void StructureEditor::LumpedEditor() {
  io::Json& net = model_["network"];
  if (!net.is_object()) net = io::Json::object();
  if (!net.contains("masses") || !net["masses"].is_array()) net["masses"] = io::Json::array();
  io::Json& masses = net["masses"];
  const std::string p = "model.network";
  const float form_w = std::max(380.0f, ImGui::GetContentRegionAvail().x * 0.5f);
  const FormSplit split = SplitForm(form_w);
  ImGui::BeginChild("##lumped_form", split.form, false);

  // Which masses carry a force / a sensor (model.modal.actuators / sensors are mass indices).
  auto has_channel = [&](const char* list, int i) {
    if (!model_.contains("modal") || !model_["modal"].contains(list)) return false;
    for (const auto& e : model_["modal"][list]) {
      const io::Json& d = e.is_object() ? Member(e, "dof") : e;
      if (d.is_number_integer() && d.get<int>() == i) return true;
    }
    return false;
  };
  Section("Masses");
  int remove = -1;
  if (ImGui::BeginTable("##masses", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, 110);
    ImGui::TableSetupColumn("mass [kg]");
    ImGui::TableSetupColumn("force", ImGuiTableColumnFlags_WidthFixed, 40);
    ImGui::TableSetupColumn("sensor", ImGuiTableColumnFlags_WidthFixed, 46);
    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 24);
    ImGui::TableHeadersRow();
    for (size_t i = 0; i < masses.size(); ++i) {
      io::Json& m = masses[i];
      const std::string mp = Index(p + ".masses", i);
      ImGui::PushID((int)i);
      ImGui::TableNextRow();
      if ((int)i == selected_) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(255, 220, 170, 255));
      ImGui::TableNextColumn();
      std::string name = Str(m, "name", "");
      ImGui::SetNextItemWidth(-FLT_MIN);
      if (ImGui::InputText("##name", &name)) m["name"] = name, Edited(false);
      if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
      ImGui::TableNextColumn();
      NumberOrName("##mass", mp + ".mass", m, "mass");
      ImGui::TableNextColumn();
      bool act = has_channel("actuators", (int)i);
      if (ImGui::Checkbox("##act", &act)) io::SetLumpedActuator(model_, (int)i, act), Edited(true);
      field_rects_[mp + ".force"] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("a unit force on this mass (an input)");
      ImGui::TableNextColumn();
      bool sen = has_channel("sensors", (int)i);
      if (ImGui::Checkbox("##sen", &sen)) io::SetLumpedSensor(model_, (int)i, sen), Edited(true);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("a displacement sensor on this mass (an output)");
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("x")) remove = (int)i;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("remove the mass and its springs and dampers");
      ImGui::PopID();
      FieldError(mp);
    }
    EndTable();
  }
  if (remove >= 0) {
    io::RemoveLumpedMass(model_, remove);
    selected_ = -1;
    Edited(true);
  }
  if (ImGui::Button("Add mass")) {
    const int n = (int)masses.size();
    const ImVec2 last = n > 0 ? MassPosition(masses, n - 1) : ImVec2(-1, 0);
    const bool placed = n > 0 && masses[n - 1].contains("position");
    io::AddLumpedMass(model_, "m" + std::to_string(n + 1), 1.0, placed ? last.x + 1.0 : NAN, placed ? last.y : NAN);
    Edited(true);
  }
  FieldError(p + ".masses");
  FieldError("model.modal.actuators");
  FieldError("model.modal.sensors");
  FieldError("model.input_names");
  FieldError("model.output_names");
  Section("Springs (N/m)");
  LumpedLinks("springs", "k", "k [N/m]");
  Section("Dampers (N s/m)");
  LumpedLinks("dampers", "c", "c [N s/m]");

  Section("Parameters");
  if (!net.contains("parameters") || !net["parameters"].is_array()) net["parameters"] = io::Json::array();
  io::Json& params = net["parameters"];
  int remove_param = -1;
  for (size_t k = 0; k < params.size(); ++k) {
    io::Json& par = params[k];
    const std::string pp = Index(p + ".parameters", k);
    ImGui::PushID(1000 + (int)k);
    std::string name = Str(par, "name", "");
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputText("##pname", &name)) par["name"] = name, Edited(false);
    if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
    ImGui::SameLine();
    if (par.contains("of")) {
      std::string of = Str(par, "of", "");
      ImGui::TextUnformatted("= Taylor polynomial in");
      ImGui::SameLine();
      ImGui::SetNextItemWidth(50);
      if (ImGui::InputText("##of", &of)) par["of"] = of, Edited(false);
      if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
      ImGui::SameLine();
      Number("about", pp + ".center", par, "center", 0.0, "%.6g", 60.0f);
      ImGui::SameLine();
      static std::map<ImGuiID, std::string> coef_text;
      const ImGuiID id = ImGui::GetID("##coef");
      std::string& t = coef_text[id];
      if (ImGui::GetActiveID() != id)
        t = NumberListText((par.contains("coefficients") ? par["coefficients"] : io::Json::array()));
      ImGui::SetNextItemWidth(150);
      if (ImGui::InputText("##coef", &t)) par["coefficients"] = ParseNumberList(t), Edited(false);
      if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("f0, f1, f2, ... of thesis A eq. (2-14)");
    } else {
      Number("##pvalue", pp + ".value", par, "value", 0.0);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove_param = (int)k;
    ImGui::PopID();
    FieldError(pp);
  }
  if (remove_param >= 0) {
    params.erase((size_t)remove_param);
    Edited(true);
  }
  if (ImGui::Button("Add parameter")) {
    params.push_back(io::Json{{"name", "p" + std::to_string(params.size() + 1)}, {"value", 1.0}});
    Edited(true);
  }
  ModalSection();
  ImGui::EndChild();
  if (!split.stacked) ImGui::SameLine();
  ImGui::BeginChild("##lumped_drawing", ImVec2(0, 0), true);
  LumpedDrawing(ImGui::GetContentRegionAvail());
  ImGui::EndChild();
}

// The modal-reduction settings shared by the lumped and beam forms: number of modes and (when
// the project gives one ratio for every mode) the damping ratio.
void StructureEditor::ModalSection() {
  Section("Modal model");
  io::Json& solver = model_["modal"]["solver"];
  if (!solver.is_object()) solver = io::Json::object();
  Integer("modes", "model.modal.solver.num_modes", solver, "num_modes", 8, 1);
  if (model_["modal"].contains("damping") && model_["modal"]["damping"].is_number())
    Number("damping ratio", "model.modal.damping", model_["modal"], "damping", 0.0, "%.4g");
}

void StructureEditor::LumpedDrawing(ImVec2 size) {
  io::Json& net = model_["network"];
  io::Json& masses = net["masses"];
  const int n = (int)masses.size();
  ImGui::TextDisabled("Drag a mass to move it in the drawing (no physics); click to select.");
  ImGui::SameLine();
  if (ImGui::SmallButton("line up")) {
    for (auto& m : masses) m.erase("position");
    Edited(true);
  }
  const CanvasArea area = BeginCanvasArea("##lumped_canvas");
  size = area.size;
  const ImVec2 a = area.a, b = area.b;
  const bool hovered = area.hovered;
  ImDrawList* dl = area.dl;
  std::vector<ImVec2> pos(n);
  float xa = 0, xb = 1, ya = 0, yb = 0;
  for (int i = 0; i < n; ++i) {
    pos[i] = MassPosition(masses, i);
    xa = std::min(xa, pos[i].x), xb = std::max(xb, pos[i].x);
    ya = std::min(ya, pos[i].y), yb = std::max(yb, pos[i].y);
  }
  // Fixed while dragging, so the drawing does not run away from the mouse.
  static Canvas frozen;
  const Canvas c = dragging_ >= 0 ? frozen : Canvas::Fit(a, b, xa - 0.6, xb + 0.6, ya - 0.9, yb + 0.9, 10.0f);
  frozen = c;
  drawing_ = c;
  const float half = (float)(0.18 * c.scale);  // half the side of a mass's square
  auto valid = [&](const io::Json& l, const char* end) {
    return l.contains(end) && l[end].is_number_integer() && l[end].get<int>() >= 0 && l[end].get<int>() < n;
  };
  auto draw_links = [&](const char* kind, bool damper) {
    if (!net.contains(kind) || !net[kind].is_array()) return;
    std::map<int, int> grounds;
    for (const auto& l : net[kind]) {
      if (!valid(l, "i")) continue;
      const int i = l["i"].get<int>();
      const float shift = damper ? 0.12f : 0.0f;  // dampers beside the springs
      const ImVec2 pi = c.P(pos[i].x, pos[i].y - shift);
      if (l.contains("j") && l["j"].is_string()) {
        const float off = 0.15f * grounds[i]++ + (damper ? 0.25f : 0.0f);
        const ImVec2 g = c.P(pos[i].x + off, pos[i].y - 0.65);
        const ImVec2 top = c.P(pos[i].x + off, pos[i].y);
        if (damper)
          Dashpot(dl, ImVec2(top.x, top.y + half), g, kSpring, half * 0.35f);
        else
          Zigzag(dl, ImVec2(top.x, top.y + half), g, kSpring, half * 0.35f);
        Ground(dl, g, half * 0.8f);
      } else if (valid(l, "j")) {
        const int j = l["j"].get<int>();
        const ImVec2 pj = c.P(pos[j].x, pos[j].y - shift);
        if (damper)
          Dashpot(dl, pi, pj, kSpring, half * 0.35f);
        else
          Zigzag(dl, pi, pj, kSpring, half * 0.35f);
      }
    }
  };
  draw_links("springs", false);
  draw_links("dampers", true);
  auto has_channel = [&](const char* list, int i) {
    if (!model_.contains("modal") || !model_["modal"].contains(list)) return false;
    for (const auto& e : model_["modal"][list]) {
      const io::Json& d = e.is_object() ? Member(e, "dof") : e;
      if (d.is_number_integer() && d.get<int>() == i) return true;
    }
    return false;
  };
  int under = -1;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  for (int i = 0; i < n; ++i) {
    const ImVec2 q = c.P(pos[i].x, pos[i].y);
    const bool hit = std::fabs(mouse.x - q.x) <= half && std::fabs(mouse.y - q.y) <= half;
    if (hit && hovered) under = i;
    const ImU32 fill = i == selected_ || i == dragging_ ? IM_COL32(255, 205, 150, 255) : IM_COL32(200, 214, 235, 255);
    dl->AddRectFilled(ImVec2(q.x - half, q.y - half), ImVec2(q.x + half, q.y + half), fill, 3.0f);
    dl->AddRect(ImVec2(q.x - half, q.y - half), ImVec2(q.x + half, q.y + half), kEdge, 3.0f, 0, hit ? 2.5f : 1.5f);
    const std::string name = Str(masses[i], "name", "m" + std::to_string(i + 1));
    const ImVec2 ts = ImGui::CalcTextSize(name.c_str());
    dl->AddText(ImVec2(q.x - ts.x * 0.5f, q.y - ts.y * 0.5f), kEdge, name.c_str());
    if (has_channel("actuators", i))
      Arrow(dl, ImVec2(q.x - half - 28, q.y - half * 0.5f), ImVec2(q.x - half, q.y - half * 0.5f), kActuator);
    if (has_channel("sensors", i)) dl->AddCircleFilled(ImVec2(q.x + half * 0.6f, q.y - half * 0.6f), 4.0f, kSensor);
  }
  if (hovered && under >= 0 && dragging_ < 0) {
    const io::Json mv = Member(masses[under], "mass");
    ImGui::SetTooltip("%s: %s kg (drag to move)", Str(masses[under], "name", "").c_str(), ValueText(mv).c_str());
  }
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    selected_ = under;
    dragging_ = under;
  }
  if (dragging_ >= 0 && dragging_ < n) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      const double x = std::round(c.X(mouse.x) / 0.05) * 0.05, y = std::round(c.Y(mouse.y) / 0.05) * 0.05;
      const ImVec2 old = pos[dragging_];
      if (std::fabs(old.x - x) > 1e-9 || std::fabs(old.y - y) > 1e-9) {
        masses[dragging_]["position"] = {std::round(x * 100) / 100, std::round(y * 100) / 100};
        Edited(false);
      }
    } else {
      dragging_ = -1;
      Edited(true);
    }
  }
  dl->PopClipRect();
}

// ---------------------------------------------------------------------------------------------
// Beam

void StructureEditor::BeamEditor() {
  io::Json& beam = model_["beam"];
  if (!beam.is_object()) beam = io::Json::object();
  if (!beam.contains("elements") || !beam["elements"].is_array()) beam["elements"] = io::Json::array();
  io::Json& els = beam["elements"];
  const std::string p = "model.beam";
  const float form_w = std::max(420.0f, ImGui::GetContentRegionAvail().x * 0.55f);
  const FormSplit split = SplitForm(form_w);
  ImGui::BeginChild("##beam_form", split.form, false);
  Section("Elements (node e to node e+1)");
  int remove = -1;
  if (ImGui::BeginTable("##elements", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 20);
    ImGui::TableSetupColumn("length [m]");
    ImGui::TableSetupColumn("rhoA [kg/m]");
    ImGui::TableSetupColumn("EJ [N m2]");
    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 24);
    ImGui::TableHeadersRow();
    for (size_t e = 0; e < els.size(); ++e) {
      const std::string ep = Index(p + ".elements", e);
      ImGui::PushID((int)e);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%zu", e);
      for (const char* key : {"length", "rhoA", "EJ"}) {
        ImGui::TableNextColumn();
        Number((std::string("##") + key).c_str(), ep + "." + key, els[e], key, 1.0, "%.6g", -FLT_MIN);
      }
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("x")) remove = (int)e;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("remove the element and its far node %zu", e + 1);
      ImGui::PopID();
      FieldError(ep);
    }
    EndTable();
  }
  FieldError(p + ".elements");
  if (remove >= 0) {
    io::RemoveBeamElement(model_, remove);
    selected_ = -1;
    Edited(true);
  }
  if (ImGui::Button("Add element")) {
    io::AddBeamElement(model_);
    Edited(true);
  }
  // Material: rhoA = rho·A, EJ = E·I for every element (the thesis B cantilever: rhoA 1.4, EJ 27).
  static double E = 210e9, I = 1e-8, rho = 7850, A = 1e-4;
  ImGui::SameLine();
  if (ImGui::TreeNode("from a material")) {
    ImGui::SetNextItemWidth(100);
    ImGui::InputDouble("E [Pa]", &E, 0, 0, "%.4g");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(100);
    ImGui::InputDouble("I [m4]", &I, 0, 0, "%.4g");
    ImGui::SetNextItemWidth(100);
    ImGui::InputDouble("rho [kg/m3]", &rho, 0, 0, "%.6g");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(100);
    ImGui::InputDouble("A [m2]", &A, 0, 0, "%.4g");
    if (ImGui::Button("set rhoA and EJ of every element")) {
      for (auto& el : els) {
        el["rhoA"] = rho * A;
        el["EJ"] = E * I;
      }
      Edited(true);
    }
    ImGui::TextDisabled("rhoA = %.6g kg/m, EJ = %.6g N m2", rho * A, E * I);
    ImGui::TreePop();
  }

  Section("Nodes");
  const int nodes = (int)els.size() + 1;
  auto entry = [&](const char* list, int node) -> const io::Json* {
    if (!beam.contains(list) || !beam[list].is_array()) return nullptr;
    for (const auto& e : beam[list])
      if (Int(e, "node", -1) == node) return &e;
    return nullptr;
  };
  auto entry_index = [&](const char* list, int node) -> long {
    if (!beam.contains(list) || !beam[list].is_array()) return -1;
    for (size_t k = 0; k < beam[list].size(); ++k)
      if (Int(beam[list][k], "node", -1) == node) return (long)k;
    return -1;
  };
  auto has_channel = [&](const char* list, int node) {
    if (!model_.contains("modal") || !model_["modal"].contains(list)) return false;
    for (const auto& e : model_["modal"][list]) {
      const io::Json& d = e.is_object() ? Member(e, "dof") : e;
      if (d.is_number_integer() && d.get<int>() == 2 * node) return true;
    }
    return false;
  };
  if (ImGui::BeginTable("##nodes", 9, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("node", ImGuiTableColumnFlags_WidthFixed, 34);
    ImGui::TableSetupColumn("support", ImGuiTableColumnFlags_WidthFixed, 80);
    ImGui::TableSetupColumn("mass [kg]");
    ImGui::TableSetupColumn("inertia [kg m2]");
    ImGui::TableSetupColumn("k_w [N/m]");
    ImGui::TableSetupColumn("k_theta [N m]");
    ImGui::TableSetupColumn("force", ImGuiTableColumnFlags_WidthFixed, 36);
    ImGui::TableSetupColumn("sensor", ImGuiTableColumnFlags_WidthFixed, 44);
    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 1);
    ImGui::TableHeadersRow();
    static const char* kKinds[] = {"free", "pinned", "clamped"};
    for (int node = 0; node < nodes; ++node) {
      ImGui::PushID(node);
      ImGui::TableNextRow();
      if (node == selected_) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(255, 220, 170, 255));
      ImGui::TableNextColumn();
      ImGui::Text("%d", node);
      ImGui::TableNextColumn();
      const io::Json* su = entry("supports", node);
      const std::string kind = su ? Str(*su, "kind", "clamped") : "free";
      int ki = kind == "pinned" ? 1 : kind == "clamped" ? 2 : 0;
      ImGui::SetNextItemWidth(-FLT_MIN);
      if (ImGui::Combo("##support", &ki, kKinds, 3)) io::SetBeamSupport(model_, node, kKinds[ki]), Edited(true);
      const io::Json* ms = entry("masses", node);
      const io::Json* sp = entry("springs", node);
      double vals[4] = {ms ? Dbl(*ms, "mass", 0.0) : 0.0, ms ? Dbl(*ms, "rotational_inertia", 0.0) : 0.0,
                        sp ? Dbl(*sp, "translational", 0.0) : 0.0, sp ? Dbl(*sp, "rotational", 0.0) : 0.0};
      const long mk = entry_index("masses", node), sk = entry_index("springs", node);
      const std::string paths[4] = {
          Index(p + ".masses", mk) + ".mass", Index(p + ".masses", mk) + ".rotational_inertia",
          Index(p + ".springs", sk) + ".translational", Index(p + ".springs", sk) + ".rotational"};
      for (int q = 0; q < 4; ++q) {
        ImGui::TableNextColumn();
        const bool bad = (q < 2 ? mk : sk) >= 0 && HasError(paths[q]);
        if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(1.0f, 0.82f, 0.82f, 1.0f));
        ImGui::SetNextItemWidth(-FLT_MIN);
        const bool changed = ImGui::InputDouble(("##v" + std::to_string(q)).c_str(), &vals[q], 0, 0, "%.6g");
        if (bad) ImGui::PopStyleColor();
        if (changed) {
          if (q < 2)
            io::SetBeamNodeMass(model_, node, vals[0], vals[1]);
          else
            io::SetBeamNodeSpring(model_, node, vals[2], vals[3]);
          Edited(false);
        }
        if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
      }
      ImGui::TableNextColumn();
      bool act = has_channel("actuators", node);
      if (ImGui::Checkbox("##act", &act)) io::SetBeamActuator(model_, node, act), Edited(true);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("a unit force on the deflection w of this node");
      ImGui::TableNextColumn();
      bool sen = has_channel("sensors", node);
      if (ImGui::Checkbox("##sen", &sen)) io::SetBeamSensor(model_, node, sen), Edited(true);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("a sensor of the deflection w of this node");
      ImGui::TableNextColumn();
      ImGui::PopID();
      if (mk >= 0) FieldError(Index(p + ".masses", mk));
      if (sk >= 0) FieldError(Index(p + ".springs", sk));
    }
    EndTable();
  }
  FieldError(p + ".supports");
  FieldError("model.modal.actuators");
  FieldError("model.modal.sensors");
  FieldError("model.input_names");
  FieldError("model.output_names");
  ModalSection();
  ImGui::EndChild();
  if (!split.stacked) ImGui::SameLine();
  ImGui::BeginChild("##beam_drawing", ImVec2(0, 0), true);
  BeamDrawing(ImGui::GetContentRegionAvail());
  ImGui::EndChild();
}

void StructureEditor::BeamDrawing(ImVec2 size) {
  const io::Json& beam = model_["beam"];
  const io::Json& els = beam["elements"];
  std::vector<double> xn = {0.0};
  for (const auto& e : els)
    xn.push_back(xn.back() + (e.contains("length") && e["length"].is_number() && e["length"].get<double>() > 0
                                  ? e["length"].get<double>()
                                  : 1.0));
  const int nodes = (int)xn.size();
  ImGui::TextDisabled("Node 0 on the left; click a node to find it in the table.");
  const CanvasArea area = BeginCanvasArea("##beam_canvas");
  size = area.size;
  const ImVec2 a = area.a, b = area.b;
  const bool hovered = area.hovered;
  ImDrawList* dl = area.dl;
  const double L = std::max(1e-9, xn.back());
  const Canvas c = Canvas::Fit(a, b, -0.08 * L, 1.08 * L, -0.25 * L, 0.25 * L, 10.0f);
  drawing_ = c;
  const float u = (float)std::clamp(0.03 * L * c.scale, 6.0, 18.0);  // symbol size in pixels
  dl->AddLine(c.P(0, 0), c.P(L, 0), kEdge, 4.0f);
  auto node_of = [&](const io::Json& e) { return Int(e, "node", -1); };
  if (beam.contains("springs"))
    for (const auto& s : beam["springs"]) {
      const int n = node_of(s);
      if (n < 0 || n >= nodes) continue;
      const ImVec2 q = c.P(xn[n], 0);
      Zigzag(dl, q, ImVec2(q.x, q.y + 3 * u), kSpring, u * 0.4f);
      Ground(dl, ImVec2(q.x, q.y + 3 * u), u);
    }
  if (beam.contains("supports"))
    for (const auto& s : beam["supports"]) {
      const int n = node_of(s);
      if (n < 0 || n >= nodes) continue;
      const ImVec2 q = c.P(xn[n], 0);
      if (Str(s, "kind", "") == "clamped") {  // a wall on the node
        const float side = n == 0 ? -1.0f : 1.0f;
        dl->AddLine(ImVec2(q.x, q.y - 2 * u), ImVec2(q.x, q.y + 2 * u), kEdge, 3.0f);
        for (int k = 0; k < 6; ++k) {
          const float y = q.y - 2 * u + 4 * u * (k + 0.5f) / 6;
          dl->AddLine(ImVec2(q.x, y), ImVec2(q.x + side * u * 0.6f, y + u * 0.5f), kEdge, 1.0f);
        }
      } else if (Str(s, "kind", "") == "pinned") {
        dl->AddTriangle(q, ImVec2(q.x - u * 0.7f, q.y + u * 1.2f), ImVec2(q.x + u * 0.7f, q.y + u * 1.2f), kEdge, 2.0f);
        Ground(dl, ImVec2(q.x, q.y + u * 1.2f), u);
      }
    }
  if (beam.contains("masses"))
    for (const auto& m : beam["masses"]) {
      const int n = node_of(m);
      if (n < 0 || n >= nodes) continue;
      const ImVec2 q = c.P(xn[n], 0);
      dl->AddCircleFilled(ImVec2(q.x, q.y - u), u * 0.7f, IM_COL32(90, 110, 150, 255));
    }
  auto channel_nodes = [&](const char* list) {
    std::vector<int> out;
    if (!model_.contains("modal") || !model_["modal"].contains(list)) return out;
    for (const auto& e : model_["modal"][list]) {
      const io::Json& d = e.is_object() ? Member(e, "dof") : e;
      if (d.is_number_integer()) out.push_back(d.get<int>() / 2);
    }
    return out;
  };
  for (int n : channel_nodes("actuators"))
    if (n >= 0 && n < nodes) {
      const ImVec2 q = c.P(xn[n], 0);
      Arrow(dl, ImVec2(q.x, q.y - 4 * u), ImVec2(q.x, q.y - 3), kActuator);
    }
  for (int n : channel_nodes("sensors"))
    if (n >= 0 && n < nodes) dl->AddCircleFilled(c.P(xn[n], 0), 5.0f, kSensor);
  int under = -1;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  for (int n = 0; n < nodes; ++n) {
    const ImVec2 q = c.P(xn[n], 0);
    const bool hit = std::hypot(mouse.x - q.x, mouse.y - q.y) < 9.0f;
    if (hit && hovered) under = n;
    dl->AddCircle(q, 4.0f, n == selected_ ? kHighlight : kEdge, 12, hit || n == selected_ ? 2.5f : 1.5f);
    char label[16];
    std::snprintf(label, sizeof label, "%d", n);
    dl->AddText(ImVec2(q.x + 4, q.y + 4), IM_COL32(90, 90, 90, 255), label);
  }
  if (under >= 0) ImGui::SetTooltip("node %d at x = %.6g m", under, xn[under]);
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) selected_ = under;
  dl->PopClipRect();
}

// ---------------------------------------------------------------------------------------------
// Mechanism (thesis B §5.2, §6.3)

void StructureEditor::MechanismEditor() {
  io::Json& mech = model_["mechanism"];
  if (!mech.is_object()) mech = io::Json::object();
  const std::string p = "model.mechanism";
  const float form_w = std::max(420.0f, ImGui::GetContentRegionAvail().x * 0.5f);
  const FormSplit split = SplitForm(form_w);
  ImGui::BeginChild("##mechanism_form", split.form, false);
  if (mech.contains("actuated") && mech["actuated"].is_array()) {
    Section("Configuration");
    for (size_t k = 0; k < mech["actuated"].size(); ++k) {
      io::Json& a = mech["actuated"][k];
      if (!a.is_object()) continue;
      const std::string ap = Index(p + ".actuated", k) + ".angle_deg";
      float deg = a.contains("angle_deg") && a["angle_deg"].is_number() ? a["angle_deg"].get<float>() : 0.0f;
      ImGui::PushID((int)k);
      ImGui::SetNextItemWidth(220);
      const std::string label = "angle of " + Str(a, "link", "?") + " [deg]";
      if (ImGui::SliderFloat(label.c_str(), &deg, -180.0f, 180.0f, "%.1f")) {
        a["angle_deg"] = std::round((double)deg * 10.0) / 10.0;
        Edited(false);
      }
      field_rects_[ap] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
      if (ImGui::IsItemDeactivatedAfterEdit()) Edited(true);
      FieldError(ap);
      ImGui::PopID();
    }
  }
  if (mech.contains("links") && mech["links"].is_array()) {
    Section("Links");
    io::Json& links = mech["links"];
    if (ImGui::BeginTable("##links", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
      ImGui::TableSetupColumn("link");
      ImGui::TableSetupColumn("joints");
      ImGui::TableSetupColumn("length [m]");
      ImGui::TableSetupColumn("elements");
      ImGui::TableHeadersRow();
      for (size_t l = 0; l < links.size(); ++l) {
        if (!links[l].is_object()) continue;
        const std::string lp = Index(p + ".links", l);
        ImGui::PushID((int)l);
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(Str(links[l], "name", "?").c_str());
        ImGui::TableNextColumn();
        const io::Json ends = Member(links[l], "joints");
        ImGui::TextUnformatted(ends.is_array() && ends.size() == 2 && ends[0].is_string() && ends[1].is_string()
                                   ? (ends[0].get<std::string>() + " - " + ends[1].get<std::string>()).c_str()
                                   : "?");
        ImGui::TableNextColumn();
        Number("##length", lp + ".length", links[l], "length", 1.0, "%.6g", -FLT_MIN);
        ImGui::TableNextColumn();
        Integer("##elements", lp + ".elements", links[l], "elements", 1, 1);
        ImGui::PopID();
        FieldError(lp);
      }
      EndTable();
    }
  }
  if (mech.contains("joints") && mech["joints"].is_array()) {
    Section("Joints");
    io::Json& joints = mech["joints"];
    if (ImGui::BeginTable("##joints", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
      ImGui::TableSetupColumn("joint");
      ImGui::TableSetupColumn("kind");
      ImGui::TableSetupColumn("mass [kg]");
      ImGui::TableSetupColumn("inertia [kg m2]");
      ImGui::TableHeadersRow();
      for (size_t j = 0; j < joints.size(); ++j) {
        if (!joints[j].is_object()) continue;
        const std::string jp = Index(p + ".joints", j);
        ImGui::PushID((int)j);
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(Str(joints[j], "name", "?").c_str());
        ImGui::TableNextColumn();
        const bool ground = joints[j].contains("ground") && joints[j]["ground"].is_boolean() && joints[j]["ground"].get<bool>();
        ImGui::TextUnformatted(ground ? "ground" : "moving");
        ImGui::TableNextColumn();
        Number("##mass", jp + ".mass", joints[j], "mass", 0.0, "%.6g", -FLT_MIN);
        ImGui::TableNextColumn();
        Number("##inertia", jp + ".inertia", joints[j], "inertia", 0.0, "%.6g", -FLT_MIN);
        ImGui::PopID();
        FieldError(jp);
      }
      EndTable();
    }
  }
  Section("Gravity and damping");
  io::Json& grav = mech["gravity"];
  bool on = grav.is_boolean() ? grav.get<bool>() : (grav.is_object() && grav.contains("enabled") && grav["enabled"].is_boolean() && grav["enabled"].get<bool>());
  if (ImGui::Checkbox("gravity", &on)) {
    if (grav.is_object()) grav["enabled"] = on;
    else grav = on;
    Edited(true);
  }
  io::Json& damping = mech["damping"];
  if (!damping.is_object()) damping = io::Json::object();
  Number("alpha [1/s]", p + ".damping.alpha", damping, "alpha", 0.0, "%.4g");
  Number("beta [s]", p + ".damping.beta", damping, "beta", 0.0, "%.4g");
  ModalSection();
  ImGui::EndChild();
  if (!split.stacked) ImGui::SameLine();
  ImGui::BeginChild("##mechanism_drawing", ImVec2(0, 0), true);
  MechanismDrawing(ImGui::GetContentRegionAvail());
  ImGui::EndChild();
}

// The linkage where the closure equations put it at the slider's angle (the ERLS of the working
// copy; nothing is drawn while the copy is invalid, the form says why).
void StructureEditor::MechanismDrawing(ImVec2 size) {
  mechanism::MechanismSpec spec;
  mechanism::Configuration cfg;
  std::string why;
  try {
    spec = mechanism::ParseMechanism(io::JsonReader(model_["mechanism"], "model.mechanism"));
    Eigen::VectorXd q((long)spec.actuated.size());
    for (size_t k = 0; k < spec.actuated.size(); ++k) q((long)k) = spec.actuated[k].angle;
    cfg = mechanism::SolveConfiguration(spec, q);
  } catch (const InputError& e) {
    why = e.what();
  }
  if (!why.empty()) {
    ImGui::TextWrapped("The linkage cannot be drawn: %s", why.c_str());
    return;
  }
  ImGui::TextDisabled("Closure residual %.1e m; ground pivots grey, joint masses blue.", cfg.closure_residual);
  const CanvasArea area = BeginCanvasArea("##mechanism_canvas");
  ImDrawList* dl = area.dl;
  const Eigen::Vector2d lo = cfg.P.colwise().minCoeff().transpose(), hi = cfg.P.colwise().maxCoeff().transpose();
  const double ext = std::max(1e-9, (hi - lo).maxCoeff());
  const Canvas c = Canvas::Fit(area.a, area.b, lo.x() - 0.1 * ext, hi.x() + 0.1 * ext, lo.y() - 0.15 * ext,
                               hi.y() + 0.15 * ext, 10.0f);
  drawing_ = c;
  const float u = (float)std::clamp(0.03 * ext * c.scale, 6.0, 16.0);
  auto at = [&](int j) { return c.P(cfg.P(j, 0), cfg.P(j, 1)); };
  for (const auto& sp : spec.springs) Zigzag(dl, c.P(sp.anchor.x(), sp.anchor.y()), at(sp.joint), kSpring, u * 0.4f);
  for (size_t j = 0; j < spec.joints.size(); ++j)  // the frame between ground pivots
    for (size_t k = j + 1; k < spec.joints.size(); ++k)
      if (spec.joints[j].ground && spec.joints[k].ground) dl->AddLine(at((int)j), at((int)k), IM_COL32(150, 150, 150, 255), 1.5f);
  for (const auto& l : spec.links) dl->AddLine(at(l.a), at(l.b), kEdge, 4.0f);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int under = -1;
  for (size_t j = 0; j < spec.joints.size(); ++j) {
    const ImVec2 q = at((int)j);
    if (spec.joints[j].ground) {
      dl->AddTriangle(q, ImVec2(q.x - u * 0.7f, q.y + u * 1.2f), ImVec2(q.x + u * 0.7f, q.y + u * 1.2f), kEdge, 2.0f);
      Ground(dl, ImVec2(q.x, q.y + u * 1.2f), u);
    }
    if (spec.joints[j].mass > 0) dl->AddCircleFilled(q, u * 0.5f, IM_COL32(90, 110, 150, 255));
    dl->AddCircle(q, 4.0f, kEdge, 12, 1.5f);
    dl->AddText(ImVec2(q.x + 5, q.y - 18), IM_COL32(60, 60, 60, 255), spec.joints[j].name.c_str());
    if (area.hovered && std::hypot(mouse.x - q.x, mouse.y - q.y) < 9.0f) under = (int)j;
  }
  for (const auto& a : spec.actuated) {
    const ImVec2 q = at(a.joint);
    dl->PathArcTo(q, u * 1.4f, -0.3f, 1.6f, 16);
    dl->PathStroke(kActuator, 0, 2.0f);
  }
  if (under >= 0)
    ImGui::SetTooltip("joint %s at (%.4g, %.4g) m", spec.joints[under].name.c_str(), cfg.P(under, 0), cfg.P(under, 1));
  dl->PopClipRect();
  (void)size;
}

}  // namespace ew::ui
