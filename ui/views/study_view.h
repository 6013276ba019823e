// Views of study types. Each lives in its own file of ui/views/ and registers itself there with
// EW_REGISTER_STUDY_VIEW; the workbench (ui/app.cc) asks the registry which views serve a study
// and names no study type. A view may give a panel window for the selected study (the CSO
// panel), a tab of the Study results window drawn before the generic ones (the CSO summary), or
// both. A new study type touches one domain file, one study file and at most one view.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "study/study.h"

namespace ew::ui {

/// What a view may ask of the workbench for the study it shows.
struct StudyViewHooks {
  /// Replaces the study's settings: "" when applied, else the reason (the view keeps its
  /// edited fields and shows it).
  std::function<std::string(const io::Json& settings)> apply;
  /// Runs the study and opens the Study results window.
  std::function<void()> run;
  /// Shows figure `name` of the study's result in the Study results window.
  std::function<void(const std::string& name)> inspect;
  /// The open project (the study's model: dof names, the structure's elements); null when none.
  const io::Project* project = nullptr;
  /// Records the last drawn item's rectangle as "<panel title>><name>" for the browser tests
  /// (window.ewStatus().items); may be empty.
  std::function<void(const std::string& name)> mark;
};

class StudyView {
 public:
  virtual ~StudyView() = default;
  /// Whether this view shows studies of `study_type`.
  virtual bool Serves(const std::string& study_type) const = 0;

  /// Title of the panel window shown for a selected study it serves; nullptr for none.
  virtual const char* panel_title() const { return nullptr; }
  /// Draws the panel's content (inside its window) for `spec` with its last result `last` (null
  /// when none or while it runs).
  virtual void DrawPanel(const StudySpec& spec, const StudyResult* last, bool running,
                         const StudyViewHooks& hooks) {}

  /// Label of a tab of the Study results window for results it serves; nullptr for none.
  virtual const char* result_tab() const { return nullptr; }
  virtual void DrawResultTab(const StudyResult& r) {}
};

using StudyViewFactory = std::unique_ptr<StudyView> (*)();

/// Adds a view (EW_REGISTER_STUDY_VIEW calls it at static initialization; `where` is the file).
bool RegisterStudyView(StudyViewFactory factory, const char* where);

/// A new instance of every registered view, in the order of their files' names (views hold edit
/// state, so each workbench keeps its own).
std::vector<std::unique_ptr<StudyView>> MakeStudyViews();

}  // namespace ew::ui

/// Registers view class `Class` (default-constructible, derived from ew::ui::StudyView).
#define EW_REGISTER_STUDY_VIEW(Class)                                   \
  [[maybe_unused]] static const bool ew_registered_view_##Class =       \
      ::ew::ui::RegisterStudyView(                                      \
          []() -> std::unique_ptr<::ew::ui::StudyView> { return std::make_unique<Class>(); }, \
          __FILE__)
