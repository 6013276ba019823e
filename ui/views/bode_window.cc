#include "views/bode_window.h"

#include <algorithm>
#include <string>
#include <vector>

#include "study/readout.h"
#include "views/readouts.h"
#include "widget_sizes.h"

namespace ew::ui {

namespace {

const char kJob[] = "__bode_view";  // the hidden job's name (never shown)
const char kStudyType[] = "bode";

// `after_previous`: on the line of the previous widget if it fits there.
bool ChannelCombo(const char* label, int* index, long count, const std::vector<std::string>& names,
                  const char* prefix, bool after_previous) {
  bool changed = false;
  auto name = [&](int i) {
    return i < (long)names.size() ? names[i] : prefix + std::to_string(i + 1);
  };
  std::vector<std::string> all;
  for (int i = 0; i < count; ++i) all.push_back(name(i));
  if (after_previous) SameLineIfFits(WithLabel(ComboWidth(all), label));
  ImGui::SetNextItemWidth(ComboWidth(all));
  if (ImGui::BeginCombo(label, name(*index).c_str())) {
    for (int i = 0; i < count; ++i) {
      if (ImGui::Selectable(name(i).c_str(), i == *index)) {
        *index = i;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace

void BodeWindow::Reset() {
  input_ = output_ = 0;
  dirty_ = true;
  requested_ = false;
}

void BodeWindow::Draw(const io::Project* project, const Host& host) {
  if (!project) {
    ImGui::TextDisabled("No project open.");
    return;
  }
  const auto& model = project->model;
  // The tool line wraps in a narrow tile instead of drawing widgets over each other.
  dirty_ |= ChannelCombo("input", &input_, model.inputs(), model.input_names, "u", false);
  host.mark("Bode plot>input");
  dirty_ |= ChannelCombo("output", &output_, model.outputs(), model.output_names, "y", true);
  host.mark("Bode plot>output");
  // A bode study with an "overlay" (several parameter values, thesis A figure 2-5) is drawn as
  // such while the checkbox is on; off, the view shows the model's single response.
  const StudySpec* overlay_study = nullptr;
  for (const auto& s : project->studies)
    if (s.type == kStudyType && s.settings.contains("overlay")) {
      overlay_study = &s;
      break;
    }
  if (overlay_study) {
    SameLineIfFits(WithLabel(ImGui::GetFrameHeight(), "overlay"));
    dirty_ |= ImGui::Checkbox("overlay", &overlay_);
    host.mark("Bode plot>overlay");
  }
  // Large finite-element models take seconds to reduce: computed on request, off the UI thread.
  const bool large = model.kind == ModelKind::kBlockWithHole;
  const bool running = host.running(kJob);
  if (large && !host.result(kJob) && !running) {
    SameLineIfFits(ButtonWidth("Compute"));
    if (ImGui::Button("Compute")) dirty_ = true, requested_ = true;
    host.mark("Bode plot>Compute");
    if (!requested_) {
      ImGui::TextDisabled(
          "Large finite-element model: press Compute (the modal reduction takes a few seconds).");
      return;
    }
  }
  if (dirty_ && !running) {
    StudySpec spec;
    spec.name = kJob;
    spec.type = kStudyType;
    spec.path = "bode view";
    spec.settings = io::Json::object();
    for (const auto& s : project->studies)
      if (s.type == kStudyType) {
        spec.settings = s.settings;
        break;
      }
    if (overlay_study && overlay_) spec.settings = overlay_study->settings;
    else spec.settings.erase("overlay");
    spec.settings["input"] = input_;
    spec.settings["output"] = output_;
    host.start(spec);
    host.figure_state(kJob)->fit = true;
    dirty_ = false;  // until the new response arrives, the last one stays on screen
  }
  const StudyResult* r = host.result(kJob);
  if (running || !r) {
    ImGui::TextDisabled("computing...");
    return;
  }
  // The peak as a reader wants it: with a rigid-body mode the gain grows without bound towards
  // 0 rad/s, and the study reports the resonance peak instead (engine/study/bode_study.cc).
  const double* peak = r->Find("peak_gain_db");
  const double* wp = r->Find("peak_frequency_rad_s");
  const bool unbounded = r->Find("poles_at_origin") != nullptr;
  std::string readout;
  if (peak && wp)
    readout = (unbounded ? "resonance peak " : "peak ") + FormatSignificant(*peak, 4) + " dB at " +
              FormatSignificant(*wp, 4) + " rad/s";
  if (unbounded) readout += std::string(readout.empty() ? "" : "; ") + "gain unbounded towards 0 rad/s";
  PublishReadout("bode", readout);
  // On the channel line if it fits there beside the Export button, else on a line of its own
  // (never cut by the button, which goes to the right end of the last line it fits on).
  const float export_w = ButtonWidth("Export PNG") + ImGui::GetStyle().ItemSpacing.x;
  SameLineIfFits(ImGui::CalcTextSize(("   " + readout).c_str()).x + export_w);
  ImGui::Text("   %s", readout.c_str());
  if (const Figure* f = r->FindFigure("bode")) {
    SameLineIfFits(export_w);
    const float right = ImGui::GetWindowContentRegionMax().x;
    ImGui::SetCursorPosX(std::max(ImGui::GetCursorPosX(), right - export_w + ImGui::GetStyle().ItemSpacing.x));
    bool do_export = ImGui::SmallButton("Export PNG");
    host.mark("Bode plot>Export PNG");
    ImVec2 a = ImGui::GetCursorScreenPos();
    ImVec2 avail = ImGui::GetContentRegionAvail();
    DrawFigure(*f, avail, host.interactive, host.figure_state(kJob));
    if (do_export) host.export_figure("bode_view", "bode", a, ImVec2(a.x + avail.x, a.y + avail.y));
  } else if (r->status != StudyStatus::kOk) {
    ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", r->message.c_str());
  }
}

}  // namespace ew::ui
