#include "cso_view.h"

#include <imgui.h>

#include <cmath>
#include <string>

namespace ew::ui {

namespace {

// The methods of the cso study (engine/study/cso_study.cc) and their Table 5-1 column.
struct MethodRow {
  const char* prefix;
  const char* label;
  double thesis_wb;  // Table 5-1's ωb* (NaN: no column)
};
constexpr MethodRow kRows[] = {
    {"true_", "true model, m fixed", 4.1530},
    {"true_free_", "true model, m free", NAN},
    {"pdss_", "PDSS model", 4.2110},
    {"integrated_", "integrated", 4.2109},
    {"nested_half_", "nested, lambda 0.5", 4.2031},
    {"nested_golden_", "nested, lambda 0.618", 4.2062},
};

void Cell(const StudyResult& r, const std::string& key, const char* fmt) {
  ImGui::TableNextColumn();
  if (const double* v = r.Find(key)) ImGui::Text(fmt, *v);
  else ImGui::TextDisabled("-");
}

}  // namespace

bool DrawCsoSummary(const StudyResult& r) {
  if (r.study_type != "cso") return false;
  ImGui::TextWrapped("max omega_b s.t. ||Wp S||inf <= 1 (thesis A eq. (2-4)-(2-8)); every optimum "
                     "re-checked with the exact H-infinity norm and the closed-loop poles. PM, GM: "
                     "the controller on the true structure.");
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX;
  if (!ImGui::BeginTable("cso_summary", 11, flags)) return true;
  for (const char* c : {"method", "m*", "omega_b*", "thesis omega_b*", "omega_c*", "Kp*",
                        "||Wp S||inf", "margin left", "PM [deg]", "GM [dB]", "iterations"})
    ImGui::TableSetupColumn(c);
  ImGui::TableHeadersRow();
  for (const MethodRow& m : kRows) {
    const std::string p = m.prefix;
    if (!r.Find(p + "wb_opt")) continue;  // not run, or failed (the message says why)
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const double* ok = r.Find(p + "hinf_ok");
    const bool pass = ok && *ok == 1.0;
    ImGui::TextColored(pass ? ImVec4(0.1f, 0.6f, 0.1f, 1) : ImVec4(0.8f, 0.1f, 0.1f, 1), "%s %s",
                       pass ? "[ok]" : "[re-check failed]", m.label);
    Cell(r, p + "m_opt", "%.4f");
    Cell(r, p + "wb_opt", "%.4f");
    ImGui::TableNextColumn();
    if (std::isnan(m.thesis_wb)) ImGui::TextDisabled("-");
    else ImGui::Text("%.4f", m.thesis_wb);
    Cell(r, p + "wc_opt", "%.4f");
    Cell(r, p + "Kp_opt", "%.4f");
    Cell(r, p + "hinf_norm", "%.6f");
    Cell(r, p + "hinf_margin", "%.2e");
    Cell(r, p + "pm_deg", "%.2f");
    Cell(r, p + "gm_db", "%.2f");
    ImGui::TableNextColumn();
    const double* it = r.Find(p + "iterations");
    const double* steps = r.Find(p + "line_iterations");
    if (it && steps) ImGui::Text("%.0f (%.0f steps)", *it, *steps);
    else if (it) ImGui::Text("%.0f", *it);
    else ImGui::TextDisabled("-");
  }
  ImGui::EndTable();
  return true;
}

}  // namespace ew::ui
