// The mode-shape viewer: the modes of the open project's structure drawn side by side, animated
// (deformation × sin(ω t) at a viewing rate), with a scale slider, the undeformed shape as an
// outline, and the frequency in each panel's title (thesis A figure 6-5). The modes are computed
// off the UI thread (ui/job.h); the drawing is the engine's ModeShapesFigure.
#pragma once

#include <imgui.h>

#include <memory>
#include <string>
#include <vector>

#include "figure_view.h"
#include "job.h"
#include "io/project.h"
#include "study/mode_shapes.h"

namespace ew::ui {

/// Where a view window goes and how it behaves this frame.
struct ViewPlacement {
  ImVec2 pos, size;  // default rectangle (screen pixels)
  ImGuiCond cond = ImGuiCond_FirstUseEver;
  bool fixed_layout = false;  // headless screenshot: no animation, compute inline
  float ui_scale = 1.0f;
};

class ModeShapeView {
 public:
  /// Draws the window (`open` is its close button). `project` may be null.
  void Draw(const io::Project* project, bool* open, const ViewPlacement& placement);
  /// The project changed: computed shapes are dropped and computed again when shown (a
  /// computation still running is abandoned: it stops on its own, the frame does not wait).
  void Reset();
  /// Teardown: waits for every computation of the view (they have no cancellation points).
  void Stop();

  // View settings (public for tests and the headless screenshot).
  struct Settings {
    float amplitude = -1.0f;  // fraction of the reference length; < 0: the set's default
    bool animate = true;
    float rate_hz = 0.5f;         // viewing rate of the animation (screen cycles per second)
    bool relative_rates = false;  // modes move at rates proportional to their frequencies
    bool undeformed = true, mesh = true, io_points = true;
    int columns = 0;          // 0: automatic
    std::vector<bool> shown;  // per mode; empty: the first up to 8
  };
  Settings& settings() { return settings_; }
  const ModeShapeSet* shapes() const { return shapes_.get(); }
  /// The figure drawn in the last frame (what tests read the animation from).
  const Figure& last_figure() const { return last_figure_; }

 private:
  void Start(const io::Project& project, bool inline_now);
  void Collect();
  void Controls();

  using Result = std::shared_ptr<const ModeShapeSet>;
  std::unique_ptr<Job> job_;  // computing the modes
  RetiredJobs retired_;       // computations of earlier projects, until they end
  Result shapes_;
  std::string error_;
  bool requested_ = false;  // large models: the user pressed Compute
  Settings settings_;
  double time_ = 0.0;
  FigureViewState figure_state_;
  int columns_shown_ = 0;  // automatic columns of the last frame (a change re-fits)
  Figure last_figure_;
};

}  // namespace ew::ui
