// The model-updating panel (study "model_updating", thesis B §5.3–5.5): the study's settings as a
// form. Measurements are imported from a JSON or CSV file (engine/update/measurements.h; a
// malformed file is refused with the file, the row and the reason, and the study keeps its data);
// the updating parameters are a table with their bounds and regularization weights Ω (eq. (5.18),
// (5.24)) and λ below it; after a run, the MAC heat map (figure 5.8), the frequency errors (5.26)
// before and after and the measured shapes over the model's are drawn from the study's figures
// (study/model_updating_figures.h).
//
// Every committed edit (Enter or leaving a field, a button) replaces the study's settings through
// the workbench (StudyViewHooks::apply: one undo step, the whole project validated); a refused
// edit keeps the form's fields and shows the reason under the table, as the assignment panel does.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "figure_view.h"
#include "update/measurements.h"
#include "views/readouts.h"
#include "views/study_view.h"

namespace ew::ui {

namespace {

using io::Json;

constexpr const char* kTitle = "Model updating";
const ImVec4 kErrorColor(0.8f, 0.1f, 0.1f, 1.0f);

void Heading(const char* text) {
  ImGui::Spacing();
  ImGui::TextUnformatted(text);
  ImGui::Separator();
}

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string BaseName(const std::string& path) {
  const size_t s = path.find_last_of("/\\");
  return s == std::string::npos ? path : path.substr(s + 1);
}

class UpdatePanel final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "model_updating"; }
  const char* panel_title() const override { return kTitle; }
  void DrawPanel(const StudySpec& spec, const StudyResult* last, bool running, const StudyViewHooks& hooks) override;

 private:
  void Sync(const StudySpec& spec);
  void Commit();
  void Mark(const std::string& name) const {
    if (hooks_->mark) hooks_->mark(name);
  }
  bool InputNumber(const char* id, Json& slot, const std::string& mark, float width = 110.0f);
  void Import();
  void DrawMeasured();
  void DrawParameters();
  void DrawRun(const StudyResult* last, bool running);
  void DrawFigures(const StudyResult& last);

  const StudyViewHooks* hooks_ = nullptr;
  std::string study_, synced_;
  Json settings_;
  std::string error_;         // the last refused edit (the workbench's message: path and reason)
  std::string import_error_;  // the last refused import (file, row, reason)
  char path_[512] = "";
  std::vector<FigureViewState> figure_state_;
};

void UpdatePanel::Sync(const StudySpec& spec) {
  const std::string text = spec.settings.dump();
  if (spec.name == study_ && text == synced_) return;
  study_ = spec.name;
  synced_ = text;
  settings_ = spec.settings;
  error_.clear();
}

void UpdatePanel::Commit() {
  if (!hooks_->apply) return;
  error_ = hooks_->apply(settings_);
}

bool UpdatePanel::InputNumber(const char* id, Json& slot, const std::string& mark, float width) {
  double v = slot.is_number() ? slot.get<double>() : 0.0;
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::InputDouble(id, &v, 0, 0, "%.6g");
  if (changed) slot = v;
  Mark(mark);
  if (ImGui::IsItemDeactivatedAfterEdit()) Commit();
  return changed;
}

// Reads the file, checks it (rows, lengths, dofs of the model), and puts it into the settings
// in place of the synthetic data.
void UpdatePanel::Import() {
  import_error_.clear();
  const std::string path = path_;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    import_error_ = path + ": cannot be read";
    return;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str(), name = BaseName(path);
  try {
    const update::MeasurementSet set = update::ParseMeasurements(text, name);
    if (hooks_->project && hooks_->project->model.IsStructural())
      update::MapToModel(set, *hooks_->project->model.structure, hooks_->project->model.Analysis());
    const size_t a = text.find_first_not_of(" \t\r\n");
    settings_["measured"] = a != std::string::npos && text[a] == '{' ? Json::parse(text) : Json(text);
    settings_["measured_name"] = name;
    settings_.erase("synthetic");
    Commit();
  } catch (const std::exception& e) {
    import_error_ = e.what();
  }
}

void UpdatePanel::DrawMeasured() {
  Heading("Measured modes (JSON or CSV; thesis B §5.3: physical frame, expansion)");
  std::string source;
  if (settings_.contains("measured")) {
    const Json& m = settings_["measured"];
    size_t modes = 0;
    if (m.is_object() && m.contains("modes") && m["modes"].is_array()) modes = m["modes"].size();
    if (m.is_string()) {
      std::stringstream ss(m.get<std::string>());
      std::string line;
      bool header = false;
      while (std::getline(ss, line)) {
        const size_t a = line.find_first_not_of(" \t\r");
        if (a == std::string::npos || line[a] == '#') continue;
        if (header) ++modes;
        header = true;
      }
    }
    source = "measured: " + settings_.value("measured_name", std::string("measured")) + ", " + std::to_string(modes) + " modes";
  } else if (settings_.contains("synthetic")) {
    const Json& y = settings_["synthetic"];
    source = "synthetic: " + std::to_string(y.value("modes", 7)) + " modes, shape noise " + Num(y.value("shape_noise", 0.0)) +
             ", frequency noise " + Num(y.value("frequency_noise", 0.0));
    if (y.contains("channels") && y["channels"].is_array())
      source += ", " + std::to_string(y["channels"].size()) + " sensors in the links' frames";
  }
  ImGui::TextUnformatted(source.c_str());
  PublishReadout(std::string(kTitle) + ">measured", source);
  ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 120.0f));
  ImGui::InputTextWithHint("##path", "measurements file (.json, .csv)", path_, sizeof path_);
  Mark("import_path");
  ImGui::SameLine();
  if (ImGui::Button("Import")) Import();
  Mark("import");
  if (!import_error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("Not imported: %s", import_error_.c_str());
    ImGui::PopStyleColor();
    Mark("import_error");
  }
  PublishReadout(std::string(kTitle) + ">import_error", import_error_);
}

void UpdatePanel::DrawParameters() {
  Heading("Updating parameters (Table 5.3): bounds and regularization weights (eq. (5.18), (5.24))");
  if (!settings_.contains("parameters") || !settings_["parameters"].is_array()) settings_["parameters"] = Json::array();
  Json& params = settings_["parameters"];
  std::string summary;
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("update_parameters", 6, flags)) {
    for (const char* c : {"name", "model parameter(s)", "lower", "upper", "omega", "unit"}) ImGui::TableSetupColumn(c);
    ImGui::TableHeadersRow();
    for (size_t k = 0; k < params.size(); ++k) {
      Json& q = params[k];
      if (!q.is_object()) continue;
      const std::string path = "parameters[" + std::to_string(k) + "]";
      ImGui::PushID(static_cast<int>(k));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(q.value("name", std::string("?")).c_str());
      ImGui::TableNextColumn();
      const Json of = q.value("of", Json());
      ImGui::TextUnformatted(of.is_string() ? of.get<std::string>().c_str() : of.dump().c_str());
      if (!q.contains("bounds") || !q["bounds"].is_array() || q["bounds"].size() != 2) q["bounds"] = Json::array({0.0, 0.0});
      ImGui::TableNextColumn();
      InputNumber("##lo", q["bounds"][0], path + ".bounds[0]");
      ImGui::TableNextColumn();
      InputNumber("##hi", q["bounds"][1], path + ".bounds[1]");
      ImGui::TableNextColumn();
      if (!q.contains("omega")) q["omega"] = 1.0;  // the default, shown
      InputNumber("##omega", q["omega"], path + ".omega", 70.0f);
      const Json& omega = q["omega"];
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(q.value("unit", std::string()).c_str());
      ImGui::PopID();
      const Json& b = q["bounds"];
      summary += (summary.empty() ? "" : "; ") + q.value("name", std::string("?")) + " [" +
                 Num(b[0].is_number() ? b[0].get<double>() : 0) + ", " + Num(b[1].is_number() ? b[1].get<double>() : 0) +
                 "] omega " + Num(omega.is_number() ? omega.get<double>() : 1.0);
    }
    ImGui::EndTable();
  }
  if (!settings_.contains("lambda")) settings_["lambda"] = 0.0;  // the default, shown
  ImGui::TextUnformatted("lambda (regularization, eq. (5.24))");
  ImGui::SameLine();
  InputNumber("##lambda", settings_["lambda"], "lambda", 90.0f);
  const Json& lambda = settings_["lambda"];
  summary += "; lambda " + Num(lambda.is_number() ? lambda.get<double>() : 0.0);
  PublishReadout(std::string(kTitle) + ">parameters", summary);
}

void UpdatePanel::DrawRun(const StudyResult* last, bool running) {
  ImGui::BeginDisabled(running || !error_.empty());
  if (ImGui::Button("Run")) {
    if (hooks_->run) hooks_->run();
  }
  ImGui::EndDisabled();
  Mark("run");
  ImGui::SameLine();
  if (running) {
    ImGui::TextDisabled("running");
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
  const double* eb = last->Find("freq_error_mean_before");
  const double* ea = last->Find("freq_error_mean_after");
  const double* mb = last->Find("mac_mean_before");
  const double* ma = last->Find("mac_mean_after");
  char line[200] = "";
  if (eb && ea) std::snprintf(line, sizeof line, "mean |frequency error| %.4f %% -> %.4f %%", *eb, *ea);
  std::string summary = line;
  if (mb && ma) {
    std::snprintf(line, sizeof line, ", mean MAC %.5f -> %.5f", *mb, *ma);
    summary += line;
  }
  ImGui::NewLine();
  ImGui::TextUnformatted(summary.c_str());
  PublishReadout(std::string(kTitle) + ">result", summary);
}

void UpdatePanel::DrawFigures(const StudyResult& last) {
  Heading("MAC, frequency errors before/after, mode shapes (figure 5.8, eq. (5.26), (5.27))");
  std::string drawn;
  const char* names[] = {"mac", "frequency_errors", "shape_overlay"};
  figure_state_.resize(3);
  const float w = std::max(200.0f, ImGui::GetContentRegionAvail().x);
  for (int k = 0; k < 3; ++k) {
    const Figure* f = last.FindFigure(names[k]);
    if (!f) continue;
    const float h = k == 2 ? 170.0f * static_cast<float>((f->panels.size() + 1) / 2) : 240.0f;
    DrawFigure(*f, ImVec2(w, h), true, &figure_state_[k]);
    Mark(std::string("figure>") + names[k]);
    drawn += (drawn.empty() ? "" : ", ") + std::string(names[k]);
  }
  PublishReadout(std::string(kTitle) + ">figures", drawn);
}

void UpdatePanel::DrawPanel(const StudySpec& spec, const StudyResult* last, bool running, const StudyViewHooks& hooks) {
  hooks_ = &hooks;
  Sync(spec);
  ImGui::Text("%s: model updating from measured modes (thesis B ch. 5)", spec.name.c_str());
  if (!error_.empty()) {
    ImGui::TextColored(kErrorColor, "Not applied (the fields keep your edit):");
    ImGui::SameLine();
    if (ImGui::SmallButton("Revert")) synced_.clear();  // reloads from the project next frame
    Mark("revert");
  }
  DrawRun(last, running);
  DrawMeasured();
  DrawParameters();
  if (!error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", error_.c_str());
    ImGui::PopStyleColor();
    Mark("message");
  }
  PublishReadout(std::string(kTitle) + ">message", error_);
  if (last && last->status == StudyStatus::kOk && !running) DrawFigures(*last);
  hooks_ = nullptr;
}

EW_REGISTER_STUDY_VIEW(UpdatePanel);

}  // namespace

}  // namespace ew::ui
