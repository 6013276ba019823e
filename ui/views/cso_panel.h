// The CSO panel (issue 6): the settings of a `cso` or `pareto` study (method, step reduction λ,
// α, bounds, random starts, orderings) edited as fields and applied to the study, the results
// against the thesis's tables (the study's validation references), and buttons that open the
// optimum's inspection figures (Bode of L, sensitivity with the bound, step responses) in the
// Study results window. Live progress and Cancel are the solver panel's. Registered as the
// "CSO panel" view of both study types (cso_panel.cc).
#pragma once

#include <string>

#include "core/json_reader.h"
#include "study/study.h"
#include "views/study_view.h"

namespace ew::ui {

class CsoPanel {
 public:
  using Hooks = StudyViewHooks;
  /// Draws the panel for `spec` (a cso or pareto study; anything else: a note) with its last
  /// result `r` (may be null).
  void Draw(const StudySpec& spec, const StudyResult* r, bool running, const Hooks& hooks);

 private:
  void Load(const StudySpec& spec);
  io::Json Edited() const;

  std::string study_;        // the study the fields were loaded from
  std::string loaded_text_;  // its settings when loaded (reload when they change elsewhere)
  io::Json base_;            // the study's settings; the fields overwrite their keys
  std::string type_, parameter_;
  double bounds_[4][2] = {};
  int method_ = 0;     // pareto: 0 nested, 1 integrated
  int lambda_ = 0;     // 0: 0.5, 1: golden
  double alpha_ = 0.0;  // cso: alpha; pareto: contour_alpha
  int starts_ = 1;
  bool shape_ = true, frequency_ = false;  // pareto orderings
  std::string error_;
};

}  // namespace ew::ui
