// Browser runner: Emscripten + WebGL2, emscripten_set_main_loop around App::Frame. The canvas
// fills the window; it is sized in device pixels (CSS size x devicePixelRatio) and the UI is
// scaled by the same factor, so text stays crisp on HiDPI screens.
#include <GLFW/glfw3.h>
#include <emscripten.h>
#include <emscripten/threading.h>
#include <emscripten/html5.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cmath>
#include <string>

#include "app.h"
#include "gl_headers.h"
#include "study_names.h"
#include "ui_probes.h"
#include "wheel_input.h"
#include "core/json_reader.h"
#include "plot/plot.h"
#include "views/readouts.h"

namespace {
ew::ui::App* g_app = nullptr;
GLFWwindow* g_window = nullptr;
int g_fb_w = 0, g_fb_h = 0;
std::string g_status;

// Drawing policy. A frame is drawn while the user acts (and for a second after the last event:
// ImGui needs a few frames to settle a click, a menu or a drag), when the page opened a project
// or the canvas changed size, and otherwise at 4 frames per second while a study runs (its
// progress) or 2 when idle; in between the browser keeps showing the last frame. Drawing every
// animation frame cost a whole core with software WebGL (machines without a GPU, CI), taken from
// the studies' worker threads: the Pareto front of bench/pareto_browser.js ran 2× slower.
constexpr double kSettleMs = 1000.0, kBusyPeriodMs = 250.0, kIdlePeriodMs = 500.0;
double g_last_input_ms = 0.0, g_last_draw_ms = -1e300;
bool g_wake = true;
long g_frames_drawn = 0;

void NoteInput() { g_last_input_ms = emscripten_get_now(); }

// Installed before ImGui's GLFW backend, which chains to them.
void InstallInputWatch(GLFWwindow* w) {
  glfwSetMouseButtonCallback(w, [](GLFWwindow*, int, int, int) { NoteInput(); });
  glfwSetCursorPosCallback(w, [](GLFWwindow*, double, double) { NoteInput(); });
  glfwSetKeyCallback(w, [](GLFWwindow*, int, int, int, int) { NoteInput(); });
  glfwSetCharCallback(w, [](GLFWwindow*, unsigned int) { NoteInput(); });
  glfwSetCursorEnterCallback(w, [](GLFWwindow*, int) { NoteInput(); });
  glfwSetWindowFocusCallback(w, [](GLFWwindow*, int) { NoteInput(); });
}

// The wheel, normalized once for plots and windows (ui/wheel_input.h): browser deltas in pixels,
// lines or pages become notches with the native sign. GLFW's scroll callback is unset after
// ImGui's backend installed it (main), so the raw deltas are not counted a second time.
EM_BOOL OnWheel(int, const EmscriptenWheelEvent* e, void*) {
  NoteInput();
  const ew::ui::WheelNotches n = ew::ui::BrowserWheelToNotches(e->deltaX, e->deltaY, (int)e->deltaMode);
  ImGuiIO& io = ImGui::GetIO();
  io.MouseWheelH += n.x;
  io.MouseWheel += n.y;
  return EM_TRUE;  // the page itself does not scroll
}

bool ShouldDraw(bool changed) {
  const double now = emscripten_get_now();
  if (changed || g_wake || now - g_last_input_ms < kSettleMs) return true;
  const double period = g_app->HasRunningJobs() ? kBusyPeriodMs : kIdlePeriodMs;
  return now - g_last_draw_ms >= period;
}

void Frame() {
  double css_w = 0, css_h = 0;
  emscripten_get_element_css_size("#canvas", &css_w, &css_h);
  const double dpr = emscripten_get_device_pixel_ratio();
  int w = std::max(1, (int)std::lround(css_w * dpr)), h = std::max(1, (int)std::lround(css_h * dpr));
  const bool resized = w != g_fb_w || h != g_fb_h;
  if (resized) {
    // Not glfwSetWindowSize: emscripten's GLFW requests fullscreen when the size equals the
    // screen's, which the browser refuses outside a user gesture.
    emscripten_set_canvas_element_size("#canvas", w, h);
    g_fb_w = w;
    g_fb_h = h;
  }
  const bool rescaled = g_app->SetUiScale((float)dpr);
  if (rescaled) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  if (!ShouldDraw(resized || rescaled)) return;
  g_last_draw_ms = emscripten_get_now();
  g_wake = false;
  ++g_frames_drawn;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  // The UI works in device pixels (mouse positions from emscripten's GLFW are scaled to the
  // canvas' pixel size as well), with fonts and sizes scaled by the device pixel ratio.
  ImGui::GetIO().DisplaySize = ImVec2((float)g_fb_w, (float)g_fb_h);
  ImGui::GetIO().DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  ImGui::NewFrame();
  g_app->Frame();
  ImGui::Render();
  glViewport(0, 0, g_fb_w, g_fb_h);
  glClearColor(0.94f, 0.94f, 0.94f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  g_app->AfterRender(g_fb_w, g_fb_h);
}
}  // namespace

extern "C" {
// Called from web/shell.html: an uploaded file or the autosaved project (over unsaved edits the
// workbench asks first: 0 then, and the answer opens it later).
EMSCRIPTEN_KEEPALIVE int ew_open_text(const char* name, const char* text) {
  g_wake = true;
  return g_app && g_app->RequestOpenText(text, name) ? 1 : 0;
}
EMSCRIPTEN_KEEPALIVE int ew_open_example(const char* file) {
  g_wake = true;
  return g_app && g_app->RequestOpenFile(std::string("/assets/examples/") + file) ? 1 : 0;
}
// File > Recent as IndexedDB kept it (web/shell.html, before the autosave is restored).
EMSCRIPTEN_KEEPALIVE void ew_load_recent(const char* json) {
  if (g_app) g_app->LoadRecent(json);
}
// A JSON summary for tests and the page: open project, log counts and the last log lines.
EMSCRIPTEN_KEEPALIVE const char* ew_status() {
  ew::io::Json j;
  j["project"] = g_app && g_app->project() ? g_app->project()->name : "";
  int errors = 0;
  ew::io::Json lines = ew::io::Json::array();
  if (g_app)
    for (const auto& e : g_app->log()) {
      errors += e.level == ew::ui::LogLevel::kError;
      lines.push_back((e.level == ew::ui::LogLevel::kError ? "error: " : "") + e.text);
    }
  const size_t total = lines.size();
  while (lines.size() > 20) lines.erase(lines.begin());
  j["errors"] = errors;
  j["log"] = lines;
  j["log_total"] = total;  // lines logged so far: log[i] is line log_total − log.length + i
  j["framebuffer"] = {g_fb_w, g_fb_h};
  j["dpr"] = emscripten_get_device_pixel_ratio();
  j["windows"] = g_app ? g_app->OpenWindows() : std::vector<std::string>();
  ew::io::Json items = ew::io::Json::object();
  if (g_app)
    for (const auto& [k, r] : g_app->automation_items()) items[k] = {r.first.x, r.first.y, r.second.x, r.second.y};
  j["items"] = items;
  // What the user reads: the plot hover read-out of the last frame and the published read-outs
  // (the Bode window's peak line, the text of the last "Copy as text").
  j["hover"] = ew::plot::HoverText();
  j["readouts"] = ew::ui::Readouts();
  j["texts"] = g_app ? g_app->automation_texts() : std::map<std::string, std::string>();
  ew::io::Json jobs = ew::io::Json::array();
  if (g_app)
    for (const auto& [name, progress, stage] : g_app->RunningJobs())
      jobs.push_back({{"name", name}, {"label", ew::ui::StudyDisplayName(name)}, {"progress", progress}, {"stage", stage}});
  j["jobs"] = jobs;
  j["threads"] = emscripten_has_threading_support() ? 1 : 0;
  j["frames_drawn"] = g_frames_drawn;
  j["plots"] = ew::ui::PlotProbes();
  j["scroll"] = ew::ui::ScrollProbes();
#ifdef NDEBUG
  j["debug_build"] = false;
#else
  j["debug_build"] = true;
#endif
  if (g_app) {
    j["dirty"] = g_app->Dirty();
    j["undo"] = g_app->history().undo_steps();
    j["redo"] = g_app->history().redo_steps();
    j["unsaved_prompt"] = g_app->UnsavedPromptOpen();
    ew::io::Json recent = ew::io::Json::array();
    for (const auto& r : g_app->recent().items())
      recent.push_back({{"name", r.name}, {"file", r.file}, {"time", r.time_ms}});
    j["recent"] = recent;
  }
  g_status = j.dump();
  return g_status.c_str();
}
}

int main() {
  if (!glfwInit()) return 1;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  g_window = glfwCreateWindow(1280, 800, "eigenwork", nullptr, nullptr);
  if (!g_window) return 1;
  glfwMakeContextCurrent(g_window);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  static ew::ui::App app({"/assets", (float)emscripten_get_device_pixel_ratio(),
                          {{"GLFW", std::string("emscripten's GLFW ") + glfwGetVersionString()}}});
  g_app = &app;
  app.Setup();
  InstallInputWatch(g_window);
  ImGui_ImplGlfw_InitForOpenGL(g_window, true);
  glfwSetScrollCallback(g_window, nullptr);  // the wheel comes through OnWheel instead
  emscripten_set_wheel_callback("#canvas", nullptr, true, OnWheel);
  ImGui_ImplOpenGL3_Init("#version 300 es");
  EM_ASM({ if (Module.ewReady) Module.ewReady(); });
  emscripten_set_main_loop(Frame, 0, 1);
  return 0;
}
