// The Bode plot window: the model's frequency response, always at hand. It runs the project's
// first "bode" study as a hidden job with the channel chosen in the window (default settings
// when the project has none), drawn as the study's overlay while its checkbox is on.
#pragma once

#include <imgui.h>

#include <functional>
#include <string>

#include "figure_view.h"
#include "io/project.h"
#include "study/study.h"

namespace ew::ui {

class BodeWindow {
 public:
  /// What the window needs of the workbench (ui/app.cc provides it).
  struct Host {
    std::function<bool(const std::string& job)> running;
    std::function<const StudyResult*(const std::string& job)> result;
    std::function<void(const StudySpec& spec)> start;  // a hidden job; may finish at once
    std::function<FigureViewState*(const std::string& key)> figure_state;
    std::function<void(const std::string& study, const std::string& figure, ImVec2 min,
                       ImVec2 max)>
        export_figure;
    std::function<void(const std::string& name)> mark;  // the last item, for browser tests
    float ui_scale = 1.0f;
    bool interactive = true;
  };

  /// A new project: first channel, nothing computed, large models wait for Compute again.
  void Reset();
  /// The project was edited: compute again on the next frame.
  void Invalidate() { dirty_ = true; }
  /// Draws the window's content (the caller opens and closes the window).
  void Draw(const io::Project* project, const Host& host);

 private:
  int input_ = 0, output_ = 0;
  bool dirty_ = true;
  bool requested_ = false;  // large models: the user pressed Compute
  bool overlay_ = true;     // draw the project's bode overlay (if it has one)
};

}  // namespace ew::ui
