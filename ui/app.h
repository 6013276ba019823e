// The eigenwork workbench: one application class with Setup / Frame / Teardown. The runners
// (desktop: GLFW loop, browser: emscripten_set_main_loop, headless: a fixed number of frames)
// differ only in how they create the GL context and drive frames.
#pragma once

#include <imgui.h>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "edit_history.h"
#include "figure_view.h"
#include "job.h"
#include "layout.h"
#include "mode_shape_view.h"
#include "recent_projects.h"
#include "structure_editor.h"
#include "io/project.h"
#include "study/study.h"
#include "views/bode_window.h"
#include "views/study_view.h"

namespace ew::ui {

enum class LogLevel { kInfo, kWarning, kError };
struct LogEntry {
  LogLevel level;
  std::string time;
  std::string text;
};

/// A request to copy a screen rectangle of the rendered frame into a PNG (File > Export figure).
struct CaptureRequest {
  ImVec2 min, max;   // in framebuffer pixels (the UI works in framebuffer pixels)
  std::string file;  // target path (native) or download name (browser)
  int frames_to_wait = 0;  // lets a closing dialog leave the screen before the read-back
};

class App {
 public:
  struct Options {
    std::string assets_dir = "assets";  // holds fonts/ and examples/
    float ui_scale = 1.0f;              // HiDPI factor: fonts and sizes are scaled by it
    std::vector<std::pair<std::string, std::string>> runner_versions;  // e.g. GLFW, for About
    std::string recent_file;  // native File > Recent storage; "" keeps none (browser: IndexedDB)
  };

  explicit App(Options options);
  ~App();

  /// Loads fonts and style. Call after ImGui::CreateContext and before the first frame.
  void Setup();
  /// Builds the whole UI for one frame (between ImGui::NewFrame and ImGui::Render).
  void Frame();
  /// Cancels every job, then joins them all (also run by the destructor).
  void Teardown();

  /// The runner calls this after rendering a frame (GL context current, frame not yet swapped)
  /// so pending figure exports can read the framebuffer.
  void AfterRender(int framebuffer_width, int framebuffer_height);

  /// Changes the HiDPI scale; returns true when the font atlas must be rebuilt by the runner
  /// (destroy + create the renderer's font texture) before the next frame.
  bool SetUiScale(float scale);
  void BuildFonts();

  /// Replaces the open project by `text` if it is a valid project; otherwise logs the error and
  /// keeps the open project. Returns whether it was opened.
  bool OpenProjectText(const std::string& text, const std::string& name, const std::string& path = "");
  bool OpenProjectFile(const std::string& path);
  /// Replaces the open project by an edited version of it (same file): returns "" when `text`
  /// is a valid project and was applied (results are dropped), else the reason, and the open
  /// project is kept.
  std::string ApplyProjectText(const std::string& text);
  /// Replaces the settings of study `name` (validated with the whole project); drops that study's
  /// result only. "" when applied, else the reason (the open project is kept).
  std::string ApplyStudySettings(const std::string& name, const io::Json& settings);
  bool HasProject() const { return project_.has_value(); }
  const io::Project* project() const { return project_ ? &*project_ : nullptr; }
  std::string ProjectText() const;

  /// Runs a study of the open project synchronously (headless, tests) and stores its result.
  const StudyResult* RunStudyNow(const std::string& name);
  const StudyResult* ResultOf(const std::string& name) const;

  const std::deque<LogEntry>& log() const { return log_; }
  void Log(LogLevel level, const std::string& text);

  std::vector<std::string> ExampleFiles() const;

  /// Screen rectangles (framebuffer pixels) of named menu entries from the last frame, and the
  /// titles of the open windows: what browser tests use to click through the UI.
  const std::map<std::string, std::pair<ImVec2, ImVec2>>& automation_items() const { return automation_; }
  /// Texts the last frame showed only while hovering (e.g. "Structure editor>hint").
  const std::map<std::string, std::string>& automation_texts() const { return automation_texts_; }
  std::vector<std::string> OpenWindows() const;
  /// Running studies (name, progress in [0, 1], stage) for the page and the browser tests.
  std::vector<std::tuple<std::string, double, std::string>> RunningJobs() const;
  /// Whether a study runs (what the browser's drawing policy asks every frame; no copies).
  bool HasRunningJobs() const { return !jobs_.empty(); }

  /// Headless screenshot mode: windows at fixed positions, no autosave.
  void SetFixedLayout(bool fixed) { fixed_layout_ = fixed; }
  /// Which window the headless screenshot shows as the main view.
  void ShowBode(bool show) { show_bode_ = show; }
  /// Every window of the workbench by title, with its open flag (the View menu's order).
  std::vector<std::pair<std::string, bool*>> Windows();
  /// Opens or closes a window by its title (OpenWindows() lists the open ones); false if unknown.
  bool ShowWindow(const std::string& title, bool show);
  const StructureEditor& structure_editor() const { return structure_editor_; }
  const ModeShapeView& mode_shape_view() const { return mode_shapes_; }

  // Habits of desktop programs (ui/app_habits.cc): no lost work, undo, shortcuts, recent, help.
  /// Opens a project as the user does (menus, upload, File > Recent): over unsaved edits it asks
  /// first (save, discard, cancel). True when it was opened now.
  bool RequestOpenText(const std::string& text, const std::string& name, const std::string& path = "");
  bool RequestOpenFile(const std::string& path);
  enum class UnsavedChoice { kSave, kDiscard, kCancel };
  /// Whether the unsaved-edits question waits for an answer, and the answer (tests; the modal).
  bool UnsavedPromptOpen() const { return static_cast<bool>(pending_open_); }
  void ResolveUnsaved(UnsavedChoice choice);
  /// Project edits since the last open or save; Undo/Redo restore them (false: nothing to do).
  bool Dirty() const { return project_ && history_.Dirty(); }
  const EditHistory& history() const { return history_; }
  bool Undo();
  bool Redo();
  const RecentProjects& recent() const { return recent_; }
  void LoadRecent(const std::string& json) { recent_.FromJson(json); }
  /// Renders figure `figure` of study `study`'s result offscreen at width x height pixels with
  /// text and lines scaled by `scale`, after the next rendered frame, as PNG `file`.
  void RequestFigureExport(const std::string& study, const std::string& figure, int width, int height,
                           float scale, const std::string& file);

 private:
  void MenuBar();
  void ProjectPanel();
  void LogPanel();
  void BodeView();
  void ResultsView();
  void AboutWindow();
  void SolverPanel();
  struct ViewSlot;
  void StudyPanelWindow(ViewSlot& slot);
  // The window table: title, open flag and layout slot of every window (the View menu's order).
  template <class Flag>
  struct WindowEntry {
    std::string title;
    Flag shown;
    Slot slot;
  };
  template <class Self>
  static auto WindowsOf(Self& app);
  bool Drawn(const bool* shown) const;  // open and drawn this frame
  std::vector<TiledWindow> TiledWindows() const;
  ViewPlacement Placement(const std::string& title);
  void FileDialog();
  void StartStudy(const std::string& name);
  void StartSpec(const StudySpec& spec);
  void PollJobs();
  void AbandonJobs();
  struct StudyRun;
  StudyRun* FindJob(const std::string& study);
  void SaveProject(bool save_as);
  void ExportFigure(const std::string& study, const std::string& figure, ImVec2 min, ImVec2 max);
  void ProjectChanged();
  void Mark(const std::string& name);
  // ui/app_habits.cc
  void HabitsFrame();  // shortcuts and the habits' popups and windows, once per frame
  void HandleShortcuts();
  void EditMenu();
  void RecentMenu();
  void UnsavedPrompt();
  void SaveAsPopup();
  void ExportDialog();
  void MarkTextBox(const std::string& name);
  void RecordEdit(const std::string& before);  // before an edit replaces the project
  void ProjectOpened();                       // a new project replaced the open one
  void RestoreText(const std::string& text, const char* what);  // undo/redo: replace, not recorded
  void NoteRecent(const std::string& text);   // the open project's File > Recent entry
  void RunFigureExport();                     // in AfterRender (GL context current)
  std::map<std::string, std::pair<ImVec2, ImVec2>> automation_;
  std::map<std::string, std::string> automation_texts_;

  Options options_;
  bool fonts_dirty_ = true;
  std::optional<io::Project> project_;
  std::string project_name_;   // display name (file name)
  std::string project_path_;   // native path if opened from a writable file
  bool project_is_example_ = false;
  std::string editor_text_;
  std::string editor_error_;
  std::map<std::string, StudyResult> results_;
  std::map<std::string, FigureViewState> figure_states_;
  // Studies running off the UI thread (ui/job.h), one job per study name.
  struct StudyRun {
    std::string name, type;
    std::unique_ptr<Job> job;
  };
  std::vector<StudyRun> jobs_;
  RetiredJobs retired_;  // cancelled when the project changed, dropped once they stop
  std::deque<LogEntry> log_;
  std::string selected_study_;
  std::optional<CaptureRequest> capture_;
  // windows
  bool show_project_ = true, show_log_ = true, show_bode_ = true;
  bool show_results_ = false;  // opens when a study is run
  bool show_about_ = false, show_demo_ = false, show_solver_ = true;
  // The solver panel keeps the history of the last finished job.
  struct SolverHistory {
    std::string study, status;
    IterationSeries series;
  } last_solve_;
  bool fixed_layout_ = false;
  ModeShapeView mode_shapes_;  // ui/mode_shape_view.h
  bool show_mode_shapes_ = false;
  // The registered study views (ui/views/study_view.h), each with its panel window's flag.
  struct ViewSlot {
    std::unique_ptr<StudyView> view;
    bool open = false;
  };
  std::vector<ViewSlot> views_;
  BodeWindow bode_;  // ui/views/bode_window.h
  std::string select_figure_;  // a figure tab the Study results window selects once
  StructureEditor structure_editor_;  // ui/structure_editor.h
  bool show_structure_ = false;
  bool structure_was_open_ = false;  // in the last frame: a close applies its pending edit
  Layout layout_;                    // ui/layout.h
  // native file dialog
  enum class DialogMode { kNone, kOpen, kSaveAs, kExport } dialog_ = DialogMode::kNone;
  std::string dialog_dir_, dialog_file_;
  std::string export_study_, export_figure_;
  ImVec2 export_min_, export_max_;
  // habits (ui/app_habits.cc)
  EditHistory history_{100};
  bool restoring_ = false;                 // an undo/redo applies: not an edit to record
  RecentProjects recent_;
  std::string recent_id_;                  // the open project's File > Recent entry
  std::function<void()> pending_open_;     // waits for the unsaved-edits answer
  bool open_after_save_ = false;           // the answer was Save and a Save-as dialog is open
  bool show_help_ = false;
  bool save_as_popup_ = false;             // browser: Save as asks for the file name
  std::string save_as_name_;
  bool export_dialog_ = false;             // File > Export figure
  int export_pick_ = 0, export_w_ = 1200, export_h_ = 800;
  float export_scale_ = 1.0f;
  struct FigureExport {
    std::string study, figure, file;
    int width, height;
    float scale;
  };
  std::optional<FigureExport> figure_export_;
};

}  // namespace ew::ui
