// The frequency-assignment result view (study "frequency_assignment", thesis B ch. 4): the
// eigenvalue comparison of Tables 4.2/4.4/4.6 ((M0, K0), (Ms, Ks), (M, K) with relative errors to
// the wanted spectrum), the modifications with their bounds and active flags (Tables 4.1, 4.3,
// 4.5) and how the flow ended. Registered as the "Frequency assignment" tab of the Study results
// window; F(P(t)), the eigenvalues along the flow and the error comparison (engine-built figures
// flow_distance, flow_eigenvalues, eigenvalue_comparison) are in the generic figure tabs. The
// specification form and the run with the live flow plots are the Frequency assignment panel
// (spillover_panel.cc).
#include <imgui.h>

#include <string>

#include "views/study_view.h"

namespace ew::ui {

namespace {

void DrawTable(const char* id, const Table& t, const std::vector<const char*>& formats) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX;
  if (!ImGui::BeginTable(id, static_cast<int>(t.columns.size()), flags)) return;
  for (const std::string& c : t.columns) ImGui::TableSetupColumn(c.c_str());
  ImGui::TableHeadersRow();
  for (const auto& row : t.rows) {
    ImGui::TableNextRow();
    for (size_t j = 0; j < row.size(); ++j) {
      ImGui::TableNextColumn();
      const io::Json& v = row[j];
      if (v.is_number()) ImGui::Text(j < formats.size() ? formats[j] : "%.5g", v.get<double>());
      else if (v.is_string()) ImGui::TextUnformatted(v.get<std::string>().c_str());
      else ImGui::TextDisabled("-");
    }
  }
  ImGui::EndTable();
}

class SpilloverView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "frequency_assignment"; }
  const char* result_tab() const override { return "Frequency assignment"; }
  void DrawResultTab(const StudyResult& r) override {
    ImGui::TextWrapped("Direct updating (thesis B eq. (4.6)) gives (Ms, Ks) with exactly the wanted eigenvalues; the "
                       "isospectral flow (4.17) moves it towards the feasible modifications and (4.20) projects it.");
    const double* a = r.Find("rel_error_assigned_max");
    const double* o = r.Find("rel_error_others_max");
    const double* t = r.Find("flow_time");
    const double* F = r.Find("distance_final");
    const double* g = r.Find("flow_stopped_by_gradient");
    if (a && o && t && F && g)
      ImGui::Text("assigned: max error %.4f %%, others (spill-over): max %.4f %%; flow to t = %.4g (%s), F = %.4g", *a, *o,
                  *t, *g > 0 ? "gradient below tolerance" : "reached T_f", *F);
    if (const Table* ev = r.FindTable("eigenvalues")) {
      ImGui::Separator();
      ImGui::TextUnformatted("Eigenvalues [rad^2/s^2] and relative errors [%] (Tables 4.2, 4.4, 4.6)");
      DrawTable("spill_eigenvalues", *ev, {"%s", "%.5g", "%.5g", "%.5g", "%.5g", "%.4f", "%.4f", "%.4f"});
    }
    if (const Table* pt = r.FindTable("parameters")) {
      ImGui::Separator();
      ImGui::TextUnformatted("Modifications (Tables 4.1, 4.3, 4.5)");
      DrawTable("spill_parameters", *pt, {"%s", "%s", "%.5g", "%+.5g", "%.5g", "%.5g", "%s"});
    }
  }
};
EW_REGISTER_STUDY_VIEW(SpilloverView);

}  // namespace

}  // namespace ew::ui
