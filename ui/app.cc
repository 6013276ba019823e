#include "app.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <type_traits>

#include "core/input_error.h"
#include "core/versions.h"
#include "backend_note.h"
#include "platform.h"
#include "study_names.h"
#include "views/result_table.h"

namespace ew::ui {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// App

App::App(Options options) : options_(std::move(options)) {
  std::error_code ec;
  dialog_dir_ = fs::current_path(ec).string();
  for (auto& view : MakeStudyViews()) views_.push_back({std::move(view), false});
}

App::~App() { Teardown(); }

void App::Setup() {
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 3.0f;
  style.FrameRounding = 2.0f;
  style.WindowBorderSize = 1.0f;
  BuildFonts();
  ImGui::GetIO().ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;  // Tab between fields, Esc
  Log(LogLevel::kInfo, std::string("eigenwork ") + Version() + " ready");
}

void App::BuildFonts() {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const float px = 15.0f * options_.ui_scale;
  std::string path = options_.assets_dir + "/fonts/DejaVuSans.ttf";
  ImFontConfig cfg;
  cfg.OversampleH = 2;
  cfg.OversampleV = 1;
  ImFont* font = nullptr;
  if (fs::exists(path)) font = io.Fonts->AddFontFromFileTTF(path.c_str(), px, &cfg);
  if (!font) {
    ImFontConfig def;
    def.SizePixels = px;
    io.Fonts->AddFontDefault(&def);
    Log(LogLevel::kWarning, "font " + path + " not found; using ImGui's built-in font");
  }
  io.Fonts->Build();
  ImGuiStyle fresh;
  ImGui::StyleColorsLight(&fresh);
  fresh.WindowRounding = 3.0f;
  fresh.FrameRounding = 2.0f;
  fresh.ScaleAllSizes(options_.ui_scale);
  ImGui::GetStyle() = fresh;
  fonts_dirty_ = false;
}

bool App::SetUiScale(float scale) {
  if (std::fabs(scale - options_.ui_scale) < 1e-3f) return false;
  options_.ui_scale = scale;
  BuildFonts();
  return true;
}

void App::Teardown() {
  for (auto& run : jobs_) retired_.Add(std::move(run.job));  // cancels
  jobs_.clear();
  mode_shapes_.Stop();
  retired_.JoinAll();
}

void App::Log(LogLevel level, const std::string& text) {
  std::time_t t = std::time(nullptr);
  char buf[16];
  std::strftime(buf, sizeof buf, "%H:%M:%S", std::localtime(&t));
  log_.push_back({level, buf, text});
  while (log_.size() > 2000) log_.pop_front();
}

std::vector<std::string> App::ExampleFiles() const {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(options_.assets_dir + "/examples", ec))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool App::OpenProjectText(const std::string& text, const std::string& name, const std::string& path) {
  try {
    io::Project p = ew::ParseProject(text, name);
    project_ = std::move(p);
    project_name_ = name;
    project_path_ = path;
    project_is_example_ = !path.empty() && path.rfind(options_.assets_dir + "/examples", 0) == 0;
    editor_text_ = io::SerializeProject(*project_);
    editor_error_.clear();
    results_.clear();
    figure_states_.clear();
    AbandonJobs();
    selected_study_ = project_->studies.empty() ? "" : project_->studies.front().name;
    bode_.Reset();
    Log(LogLevel::kInfo, "opened " + name + " (" + project_->name + ")");
    ProjectOpened();
    ProjectChanged();
    return true;
  } catch (const std::exception& e) {
    Log(LogLevel::kError, std::string("could not open ") + name + ": " + e.what() +
                              (project_ ? " (the open project is kept)" : ""));
    return false;
  }
}

bool App::OpenProjectFile(const std::string& path) {
  std::string text;
  try {
    text = io::ReadTextFile(path);
  } catch (const std::exception& e) {
    Log(LogLevel::kError, e.what());
    return false;
  }
  return OpenProjectText(text, fs::path(path).filename().string(), path);
}

std::string App::ApplyProjectText(const std::string& text) {
  try {
    io::Project p = ew::ParseProject(text, project_name_);
    const std::string before = ProjectText();
    project_ = std::move(p);
    RecordEdit(before);
    editor_text_ = io::SerializeProject(*project_);
    editor_error_.clear();
    results_.clear();
    figure_states_.clear();
    bode_.Invalidate();
    Log(LogLevel::kInfo, "applied edits to " + project_name_);
    ProjectChanged();
    return "";
  } catch (const std::exception& e) {
    Log(LogLevel::kError, std::string("edit not applied: ") + e.what());
    return e.what();
  }
}

std::string App::ApplyStudySettings(const std::string& name, const io::Json& settings) {
  if (!project_) return "no project is open";
  io::Json doc = project_->document;
  bool found = false;
  for (auto& st : doc["studies"])
    if (st.value("name", std::string()) == name) {
      st["settings"] = settings;
      found = true;
    }
  if (!found) return "no study named \"" + name + "\"";
  try {
    io::Project p = ew::ParseProject(doc.dump(), project_name_);
    const std::string before = ProjectText();
    project_ = std::move(p);
    RecordEdit(before);
    editor_text_ = io::SerializeProject(*project_);
    editor_error_.clear();
    results_.erase(name);
    Log(LogLevel::kInfo, "applied new settings to study " + name);
    ProjectChanged();
    return "";
  } catch (const std::exception& e) {
    Log(LogLevel::kError, std::string("settings not applied: ") + e.what());
    return e.what();
  }
}

// The panel window of a study view for the selected study (while it is of a type the view
// serves; otherwise a note).
void App::StudyPanelWindow(ViewSlot& slot) {
  if (!ImGui::Begin(slot.view->panel_title(), &slot.open)) {
    ImGui::End();
    return;
  }
  const StudySpec* spec = project_ ? project_->FindStudy(selected_study_) : nullptr;
  if (!spec || !slot.view->Serves(spec->type)) {
    ImGui::TextDisabled("Select a study that this panel shows in the Project panel.");
    ImGui::End();
    return;
  }
  const bool running = FindJob(spec->name) != nullptr;
  const std::string name = spec->name;
  StudyViewHooks hooks;
  hooks.apply = [this, name](const io::Json& s) { return ApplyStudySettings(name, s); };
  hooks.run = [this, name] {
    StartStudy(name);
    show_results_ = true;
  };
  hooks.inspect = [this](const std::string& figure) {
    select_figure_ = figure;
    show_results_ = true;
  };
  hooks.project = project();
  hooks.mark = [this, title = std::string(slot.view->panel_title())](const std::string& n) { Mark(title + ">" + n); };
  slot.view->DrawPanel(*spec, running ? nullptr : ResultOf(name), running, hooks);
  ImGui::End();
}

std::string App::ProjectText() const { return project_ ? io::SerializeProject(*project_) : ""; }

void App::ProjectChanged() {
  mode_shapes_.Reset();
  if (!project_ || fixed_layout_) return;
  const std::string text = io::SerializeProject(*project_);
  platform::Autosave(project_name_, text);
  NoteRecent(text);
}

const StudyResult* App::RunStudyNow(const std::string& name) {
  if (!project_) return nullptr;
  const StudySpec* spec = project_->FindStudy(name);
  if (!spec) {
    Log(LogLevel::kError, "no study named " + name);
    return nullptr;
  }
  results_[name] = RunStudy(*project_, *spec, {});
  figure_states_.clear();
  return &results_[name];
}

const StudyResult* App::ResultOf(const std::string& name) const {
  auto it = results_.find(name);
  return it == results_.end() ? nullptr : &it->second;
}

void App::StartStudy(const std::string& name) {
  if (!project_) return;
  const StudySpec* spec = project_->FindStudy(name);
  if (!spec) return;
  Log(LogLevel::kInfo, "running study " + name + " (" + spec->type + ")");
  StartSpec(*spec);
}

void App::StartSpec(const StudySpec& spec) {
  if (fixed_layout_) {  // headless screenshots: deterministic, run inline
    results_[spec.name] = RunStudy(*project_, spec, {});
    return;
  }
  if (FindJob(spec.name)) return;  // already running
  // The job owns copies of what it reads (the copy shares the model's analysis cache).
  auto work = [project = *project_, spec](JobControl& control) { return RunStudy(project, spec, control.Study()); };
  jobs_.push_back({spec.name, spec.type, std::make_unique<Job>(std::move(work))});
}

App::StudyRun* App::FindJob(const std::string& study) {
  for (auto& run : jobs_)
    if (run.name == study) return &run;
  return nullptr;
}

std::vector<std::tuple<std::string, double, std::string>> App::RunningJobs() const {
  std::vector<std::tuple<std::string, double, std::string>> out;
  for (const auto& run : jobs_) out.emplace_back(run.name, run.job->Progress(), run.job->Stage());
  return out;
}

void App::AbandonJobs() {
  for (auto& run : jobs_) retired_.Add(std::move(run.job));
  jobs_.clear();
}

namespace {

// The solver panel's copy of a job's iterations; infeasibility is drawn on a log axis.
IterationSeries PlottedHistory(const Job& job) {
  IterationSeries s = job.History();
  for (double& v : s.infeasibility) v = std::max(v, 1e-16);
  return s;
}

}  // namespace

void App::PollJobs() {
  retired_.Poll();
  for (size_t i = 0; i < jobs_.size();) {
    Job& job = *jobs_[i].job;
    if (!job.Done()) { ++i; continue; }
    const std::string name = jobs_[i].name;
    StudyResult r;
    if (StudyResult* done = job.Result<StudyResult>()) {
      r = std::move(*done);
    } else {  // RunStudy does not throw; a job that could not start has no result
      r.study_name = name;
      r.study_type = jobs_[i].type;
      r.status = StudyStatus::kError;
      r.message = job.Error();
    }
    {
      SolverHistory h{name, ToString(r.status), PlottedHistory(job)};
      if (!h.series.empty()) last_solve_ = std::move(h);
    }
    jobs_.erase(jobs_.begin() + i);
    const std::string shown = StudyDisplayName(name);  // never an internal "__" name
    for (const auto& line : r.log) Log(LogLevel::kInfo, shown + ": " + line);
    if (r.status == StudyStatus::kOk && IsInternalStudy(name)) {
      // no log line for routine view updates
    } else if (r.status == StudyStatus::kOk) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (%.3f s)", r.wall_seconds);
      Log(LogLevel::kInfo, "study " + shown + " finished" + buf);
    } else {
      Log(r.status == StudyStatus::kCancelled ? LogLevel::kWarning : LogLevel::kError,
          "study " + shown + " " + ToString(r.status) + ": " + r.message);
    }
    results_[name] = std::move(r);
    for (auto it = figure_states_.begin(); it != figure_states_.end();)
      it = it->first.rfind(name + "/", 0) == 0 ? figure_states_.erase(it) : std::next(it);
  }
}

void App::SaveProject(bool save_as) {
  if (!project_) return;
  std::string text = io::SerializeProject(*project_);
  if (platform::IsBrowser() && save_as) {  // asks for the download's name (ui/app_habits.cc)
    save_as_popup_ = true;
    save_as_name_ = project_name_.empty() ? project_->name + ".json" : project_name_;
    return;
  }
  if (platform::IsBrowser()) {
    std::string name = project_name_.empty() ? "project.json" : project_name_;
    platform::SaveBytes(name, "application/json", text);
    history_.MarkSaved();
    Log(LogLevel::kInfo, "downloaded " + name);
    return;
  }
  if (save_as || project_path_.empty() || project_is_example_) {
    dialog_ = DialogMode::kSaveAs;
    dialog_file_ = project_name_.empty() ? "project.json" : project_name_;
    return;
  }
  try {
    io::WriteFileAtomic(project_path_, text);
    history_.MarkSaved();
    Log(LogLevel::kInfo, "saved " + project_path_);
  } catch (const std::exception& e) {
    Log(LogLevel::kError, e.what());
  }
}

void App::ExportFigure(const std::string& study, const std::string& figure, ImVec2 min, ImVec2 max) {
  std::string name = study + "_" + figure + ".png";
  if (platform::IsBrowser()) {
    capture_ = CaptureRequest{min, max, name};
    return;
  }
  dialog_ = DialogMode::kExport;
  dialog_file_ = name;
  export_min_ = min;
  export_max_ = max;
}

void App::AfterRender(int fb_w, int fb_h) {
  RunFigureExport();
  if (!capture_) return;
  if (capture_->frames_to_wait > 0) { --capture_->frames_to_wait; return; }
  CaptureRequest req = *capture_;
  capture_.reset();
  int x0 = std::clamp((int)req.min.x, 0, fb_w), y0 = std::clamp((int)req.min.y, 0, fb_h);
  int x1 = std::clamp((int)req.max.x, 0, fb_w), y1 = std::clamp((int)req.max.y, 0, fb_h);
  if (x1 - x0 < 2 || y1 - y0 < 2) {
    Log(LogLevel::kError, "export: the figure is not visible on screen");
    return;
  }
  std::vector<uint8_t> px = platform::ReadPixels(x0, y0, x1 - x0, y1 - y0, fb_h);
  try {
    platform::SaveBytes(req.file, "image/png", platform::EncodePng(px, x1 - x0, y1 - y0));
    Log(LogLevel::kInfo, "exported figure " + req.file);
  } catch (const std::exception& e) {
    Log(LogLevel::kError, e.what());
  }
}

// ---------------------------------------------------------------------------------------------
// Frame

void App::Frame() {
  plot::NewFrame();
  automation_.clear();  // only what this frame draws is clickable for the browser tests
  automation_texts_.clear();
  PollJobs();
  HandleShortcuts();
  MenuBar();
  // The tiled layout (ui/layout.h) in the work area below the menu bar. WorkPos only accounts
  // for the menu bar from the next frame on, so the offset is taken from its height directly.
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float menu_h = ImGui::GetFrameHeight();
  layout_.BeginFrame(ImVec2(vp->Pos.x, vp->Pos.y + menu_h), ImVec2(vp->Size.x, vp->Size.y - menu_h),
                     options_.ui_scale, TiledWindows(), fixed_layout_);
  const StructureEditor::ApplyFn apply = [this](const std::string& text) { return ApplyProjectText(text); };
  if (Drawn(&show_project_)) layout_.Place("Project"), ProjectPanel();
  if (Drawn(&show_log_)) layout_.Place("Log"), LogPanel();
  if (Drawn(&show_bode_)) layout_.Place("Bode plot"), BodeView();
  if (Drawn(&show_results_)) layout_.Place("Study results"), ResultsView();
  if (Drawn(&show_structure_)) {
    layout_.Place("Structure editor");
    structure_editor_.Draw(project(), &show_structure_, Placement("Structure editor"), apply);
    for (const auto& [path, rect] : structure_editor_.field_rects()) automation_["Structure editor>" + path] = rect;
    if (ImVec2 a, b; structure_editor_.MessageRect(&a, &b)) automation_["Structure editor>message"] = {a, b};
    if (!structure_editor_.hint().empty()) automation_texts_["Structure editor>hint"] = structure_editor_.hint();
  }
  // A closed editor (its close button, or ShowWindow) applies its valid pending edit.
  if (structure_was_open_ && !show_structure_) structure_editor_.ApplyPending(project(), apply);
  structure_was_open_ = show_structure_;
  if (Drawn(&show_mode_shapes_)) {
    layout_.Place("Mode shapes");
    mode_shapes_.Draw(project(), &show_mode_shapes_, Placement("Mode shapes"));
  }
  if (Drawn(&show_solver_)) layout_.Place("Solver progress"), SolverPanel();
  for (auto& slot : views_)
    if (Drawn(&slot.open)) layout_.Place(slot.view->panel_title()), StudyPanelWindow(slot);
  if (show_about_) layout_.Place("About eigenwork");
  if (show_about_) AboutWindow();
#ifndef NDEBUG
  if (show_demo_) ImGui::ShowDemoWindow(&show_demo_);  // a developer's reference, not for users
#endif
  // Where each window landed and which one has the focus, for the browser tests.
  for (const TiledWindow& w : TiledWindows()) {
    Tile r;
    if (WindowRect(w.title, &r)) automation_["Window>" + w.title] = {r.pos, r.max()};
  }
  if (Tile r; WindowRect(FocusedWindow(), &r)) automation_["Focused>" + FocusedWindow()] = {r.pos, r.max()};
  FileDialog();
  HabitsFrame();
}

void App::Mark(const std::string& name) { automation_[name] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()}; }

// The one list of the workbench's windows (the View menu's order) with the slot each is tiled
// into (ui/layout.h); `Self` is App or const App.
template <class Self>
auto App::WindowsOf(Self& app) {
  using Flag = std::conditional_t<std::is_const_v<Self>, const bool*, bool*>;
  std::vector<WindowEntry<Flag>> w = {
      {"Project", &app.show_project_, Slot::kLeft},
      {"Bode plot", &app.show_bode_, Slot::kCentre},
      {"Study results", &app.show_results_, Slot::kCentre},
      {"Mode shapes", &app.show_mode_shapes_, Slot::kCentre},
      {"Structure editor", &app.show_structure_, Slot::kRight},
      {"Log", &app.show_log_, Slot::kBottom},
      {"Solver progress", &app.show_solver_, Slot::kRight}};
  for (auto& slot : app.views_)
    if (slot.view->panel_title()) w.push_back({slot.view->panel_title(), &slot.open, Slot::kRight});
  w.push_back({"About eigenwork", &app.show_about_, Slot::kFloating});
  w.push_back({"Help", &app.show_help_, Slot::kFloating});
  return w;
}

std::vector<std::pair<std::string, bool*>> App::Windows() {
  std::vector<std::pair<std::string, bool*>> out;
  for (const auto& w : WindowsOf(*this)) out.emplace_back(w.title, w.shown);
  return out;
}

// Whether a window of the table is open and drawn: the solver panel only while something runs
// or a solver history exists; the headless screenshot draws neither it nor the results.
bool App::Drawn(const bool* shown) const {
  if (!*shown) return false;
  if (shown == &show_solver_) return !fixed_layout_ && !(jobs_.empty() && last_solve_.series.empty());
  return shown != &show_results_ || !fixed_layout_;
}

std::vector<TiledWindow> App::TiledWindows() const {
  std::vector<TiledWindow> out;
  for (const auto& w : WindowsOf(*this))
    if (Drawn(w.shown)) out.push_back({w.title, w.slot, WindowCollapsed(w.title)});
  return out;
}

ViewPlacement App::Placement(const std::string& title) {
  ViewPlacement p;
  Tile tile;
  if (layout_.TileOf(title, &tile, &p.cond)) p.pos = tile.pos, p.size = tile.size;
  p.fixed_layout = fixed_layout_;
  p.ui_scale = options_.ui_scale;
  return p;
}

std::vector<std::string> App::OpenWindows() const {
  std::vector<std::string> open;
  for (const auto& w : WindowsOf(*this)) {
    if (!*w.shown) continue;
    // The solver panel shows only while something runs or a solver history exists.
    if (w.shown == &show_solver_ && jobs_.empty() && last_solve_.series.empty()) continue;
    open.push_back(w.title);
  }
  return open;
}

bool App::ShowWindow(const std::string& title, bool show) {
  for (auto& w : WindowsOf(*this)) {
    if (w.title != title || w.shown == &show_solver_) continue;
    *w.shown = show;
    return true;
  }
  return false;
}

void App::MenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  // A menu's rectangle is recorded while it is closed (once open, the last item is its popup).
  auto menu = [&](const char* label, const std::string& key) {
    bool open = ImGui::BeginMenu(label);
    if (!open) Mark(key);
    return open;
  };
  if (menu("File", "File")) {
    if (menu("Open example", "File>Open example")) {
      for (const auto& f : ExampleFiles()) {
        std::string n = fs::path(f).filename().string();
        if (ImGui::MenuItem(n.c_str())) RequestOpenFile(f);
        Mark("File>Open example>" + n);
      }
      ImGui::EndMenu();
    }
    RecentMenu();
    if (ImGui::MenuItem(platform::IsBrowser() ? "Open (upload)..." : "Open...", "Ctrl+O")) {
      if (platform::IsBrowser()) platform::RequestUpload();
      else dialog_ = DialogMode::kOpen;
    }
    if (ImGui::MenuItem(platform::IsBrowser() ? "Save (download)" : "Save", "Ctrl+S", false, HasProject()))
      SaveProject(false);
    Mark("File>Save");
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S", false, HasProject())) SaveProject(true);
    Mark("File>Save as");
    if (ImGui::MenuItem("Export figure...", nullptr, false, !results_.empty())) export_dialog_ = true;
    Mark("File>Export figure");
    ImGui::EndMenu();
  }
  EditMenu();
  if (menu("View", "View")) {
    for (auto& w : WindowsOf(*this)) {
      if (w.slot == Slot::kFloating) continue;  // About and Help: in the Help menu
      // A check mark on the open ones; choosing an open window raises and focuses it (its own
      // close button closes it).
      if (ImGui::MenuItem(w.title.c_str(), nullptr, Drawn(w.shown))) {
        if (*w.shown) layout_.Raise(w.title);
        *w.shown = true;
      }
      Mark("View>" + w.title);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Reset layout")) layout_.Reset();
    Mark("View>Reset layout");
#ifndef NDEBUG
    ImGui::MenuItem("ImGui demo", nullptr, &show_demo_);
    Mark("View>ImGui demo");
#endif
    ImGui::EndMenu();
  }
  if (menu("Help", "Help")) {
    if (ImGui::MenuItem("Help", "F1")) show_help_ = true;
    Mark("Help>Help");
    if (ImGui::MenuItem("About eigenwork")) show_about_ = true;
    Mark("Help>About eigenwork");
    ImGui::EndMenu();
  }
  if (project_) {
    std::string t = project_->name + "  [" + project_name_ + (Dirty() ? " *" : "") + "]";
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(t.c_str()).x - 20);
    ImGui::TextDisabled("%s", t.c_str());
  }
  ImGui::EndMainMenuBar();
}

void App::ProjectPanel() {
  if (!ImGui::Begin("Project", &show_project_)) { ImGui::End(); return; }
  if (!project_) {
    ImGui::TextWrapped("No project open. File > Open example, or open a project file.");
    ImGui::End();
    return;
  }
  ImGui::TextWrapped("%s", project_->name.c_str());
  if (!project_->description.empty()) ImGui::TextDisabled("%s", project_->description.c_str());
  const auto& model = project_->model;
  ImGui::Separator();
  if (model.IsStructural())
    ImGui::Text("Model: %s structure, %ld inputs, %ld outputs", ToString(model.kind), model.inputs(), model.outputs());
  else
    ImGui::Text("Model: %s, %ld states, %ld inputs, %ld outputs", ToString(model.kind), model.state_space.states(),
                model.inputs(), model.outputs());
  ImGui::Separator();
  ImGui::TextUnformatted("Studies");
  if (ImGui::BeginTable("studies", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("name");
    ImGui::TableSetupColumn("type");
    ImGui::TableSetupColumn("status");
    ImGui::TableSetupColumn("");
    ImGui::TableHeadersRow();
    std::string use_alternative;  // a study switched to an available backend (applied below)
    for (const auto& s : project_->studies) {
      ImGui::PushID(s.name.c_str());
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      if (ImGui::Selectable(s.name.c_str(), selected_study_ == s.name)) {
        selected_study_ = s.name;
        for (auto& slot : views_)
          if (slot.view->panel_title() && slot.view->Serves(s.type)) slot.open = true;
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.type.c_str());
      ImGui::TableNextColumn();
      StudyRun* run = FindJob(s.name);
      Job* running = run ? run->job.get() : nullptr;
      const StudyResult* r = ResultOf(s.name);
      const std::optional<MissingBackend> missing = running ? std::nullopt : FindMissingBackend(s);
      if (running) ImGui::ProgressBar((float)running->Progress(), ImVec2(-1, 0));
      else if (missing) MissingBackendNote(*missing), Mark("Studies>" + s.name + ">needs " + missing->backend);
      else if (r) ImGui::TextColored(r->status == StudyStatus::kOk ? ImVec4(0.1f, 0.5f, 0.1f, 1) : ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", ToString(r->status));
      else ImGui::TextDisabled("-");
      ImGui::TableNextColumn();
      if (running) {
        if (ImGui::SmallButton("Cancel")) running->Cancel();
        Mark("Studies>" + s.name + ">Cancel");
      } else if (missing) {
        if (UseAlternativeButton(*missing)) use_alternative = s.name;
        Mark("Studies>" + s.name + ">" + UseAlternativeLabel(*missing));
      } else {
        if (ImGui::SmallButton("Run")) {
          StartStudy(s.name);
          selected_study_ = s.name;
          show_results_ = true;
        }
        Mark("Studies>" + s.name + ">Run");
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
    // After the table: applying the settings replaces the project's list of studies.
    const StudySpec* spec = use_alternative.empty() ? nullptr : project_->FindStudy(use_alternative);
    if (auto m = spec ? FindMissingBackend(*spec) : std::nullopt;
        m && ApplyStudySettings(use_alternative, WithAlternativeBackend(spec->settings, *m)).empty()) {
      StartStudy(use_alternative);
      selected_study_ = use_alternative;
      show_results_ = true;
    }
  }
  ImGui::Separator();
  if (ImGui::CollapsingHeader("Project file (JSON)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextDisabled("Edit and press Apply; invalid input is reported and the project is kept.");
    float h = std::max(120.0f, ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() * 2.5f);
    ImGui::InputTextMultiline("##editor", &editor_text_, ImVec2(-1, h), ImGuiInputTextFlags_AllowTabInput);
    Mark("Project>JSON editor");
    if (ImGui::Button("Apply")) {
      const std::string text = editor_text_;  // kept as typed
      editor_error_ = ApplyProjectText(text);
      editor_text_ = text;
    }
    Mark("Project>Apply");
    ImGui::SameLine();
    if (ImGui::Button("Revert")) { editor_text_ = io::SerializeProject(*project_); editor_error_.clear(); }
    if (!editor_error_.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", editor_error_.c_str());
  }
  ImGui::End();
}

void App::LogPanel() {
  if (!ImGui::Begin("Log", &show_log_)) { ImGui::End(); return; }
  if (ImGui::SmallButton("Clear")) log_.clear();
  ImGui::Separator();
  ImGui::BeginChild("##logscroll");
  for (const auto& e : log_) {
    ImVec4 c = e.level == LogLevel::kError ? ImVec4(0.8f, 0.1f, 0.1f, 1)
               : e.level == LogLevel::kWarning ? ImVec4(0.7f, 0.45f, 0.0f, 1) : ImVec4(0.15f, 0.15f, 0.15f, 1);
    ImGui::TextDisabled("%s", e.time.c_str());
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, c);
    ImGui::TextWrapped("%s", e.text.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 5) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
  ImGui::End();
}

void App::BodeView() {
  if (!ImGui::Begin("Bode plot", &show_bode_)) {
    ImGui::End();
    return;
  }
  BodeWindow::Host host;
  host.running = [this](const std::string& job) { return FindJob(job) != nullptr; };
  host.result = [this](const std::string& job) { return ResultOf(job); };
  host.start = [this](const StudySpec& spec) {
    StartSpec(spec);
    PollJobs();  // picks up a job that already finished (a single-threaded build runs it inline)
  };
  host.figure_state = [this](const std::string& key) { return &figure_states_[key]; };
  host.export_figure = [this](const std::string& study, const std::string& figure, ImVec2 a,
                              ImVec2 b) { ExportFigure(study, figure, a, b); };
  host.mark = [this](const std::string& name) { Mark(name); };
  host.ui_scale = options_.ui_scale;
  host.interactive = !fixed_layout_;
  bode_.Draw(project(), host);
  ImGui::End();
}

void App::ResultsView() {
  if (!ImGui::Begin("Study results", &show_results_)) { ImGui::End(); return; }
  const StudyResult* r = selected_study_.empty() ? nullptr : ResultOf(selected_study_);
  if (!r) {
    ImGui::TextDisabled("Select a study in the Project panel and press Run.");
    ImGui::End();
    return;
  }
  ImGui::Text("%s (%s): %s", r->study_name.c_str(), r->study_type.c_str(), ToString(r->status));
  if (!r->message.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", r->message.c_str());
  // Tabs keep their whole labels (scroll arrows and a list instead of cut labels).
  if (ImGui::BeginTabBar("##result_tabs", ImGuiTabBarFlags_FittingPolicyScroll | ImGuiTabBarFlags_TabListPopupButton)) {
    for (auto& slot : views_) {
      if (!slot.view->result_tab() || !slot.view->Serves(r->study_type)) continue;
      const bool open = ImGui::BeginTabItem(slot.view->result_tab());
      TabLabelTooltip(slot.view->result_tab());
      Mark(std::string("Study results>") + slot.view->result_tab());
      if (open) {
        slot.view->DrawResultTab(*r);
        ImGui::EndTabItem();
      }
    }
    const bool quantities = ImGui::BeginTabItem("Quantities");
    TabLabelTooltip("Quantities");
    if (quantities) {
      automation_["Study results>Quantities>Copy as text"] = DrawQuantities(r->quantities);
      ImGui::EndTabItem();
    }
    for (const auto& [name, table] : r->tables) {
      const bool open = ImGui::BeginTabItem(name.c_str());
      TabLabelTooltip(name);
      Mark("Study results>" + name);
      if (!open) continue;
      automation_["Study results>" + name + ">Copy as text"] = DrawResultTable(name.c_str(), table);
      ImGui::EndTabItem();
    }
    for (const Figure& f : r->figures) {
      const bool select = select_figure_ == f.name;
      if (select) select_figure_.clear();
      const std::string tab = "figure: " + f.name;
      const bool open = ImGui::BeginTabItem(tab.c_str(), nullptr, select ? ImGuiTabItemFlags_SetSelected : 0);
      TabLabelTooltip(tab);
      Mark("Study results>" + tab);
      if (!open) continue;
      bool do_export = ImGui::SmallButton("Export PNG");
      ImVec2 a = ImGui::GetCursorScreenPos();
      ImVec2 avail = ImGui::GetContentRegionAvail();
      DrawFigure(f, avail, true, &figure_states_[r->study_name + "/" + f.name]);
      if (do_export) ExportFigure(r->study_name, f.name, a, ImVec2(a.x + avail.x, a.y + avail.y));
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

// Live view of running studies: progress, stage, solver iterations (cost and infeasibility) and
// cancel. Shown only while something runs or a solver history exists.
void App::SolverPanel() {
  if (!ImGui::Begin("Solver progress", &show_solver_)) { ImGui::End(); return; }
  SolverHistory live;
  for (const auto& run : jobs_) {
    ImGui::PushID(run.name.c_str());
    ImGui::Text("%s (%s)", StudyDisplayName(run.name).c_str(), run.type.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) {
      run.job->Cancel();
      Log(LogLevel::kWarning, "cancel requested for " + StudyDisplayName(run.name));
    }
    Mark("Solver progress>" + run.name + ">Cancel");
    ImGui::ProgressBar((float)run.job->Progress(), ImVec2(-1, 0), run.job->Stage().c_str());
    if (live.series.empty()) live = {run.name, "running", PlottedHistory(*run.job)};
    ImGui::PopID();
  }
  const SolverHistory& h = live.series.empty() ? last_solve_ : live;
  if (!h.series.empty()) {
    const IterationSeries& p = h.series;
    ImGui::Text("%s: %s, %zu iterations, cost %.10g, infeasibility %.3g", StudyDisplayName(h.study).c_str(), h.status.c_str(),
                p.total(), p.cost.back(), p.infeasibility.back());
    if (p.dropped > 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("(the last %zu plotted)", p.size());
    }
    float ph = std::max(80.0f, (ImGui::GetContentRegionAvail().y - ImGui::GetStyle().ItemSpacing.y) * 0.5f);
    if (plot::BeginPlot("##solver_cost", ImVec2(-1, ph))) {
      plot::SetupAxis(plot::Axis::kY, "cost");
      plot::SetupFit();
      plot::PlotLine("cost", p.iteration.data(), p.cost.data(), (int)p.size());
      plot::EndPlot();
    }
    if (plot::BeginPlot("##solver_infeas", ImVec2(-1, ph))) {
      plot::SetupAxis(plot::Axis::kX, "iteration");
      plot::SetupAxis(plot::Axis::kY, "infeasibility", plot::Scale::kLog10);
      plot::SetupFit();
      plot::ItemSpec spec;
      spec.color = 3;
      plot::PlotLine("infeasibility", p.iteration.data(), p.infeasibility.data(), (int)p.size(), spec);
      plot::EndPlot();
    }
  }
  ImGui::End();
}

void App::AboutWindow() {
  ImGui::SetNextWindowSize(ImVec2(520 * options_.ui_scale, 0), ImGuiCond_Appearing);
  if (!ImGui::Begin("About eigenwork", &show_about_, ImGuiWindowFlags_NoCollapse)) { ImGui::End(); return; }
  ImGui::TextWrapped("eigenwork: design of vibrating mechanical structures together with their controllers.");
  ImGui::Separator();
  if (ImGui::BeginTable("versions", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders)) {
    auto rows = EngineDependencyVersions();
    for (auto& v : platform::UiDependencyVersions()) rows.push_back(v);
    for (auto& v : options_.runner_versions) rows.push_back(v);
    for (const auto& [k, v] : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k.c_str());
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", v.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void App::FileDialog() {
  if (dialog_ == DialogMode::kNone) return;
  const char* title = dialog_ == DialogMode::kOpen ? "Open project" : dialog_ == DialogMode::kSaveAs ? "Save project as" : "Export figure as PNG";
  ImGui::OpenPopup(title);
  ImGui::SetNextWindowSize(ImVec2(560 * options_.ui_scale, 420 * options_.ui_scale), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr)) return;
  ImGui::InputText("folder", &dialog_dir_);
  ImGui::BeginChild("##files", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 2));
  std::error_code ec;
  fs::path dir(dialog_dir_);
  if (ImGui::Selectable("..")) dialog_dir_ = dir.parent_path().string();
  std::vector<fs::directory_entry> entries;
  for (const auto& e : fs::directory_iterator(dir, ec)) entries.push_back(e);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
  for (const auto& e : entries) {
    std::string n = e.path().filename().string();
    if (e.is_directory(ec)) {
      if (ImGui::Selectable((n + "/").c_str())) dialog_dir_ = e.path().string();
    } else if (dialog_ == DialogMode::kExport ? e.path().extension() == ".png" : e.path().extension() == ".json") {
      if (ImGui::Selectable(n.c_str(), n == dialog_file_)) dialog_file_ = n;
    }
  }
  ImGui::EndChild();
  ImGui::InputText("file", &dialog_file_);
  bool ok = ImGui::Button(dialog_ == DialogMode::kOpen ? "Open" : "Save");
  ImGui::SameLine();
  bool cancel = ImGui::Button("Cancel");
  if (ok && !dialog_file_.empty()) {
    std::string path = (dir / dialog_file_).string();
    if (dialog_ == DialogMode::kOpen) {
      RequestOpenFile(path);
    } else if (dialog_ == DialogMode::kSaveAs) {
      try {
        io::WriteFileAtomic(path, io::SerializeProject(*project_));
        project_path_ = path;
        project_name_ = dialog_file_;
        project_is_example_ = false;
        history_.MarkSaved();
        Log(LogLevel::kInfo, "saved " + path);
      } catch (const std::exception& e) {
        Log(LogLevel::kError, e.what());
      }
    } else {
      capture_ = CaptureRequest{export_min_, export_max_, path, 2};
    }
    cancel = true;
  }
  if (cancel) {
    dialog_ = DialogMode::kNone;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace ew::ui
