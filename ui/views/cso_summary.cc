// The CSO result view (study "cso", thesis A Table 5-1): one row per optimization method with its
// optimum, the exact re-check (‖Wp S‖∞, margin left, closed-loop stability) and the margins of the
// controller on the true structure, beside the published column where one exists. Registered as
// the "CSO summary" tab of the Study results window for cso results.
#include <imgui.h>

#include <cmath>
#include <string>

#include "views/study_view.h"

namespace ew::ui {

namespace {

// The methods of the cso study (engine/study/cso_study.cc).
struct MethodRow {
  const char* prefix;
  const char* label;
};
constexpr MethodRow kRows[] = {
    {"true_", "true model, p fixed"},       {"true_free_", "true model, p free"},
    {"pdss_", "PDSS model"},                {"integrated_", "integrated"},
    {"nested_half_", "nested, lambda 0.5"}, {"nested_golden_", "nested, lambda 0.618"},
};

// The published value of a quantity: the reference of the study's validation block (Table 5-1
// for two_mass.json, Table 6-4 for the block), if it has one.
const io::Reference* ReferenceOf(const StudyResult& r, const std::string& quantity) {
  for (const Check& c : r.checks)
    if (c.reference.quantity == quantity) return &c.reference;
  return nullptr;
}

void Cell(const StudyResult& r, const std::string& key, const char* fmt) {
  ImGui::TableNextColumn();
  if (const double* v = r.Find(key)) ImGui::Text(fmt, *v);
  else ImGui::TextDisabled("-");
}

/// Draws the summary of a `cso` study result into the current window (a table). Returns false
/// when `r` is not a cso result.
bool DrawCsoSummary(const StudyResult& r) {
  if (r.study_type != "cso") return false;
  ImGui::TextWrapped("max omega_b s.t. ||Wp S||inf <= 1 (thesis A eq. (2-4)-(2-8)); every optimum "
                     "re-checked with the exact H-infinity norm and the closed-loop poles. PM, GM: "
                     "the controller on the true structure.");
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_ScrollX;
  if (!ImGui::BeginTable("cso_summary", 11, flags)) return true;
  for (const char* c : {"method", "p*", "omega_b*", "thesis omega_b*", "omega_c*", "Kp*",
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
    Cell(r, p + "m_opt", "%.5g");
    Cell(r, p + "wb_opt", "%.6g");
    ImGui::TableNextColumn();
    if (const io::Reference* ref = ReferenceOf(r, p + "wb_opt")) ImGui::Text("%.5g", ref->value);
    else ImGui::TextDisabled("-");
    Cell(r, p + "wc_opt", "%.6g");
    Cell(r, p + "Kp_opt", "%.5g");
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

class CsoSummaryView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "cso"; }
  const char* result_tab() const override { return "CSO summary"; }
  void DrawResultTab(const StudyResult& r) override { DrawCsoSummary(r); }
};
EW_REGISTER_STUDY_VIEW(CsoSummaryView);

}  // namespace

}  // namespace ew::ui
