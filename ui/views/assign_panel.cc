// The assignment panel (study "assign_passive", thesis B ch. 2-3): the study's specification as a
// form instead of JSON. Targets (frequency, weight and per dof a prescribed value or an unknown
// with bounds, eq. (2.2)); the structure's masses and springs marked modifiable with the bounds of
// their modification (thesis B figure 2.1's bold elements); the specification's elements and
// explicit parameters with their bounds; auxiliary masses and springs added by picking their dofs
// (i, j or the ground; a new auxiliary dof gets an unknown entry in every target, eq. (3.2)); a
// sketch of the chain with what the specification adds. The JSON layout is the one of
// engine/assign/assign_json.h.
//
// Every committed edit (Enter or leaving a field, a checkbox, a button) replaces the study's
// settings through the workbench (StudyViewHooks::apply: one undo step, the whole project
// validated); a refused edit keeps the form's fields and shows the reason under the row of the
// field its path names, as the structure editor does. The form follows the project when it
// changes underneath (undo, the JSON editor, another project).
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "assign/assign_json.h"
#include "model/structural_analysis.h"
#include "structure/lumped.h"
#include "views/readouts.h"
#include "views/study_view.h"
#include "widget_sizes.h"

namespace ew::ui {

namespace {

using io::Json;

constexpr const char* kTitle = "Assignment specification";
const ImVec4 kErrorColor(0.8f, 0.1f, 0.1f, 1.0f);

void Heading(const char* text) {
  ImGui::Spacing();
  ImGui::TextUnformatted(text);
  ImGui::Separator();
}

// Entry j of a target as the form edits it (assign_json.h: a number or {"value"} is prescribed,
// {"bounds": [lo, hi], ...} an unknown).
bool Prescribed(const Json& e) { return e.is_number() || (e.is_object() && e.contains("value")); }
double PrescribedValue(const Json& e) { return e.is_number() ? e.get<double>() : e.value("value", 0.0); }
double Bound(const Json& e, int k) {
  return e.is_object() && e.contains("bounds") && e["bounds"].is_array() && e["bounds"].size() == 2 &&
                 e["bounds"][k].is_number()
             ? e["bounds"][k].get<double>()
             : (k == 0 ? -1.0 : 1.0);
}

class AssignPanel final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "assign_passive"; }
  const char* panel_title() const override { return kTitle; }
  void DrawPanel(const StudySpec& spec, const StudyResult* last, bool running, const StudyViewHooks& hooks) override;

 private:
  void Sync(const StudySpec& spec, const io::Project* project);
  void LoadDofs(const io::Project& project, const StudySpec& spec);
  void Commit();
  bool HasError(const std::string& path) const;
  void RowError(const std::string& path);  // in a table: a row of its own under the current one
  void FlushRowMessage();                  // after EndTable
  void Mark(const std::string& name) const {
    if (hooks_->mark) hooks_->mark(name);
  }
  // A committed edit of the last item applies the settings.
  void CommitIfDone() {
    if (ImGui::IsItemDeactivatedAfterEdit()) Commit();
  }
  bool InputNumber(const char* id, Json& slot, const std::string& mark, float width = 110.0f);

  void DrawTargets();
  void DrawStructureElements(const io::Project& project);
  void DrawSpecElements();
  void DrawParameters();
  void DrawAddElement();
  void DrawSketch(const io::Project& project);
  void DrawRun(const StudyResult* last, bool running);

  int Dofs() const { return static_cast<int>(dof_names_.size()); }
  std::string DofLabel(const Json& ref) const;
  void AddAuxiliaryDof(const std::string& name);

  const StudyViewHooks* hooks_ = nullptr;
  std::string study_, synced_;  // the study shown and its settings as applied (dump)
  Json settings_;               // as edited
  std::vector<std::string> dof_names_;  // every dof of the specification (model, components, auxiliary)
  int primary_dofs_ = 0;                // the model's free dofs
  std::vector<long> free_of_mass_;      // lumped network: free dof of mass i (−1: none)
  std::string dof_error_;
  std::string error_, error_path_, error_text_;  // the last refused edit
  bool message_shown_ = false;
  struct RowMessage {
    std::string text;
    ImVec2 at;
    float wrap = 0;
  } row_message_;
  // The add-element form.
  int add_kind_ = 0;  // 0 mass, 1 spring
  char add_name_[64] = "";
  char add_aux_[64] = "";
  int add_i_ = 0, add_j_ = 0;  // add_i_ == Dofs(): a new auxiliary dof; add_j_ == Dofs(): ground
  double add_lo_ = 0.0, add_hi_ = 1.0;
  std::string add_error_;
};

void AssignPanel::Sync(const StudySpec& spec, const io::Project* project) {
  // The settings as applied and the model they refer to (an edited model renumbers the dofs).
  std::string text = spec.settings.dump();
  if (project && project->document.contains("model")) text += project->document["model"].dump();
  if (spec.name == study_ && text == synced_) return;
  study_ = spec.name;
  synced_ = text;
  settings_ = spec.settings;
  error_.clear();
  error_path_.clear();
  error_text_.clear();
  if (project) LoadDofs(*project, spec);
}

// The dofs from the applied settings (valid: the project was validated with them), so the pick
// lists and the target tables use the numbering and names the study uses.
void AssignPanel::LoadDofs(const io::Project& p, const StudySpec& spec) {
  dof_names_.clear();
  free_of_mass_.clear();
  primary_dofs_ = 0;
  dof_error_.clear();
  if (!p.model.IsStructural()) {
    dof_error_ = "the model is not structural (lumped, beam)";
    return;
  }
  try {
    const model::StructuralAnalysis& a = p.model.Analysis();
    const auto* net = std::get_if<structure::LumpedNetwork>(&p.model.structure->spec);
    std::vector<std::string> names;
    if (net) free_of_mass_.assign(net->masses.size(), -1);
    for (size_t k = 0; k < a.free_to_full.size(); ++k) {
      const long f = a.free_to_full[k];
      if (net) free_of_mass_[f] = static_cast<long>(k);
      if (net && !net->masses[f].name.empty()) names.push_back(net->masses[f].name);
      else if (p.model.kind == ModelKind::kBeam) names.push_back((f % 2 ? "th" : "w") + std::to_string(f / 2));
      else names.push_back("q" + std::to_string(f));
    }
    primary_dofs_ = static_cast<int>(names.size());
    const JsonReader r(spec.settings, "settings");
    const assign::AssignmentSpec s =
        assign::ReadAssignmentSpec(r, Eigen::MatrixXd(a.matrices.M), Eigen::MatrixXd(a.matrices.K), names);
    for (int j = 0; j < s.dofs(); ++j) dof_names_.push_back(s.DofName(j));
  } catch (const std::exception& e) {
    dof_error_ = e.what();
  }
}

void AssignPanel::Commit() {
  if (!hooks_->apply) return;
  error_ = hooks_->apply(settings_);
  error_path_.clear();
  error_text_ = error_;
  if (error_.empty()) return;
  // "studies[0].settings.targets[1].frequency_hz: expected ..." -> "targets[1].frequency_hz"
  const size_t colon = error_.find(": ");
  const std::string path = error_.substr(0, colon);
  const size_t at = path.find(".settings");
  if (colon != std::string::npos && at != std::string::npos) {
    error_path_ = path.substr(std::min(path.size(), at + 10));
    error_text_ = error_.substr(colon + 2);
  }
}

bool AssignPanel::HasError(const std::string& path) const {
  if (error_.empty() || error_path_.compare(0, path.size(), path) != 0) return false;
  return error_path_.size() == path.size() || error_path_[path.size()] == '.' || error_path_[path.size()] == '[';
}

void AssignPanel::RowError(const std::string& path) {
  if (message_shown_ || !HasError(path)) return;
  message_shown_ = true;
  if (ImGuiTable* table = ImGui::GetCurrentTable()) {
    // 1.86 tables clip each column: reserve the row here, draw the text after EndTable.
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float wrap = std::max(1.0f, table->WorkRect.Max.x - at.x);
    const ImVec2 size = ImGui::CalcTextSize(error_text_.c_str(), nullptr, false, wrap);
    ImGui::Dummy(ImVec2(1.0f, size.y));
    row_message_ = {error_text_, at, wrap};
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
  ImGui::TextWrapped("%s", error_text_.c_str());
  ImGui::PopStyleColor();
  Mark("message");
}

void AssignPanel::FlushRowMessage() {
  if (row_message_.text.empty()) return;
  ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), row_message_.at,
                                      ImGui::GetColorU32(kErrorColor), row_message_.text.c_str(), nullptr,
                                      row_message_.wrap);
  const ImVec2 size = ImGui::CalcTextSize(row_message_.text.c_str(), nullptr, false, row_message_.wrap);
  if (hooks_->mark) {
    // The message's rectangle for the browser tests (as an item rectangle).
    ImGui::SetCursorScreenPos(row_message_.at);
    ImGui::Dummy(size);
    Mark("message");
  }
  row_message_.text.clear();
}

bool AssignPanel::InputNumber(const char* id, Json& slot, const std::string& mark, float width) {
  double v = slot.is_number() ? slot.get<double>() : 0.0;
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::InputDouble(id, &v, 0, 0, "%.6g");
  if (changed) slot = v;
  Mark(mark);
  CommitIfDone();
  return changed;
}

std::string AssignPanel::DofLabel(const Json& ref) const {
  if (ref.is_string()) return ref.get<std::string>();
  if (ref.is_number_integer()) {
    const int j = ref.get<int>();
    return j >= 0 && j < Dofs() ? dof_names_[j] : "dof " + std::to_string(j);
  }
  return "?";
}

void AssignPanel::AddAuxiliaryDof(const std::string& name) {
  if (!settings_.contains("auxiliary_dofs")) settings_["auxiliary_dofs"] = Json::array();
  settings_["auxiliary_dofs"].push_back(name);
  // Its entry in every target: an unknown (thesis B ch. 3, u_e with bounds).
  if (settings_.contains("targets"))
    for (auto& t : settings_["targets"])
      if (t.contains("entries") && t["entries"].is_array()) t["entries"].push_back({{"bounds", {-1.0, 1.0}}});
}

void AssignPanel::DrawTargets() {
  Heading("Targets (desired eigenpairs, thesis B eq. (2.2))");
  if (!settings_.contains("targets") || !settings_["targets"].is_array()) settings_["targets"] = Json::array();
  Json& targets = settings_["targets"];
  int remove = -1;
  for (size_t h = 0; h < targets.size(); ++h) {
    Json& t = targets[h];
    const std::string p = "targets[" + std::to_string(h) + "]";
    ImGui::PushID(static_cast<int>(h));
    char head[160];
    std::snprintf(head, sizeof head, "%s: %.6g Hz###target", t.value("name", std::string("target")).c_str(),
                  t.value("frequency_hz", 0.0));
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::TreeNode(head)) {
      char name[64];
      std::snprintf(name, sizeof name, "%s", t.value("name", std::string()).c_str());
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted("name");
      ImGui::SameLine();
      ImGui::SetNextItemWidth(120);
      if (ImGui::InputText("##name", name, sizeof name)) t["name"] = name;
      Mark(p + ".name");
      CommitIfDone();
      ImGui::SameLine();
      ImGui::TextUnformatted("frequency [Hz]");
      ImGui::SameLine();
      InputNumber("##frequency", t["frequency_hz"], p + ".frequency_hz");
      ImGui::SameLine();
      ImGui::TextUnformatted("weight alpha_h");
      ImGui::SameLine();
      if (!t.contains("weight")) t["weight"] = 1.0;
      InputNumber("##weight", t["weight"], p + ".weight", 80.0f);
      RowError(p + ".name");
      RowError(p + ".frequency_hz");
      RowError(p + ".weight");
      if (!t.contains("entries") || !t["entries"].is_array()) t["entries"] = Json::array();
      Json& entries = t["entries"];
      const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
      if (ImGui::BeginTable("entries", 4, flags)) {
        ImGui::TableSetupColumn("dof");
        ImGui::TableSetupColumn("entry");
        ImGui::TableSetupColumn("value / lower");
        ImGui::TableSetupColumn("upper");
        ImGui::TableHeadersRow();
        for (size_t j = 0; j < entries.size(); ++j) {
          Json& e = entries[j];
          const std::string ep = p + ".entries[" + std::to_string(j) + "]";
          ImGui::PushID(static_cast<int>(j));
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(j < dof_names_.size() ? dof_names_[j].c_str() : ("dof " + std::to_string(j)).c_str());
          ImGui::TableNextColumn();
          int kind = Prescribed(e) ? 0 : 1;
          static const char* kKinds[] = {"prescribed", "unknown"};
          ImGui::SetNextItemWidth(ComboWidth(kKinds, 2));
          if (ImGui::Combo("##kind", &kind, kKinds, 2)) {
            if (kind == 1) {
              const double v = PrescribedValue(e);
              e = {{"bounds", {std::min(v, 0.0) - 0.5, std::max(v, 0.0) + 0.5}}};
            } else {
              const double v = e.contains("complete") ? e["complete"].get<double>() : 0.5 * (Bound(e, 0) + Bound(e, 1));
              e = v;
            }
            Commit();
          }
          Mark(ep + ".kind");
          if (kind == 0) {
            ImGui::TableNextColumn();
            if (e.is_object()) InputNumber("##value", e["value"], ep);
            else InputNumber("##value", e, ep);
            ImGui::TableNextColumn();
          } else {
            if (!e.contains("bounds") || !e["bounds"].is_array() || e["bounds"].size() != 2)
              e["bounds"] = {Bound(e, 0), Bound(e, 1)};
            for (int k = 0; k < 2; ++k) {
              ImGui::TableNextColumn();
              InputNumber(k ? "##upper" : "##lower", e["bounds"][k], ep + (k ? ".upper" : ".lower"));
            }
          }
          RowError(ep);
          ImGui::PopID();
        }
        RowError(p + ".entries");
        ImGui::EndTable();
        FlushRowMessage();
      }
      if (static_cast<int>(entries.size()) != Dofs() && Dofs() > 0)
        ImGui::TextColored(kErrorColor, "%zu entries for %d dofs", entries.size(), Dofs());
      if (ImGui::SmallButton("Remove this target")) remove = static_cast<int>(h);
      Mark(p + ".remove");
      ImGui::TreePop();
    }
    RowError(p);
    ImGui::PopID();
  }
  // What the form holds, for the tests (window.ewStatus().readouts): "mode 1: 50 Hz; ...".
  std::string form;
  for (const Json& t : targets) {
    char line[120];
    std::snprintf(line, sizeof line, "%s%s: %.6g Hz", form.empty() ? "" : "; ", t.value("name", std::string()).c_str(),
                  t.contains("frequency_hz") && t["frequency_hz"].is_number() ? t["frequency_hz"].get<double>() : 0.0);
    form += line;
  }
  PublishReadout(std::string(kTitle) + ">targets", form);
  if (remove >= 0 && targets.size() > 1) {
    targets.erase(targets.begin() + remove);
    Commit();
  }
  if (ImGui::Button("Add target")) {
    Json t = targets.empty() ? Json{{"name", "mode 1"}, {"frequency_hz", 50.0}} : targets.back();
    t["name"] = "mode " + std::to_string(targets.size() + 1);
    t["frequency_hz"] = t.value("frequency_hz", 50.0) + 10.0;
    if (!t.contains("entries") || t["entries"].size() != size_t(Dofs())) {
      t["entries"] = Json::array();
      for (int j = 0; j < Dofs(); ++j) t["entries"].push_back(j == 0 ? Json(1.0) : Json{{"bounds", {-1.0, 1.0}}});
    }
    targets.push_back(t);
    Commit();
  }
  Mark("add target");
  RowError("targets");
}

// The lumped network's masses and springs, each marked modifiable or not: a modifiable one is an
// element of the specification with value 0 (the structure keeps the physical one), bounds on
// its modification and the physical value as `original` (thesis B §2.4.1, Table 2.2).
void AssignPanel::DrawStructureElements(const io::Project& project) {
  const auto* net = std::get_if<structure::LumpedNetwork>(&project.model.structure->spec);
  if (!net) return;
  Heading("Modifiable elements of the structure (thesis B figure 2.1: bold)");
  std::map<std::string, double> values;
  try {
    values = structure::EvaluateParameters(*net);
  } catch (const std::exception&) {
  }
  const auto value_of = [&](const structure::LumpedValue& v) {
    return v.parameter.empty() ? v.number : (values.count(v.parameter) ? values[v.parameter] : std::nan(""));
  };
  if (!settings_.contains("elements") || !settings_["elements"].is_array()) settings_["elements"] = Json::array();
  Json& elements = settings_["elements"];
  // The element of the specification that modifies mass `f` / spring (fi, fj) (fj −1: ground).
  const auto find = [&](bool mass, long fi, long fj) -> int {
    for (size_t k = 0; k < elements.size(); ++k) {
      const Json& e = elements[k];
      if (e.value("value", 0.0) != 0.0) continue;
      if (mass && e.contains("mass") && e["mass"].is_number_integer() && e["mass"].get<long>() == fi) return int(k);
      if (!mass && e.contains("spring") && e["spring"].is_array() && e["spring"].size() == 2) {
        const Json& a = e["spring"][0];
        const Json& b = e["spring"][1];
        const long ai = a.is_number_integer() ? a.get<long>() : -2;
        const long bi = b.is_number_integer() ? b.get<long>() : (b == "ground" ? -1 : -2);
        if ((ai == fi && bi == fj) || (ai == fj && bi == fi)) return int(k);
      }
    }
    return -1;
  };
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("structure", 5, flags)) return;
  ImGui::TableSetupColumn("element");
  ImGui::TableSetupColumn("value");
  ImGui::TableSetupColumn("modifiable");
  ImGui::TableSetupColumn("lower");
  ImGui::TableSetupColumn("upper");
  ImGui::TableHeadersRow();
  const auto free = [&](int m) { return m >= 0 && m < (int)free_of_mass_.size() ? free_of_mass_[m] : -1L; };
  const size_t rows = net->masses.size() + net->springs.size();
  int id = 0;
  for (size_t r = 0; r < rows; ++r) {
    const bool mass = r < net->masses.size();
    std::string label, unit;
    double physical;
    long fi, fj = -1;
    if (mass) {
      const auto& m = net->masses[r];
      label = m.name.empty() ? "mass " + std::to_string(r) : m.name;
      physical = value_of(m.mass);
      fi = free(static_cast<int>(r));
      unit = "kg";
    } else {
      const auto& s = net->springs[r - net->masses.size()];
      fi = free(s.i);
      fj = s.j == structure::kGround ? -1 : free(s.j);
      const std::string a = fi >= 0 && fi < Dofs() ? dof_names_[fi] : "?";
      const std::string b = s.j == structure::kGround ? "ground" : (fj >= 0 && fj < Dofs() ? dof_names_[fj] : "?");
      label = "k " + a + "-" + b;
      physical = value_of(s.value);
      unit = "N/m";
    }
    if (fi < 0 || (!mass && fj < 0 && net->springs[r - net->masses.size()].j != structure::kGround)) continue;
    ImGui::PushID(id++);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(label.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.6g %s", physical, unit.c_str());
    ImGui::TableNextColumn();
    const int k = find(mass, fi, fj);
    bool on = k >= 0;
    if (ImGui::Checkbox("##modifiable", &on)) {
      if (on) {
        Json e = {{"name", mass ? label : (fj < 0 ? "kg" + std::to_string(fi + 1) : label)}};
        if (mass) e["mass"] = fi;
        else e["spring"] = {Json(fi), fj < 0 ? Json("ground") : Json(fj)};
        e["value"] = 0;
        e["bounds"] = {0.0, std::isfinite(physical) ? physical : 1.0};
        if (std::isfinite(physical)) e["original"] = physical;
        elements.push_back(e);
      } else {
        elements.erase(elements.begin() + k);
      }
      Commit();
    }
    Mark("structure>" + label);
    if (k >= 0 && on) {
      Json& e = elements[k];
      if (!e.contains("bounds") || !e["bounds"].is_array() || e["bounds"].size() != 2) e["bounds"] = {0.0, 0.0};
      const std::string ep = "elements[" + std::to_string(k) + "]";
      for (int b = 0; b < 2; ++b) {
        ImGui::TableNextColumn();
        InputNumber(b ? "##upper" : "##lower", e["bounds"][b], ep + (b ? ".upper" : ".lower"));
      }
      RowError(ep);
    }
    ImGui::PopID();
  }
  ImGui::EndTable();
  FlushRowMessage();
}

// Every element of the specification (the marked ones and the auxiliary masses and springs).
void AssignPanel::DrawSpecElements() {
  Json& elements = settings_["elements"];
  Heading("Elements of the specification (masses kg, springs N/m)");
  if (elements.empty()) {
    ImGui::TextDisabled("none");
    return;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  int remove = -1;
  if (ImGui::BeginTable("elements", 6, flags)) {
    ImGui::TableSetupColumn("name");
    ImGui::TableSetupColumn("joins");
    ImGui::TableSetupColumn("base value");
    ImGui::TableSetupColumn("lower");
    ImGui::TableSetupColumn("upper");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    for (size_t k = 0; k < elements.size(); ++k) {
      Json& e = elements[k];
      const std::string ep = "elements[" + std::to_string(k) + "]";
      ImGui::PushID(static_cast<int>(k));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(e.value("name", std::string("?")).c_str());
      ImGui::TableNextColumn();
      if (e.contains("mass")) ImGui::Text("mass on %s", DofLabel(e["mass"]).c_str());
      else if (e.contains("spring") && e["spring"].is_array() && e["spring"].size() == 2)
        ImGui::Text("spring %s - %s", DofLabel(e["spring"][0]).c_str(), DofLabel(e["spring"][1]).c_str());
      ImGui::TableNextColumn();
      if (!e.contains("value")) e["value"] = 0.0;
      InputNumber("##value", e["value"], ep + ".value", 90.0f);
      if (e.contains("bounds") && e["bounds"].is_array() && e["bounds"].size() == 2) {
        for (int b = 0; b < 2; ++b) {
          ImGui::TableNextColumn();
          InputNumber(b ? "##upper" : "##lower", e["bounds"][b], ep + (b ? ".upper" : ".lower"), 90.0f);
        }
      } else {
        ImGui::TableNextColumn();
        ImGui::TextDisabled("fixed");
        ImGui::TableNextColumn();
      }
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("Remove")) remove = static_cast<int>(k);
      Mark(ep + ".remove");
      RowError(ep);
      ImGui::PopID();
    }
    RowError("elements");
    ImGui::EndTable();
    FlushRowMessage();
  }
  if (remove >= 0) {
    elements.erase(elements.begin() + remove);
    Commit();
  }
}

// Explicit topology parameters: their bounds (the matrices stay in the JSON).
void AssignPanel::DrawParameters() {
  if (!settings_.contains("parameters") || !settings_["parameters"].is_array() || settings_["parameters"].empty()) return;
  Json& params = settings_["parameters"];
  Heading("Parameters with topology matrices");
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("parameters", 4, flags)) return;
  ImGui::TableSetupColumn("name");
  ImGui::TableSetupColumn("unit");
  ImGui::TableSetupColumn("lower");
  ImGui::TableSetupColumn("upper");
  ImGui::TableHeadersRow();
  for (size_t k = 0; k < params.size(); ++k) {
    Json& q = params[k];
    const std::string qp = "parameters[" + std::to_string(k) + "]";
    ImGui::PushID(static_cast<int>(k));
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(q.value("name", std::string("?")).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(q.value("unit", std::string()).c_str());
    if (!q.contains("bounds") || !q["bounds"].is_array() || q["bounds"].size() != 2) q["bounds"] = {0.0, 0.0};
    for (int b = 0; b < 2; ++b) {
      ImGui::TableNextColumn();
      InputNumber(b ? "##upper" : "##lower", q["bounds"][b], qp + (b ? ".upper" : ".lower"), 90.0f);
    }
    RowError(qp);
    ImGui::PopID();
  }
  ImGui::EndTable();
  FlushRowMessage();
}

// An auxiliary mass or spring (thesis B ch. 3): on existing dofs or on a new auxiliary dof, to
// another dof or the ground, with the bounds of its value (a new element starts at 0).
void AssignPanel::DrawAddElement() {
  Heading("Add an auxiliary mass or spring (thesis B eq. (3.2))");
  static const char* kKinds[] = {"mass", "spring"};
  ImGui::SetNextItemWidth(ComboWidth(kKinds, 2));
  ImGui::Combo("##addkind", &add_kind_, kKinds, 2);
  Mark("add>kind");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputText("name##add", add_name_, sizeof add_name_);
  Mark("add>name");
  std::vector<std::string> is = dof_names_, js = dof_names_;
  is.push_back("new auxiliary dof");
  js.push_back("ground");
  add_i_ = std::clamp(add_i_, 0, Dofs());
  add_j_ = std::clamp(add_j_, 0, Dofs());
  const auto combo = [](const char* id, int* v, const std::vector<std::string>& items) {
    ImGui::SetNextItemWidth(ComboWidth(items));
    if (ImGui::BeginCombo(id, items[*v].c_str())) {
      for (int k = 0; k < (int)items.size(); ++k)
        if (ImGui::Selectable(items[k].c_str(), k == *v)) *v = k;
      ImGui::EndCombo();
    }
  };
  combo(add_kind_ == 0 ? "on dof" : "i", &add_i_, is);
  Mark("add>i");
  if (add_i_ == Dofs()) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80);
    ImGui::InputText("new dof name", add_aux_, sizeof add_aux_);
    Mark("add>aux");
  }
  if (add_kind_ == 1) {
    ImGui::SameLine();
    combo("j", &add_j_, js);
    Mark("add>j");
  }
  ImGui::SetNextItemWidth(90);
  ImGui::InputDouble("lower##add", &add_lo_, 0, 0, "%.6g");
  Mark("add>lower");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputDouble("upper##add", &add_hi_, 0, 0, "%.6g");
  Mark("add>upper");
  ImGui::SameLine();
  if (ImGui::Button("Add element")) {
    add_error_.clear();
    const std::string name = add_name_;
    const std::string aux = add_aux_;
    if (name.empty()) add_error_ = "name: expected a name for the element";
    else if (add_i_ == Dofs() && aux.empty()) add_error_ = "new dof name: expected a name for the auxiliary dof";
    else if (add_i_ == Dofs() && std::find(dof_names_.begin(), dof_names_.end(), aux) != dof_names_.end())
      add_error_ = "new dof name: \"" + aux + "\" is already a dof";
    else if (add_kind_ == 1 && add_i_ == add_j_) add_error_ = "j: a spring joins two different dofs";
    if (add_error_.empty()) {
      const Json before = settings_;
      Json i = add_i_ < Dofs() ? (add_i_ < primary_dofs_ ? Json(add_i_) : Json(dof_names_[add_i_])) : Json(aux);
      if (add_i_ == Dofs()) AddAuxiliaryDof(aux);
      Json e = {{"name", name}};
      if (add_kind_ == 0) e["mass"] = i;
      else e["spring"] = {i, add_j_ == Dofs() ? Json("ground") : (add_j_ < primary_dofs_ ? Json(add_j_) : Json(dof_names_[add_j_]))};
      e["value"] = 0.0;
      e["bounds"] = {add_lo_, add_hi_};
      settings_["elements"].push_back(e);
      Commit();
      if (!error_.empty()) settings_ = before;  // keep the form, not a refused element
      else add_name_[0] = add_aux_[0] = '\0';
    }
  }
  Mark("add>add");
  if (!add_error_.empty()) ImGui::TextColored(kErrorColor, "%s", add_error_.c_str());
}

// The chain of dofs (model masses on a line, auxiliary dofs below), springs as lines (to the
// ground: down to the hatched frame); what the specification may modify in bold blue, base
// elements in grey (thesis B figures 2.1, 3.1).
void AssignPanel::DrawSketch(const io::Project& project) {
  const int n = Dofs();
  if (n == 0 || n > 24) return;
  const auto* net = std::get_if<structure::LumpedNetwork>(&project.model.structure->spec);
  Heading("Sketch");
  const float w = std::max(200.0f, ImGui::GetContentRegionAvail().x), h = 110.0f;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("sketch", ImVec2(w, h));
  Mark("sketch");
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const int aux0 = primary_dofs_;
  const int primary = std::max(1, aux0);
  const float box = 16.0f, ground_y = o.y + h - 8.0f;
  std::vector<ImVec2> at(n);
  for (int j = 0; j < n; ++j) {
    if (j < aux0) at[j] = ImVec2(o.x + w * (j + 0.5f) / primary, o.y + 22.0f);
    else at[j] = ImVec2(o.x + w * (j - aux0 + 0.7f) / std::max(1, n - aux0 + 1), o.y + 62.0f);
  }
  const ImU32 grey = IM_COL32(150, 150, 150, 255), blue = IM_COL32(31, 119, 180, 255), text = ImGui::GetColorU32(ImGuiCol_Text);
  dl->AddLine(ImVec2(o.x, ground_y), ImVec2(o.x + w, ground_y), grey, 1.5f);
  for (float x = o.x; x < o.x + w; x += 8.0f) dl->AddLine(ImVec2(x, ground_y), ImVec2(x - 5, ground_y + 6), grey);
  const auto link = [&](int i, int j, ImU32 col, float thick) {
    if (i < 0 || i >= n) return;
    ImVec2 a = at[i];
    ImVec2 b = j >= 0 && j < n ? at[j] : ImVec2(a.x + (i < aux0 ? 6.0f : 0.0f), ground_y);
    if (j < 0 && i < aux0) a.x += 6.0f;
    dl->AddLine(a, b, col, thick);
  };
  if (net && (int)free_of_mass_.size() == (int)net->masses.size())
    for (const auto& s : net->springs)
      link(free_of_mass_[s.i], s.j == structure::kGround ? -1 : free_of_mass_[s.j], grey, 1.5f);
  const auto index = [&](const Json& ref) -> int {
    if (ref.is_number_integer()) return ref.get<int>();
    if (ref == "ground") return -1;
    if (ref.is_string()) {
      auto it = std::find(dof_names_.begin(), dof_names_.end(), ref.get<std::string>());
      return it == dof_names_.end() ? -2 : int(it - dof_names_.begin());
    }
    return -2;
  };
  std::vector<bool> modified_mass(n, false);
  for (const Json& e : settings_.value("elements", Json::array())) {
    const bool modifiable = e.contains("bounds");
    if (e.contains("spring") && e["spring"].is_array() && e["spring"].size() == 2) {
      const int i = index(e["spring"][0]), j = index(e["spring"][1]);
      if (i >= 0 && j >= -1) link(i, j, modifiable ? blue : grey, modifiable ? 3.5f : 1.5f);
    } else if (e.contains("mass")) {
      const int i = index(e["mass"]);
      if (i >= 0 && i < n) modified_mass[i] = modified_mass[i] || modifiable;
    }
  }
  for (int j = 0; j < n; ++j) {
    const ImVec2 a(at[j].x - box / 2, at[j].y - box / 2), b(at[j].x + box / 2, at[j].y + box / 2);
    dl->AddRectFilled(a, b, j < aux0 ? IM_COL32(235, 235, 235, 255) : IM_COL32(255, 225, 190, 255));
    dl->AddRect(a, b, modified_mass[j] ? blue : grey, 0.0f, 0, modified_mass[j] ? 3.0f : 1.0f);
    const ImVec2 ts = ImGui::CalcTextSize(dof_names_[j].c_str());
    dl->AddText(ImVec2(at[j].x - ts.x / 2, a.y - ts.y - 1), text, dof_names_[j].c_str());
  }
}

void AssignPanel::DrawRun(const StudyResult* last, bool running) {
  ImGui::BeginDisabled(running || !error_.empty());
  if (ImGui::Button("Run")) {
    if (hooks_->run) hooks_->run();
  }
  ImGui::EndDisabled();
  Mark("run");
  ImGui::SameLine();
  if (running) {
    ImGui::TextDisabled("running: progress over lambda and Cancel in the solver panel");
    return;
  }
  if (!last) {
    ImGui::TextDisabled("not run with these settings yet");
    return;
  }
  if (last->status != StudyStatus::kOk) {
    ImGui::TextColored(kErrorColor, "%s: %s", ToString(last->status), last->message.c_str());
    return;
  }
  // One line per target, published for the browser tests (what the user reads here).
  std::string summary;
  for (int h = 1;; ++h) {
    const double* f = last->Find("frequency_hz_" + std::to_string(h));
    const double* c = last->Find("cos_" + std::to_string(h));
    const double* e = last->Find("freq_error_hz_" + std::to_string(h));
    if (!f || !c || !e) break;
    char line[160];
    std::snprintf(line, sizeof line, "target %d: %.4f Hz (error %+.4f Hz), cosine %.5f", h, *f, *e, *c);
    summary += (summary.empty() ? "" : "\n") + std::string(line);
  }
  ImGui::NewLine();
  ImGui::TextUnformatted(summary.c_str());
  PublishReadout(std::string(kTitle) + ">result", summary);
}

void AssignPanel::DrawPanel(const StudySpec& spec, const StudyResult* last, bool running, const StudyViewHooks& hooks) {
  hooks_ = &hooks;
  message_shown_ = false;
  Sync(spec, hooks.project);
  ImGui::Text("%s: assignment by structural modification (thesis B ch. 2-3)", spec.name.c_str());
  if (!dof_error_.empty()) ImGui::TextColored(kErrorColor, "%s", dof_error_.c_str());
  if (!error_.empty()) {
    ImGui::TextColored(kErrorColor, "Not applied (the fields keep your edit):");
    ImGui::SameLine();
    if (ImGui::SmallButton("Revert")) synced_.clear();  // reloads from the project next frame
    Mark("revert");
  }
  DrawRun(last, running);
  DrawTargets();
  if (hooks.project) {
    DrawStructureElements(*hooks.project);
    DrawSketch(*hooks.project);
  }
  DrawSpecElements();
  DrawParameters();
  DrawAddElement();
  if (!error_.empty() && !message_shown_) {
    // A refusal the form has no row for (a constraint, the regularization, the whole project).
    ImGui::TextColored(kErrorColor, "%s", error_.c_str());
    Mark("message");
  }
  hooks_ = nullptr;
}

EW_REGISTER_STUDY_VIEW(AssignPanel);

}  // namespace

}  // namespace ew::ui
