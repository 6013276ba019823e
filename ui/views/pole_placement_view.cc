// The pole-placement result view (study "pole_placement", thesis B ch. 6): the placement check
// (largest relative characteristic residual at the assigned poles, free poles' region membership
// and smallest margin), the gain norms against the minimum-norm particular gain, the SDP's
// status, and the poles table in Table 6.2's layout (open loop, desired, closed loop, residual,
// margin of each free pole), the closed-loop responses' summary. Registered as the "Poles" tab;
// the pole map (figure 6.4, region shaded) and the responses are the study's figures (generic
// tab); the specification is edited in the panel (pole_placement_panel.cc).
#include <imgui.h>

#include <string>

#include "views/study_view.h"

namespace ew::ui {

namespace {

void DrawPolesSummary(const StudyResult& r) {
  ImGui::TextWrapped("u = -f'q' - g'q; p poles assigned exactly by the receptance method (thesis B eq. (6.4)-(6.7)), "
                     "the 2N - p free poles kept in the LMI region by the SDP (6.17)-(6.18), normalized X >= I.");
  if (const double* v = r.Find("assigned_residual_max"))
    ImGui::Text("largest relative residual |1 + (mu f + g)' H(mu) b|: %.3g", *v);
  const double* in = r.Find("free_poles_in_region");
  const double* mm = r.Find("free_pole_margin_min");
  if (in && mm)
    ImGui::Text("free poles in the region: %s (smallest margin %.4g rad/s)", *in > 0.5 ? "yes" : "NO", *mm);
  const double* f = r.Find("gain_norm_f");
  const double* g = r.Find("gain_norm_g");
  const double* k0 = r.Find("gain_norm_min_norm_particular");
  if (f && g) ImGui::Text("|f| = %.6g N s/m, |g| = %.6g N/m", *f, *g);
  if (k0) ImGui::Text("minimum-norm particular gain |(f0, g0)| = %.6g", *k0);
  const double* out = r.Find("output_dof");
  const double* po = r.Find("frf_peak_open");
  const double* pc = r.Find("frf_peak_closed");
  const double* sd = r.Find("slowest_decay_rate");
  const double* fc = r.Find("frf_check");
  if (out && po && pc && sd && fc)
    ImGui::TextWrapped("closed-loop responses (r through b, output dof %.0f): peak |q/r| %.4g -> %.4g m/N, slowest "
                       "decay rate %.4g 1/s; receptance vs state-space FRF: largest relative difference %.3g",
                       *out, *po, *pc, *sd, *fc);
  for (const auto& line : r.log) ImGui::TextWrapped("%s", line.c_str());
  const Table* t = r.FindTable("poles");
  if (!t) return;
  ImGui::Separator();
  ImGui::TextUnformatted("Poles (Table 6.2 layout)");
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX;
  if (!ImGui::BeginTable("poles_table", static_cast<int>(t->columns.size()), flags)) return;
  for (const std::string& c : t->columns) ImGui::TableSetupColumn(c.c_str());
  ImGui::TableHeadersRow();
  for (const auto& row : t->rows) {
    ImGui::TableNextRow();
    for (const auto& v : row) {
      ImGui::TableNextColumn();
      if (v.is_number()) ImGui::Text("%.6g", v.get<double>());
      else ImGui::TextDisabled("-");
    }
  }
  ImGui::EndTable();
}

class PolePlacementView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "pole_placement"; }
  const char* result_tab() const override { return "Poles"; }
  void DrawResultTab(const StudyResult& r) override { DrawPolesSummary(r); }
};
EW_REGISTER_STUDY_VIEW(PolePlacementView);

}  // namespace

}  // namespace ew::ui
