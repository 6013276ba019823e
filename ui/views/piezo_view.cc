// The piezo-beam result view (study "piezo_beam", thesis B ch. 8): the added masses against
// Table 8.3, the projection cosines against the thesis's (figures 8.6, 8.7, 8.12), the assigned
// 50 Hz pole as the sampled closed loop with the observer shows it, and the effect of the noise
// covariances on the observer. Registered as the "Piezo beam" tab of the Study results window;
// mode shapes, the design grid, the observer and closed-loop time responses and the FRFs are the
// study's figures (generic tabs).
#include <imgui.h>

#include <string>

#include "views/result_table.h"
#include "views/study_view.h"

namespace ew::ui {

namespace {

void Line(const StudyResult& r, const char* key, const char* fmt) {
  if (const double* v = r.Find(key)) ImGui::Text(fmt, *v);
}

void DrawPiezoSummary(const StudyResult& r) {
  ImGui::TextWrapped("Two added masses maximize the cosine (7.22) between the desired 50 Hz shape and the allowable "
                     "subspace span{H(w) b} (7.9) of the piezo patch; the 50 Hz pole is then assigned with the patch and "
                     "closed through a 3-mode Kalman observer (strain gauge + vibrometer), sampled at 1 ms with RK4.");
  Line(r, "m1_g", "m1 = %.1f g");
  Line(r, "m2_g", "m2 = %.1f g");
  Line(r, "cos_best", "cosine, hybrid: %.4f");
  Line(r, "cos_active_only", "cosine, active only: %.4f");
  Line(r, "closed_loop_pole_hz", "closed-loop pole nearest the target (with observer): %.3f Hz");
  Line(r, "closed_loop_max_real", "largest real part of the sampled loop's poles: %.3g 1/s");
  Line(r, "cos_closed_loop", "cosine of the closed loop's eigenvector at that pole: %.4f");
  Line(r, "observer_error_rms", "strain-gauge estimation error (RMS, relative): %.3g");
  const double* t0 = r.Find("tip_rms_open_mm");
  const double* t1 = r.Find("tip_rms_closed_mm");
  if (t0 && t1) ImGui::Text("tip RMS without / with control: %.4g / %.4g mm", *t0, *t1);
  for (const char* name : {"masses", "cosines", "observer_noise"}) {
    if (const Table* t = r.FindTable(name)) {
      ImGui::Separator();
      ImGui::TextUnformatted(name);
      DrawResultTable(name, *t);
    }
  }
}

class PiezoSummaryView final : public StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "piezo_beam"; }
  const char* result_tab() const override { return "Piezo beam"; }
  void DrawResultTab(const StudyResult& r) override { DrawPiezoSummary(r); }
};
EW_REGISTER_STUDY_VIEW(PiezoSummaryView);

}  // namespace

}  // namespace ew::ui
