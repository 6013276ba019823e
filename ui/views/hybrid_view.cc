// The hybrid result view (studies "hybrid" and "hybrid_sweep", thesis B ch. 7): the pipelines side
// by side in Table 7.5's layout, the cosine of each target onto the allowable subspace before and
// after each design, the modification table (Table 7.4) and the solvers' log; for the sweep the
// N_B table (cosine and time of both algorithms). Registered as the "Hybrid" tab; the figures
// (pipelines, cosines, mode_shapes, nb_sweep: figure 7.2) are in the generic figure tab.
#include <imgui.h>

#include <string>

#include "views/result_table.h"
#include "views/study_view.h"

namespace ew::ui {

namespace {

void DrawHybrid(const StudyResult& r) {
  ImGui::TextWrapped(
      "Allowable subspace Psi(w) = span{H(w) B} (7.9): active control assigns only eigenvectors in it. "
      "The designs shape it by structural modification (rank minimization (7.15): Algorithm 1 (7.17), "
      "Algorithm 2 (7.21)); the gain then assigns the projection (7.22) without spill-over ([35]).");
  int h = 1;
  while (const double* c = r.Find("cos_open_" + std::to_string(h))) {
    ImGui::Text("target %d: cosine onto the original subspace %.4f", h, *c);
    ++h;
  }
  if (const Table* t = r.FindTable("pipelines")) {
    ImGui::Separator();
    ImGui::TextUnformatted("Pipelines (Table 7.5: frequency errors in Hz, cosines, norms in kg and N/m)");
    DrawResultTable("hybrid_pipelines", *t);
  }
  if (const Table* t = r.FindTable("modifications")) {
    ImGui::Separator();
    ImGui::TextUnformatted("Modifications (Table 7.4, SI: kg, N/m)");
    DrawResultTable("hybrid_modifications", *t);
  }
  if (const Table* t = r.FindTable("sweep")) {
    ImGui::Separator();
    ImGui::TextUnformatted("N_B sweep (figure 7.2): cosine onto the modified subspace and time per algorithm");
    if (const double* a = r.Find("seconds_alg1_total"))
      ImGui::Text("total time: Algorithm 1 %.3g s, Algorithm 2 %.3g s", *a, *r.Find("seconds_alg2_total"));
    DrawResultTable("hybrid_sweep", *t);
  }
  if (!r.log.empty()) {
    ImGui::Separator();
    ImGui::TextUnformatted("Solvers");
    for (const auto& line : r.log) ImGui::TextWrapped("%s", line.c_str());
  }
}

class HybridView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "hybrid" || type == "hybrid_sweep"; }
  const char* result_tab() const override { return "Hybrid"; }
  void DrawResultTab(const StudyResult& r) override { DrawHybrid(r); }
};
EW_REGISTER_STUDY_VIEW(HybridView);

}  // namespace

}  // namespace ew::ui
