// The frequency-assignment panel (study "frequency_assignment", thesis B ch. 4): the study's
// specification as a form and its run with a live view of the flow. The eigenvalues of (M0, K0)
// with a "move" box and a target each (eq. (4.1): the others are kept); the modifiable
// parameters (the model's parameter bases summed, and the study's added elements) with the
// bounds of their modification ("none" is an infinite bound), and a model parameter made
// modifiable with one click; T_f and the scalings η, τ of (4.24). Run starts the study on a job
// of its own (ui/job.h) and plots, while it runs, F(P(t)) (4.16) and the projected system's
// eigenvalue errors (4.20) of every accepted step, with the flow's progress and Cancel; when it
// ends, the eigenvalue comparison of Tables 4.2/4.4/4.6.
//
// Every committed edit replaces the study's settings through the workbench (one undo step, the
// project validated); a refused edit keeps the form's fields and shows the reason, as the
// assignment panel does. The form follows the project when it changes underneath.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "assign/direct_update.h"
#include "job.h"
#include "plot/plot.h"
#include "study/spillover_study.h"
#include "views/readouts.h"
#include "views/result_table.h"
#include "views/study_view.h"

namespace ew::ui {

namespace {

using io::Json;

constexpr const char* kTitle = "Frequency assignment";
const ImVec4 kErrorColor(0.8f, 0.1f, 0.1f, 1.0f);

// A section of the panel (open at first; the user folds what is in the way of the plots).
bool Section(const char* text) {
  ImGui::Spacing();
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  return ImGui::CollapsingHeader(text);
}

std::string Number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The samples of the running flow, written by the job's thread, read by the frame.
struct LiveFlow {
  std::mutex mu;
  std::vector<double> t, F;
  std::vector<std::vector<double>> error;  // per eigenvalue: |λ_i(t) − wanted_i| / wanted_i in %
};

class SpilloverPanel final : public StudyView {
 public:
  ~SpilloverPanel() override {
    if (job_) job_->Cancel();  // the Job's destructor joins
  }
  bool Serves(const std::string& type) const override { return type == "frequency_assignment"; }
  const char* panel_title() const override { return kTitle; }
  void DrawPanel(const StudySpec& spec, const StudyResult* last, bool running, const StudyViewHooks& hooks) override;

 private:
  void Sync(const StudySpec& spec, const io::Project* project);
  void Commit();
  void Mark(const std::string& name) const {
    if (hooks_->mark) hooks_->mark(name);
  }
  bool InputNumber(const char* id, Json& slot, const std::string& mark, float width = 110.0f);
  void InputBound(const char* id, Json& slot, double fallback, const std::string& mark);
  void DrawEigenvalues();
  void DrawParameters();
  void DrawFlowSettings();
  void DrawRun(const StudySpec& spec, const StudyResult* last);
  void DrawLive();
  void StartRun(const StudySpec& spec);

  const StudyViewHooks* hooks_ = nullptr;
  std::string study_, synced_;
  Json settings_;
  std::string error_, spec_error_;
  Eigen::VectorXd lambda0_;                 // eigenvalues of (M0, K0), ascending
  std::vector<std::string> free_bases_;     // model parameter bases not yet modifiable
  std::vector<double> free_values_;
  int add_basis_ = 0;
  // The panel's run.
  std::unique_ptr<Job> job_;
  std::shared_ptr<LiveFlow> live_;
  std::vector<bool> live_assigned_;
  std::string run_settings_;  // settings (dump) of the run shown
  StudyResult result_;
  bool have_result_ = false;
};

void SpilloverPanel::Sync(const StudySpec& spec, const io::Project* project) {
  std::string text = spec.settings.dump();
  if (project && project->document.contains("model")) text += project->document["model"].dump();
  if (spec.name == study_ && text == synced_) return;
  study_ = spec.name;
  synced_ = text;
  settings_ = spec.settings;
  error_.clear();
  spec_error_.clear();
  lambda0_.resize(0);
  free_bases_.clear();
  free_values_.clear();
  if (!project) return;
  try {
    const spillover_study::Spec s = spillover_study::ReadSpec(*project, io::JsonReader(spec.settings, "settings"));
    lambda0_ = assign::PencilEigenvalues(s.M0, s.K0);
    std::set<std::string> used;
    if (settings_.contains("parameters"))
      for (const Json& q : settings_["parameters"])
        if (q.contains("model") && q["model"].is_array())
          for (const Json& b : q["model"])
            if (b.is_string()) used.insert(b.get<std::string>());
    for (const auto& b : project->model.Analysis().parameters)
      if (!used.count(b.name)) {
        free_bases_.push_back(b.name);
        free_values_.push_back(b.value);
      }
  } catch (const std::exception& e) {
    spec_error_ = e.what();
  }
  add_basis_ = std::min(add_basis_, std::max(0, static_cast<int>(free_bases_.size()) - 1));
}

void SpilloverPanel::Commit() {
  if (!hooks_->apply) return;
  error_ = hooks_->apply(settings_);
}

bool SpilloverPanel::InputNumber(const char* id, Json& slot, const std::string& mark, float width) {
  double v = slot.is_number() ? slot.get<double>() : 0.0;
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::InputDouble(id, &v, 0, 0, "%.6g");
  if (changed) slot = v;
  Mark(mark);
  if (ImGui::IsItemDeactivatedAfterEdit()) Commit();
  return changed;
}

// A bound: a number, or null (infinite) when "none" is ticked.
void SpilloverPanel::InputBound(const char* id, Json& slot, double fallback, const std::string& mark) {
  ImGui::PushID(id);
  bool infinite = slot.is_null();
  if (ImGui::Checkbox("none", &infinite)) {
    slot = infinite ? Json(nullptr) : Json(fallback);
    Commit();
  }
  Mark(mark + ".none");
  if (!infinite) {
    ImGui::SameLine();
    InputNumber("##v", slot, mark, 90.0f);
  }
  ImGui::PopID();
}

// The eigenvalues of (M0, K0): tick the ones to move and give their targets (eq. (4.1)).
void SpilloverPanel::DrawEigenvalues() {
  if (!Section("Eigenvalues to move (thesis B eq. (4.1); the others are kept)")) return;
  if (!settings_.contains("assigned") || !settings_["assigned"].is_array()) settings_["assigned"] = Json::array();
  Json& as = settings_["assigned"];
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("eigenvalues", 5, flags)) return;
  ImGui::TableSetupColumn("mode");
  ImGui::TableSetupColumn("lambda0 [rad^2/s^2]");
  ImGui::TableSetupColumn("f0 [Hz]");
  ImGui::TableSetupColumn("move");
  ImGui::TableSetupColumn("target mu [rad^2/s^2]");
  ImGui::TableHeadersRow();
  for (long i = 0; i < lambda0_.size(); ++i) {
    const int mode = static_cast<int>(i + 1);
    auto it = std::find_if(as.begin(), as.end(), [&](const Json& e) { return e.value("mode", 0) == mode; });
    ImGui::PushID(mode);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%d", mode);
    ImGui::TableNextColumn();
    ImGui::Text("%.6g", lambda0_[i]);
    ImGui::TableNextColumn();
    ImGui::Text("%.5g", std::sqrt(std::max(0.0, lambda0_[i])) / (2 * M_PI));
    ImGui::TableNextColumn();
    bool move = it != as.end();
    if (ImGui::Checkbox("##move", &move)) {
      if (move) {
        as.push_back({{"mode", mode}, {"target", lambda0_[i]}});
        std::sort(as.begin(), as.end(), [](const Json& a, const Json& b) { return a.value("mode", 0) < b.value("mode", 0); });
      } else {
        as.erase(it);
      }
      Commit();
      ImGui::PopID();
      break;  // the array changed under the iterators: draw the rest next frame
    }
    Mark("move " + std::to_string(mode));
    ImGui::TableNextColumn();
    if (move) {
      Json& e = *it;
      if (e.contains("target_hz") && !e.contains("target")) {  // shown and edited as mu
        e["target"] = std::pow(2 * M_PI * e["target_hz"].get<double>(), 2);
        e.erase("target_hz");
      }
      InputNumber("##target", e["target"], "target " + std::to_string(mode), 130.0f);
      ImGui::SameLine();
      ImGui::TextDisabled("%.5g Hz", std::sqrt(std::max(0.0, e["target"].get<double>())) / (2 * M_PI));
    }
    ImGui::PopID();
  }
  ImGui::EndTable();
}

// The modifiable parameters and added elements with the bounds of their modification.
void SpilloverPanel::DrawParameters() {
  if (!Section("Modifiable parameters and the bounds of their modification (thesis B eq. (4.9), (4.21))")) return;
  int remove = -1;
  for (const char* key : {"parameters", "elements"}) {
    if (!settings_.contains(key) || !settings_[key].is_array()) continue;
    Json& list = settings_[key];
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable(key, 4, flags)) continue;
    ImGui::TableSetupColumn(std::string(key) == "parameters" ? "parameter (model bases)" : "added element");
    ImGui::TableSetupColumn("lower");
    ImGui::TableSetupColumn("upper");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    for (size_t k = 0; k < list.size(); ++k) {
      Json& q = list[k];
      const std::string p = std::string(key) + "[" + std::to_string(k) + "]";
      ImGui::PushID(p.c_str());
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      std::string label = q.value("name", std::string("?"));
      if (q.contains("model") && q["model"].is_array() && q["model"].size() > 1)
        label += " (" + std::to_string(q["model"].size()) + " bases)";
      ImGui::TextUnformatted(label.c_str());
      const bool modifiable = q.contains("bounds") && q["bounds"].is_array() && q["bounds"].size() == 2;
      if (modifiable) {
        for (int b = 0; b < 2; ++b) {
          ImGui::TableNextColumn();
          InputBound(b ? "upper" : "lower", q["bounds"][b], 0.0, p + (b ? ".upper" : ".lower"));
        }
      } else {
        ImGui::TableNextColumn();
        ImGui::TextDisabled("fixed");
        ImGui::TableNextColumn();
      }
      ImGui::TableNextColumn();
      if (std::string(key) == "parameters" && ImGui::SmallButton("remove")) remove = static_cast<int>(k);
      Mark(p + ".remove");
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (remove >= 0) {
    settings_["parameters"].erase(static_cast<size_t>(remove));
    Commit();
  }
  if (free_bases_.empty()) return;
  std::vector<const char*> names;
  for (const auto& s : free_bases_) names.push_back(s.c_str());
  ImGui::SetNextItemWidth(160);
  ImGui::Combo("##basis", &add_basis_, names.data(), static_cast<int>(names.size()));
  Mark("add basis");
  ImGui::SameLine();
  if (ImGui::Button("Make modifiable")) {
    // Bounds [−value, +inf): the element may vanish but not turn negative (Table 4.3's constraints).
    const std::string b = free_bases_[add_basis_];
    if (!settings_.contains("parameters")) settings_["parameters"] = Json::array();
    settings_["parameters"].push_back({{"name", b}, {"model", {b}}, {"bounds", {-free_values_[add_basis_], nullptr}}});
    Commit();
  }
  Mark("make modifiable");
}

void SpilloverPanel::DrawFlowSettings() {
  if (!Section("Flow (thesis B eq. (4.17), scalings of (4.24))")) return;
  for (const auto& [key, label, fallback] : {std::tuple{"t_final", "T_f", 100.0}, std::tuple{"mass_scale", "eta", 1.0},
                                             std::tuple{"stiffness_scale", "tau", 1.0}}) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine();
    if (!settings_.contains(key)) settings_[key] = fallback;
    InputNumber((std::string("##") + key).c_str(), settings_[key], key, 90.0f);
    ImGui::SameLine();
  }
  ImGui::NewLine();
}

void SpilloverPanel::StartRun(const StudySpec& spec) {
  auto project = std::make_shared<io::Project>(*hooks_->project);
  auto study = std::make_shared<StudySpec>(spec);
  live_ = std::make_shared<LiveFlow>();
  // The wanted spectrum: λ0 with the assigned ones replaced by their targets.
  Eigen::VectorXd wanted = lambda0_;
  live_assigned_.assign(static_cast<size_t>(wanted.size()), false);
  for (const Json& e : spec.settings["assigned"]) {
    const int m = e.value("mode", 0) - 1;
    if (m < 0 || m >= wanted.size()) continue;
    wanted[m] = e.contains("target") ? e["target"].get<double>() : std::pow(2 * M_PI * e.value("target_hz", 0.0), 2);
    live_assigned_[m] = true;
  }
  run_settings_ = spec.settings.dump();
  have_result_ = false;
  std::shared_ptr<LiveFlow> live = live_;
  job_ = std::make_unique<Job>([project, study, live, wanted](JobControl& c) {
    const auto sample = [&](const assign::FlowSample& h) {
      std::lock_guard<std::mutex> lock(live->mu);
      live->t.push_back(h.t);
      live->F.push_back(std::max(h.F, 1e-300));
      if (live->error.size() != static_cast<size_t>(wanted.size())) live->error.assign(wanted.size(), {});
      for (long i = 0; i < wanted.size() && i < h.lambda_projected.size(); ++i)
        live->error[i].push_back(std::max(100.0 * std::abs(h.lambda_projected[i] - wanted[i]) / wanted[i], 1e-8));
    };
    return spillover_study::RunFrequencyAssignment(*project, *study, c.Study(), sample);
  });
}

void SpilloverPanel::DrawLive() {
  if (!live_) return;
  std::vector<double> t, F;
  std::vector<std::vector<double>> err;
  {
    std::lock_guard<std::mutex> lock(live_->mu);
    t = live_->t;
    F = live_->F;
    err = live_->error;
  }
  if (t.empty()) return;
  char line[160];
  std::snprintf(line, sizeof line, "%zu steps, t = %.4g, F = %.4g", t.size(), t.back(), F.back());
  ImGui::TextUnformatted(line);
  PublishReadout(std::string(kTitle) + ">live", line);
  const float h = 220.0f;
  if (plot::BeginPlot("F(P(t)) (eq. (4.16))##spill_F", ImVec2(-1, h))) {
    plot::SetupAxis(plot::Axis::kX, "t");
    plot::SetupAxis(plot::Axis::kY, "F(P(t))", plot::Scale::kLog10);
    plot::SetupFit();
    plot::PlotLine("F", t.data(), F.data(), static_cast<int>(t.size()));
    plot::EndPlot();
  }
  Mark("plot F");
  if (plot::BeginPlot("Eigenvalues along the flow: error to the wanted spectrum##spill_eig", ImVec2(-1, h))) {
    plot::SetupAxis(plot::Axis::kX, "t");
    plot::SetupAxis(plot::Axis::kY, "relative error [%]", plot::Scale::kLog10);
    plot::SetupFit();
    std::vector<std::string> labels;
    for (size_t i = 0; i < err.size(); ++i)
      labels.push_back("lambda_" + std::to_string(i + 1) + (i < live_assigned_.size() && live_assigned_[i] ? " (assigned)" : ""));
    for (size_t i = 0; i < err.size(); ++i) {
      plot::ItemSpec s;
      s.style = i < live_assigned_.size() && live_assigned_[i] ? plot::LineStyle::kSolid : plot::LineStyle::kDashed;
      plot::PlotLine(labels[i].c_str(), t.data(), err[i].data(), static_cast<int>(std::min(t.size(), err[i].size())), s);
    }
    plot::EndPlot();
  }
  Mark("plot eigenvalues");
}

void SpilloverPanel::DrawRun(const StudySpec& spec, const StudyResult* last) {
  if (!Section("Run: F(P(t)) and the eigenvalues along the flow, the comparison")) return;
  const bool running = job_ && !job_->Done();
  ImGui::BeginDisabled(running || !error_.empty() || !hooks_->project || lambda0_.size() == 0);
  const bool start = ImGui::Button("Run flow");
  ImGui::EndDisabled();
  Mark("run");
  if (start) StartRun(spec);
  if (running || start) {
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) job_->Cancel();  // the flow stops at its next accepted step
    Mark("cancel");
    ImGui::SameLine();
    ImGui::ProgressBar(static_cast<float>(job_->Progress()), ImVec2(220, 0), job_->Stage().c_str());
    PublishReadout(std::string(kTitle) + ">status", "running: " + job_->Stage());
  } else if (job_ && job_->Done()) {
    if (!have_result_) {
      if (StudyResult* r = job_->Result<StudyResult>()) result_ = *r;
      else {
        result_ = StudyResult();
        result_.status = StudyStatus::kError;
        result_.message = job_->Error();
      }
      have_result_ = true;
    }
  }
  DrawLive();
  // The comparison of the panel's last run (while its settings are the study's), else the
  // workbench's last result of the study.
  const StudyResult* r = have_result_ && run_settings_ == spec.settings.dump() ? &result_ : last;
  if (running || start || !r) return;
  if (r->status != StudyStatus::kOk) {
    ImGui::TextColored(kErrorColor, "%s: %s", ToString(r->status), r->message.c_str());
    PublishReadout(std::string(kTitle) + ">status", std::string(ToString(r->status)) + ": " + r->message);
    return;
  }
  const double* a = r->Find("rel_error_assigned_max");
  const double* o = r->Find("rel_error_others_max");
  const double* t = r->Find("flow_time");
  const double* g = r->Find("flow_stopped_by_gradient");
  if (a && o && t && g) {
    const std::string s = "assigned: max error " + Number(*a) + " %, others (spill-over): max " + Number(*o) +
                          " %; flow to t = " + Number(*t) + (*g > 0 ? " (gradient below tolerance)" : " (reached T_f)");
    ImGui::TextWrapped("%s", s.c_str());
    PublishReadout(std::string(kTitle) + ">status", "done: " + s);
  }
  if (const Table* ev = r->FindTable("eigenvalues")) {
    ImGui::TextUnformatted("Eigenvalue comparison (Tables 4.2, 4.4, 4.6): rad^2/s^2 and relative errors in %");
    // Its own height (the table would take the rest of the window and hide the form below).
    const float h = (static_cast<float>(ev->rows.size()) + 3.0f) * ImGui::GetFrameHeightWithSpacing();
    ImGui::BeginChild("spill_panel_comparison", ImVec2(-1, h));
    DrawResultTable("spill_panel_eigenvalues", *ev);
    ImGui::EndChild();
    Mark("comparison");
  }
}

void SpilloverPanel::DrawPanel(const StudySpec& spec, const StudyResult* last, bool running, const StudyViewHooks& hooks) {
  hooks_ = &hooks;
  Sync(spec, hooks.project);
  ImGui::Text("%s: natural-frequency assignment without spill-over (thesis B ch. 4)", spec.name.c_str());
  if (running) ImGui::TextDisabled("the workbench runs this study: its progress is in the solver panel");
  if (!spec_error_.empty()) ImGui::TextColored(kErrorColor, "%s", spec_error_.c_str());
  if (!error_.empty()) {
    ImGui::TextColored(kErrorColor, "Not applied (the fields keep your edit): %s", error_.c_str());
    Mark("message");
    PublishReadout(std::string(kTitle) + ">message", error_);
    if (ImGui::SmallButton("Revert")) synced_.clear();
    Mark("revert");
  }
  DrawRun(spec, last);
  DrawEigenvalues();
  DrawParameters();
  DrawFlowSettings();
  hooks_ = nullptr;
}

EW_REGISTER_STUDY_VIEW(SpilloverPanel);

}  // namespace

}  // namespace ew::ui
