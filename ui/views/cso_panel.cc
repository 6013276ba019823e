#include "views/cso_panel.h"

#include <imgui.h>

#include <cmath>

#include "cso/cso_problem.h"
#include "widget_sizes.h"

namespace ew::ui {

namespace {

constexpr const char* kBoundKeys[4] = {"bounds.<parameter>", "bounds.Kp", "bounds.omega_c", "bounds.omega_b"};
constexpr const char* kBoundNames[4] = {"", "Kp", "omega_c", "omega_b"};

double NumberOr(const io::Json& v, double fallback) { return v.is_number() ? v.get<double>() : fallback; }

// The engine's default of `key` for study type `type` (its settings schema).
io::Json Default(const std::string& type, const std::string& key) {
  const StudyType* t = FindStudyType(type);
  const Setting* s = t ? t->settings.Find(key) : nullptr;
  return s ? s->default_value : io::Json();
}

// The value of dotted `key` in `settings`, else the engine's default; `key` may hold "<parameter>".
io::Json ValueOr(const io::Json& settings, const std::string& type, const std::string& key,
                 const std::string& parameter) {
  std::string resolved = key;
  if (size_t at = resolved.find("<parameter>"); at != std::string::npos) resolved.replace(at, 11, parameter);
  const io::Json* v = &settings;
  size_t from = 0;
  for (size_t dot = 0; v && dot != std::string::npos; from = dot + 1) {
    dot = resolved.find('.', from);
    const std::string part = resolved.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    v = v->is_object() && v->contains(part) ? &(*v)[part] : nullptr;
  }
  return v ? *v : Default(type, key);
}

void Heading(const char* text) {
  ImGui::Spacing();
  ImGui::TextUnformatted(text);
  ImGui::Separator();
}

}  // namespace

void CsoPanel::Load(const StudySpec& spec) {
  study_ = spec.name;
  loaded_text_ = spec.settings.dump();
  base_ = spec.settings.is_object() ? spec.settings : io::Json::object();
  type_ = spec.type;
  const bool pareto = type_ == "pareto";
  // pareto's parameter default depends on the model (Hy_percent for the block, m for lumped
  // models); the bounds it reads are then the written ones.
  parameter_ = base_.value("parameter", std::string(pareto ? "Hy_percent" : "m"));
  for (int i = 0; i < 4; ++i) {
    const io::Json b = ValueOr(base_, type_, kBoundKeys[i], parameter_);
    for (int j = 0; j < 2; ++j) bounds_[i][j] = b.is_array() && b.size() == 2 ? b[j].get<double>() : 0.0;
  }
  method_ = ValueOr(base_, type_, "method", parameter_) == "integrated" ? 1 : 0;
  lambda_ = std::abs(NumberOr(ValueOr(base_, type_, "nested.lambda", parameter_), 0.5) - cso::kGoldenLambda) < 1e-6;
  alpha_ = NumberOr(ValueOr(base_, type_, pareto ? "contour_alpha" : "alpha", parameter_), 0.0);
  starts_ = (int)NumberOr(ValueOr(base_, type_, method_ == 0 ? "nested.starts" : "integrated.starts", parameter_), 1);
  const io::Json ord = ValueOr(base_, type_, "orderings", parameter_);
  shape_ = frequency_ = false;
  for (const auto& o : ord) {
    shape_ |= o == "shape";
    frequency_ |= o == "frequency";
  }
  error_.clear();
}

io::Json CsoPanel::Edited() const {
  io::Json s = base_;
  for (int i = 0; i < 4; ++i) s["bounds"][i == 0 ? parameter_ : kBoundNames[i]] = {bounds_[i][0], bounds_[i][1]};
  if (type_ == "pareto") {
    s["method"] = method_ == 1 ? "integrated" : "nested";
    s["nested"]["lambda"] = lambda_ == 1 ? cso::kGoldenLambda : 0.5;
    s[method_ == 1 ? "integrated" : "nested"]["starts"] = starts_;
    s["contour_alpha"] = alpha_;
    io::Json ord = io::Json::array();
    if (shape_) ord.push_back("shape");
    if (frequency_) ord.push_back("frequency");
    s["orderings"] = ord;
  } else {
    s["alpha"] = alpha_;
  }
  return s;
}

void CsoPanel::Draw(const StudySpec& spec, const StudyResult* r, bool running, const Hooks& hooks) {
  if (spec.type != "cso" && spec.type != "pareto") {
    ImGui::TextDisabled("Select a cso or pareto study in the Project panel.");
    return;
  }
  if (spec.name != study_ || spec.settings.dump() != loaded_text_) Load(spec);
  const bool pareto = type_ == "pareto";
  ImGui::Text("%s (%s): %s", spec.name.c_str(), spec.type.c_str(),
              pareto ? "Pareto front of omega_b* against mass (thesis A §6-5 to §6-7)"
                     : "controller-structure optimization (thesis A chapter 5)");
  Heading("Settings");
  if (pareto) {
    ImGui::TextUnformatted("Model: PDSS, orderings");
    ImGui::SameLine();
    ImGui::Checkbox("shape", &shape_);
    ImGui::SameLine();
    ImGui::Checkbox("frequency", &frequency_);
    static const char* kMethods[] = {"nested", "integrated"};
    ImGui::SetNextItemWidth(ComboWidth(kMethods, 2));
    ImGui::Combo("method at each value", &method_, kMethods, 2);
    if (method_ == 0) {
      ImGui::SameLine();
      static const char* kLambdas[] = {"0.5 (dichotomous)", "0.618 (golden)"};
      ImGui::SetNextItemWidth(ComboWidth(kLambdas, 2));
      ImGui::Combo("step reduction lambda", &lambda_, kLambdas, 2);
    }
    ImGui::SetNextItemWidth(160);
    ImGui::InputInt("random starts", &starts_);
    ImGui::SetNextItemWidth(160);
    ImGui::InputDouble("alpha of the contour figure", &alpha_, 0.1, 1.0, "%.4g");
  } else {
    ImGui::TextWrapped("Models and methods: the study's `methods` (true, PDSS, integrated, nested "
                       "lambda 0.5 and golden) are all run.");
    ImGui::SetNextItemWidth(160);
    ImGui::InputDouble("alpha (mass weight of eq. (2-4))", &alpha_, 0.1, 1.0, "%.4g");
  }
  if (ImGui::BeginTable("bounds", 3, ImGuiTableFlags_SizingFixedFit)) {
    for (int i = 0; i < 4; ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(i == 0 ? parameter_.c_str() : kBoundNames[i]);
      for (int j = 0; j < 2; ++j) {
        ImGui::TableNextColumn();
        ImGui::SetNextItemWidth(130);
        ImGui::PushID(i * 2 + j);
        ImGui::InputDouble(j == 0 ? "lower" : "upper", &bounds_[i][j], 0, 0, "%.6g");
        ImGui::PopID();
      }
    }
    ImGui::EndTable();
  }
  ImGui::BeginDisabled(running);
  if (ImGui::Button("Apply and run")) {
    error_ = hooks.apply ? hooks.apply(Edited()) : "";
    if (error_.empty() && hooks.run) hooks.run();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Revert fields")) Load(spec);
  if (running) {
    ImGui::SameLine();
    ImGui::TextDisabled("running: progress and Cancel in the solver panel");
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", error_.c_str());

  Heading("Results against the thesis");
  if (!r) {
    ImGui::TextDisabled("not run yet");
    return;
  }
  if (!r->message.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", r->message.c_str());
  if (!r->checks.empty() &&
      ImGui::BeginTable("checks", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* c : {"quantity", "ours", "thesis", "tolerance", ""}) ImGui::TableSetupColumn(c);
    ImGui::TableHeadersRow();
    for (const Check& c : r->checks) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c.reference.quantity.c_str());
      if (!c.reference.source.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.reference.source.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.6g", c.value);
      ImGui::TableNextColumn();
      ImGui::Text("%.6g", c.reference.value);
      ImGui::TableNextColumn();
      if (c.reference.relative) ImGui::Text("%.3g %%", 100 * c.reference.tolerance);
      else ImGui::Text("%.3g", c.reference.tolerance);
      ImGui::TableNextColumn();
      if (c.pass) ImGui::TextColored(ImVec4(0.1f, 0.6f, 0.1f, 1), "reproduced");
      else ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "differs");
    }
    ImGui::EndTable();
  }
  Heading("Inspect the optimum");
  const std::pair<const char*, const char*> buttons[] = {
      {"Bode of L", pareto ? "optimum_loop" : "open_loop"},
      {"Sensitivity and bound", pareto ? "optimum_sensitivity" : "sensitivity"},
      {"Step and disturbance", "optimum_step"},
      {"Pareto front", "pareto"},
      {"alpha sweep", "alpha_sweep"},
      {"Contours", "contour"}};
  bool first = true;
  for (const auto& [label, fig] : buttons) {
    if (!r->FindFigure(fig)) continue;
    if (!first) ImGui::SameLine();
    first = false;
    if (ImGui::Button(label) && hooks.inspect) hooks.inspect(fig);
  }
  if (first) ImGui::TextDisabled("no figures in this result");
}

namespace {

// The panel as the workbench's view of cso and pareto studies.
class CsoPanelView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "cso" || type == "pareto"; }
  const char* panel_title() const override { return "CSO panel"; }
  void DrawPanel(const StudySpec& spec, const StudyResult* last, bool running,
                 const StudyViewHooks& hooks) override {
    panel_.Draw(spec, last, running, hooks);
  }

 private:
  CsoPanel panel_;
};
EW_REGISTER_STUDY_VIEW(CsoPanelView);

}  // namespace

}  // namespace ew::ui
