// The model-updating result view (study "model_updating", thesis B §5.4–5.5): the updated
// parameters against their bounds (Table 5.3's layout), the measured and model modes with the
// frequency errors (5.26) and MAC (5.27) before and after (Table 5.4), and the input check's
// warnings. Registered as the "Updating" tab of the Study results window; the MAC heat map,
// the error bars and the cost along the iterations are the study's figures (generic tabs).
#include <imgui.h>

#include <string>

#include "views/study_view.h"

namespace ew::ui {

namespace {

void UpdateCell(const io::Json& v, const char* fmt) {
  ImGui::TableNextColumn();
  if (v.is_number()) ImGui::Text(fmt, v.get<double>());
  else if (v.is_string()) ImGui::TextUnformatted(v.get<std::string>().c_str());
  else ImGui::TextDisabled("-");
}

void DrawUpdateTable(const char* id, const Table& t, const std::vector<const char*>& formats) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX;
  if (!ImGui::BeginTable(id, static_cast<int>(t.columns.size()), flags)) return;
  for (const std::string& c : t.columns) ImGui::TableSetupColumn(c.c_str());
  ImGui::TableHeadersRow();
  for (const auto& row : t.rows) {
    ImGui::TableNextRow();
    for (size_t j = 0; j < row.size(); ++j) UpdateCell(row[j], j < formats.size() ? formats[j] : "%.6g");
  }
  ImGui::EndTable();
}

void DrawUpdateSummary(const StudyResult& r) {
  ImGui::TextWrapped("min ||chi - (WA)^+ W b||^2 + ||lambda Omega chi||^2 over the bounds and the total-mass "
                     "constraint (thesis B eq. (5.24), (5.18)); one equation per measured mode, eq. (5.20) with the "
                     "measured eigenvector on both sides.");
  const double* eb = r.Find("freq_error_mean_before");
  const double* ea = r.Find("freq_error_mean_after");
  if (eb && ea) ImGui::Text("mean |frequency error|: %.3f %% -> %.3f %%", *eb, *ea);
  const double* mb = r.Find("mac_mean_before");
  const double* ma = r.Find("mac_mean_after");
  if (mb && ma) ImGui::Text("mean MAC: %.4f -> %.4f", *mb, *ma);
  if (const double* pe = r.Find("param_error_max")) ImGui::Text("largest parameter error (synthetic data): %.3g %%", *pe);
  const double* m0 = r.Find("mass_before");
  const double* m1 = r.Find("mass_after");
  if (m0 && m1) ImGui::Text("total mass %.6g kg -> %.6g kg", *m0, *m1);
  for (const auto& line : r.log)
    if (line.rfind("input check: ", 0) == 0) ImGui::TextColored(ImVec4(0.95f, 0.7f, 0.2f, 1.0f), "%s", line.c_str());
  if (const Table* t = r.FindTable("modes")) {
    ImGui::Separator();
    ImGui::TextUnformatted("Measured and model modes (Table 5.4; errors signed)");
    DrawUpdateTable("update_modes", *t, {"%.0f", "%.3f", "%.3f", "%.3f", "%+.3f", "%+.3f", "%.4f", "%.4f"});
  }
  if (const Table* t = r.FindTable("parameters")) {
    ImGui::Separator();
    ImGui::TextUnformatted("Updating parameters (Table 5.3)");
    DrawUpdateTable("update_parameters", *t, {"%.0f", "%s", "%s", "%.6g", "%.6g", "%.6g", "%.6g", "%+.4g", "%s"});
  }
}

class UpdateSummaryView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "model_updating"; }
  const char* result_tab() const override { return "Updating"; }
  void DrawResultTab(const StudyResult& r) override { DrawUpdateSummary(r); }
};
EW_REGISTER_STUDY_VIEW(UpdateSummaryView);

}  // namespace

}  // namespace ew::ui
