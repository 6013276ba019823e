// The pole-placement panel (study "pole_placement", thesis B ch. 6): the study's specification as
// a form. The system is the project's structural model (its M, C, K on the free dofs, plus the
// study's Rayleigh term); the input b is a dof or a vector; the output dof of the closed-loop
// responses. The poles to assign are typed (a complex pole edits its conjugate with it) or picked
// by clicking on the pole map (a click adds the conjugate pair, or a real pole on the real axis);
// the LMI region is a list of named parts with their parameters, shaded on the map with the
// open-loop poles of the model and, after a run, the closed-loop ones (figure 6.4). Run starts the
// study (progress and Cancel in the workbench's solver panel); the result's summary and the
// closed-loop frequency and impulse responses (buttons open them in the Study results window).
//
// Every committed edit (Enter or leaving a field, a combo, a button, a click on the map) replaces
// the study's settings through the workbench (StudyViewHooks::apply: one undo step, the whole
// project validated); a refused edit keeps the form and shows the reason. The form follows the
// project when it changes underneath (undo, the JSON editor, another project).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "figure_view.h"
#include "model/structural_analysis.h"
#include "poles/lmi_region.h"
#include "poles/pole_placement.h"
#include "structure/lumped.h"
#include "study/pole_map.h"
#include "views/readouts.h"
#include "views/study_view.h"
#include "widget_sizes.h"

namespace ew::ui {

namespace {

using io::Json;
using Complex = std::complex<double>;

constexpr const char* kTitle = "Pole placement";
const ImVec4 kErrorColor(0.8f, 0.1f, 0.1f, 1.0f);
const char* const kRegionTypes[] = {"half_plane", "sector", "disk", "strip"};

void Heading(const char* text) {
  ImGui::Spacing();
  ImGui::TextUnformatted(text);
  ImGui::Separator();
}

double Number(const Json& j, const char* key, double fallback) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

// The region of the settings as far as it can be drawn (parts with bad parameters are skipped:
// the project's validation reports them).
poles::RegionSpec DrawableRegion(const Json& settings) {
  poles::RegionSpec r;
  if (!settings.contains("region") || !settings["region"].is_array()) return r;
  for (const Json& q : settings["region"]) {
    const std::string type = q.is_object() ? q.value("type", std::string()) : std::string();
    if (type == "half_plane") r.parts.push_back(poles::LmiRegion::HalfPlane(Number(q, "alpha", 0.0)));
    const double z = Number(q, "zeta_min", -1.0), rad = Number(q, "radius", -1.0), w = Number(q, "omega", -1.0);
    if (type == "sector" && z >= 0.0 && z <= 0.999) r.parts.push_back(poles::LmiRegion::Sector(z));
    if (type == "disk" && rad > 0.0) r.parts.push_back(poles::LmiRegion::Disk(Number(q, "center", 0.0), rad));
    if (type == "strip" && w > 0.0) r.parts.push_back(poles::LmiRegion::Strip(w));
  }
  return r;
}

poles::CVec Targets(const Json& settings) {
  std::vector<Complex> z;
  if (settings.contains("targets") && settings["targets"].is_array())
    for (const Json& t : settings["targets"])
      if (t.is_array() && t.size() == 2 && t[0].is_number() && t[1].is_number())
        z.emplace_back(t[0].get<double>(), t[1].get<double>());
  poles::CVec v(static_cast<long>(z.size()));
  for (size_t i = 0; i < z.size(); ++i) v[static_cast<long>(i)] = z[i];
  return v;
}

class PolePlacementPanel final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "pole_placement"; }
  const char* panel_title() const override { return kTitle; }
  void DrawPanel(const StudySpec& spec, const StudyResult* last, bool running, const StudyViewHooks& hooks) override;

 private:
  void Sync(const StudySpec& spec, const io::Project* project);
  void LoadSystem(const io::Project& project);
  void Commit();
  void Mark(const std::string& name) const {
    if (hooks_->mark) hooks_->mark(name);
  }
  void CommitIfDone() {
    if (ImGui::IsItemDeactivatedAfterEdit()) Commit();
  }
  bool InputNumber(const char* id, Json& slot, const std::string& mark, float width = 100.0f);

  void DrawInput();
  void DrawTargets();
  void DrawRegion();
  void DrawMap(const StudyResult* last);
  void DrawRun(const StudyResult* last, bool running);
  void AddPole(Complex z);

  const StudyViewHooks* hooks_ = nullptr;
  std::string study_, synced_;
  Json settings_;
  std::vector<std::string> dof_names_;
  poles::CVec open_loop_;
  std::string system_error_;
  std::string error_;
  char b_text_[256] = "";
  int add_type_ = 0;
};

void PolePlacementPanel::Sync(const StudySpec& spec, const io::Project* project) {
  std::string text = spec.settings.dump();
  if (project && project->document.contains("model")) text += project->document["model"].dump();
  if (spec.name == study_ && text == synced_) return;
  study_ = spec.name;
  synced_ = text;
  settings_ = spec.settings;
  error_.clear();
  std::string b;
  if (settings_.contains("b") && settings_["b"].is_array())
    for (const Json& v : settings_["b"]) {
      char num[32];
      std::snprintf(num, sizeof num, "%s%.6g", b.empty() ? "" : ", ", v.is_number() ? v.get<double>() : 0.0);
      b += num;
    }
  std::snprintf(b_text_, sizeof b_text_, "%s", b.c_str());
  if (project) LoadSystem(*project);
}

// The model's dofs and open-loop poles (with the study's Rayleigh term and input), for the pick
// lists and the map; the study itself validates and runs the same system.
void PolePlacementPanel::LoadSystem(const io::Project& p) {
  dof_names_.clear();
  open_loop_.resize(0);
  system_error_.clear();
  if (!p.model.IsStructural()) {
    system_error_ = "the model is not structural (lumped, beam): a pole_placement study needs M, C, K";
    return;
  }
  try {
    const model::StructuralAnalysis& a = p.model.Analysis();
    const auto* net = std::get_if<structure::LumpedNetwork>(&p.model.structure->spec);
    for (long f : a.free_to_full) {
      if (net && !net->masses[f].name.empty()) dof_names_.push_back(net->masses[f].name);
      else if (p.model.kind == ModelKind::kBeam) dof_names_.push_back((f % 2 ? "th" : "w") + std::to_string(f / 2));
      else dof_names_.push_back("q" + std::to_string(f));
    }
    poles::SecondOrderSystem sys;
    sys.M = Eigen::MatrixXd(a.matrices.M);
    sys.K = Eigen::MatrixXd(a.matrices.K);
    const long n = sys.M.rows();
    sys.C = a.matrices.C.size() == 0 ? Eigen::MatrixXd::Zero(n, n) : Eigen::MatrixXd(a.matrices.C);
    if (settings_.contains("rayleigh") && settings_["rayleigh"].is_array() && settings_["rayleigh"].size() == 2)
      sys.C += settings_["rayleigh"][0].get<double>() * sys.M + settings_["rayleigh"][1].get<double>() * sys.K;
    sys.b = Eigen::VectorXd::Unit(n, 0);
    open_loop_ = poles::OpenLoopPoles(sys);
  } catch (const std::exception& e) {
    system_error_ = e.what();
  }
}

void PolePlacementPanel::Commit() {
  if (!hooks_->apply) return;
  error_ = hooks_->apply(settings_);
}

bool PolePlacementPanel::InputNumber(const char* id, Json& slot, const std::string& mark, float width) {
  double v = slot.is_number() ? slot.get<double>() : 0.0;
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::InputDouble(id, &v, 0, 0, "%.6g");
  if (changed) slot = v;
  Mark(mark);
  return changed;
}

void PolePlacementPanel::DrawInput() {
  Heading("System and input (thesis B eq. (6.1): M q'' + C q' + K q = b u)");
  const int n = static_cast<int>(dof_names_.size());
  ImGui::Text("%d dofs, %d open-loop poles", n, static_cast<int>(open_loop_.size()));
  std::vector<std::string> inputs = dof_names_;
  inputs.push_back("vector b");
  int input = settings_.contains("b") ? n : (settings_.contains("input_dof") && settings_["input_dof"].is_number_integer()
                                                 ? settings_["input_dof"].get<int>() : 0);
  input = std::clamp(input, 0, n);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("input (force on)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ComboWidth(inputs));
  if (ImGui::BeginCombo("##input", inputs[input].c_str())) {
    for (int k = 0; k <= n; ++k)
      if (ImGui::Selectable(inputs[k].c_str(), k == input) && k != input) {
        if (k < n) {
          settings_.erase("b");
          settings_["input_dof"] = k;
        } else {
          settings_.erase("input_dof");
          Json b = Json::array();
          for (int j = 0; j < n; ++j) b.push_back(j == input ? 1.0 : 0.0);
          settings_["b"] = b;
        }
        synced_.clear();  // reload the b text from what is applied
        Commit();
      }
    ImGui::EndCombo();
  }
  Mark("input");
  if (settings_.contains("b")) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(260);
    ImGui::InputText("b (comma separated)", b_text_, sizeof b_text_);
    Mark("b");
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      Json b = Json::array();
      std::stringstream in(b_text_);
      std::string item;
      while (std::getline(in, item, ',')) {
        try {
          b.push_back(std::stod(item));
        } catch (const std::exception&) {
          b.push_back(item);  // refused by the validation, naming settings.b
        }
      }
      settings_["b"] = b;
      Commit();
    }
  }
  std::vector<std::string> outputs = {"auto (input dof)"};
  outputs.insert(outputs.end(), dof_names_.begin(), dof_names_.end());
  int output = settings_.contains("output_dof") && settings_["output_dof"].is_number_integer()
                   ? std::clamp(settings_["output_dof"].get<int>() + 1, 0, n) : 0;
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("output of the responses");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ComboWidth(outputs));
  if (ImGui::BeginCombo("##output", outputs[output].c_str())) {
    for (int k = 0; k <= n; ++k)
      if (ImGui::Selectable(outputs[k].c_str(), k == output) && k != output) {
        if (k == 0) settings_.erase("output_dof");
        else settings_["output_dof"] = k - 1;
        Commit();
      }
    ImGui::EndCombo();
  }
  Mark("output");
}

// A new target: a conjugate pair, or one real pole when z is (nearly) on the real axis.
void PolePlacementPanel::AddPole(Complex z) {
  if (!settings_.contains("targets") || !settings_["targets"].is_array()) settings_["targets"] = Json::array();
  settings_["targets"].push_back({z.real(), std::abs(z.imag())});
  if (z.imag() != 0.0) settings_["targets"].push_back({z.real(), -std::abs(z.imag())});
  Commit();
}

void PolePlacementPanel::DrawTargets() {
  Heading("Poles to assign (rad/s; click on the map to add a conjugate pair)");
  if (!settings_.contains("targets") || !settings_["targets"].is_array()) settings_["targets"] = Json::array();
  Json& targets = settings_["targets"];
  int remove = -1;
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("targets", 4, flags)) {
    ImGui::TableSetupColumn("#");
    ImGui::TableSetupColumn("Re");
    ImGui::TableSetupColumn("Im");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    for (size_t i = 0; i < targets.size(); ++i) {
      Json& t = targets[i];
      if (!t.is_array() || t.size() != 2) t = Json::array({0.0, 0.0});
      const std::string p = "targets[" + std::to_string(i) + "]";
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%zu", i + 1);
      // The partner: the target that is this one's conjugate before the edit.
      const Json before = t;
      int partner = -1;
      if (before[1].is_number() && before[1].get<double>() != 0.0)
        for (size_t k = 0; k < targets.size(); ++k)
          if (k != i && targets[k] == Json::array({before[0], -before[1].get<double>()})) {
            partner = static_cast<int>(k);
            break;
          }
      for (int c = 0; c < 2; ++c) {
        ImGui::TableNextColumn();
        const bool changed = InputNumber(c ? "##im" : "##re", t[c], p + (c ? ".im" : ".re"));
        if (changed && partner >= 0) targets[partner] = Json::array({t[0], t[1].is_number() ? -t[1].get<double>() : 0.0});
        CommitIfDone();
      }
      ImGui::TableNextColumn();
      if (ImGui::SmallButton("Remove")) remove = static_cast<int>(i);
      Mark(p + ".remove");
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (ImGui::SmallButton("Add a pair")) {
    // Next to the last target, or at the lowest open-loop pole damped to 10 %.
    Complex z(-10.0, 100.0);
    if (!targets.empty() && targets.back().is_array() && targets.back()[0].is_number())
      z = Complex(targets.back()[0].get<double>(), std::abs(targets.back()[1].get<double>()) * 1.2 + 1.0);
    else if (open_loop_.size() > 0)
      z = std::abs(open_loop_[0]) * Complex(-0.1, std::sqrt(0.99));
    AddPole(z);
  }
  Mark("targets>add");
  std::string form;
  for (const Json& t : targets) {
    char line[80];
    std::snprintf(line, sizeof line, "%s%.6g%+.6gi", form.empty() ? "" : "; ", t[0].is_number() ? t[0].get<double>() : 0.0,
                  t[1].is_number() ? t[1].get<double>() : 0.0);
    form += line;
  }
  PublishReadout(std::string(kTitle) + ">targets", form);
  if (remove >= 0) {
    targets.erase(targets.begin() + remove);
    Commit();
  }
}

void PolePlacementPanel::DrawRegion() {
  Heading("LMI region of the free poles (thesis B eq. (6.9), the intersection of the parts)");
  if (!settings_.contains("region") || !settings_["region"].is_array()) settings_["region"] = Json::array();
  Json& region = settings_["region"];
  int remove = -1;
  for (size_t k = 0; k < region.size(); ++k) {
    Json& q = region[k];
    const std::string p = "region[" + std::to_string(k) + "]";
    ImGui::PushID(static_cast<int>(k));
    const std::string type = q.is_object() ? q.value("type", std::string()) : std::string();
    ImGui::AlignTextToFramePadding();
    ImGui::Text("%s", type.c_str());
    auto param = [&](const char* key, const char* label, double fallback) {
      ImGui::SameLine();
      ImGui::TextUnformatted(label);
      ImGui::SameLine();
      if (!q.contains(key)) q[key] = fallback;
      InputNumber((std::string("##") + key).c_str(), q[key], p + "." + key, 90.0f);
      CommitIfDone();
    };
    if (type == "half_plane") param("alpha", "Re z < -alpha, alpha", 1.0);
    else if (type == "sector") param("zeta_min", "damping ratio >", 0.1);
    else if (type == "disk") param("center", "|z - center| < radius, center", -1.0), param("radius", "radius", 1.0);
    else if (type == "strip") param("omega", "|Im z| < omega", 1.0);
    else ImGui::SameLine(), ImGui::TextDisabled("(edit R, S in the JSON)");
    ImGui::SameLine();
    if (ImGui::SmallButton("Remove")) remove = static_cast<int>(k);
    Mark(p + ".remove");
    ImGui::PopID();
  }
  if (region.empty()) ImGui::TextDisabled("none: the minimum-norm gains, free poles unconstrained");
  ImGui::SetNextItemWidth(ComboWidth(kRegionTypes, 4));
  ImGui::Combo("##addtype", &add_type_, kRegionTypes, 4);
  Mark("region>type");
  ImGui::SameLine();
  if (ImGui::SmallButton("Add a part")) {
    static const Json kDefaults[] = {{{"type", "half_plane"}, {"alpha", 1.0}},
                                     {{"type", "sector"}, {"zeta_min", 0.1}},
                                     {{"type", "disk"}, {"center", -1.0}, {"radius", 1.0}},
                                     {{"type", "strip"}, {"omega", 1.0}}};
    region.push_back(kDefaults[std::clamp(add_type_, 0, 3)]);
    Commit();
  }
  Mark("region>add");
  ImGui::SameLine();
  ImGui::TextUnformatted("margin [rad/s]");
  ImGui::SameLine();
  if (!settings_.contains("margin")) settings_["margin"] = 0.0;
  InputNumber("##margin", settings_["margin"], "margin", 80.0f);
  CommitIfDone();
  if (remove >= 0) {
    region.erase(region.begin() + remove);
    if (region.empty()) settings_.erase("region");
    Commit();
  }
  if (settings_.contains("region") && settings_["region"].empty()) settings_.erase("region");
}

// Figure 6.4 of the current form: open-loop poles of the model, the targets, the region and the
// last run's closed-loop poles; a click adds the pair at the clicked point.
void PolePlacementPanel::DrawMap(const StudyResult* last) {
  poles::CVec closed;
  if (last)
    if (const Figure* f = last->FindFigure("pole_map"))
      for (const Series& s : f->panels[0].series)
        if (s.label == "closed loop") {
          closed.resize(static_cast<long>(s.x.size()));
          for (size_t i = 0; i < s.x.size(); ++i) closed[static_cast<long>(i)] = Complex(s.x[i], s.y[i]);
        }
  Figure fig = PoleMapFigure(open_loop_, Targets(settings_), closed, DrawableRegion(settings_));
  fig.title.clear();
  fig.panels[0].legend = false;  // the map is small: a legend line above it instead
  ImGui::TextColored(ImVec4(0.12f, 0.47f, 0.71f, 1), "x open loop");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.84f, 0.15f, 0.16f, 1), "<> closed loop");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.05f, 1), "o desired");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.17f, 0.63f, 0.17f, 1), "shaded: LMI region");
  const float w = std::max(300.0f, ImGui::GetContentRegionAvail().x);
  const ImVec2 start = ImGui::GetCursorScreenPos();
  const std::vector<plot::PlotInfo> infos = DrawFigure(fig, ImVec2(w, 320.0f), false, nullptr);
  const ImVec2 after = ImGui::GetCursorScreenPos();
  if (infos.empty()) return;
  const plot::PlotInfo& info = infos[0];
  // A button over the data area: the click's data coordinates (linear axes).
  ImGui::SetCursorScreenPos(info.area_min);
  ImGui::InvisibleButton("map", ImVec2(info.area_max.x - info.area_min.x, info.area_max.y - info.area_min.y));
  Mark("map");
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const double x = info.x_min + (info.x_max - info.x_min) * (m.x - info.area_min.x) / (info.area_max.x - info.area_min.x);
    double y = info.y_max - (info.y_max - info.y_min) * (m.y - info.area_min.y) / (info.area_max.y - info.area_min.y);
    if (std::abs(y) < 0.02 * (info.y_max - info.y_min)) y = 0.0;  // on the real axis: one real pole
    AddPole(Complex(x, y));
  }
  ImGui::SetCursorScreenPos(ImVec2(start.x, std::max(after.y, info.area_max.y + 40.0f)));
}

void PolePlacementPanel::DrawRun(const StudyResult* last, bool running) {
  ImGui::BeginDisabled(running || !error_.empty());
  if (ImGui::Button("Run")) {
    if (hooks_->run) hooks_->run();
  }
  ImGui::EndDisabled();
  Mark("run");
  ImGui::SameLine();
  if (running) {
    ImGui::TextDisabled("running: progress and Cancel in the solver panel");
    return;
  }
  if (!last) {
    ImGui::TextDisabled("not run with these settings yet");
    return;
  }
  if (last->status != StudyStatus::kOk) {
    ImGui::TextColored(kErrorColor, "%s: %s", ToString(last->status), last->message.c_str());
    PublishReadout(std::string(kTitle) + ">result", std::string(ToString(last->status)) + ": " + last->message);
    return;
  }
  auto q = [&](const char* name) {
    const double* v = last->Find(name);
    return v ? *v : std::nan("");
  };
  char text[400];
  std::snprintf(text, sizeof text,
                "%.0f poles assigned, largest residual %.3g; %.0f free poles in the region: %s (smallest margin "
                "%.4g rad/s); |f| = %.4g N s/m, |g| = %.4g N/m; SDP %.0f iterations; slowest closed-loop decay "
                "%.4g 1/s, peak |q/r| %.3g -> %.3g m/N",
                q("assigned"), q("assigned_residual_max"), q("free"), q("free_poles_in_region") > 0.5 ? "yes" : "NO",
                q("free_pole_margin_min"), q("gain_norm_f"), q("gain_norm_g"), q("sdp_iterations"),
                q("slowest_decay_rate"), q("frf_peak_open"), q("frf_peak_closed"));
  ImGui::NewLine();
  ImGui::TextWrapped("%s", text);
  PublishReadout(std::string(kTitle) + ">result", text);
  for (const char* name : {"pole_map", "frequency_response", "impulse_response"}) {
    if (!last->FindFigure(name)) continue;
    if (ImGui::SmallButton(name) && hooks_->inspect) hooks_->inspect(name);
    Mark(std::string("show>") + name);
    ImGui::SameLine();
  }
  ImGui::NewLine();
}

void PolePlacementPanel::DrawPanel(const StudySpec& spec, const StudyResult* last, bool running,
                                   const StudyViewHooks& hooks) {
  hooks_ = &hooks;
  Sync(spec, hooks.project);
  ImGui::Text("%s: receptance partial pole placement, free poles in an LMI region (thesis B ch. 6)", spec.name.c_str());
  if (!system_error_.empty()) ImGui::TextColored(kErrorColor, "%s", system_error_.c_str());
  if (!error_.empty()) {
    ImGui::TextColored(kErrorColor, "Not applied (the fields keep your edit): %s", error_.c_str());
    Mark("message");
    ImGui::SameLine();
    if (ImGui::SmallButton("Revert")) synced_.clear();
    Mark("revert");
  }
  DrawRun(last, running);
  DrawInput();
  DrawTargets();
  DrawRegion();
  Heading("Pole map (thesis B figure 6.4)");
  DrawMap(last);
  hooks_ = nullptr;
}

EW_REGISTER_STUDY_VIEW(PolePlacementPanel);

}  // namespace

}  // namespace ew::ui
