#include "mode_shape_view.h"

#include <algorithm>
#include <cmath>

namespace ew::ui {

namespace {

// Finite-element models above this many nodes take seconds to solve: computed on request.
constexpr long kLargeNodes = 5000;

bool IsLarge(const io::Project& p) {
  if (p.model.kind != ModelKind::kBlockWithHole) return false;
  const auto& b = std::get<structure::BlockWithHoleSpec>(p.model.structure->spec);
  return (long)b.nx * b.ny > kLargeNodes;
}

}  // namespace

void ModeShapeView::Reset() {
  retired_.Add(std::move(job_));
  shapes_.reset();
  error_.clear();
  requested_ = false;
  settings_.shown.clear();
  figure_state_ = FigureViewState();
}

void ModeShapeView::Stop() {
  retired_.Add(std::move(job_));
  retired_.JoinAll();
}

void ModeShapeView::Start(const io::Project& project, bool inline_now) {
  error_.clear();
  // The copy shares the model's analysis cache: a modal study that ran already makes this quick.
  auto work = [p = project](JobControl&) -> Result {
    const io::StructuralAnalysis& a = p.model.Analysis();
    return std::make_shared<const ModeShapeSet>(ComputeModeShapes(*p.model.structure, a));
  };
  Job::Options options;
  options.run_inline = inline_now;
  job_ = std::make_unique<Job>(std::move(work), options);
  Collect();
}

// Takes the modes (or the reason there are none) from a job that has ended.
void ModeShapeView::Collect() {
  if (!job_ || !job_->Done()) return;
  if (const Result* r = job_->Result<Result>())
    shapes_ = *r;
  else
    error_ = job_->Error();
  job_.reset();
}

void ModeShapeView::Controls() {
  Settings& s = settings_;
  const ModeShapeSet& set = *shapes_;
  const int n = set.modes();
  if ((int)s.shown.size() != n) {
    s.shown.assign(n, false);
    for (int r = 0; r < std::min(n, 8); ++r) s.shown[r] = true;
  }
  if (s.amplitude < 0) s.amplitude = (float)set.default_amplitude;

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Modes");
  for (int r = 0; r < n; ++r) {
    ImGui::SameLine();
    bool on = s.shown[r];
    std::string label = std::to_string(r + 1) + "##mode" + std::to_string(r);
    if (ImGui::Checkbox(label.c_str(), &on)) {
      s.shown[r] = on;
      figure_state_.fit = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ModeTitle(set, r).c_str());
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("all")) s.shown.assign(n, true), figure_state_.fit = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("none")) s.shown.assign(n, false);

  ImGui::SetNextItemWidth(160);
  float pct = s.amplitude * 100.0f;
  if (ImGui::SliderFloat("scale", &pct, 0.0f, 50.0f, "%.1f %% of size")) {
    s.amplitude = pct / 100.0f;
    figure_state_.fit = true;  // the limits follow the amplitude
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Largest deformation as a fraction of the model's size (%.3g)", set.reference_length);
  ImGui::SameLine();
  ImGui::Checkbox("undeformed", &s.undeformed);
  if (set.Find(ShapeLayer::Role::kMesh)) {
    ImGui::SameLine();
    ImGui::Checkbox("mesh", &s.mesh);
  }
  ImGui::SameLine();
  ImGui::Checkbox("actuator/sensor", &s.io_points);

  ImGui::Checkbox("animate", &s.animate);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("rate", &s.rate_hz, 0.05f, 3.0f, "%.2f Hz", ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Cycles per second on screen (the real frequencies are in the titles)");
  ImGui::SameLine();
  ImGui::Checkbox("rates ~ frequency", &s.relative_rates);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Each mode moves at a rate proportional to its frequency; the lowest shown\n"
        "flexible mode moves at the viewing rate");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  if (ImGui::SliderInt("columns", &s.columns, 0, 8, s.columns == 0 ? "auto" : "%d")) figure_state_.fit = true;
  ImGui::TextDisabled("%s; wheel zooms, drag pans, double-click re-fits", ModeShapesLegend(set).c_str());
}

void ModeShapeView::Draw(const io::Project* project, bool* open, const ViewPlacement& placement) {
  ImGui::SetNextWindowPos(placement.pos, placement.cond);
  ImGui::SetNextWindowSize(placement.size, placement.cond);
  if (!ImGui::Begin("Mode shapes", open)) {
    ImGui::End();
    return;
  }
  if (!project || !project->model.IsStructural()) {
    ImGui::TextDisabled(project ? "The model is not a structure (lumped, beam, block_with_hole or mechanism): no mode shapes."
                                : "No project open.");
    ImGui::End();
    return;
  }
  retired_.Poll();
  Collect();
  if (!shapes_ && !job_ && error_.empty()) {
    if (placement.fixed_layout) {
      Start(*project, true);
    } else if (IsLarge(*project) && !requested_) {
      ImGui::TextWrapped(
          "Large finite-element model: the modes take a few seconds to compute (off the UI "
          "thread; quick if the modal study ran already).");
      if (ImGui::Button("Compute modes")) {
        requested_ = true;
        Start(*project, false);
      }
    } else {
      Start(*project, false);
    }
  }
  if (job_) {
    ImGui::TextDisabled("computing modes...");
    ImGui::End();
    return;
  }
  if (!error_.empty()) {
    ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", error_.c_str());
    if (ImGui::Button("Retry")) Start(*project, placement.fixed_layout);
    ImGui::End();
    return;
  }
  if (!shapes_) {  // waiting for the user to press Compute
    ImGui::End();
    return;
  }
  Controls();
  const Settings& s = settings_;
  ModeShapeFigureOptions fo;
  fo.amplitude = s.amplitude;
  fo.undeformed = s.undeformed;
  fo.mesh = s.mesh;
  fo.io_points = s.io_points;
  fo.columns = s.columns;
  double omega_ref = 0.0;  // lowest shown flexible frequency: the reference of relative rates
  for (int r = 0; r < shapes_->modes(); ++r)
    if (s.shown[r]) {
      fo.modes.push_back(r);
      if (shapes_->omega[r] > 0 && (omega_ref == 0.0 || shapes_->omega[r] < omega_ref)) omega_ref = shapes_->omega[r];
    }
  if (fo.modes.empty()) {
    ImGui::TextDisabled("Choose one or more modes above.");
    ImGui::End();
    return;
  }
  const bool animate = s.animate && !placement.fixed_layout;  // a screenshot shows the peak
  if (animate) {
    time_ += ImGui::GetIO().DeltaTime;
    for (int r : fo.modes) {
      const double ratio =
          s.relative_rates && omega_ref > 0 && shapes_->omega[r] > 0 ? shapes_->omega[r] / omega_ref : 1.0;
      fo.factors.push_back(std::sin(2 * M_PI * s.rate_hz * ratio * time_));
    }
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (fo.columns == 0) {
    fo.columns = ModeShapeColumns(*shapes_, (int)fo.modes.size(), fo.amplitude, avail.x, avail.y);
    if (fo.columns != columns_shown_) figure_state_.fit = true, columns_shown_ = fo.columns;
  }
  last_figure_ = ModeShapesFigure(*shapes_, "", fo);
  DrawFigure(last_figure_, avail, !placement.fixed_layout, &figure_state_);
  ImGui::End();
}

}  // namespace ew::ui
