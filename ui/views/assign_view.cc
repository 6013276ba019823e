// The assignment result view (study "assign_passive", thesis B Tables 2.2/2.3 and 3.2/3.3): the
// modifiable parameters with their original values, modifications and bounds, and per target the
// desired and obtained frequency, its error and the cosine on the desired entries, beside the
// unmodified system's matched mode. Registered as the "Assignment" tab of the Study results
// window; the FRFs before and after (figure "frf") and the mode-shape comparison (figure
// "mode_comparison") are in the generic figure tabs. Below the tables, the run's progress over λ
// as the workbench showed it live (the result's history: the cost of every homotopy step of
// every start). What the tab says is published as the read-out "Assignment" for the browser tests.
#include <imgui.h>

#include <cstdio>
#include <string>
#include <vector>

#include "plot/plot.h"
#include "views/readouts.h"

#include "views/study_view.h"

namespace ew::ui {

namespace {

void CellValue(const io::Json& v, const char* fmt) {
  ImGui::TableNextColumn();
  if (v.is_number()) ImGui::Text(fmt, v.get<double>());
  else if (v.is_string()) ImGui::TextUnformatted(v.get<std::string>().c_str());
  else ImGui::TextDisabled("-");
}

// Draws `t` with the given column formats (one per column; strings are shown as they are).
void DrawTable(const char* id, const Table& t, const std::vector<const char*>& formats) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX;
  // A scrolling table fills the remaining height unless told otherwise: sized to its rows (and the
  // horizontal scroll bar), so the tables below it stay in view.
  const float height = (t.rows.size() + 1) * (ImGui::GetTextLineHeight() + 2 * ImGui::GetStyle().CellPadding.y + 1) +
                       ImGui::GetStyle().ScrollbarSize + 4;
  if (!ImGui::BeginTable(id, static_cast<int>(t.columns.size()), flags, ImVec2(0, height))) return;
  for (const std::string& c : t.columns) ImGui::TableSetupColumn(c.c_str());
  ImGui::TableHeadersRow();
  for (const auto& row : t.rows) {
    ImGui::TableNextRow();
    for (size_t j = 0; j < row.size(); ++j) CellValue(row[j], j < formats.size() ? formats[j] : "%.6g");
  }
  ImGui::EndTable();
}

// The homotopy steps of the run (study/assign_study.cc: iteration = steps over all starts, cost
// = the scaled cost of (2.3)) on a log axis, and the last stage reported.
void DrawProgress(const StudyResult& r, std::string* readout) {
  const auto& it = r.history.iterations;
  std::string last;
  for (const auto& [f, what] : r.history.progress)
    if (what.find("lambda") != std::string::npos) last = what;
  char line[200];
  std::snprintf(line, sizeof line, "; progress: %zu homotopy steps%s%s", it.size(), last.empty() ? "" : ", last: ",
                last.c_str());
  *readout += line;
  if (it.empty()) return;
  ImGui::Text("Progress over lambda: %zu homotopy steps (all starts), last: %s", it.size(), last.c_str());
  std::vector<double> x, y;
  for (const auto& p : it)
    if (p.cost > 0) {
      x.push_back(p.iteration);
      y.push_back(p.cost);
    }
  if (x.empty()) return;
  if (plot::BeginPlot("cost per homotopy step##assign_progress", ImVec2(-1, 180))) {
    plot::SetupAxis(plot::Axis::kX, "homotopy step (all starts)", plot::Scale::kLinear, plot::Unit::kInteger);
    plot::SetupAxis(plot::Axis::kY, "scaled cost", plot::Scale::kLog10);
    plot::ItemSpec spec;
    spec.marker = plot::Marker::kCircle;
    plot::PlotLine("cost", x.data(), y.data(), static_cast<int>(x.size()), spec);
    plot::EndPlot();
  }
}

bool DrawAssignSummary(const StudyResult& r) {
  if (r.study_type != "assign_passive") return false;
  ImGui::TextWrapped("min sum_h alpha_h ||[w_h^2 (M + dM(x)) - (K + dK(x))] u_h(y)||^2 over the feasible set "
                     "(thesis B eq. (2.3)), by homotopy over lambda (Table 2.1). Targets are matched to the mode "
                     "with the best cosine on the desired entries.");
  const double* res = r.Find("residual");
  const double* steps = r.Find("homotopy_steps");
  const double* viol = r.Find("bounds_violation_max");
  if (res && steps && viol)
    ImGui::Text("residual %.4g N^2, %.0f homotopy solves, bounds violation %.2g", *res, *steps, *viol);
  if (const double* rate = r.Find("success_rate"))
    ImGui::Text("success over %.0f starts: %.0f %%", *r.Find("starts"), 100 * *rate);
  std::string readout;
  for (size_t h = 1;; ++h) {
    const double* f = r.Find("frequency_hz_" + std::to_string(h));
    const double* c = r.Find("cos_" + std::to_string(h));
    if (!f || !c) break;
    char line[96];
    std::snprintf(line, sizeof line, "%starget %zu: %.4f Hz, cosine %.5f", readout.empty() ? "" : "; ", h, *f, *c);
    readout += line;
  }
  if (const Table* t = r.FindTable("eigenpairs")) {
    ImGui::Separator();
    ImGui::TextUnformatted("Eigenpairs (Tables 2.3, 3.3)");
    DrawTable("assign_eigenpairs", *t, {"%s", "%.2f", "%.4f", "%+.4f", "%.5f", "%.4f", "%.5f"});
  }
  if (const Table* t = r.FindTable("parameters")) {
    ImGui::Separator();
    ImGui::TextUnformatted("Modifications (Tables 2.2, 2.4, 3.2, 3.5)");
    DrawTable("assign_parameters", *t, {"%s", "%s", "%.6g", "%+.6g", "%.6g", "%.6g"});
  }
  if (const Table* t = r.FindTable("eigenvectors")) {
    ImGui::Separator();
    ImGui::TextUnformatted("Eigenvectors: desired (value or bounds) and obtained");
    DrawTable("assign_vectors", *t, {"%s"});
  }
  ImGui::Separator();
  DrawProgress(r, &readout);
  PublishReadout("Assignment", readout);
  return true;
}

class AssignSummaryView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "assign_passive"; }
  const char* result_tab() const override { return "Assignment"; }
  void DrawResultTab(const StudyResult& r) override { DrawAssignSummary(r); }
};
EW_REGISTER_STUDY_VIEW(AssignSummaryView);

}  // namespace

}  // namespace ew::ui
