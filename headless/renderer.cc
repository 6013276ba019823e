#include "renderer.h"

#include <GL/osmesa.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <functional>
#include <stdexcept>

#include "app.h"
#include "figure_view.h"
#include "gl_headers.h"
#include "core/input_error.h"
#include "io/project.h"
#include "platform.h"

namespace ew::headless {

namespace {

// One OSMesa context + ImGui context for the duration of a render.
class OffscreenContext {
 public:
  OffscreenContext(int w, int h) : w_(w), h_(h), buffer_((size_t)w * h * 4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create a GL 3.3 core context");
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("OSMesa: cannot make the context current");
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2((float)w, (float)h);
    io.DeltaTime = 1.0f / 60.0f;
  }
  ~OffscreenContext() {
    if (backend_) ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
    OSMesaDestroyContext(ctx_);
  }
  void InitBackend() {
    ImGui_ImplOpenGL3_Init("#version 330");
    backend_ = true;
  }
  // Runs `frames` frames of `build`, returns the last frame's pixels.
  Image Run(const std::function<void()>& build, int frames, const std::function<void()>& after = {},
            const std::function<void(int)>& before = {}) {
    Image img;
    for (int f = 0; f < frames; ++f) {
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::GetIO().DisplaySize = ImVec2((float)w_, (float)h_);
      if (before) before(f);
      ImGui::NewFrame();
      build();
      ImGui::Render();
      glViewport(0, 0, w_, h_);
      glClearColor(1, 1, 1, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (after) after();
    }
    glFinish();
    img.width = w_;
    img.height = h_;
    img.rgba = ui::platform::ReadPixels(0, 0, w_, h_, h_);
    return img;
  }

 private:
  int w_, h_;
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
  bool backend_ = false;
};

void LoadFigureFont(const std::string& assets_dir) {
  ImGuiIO& io = ImGui::GetIO();
  std::string path = assets_dir + "/fonts/DejaVuSans.ttf";
  ImFontConfig cfg;
  cfg.OversampleH = 2;
  if (!io.Fonts->AddFontFromFileTTF(path.c_str(), 15.0f, &cfg))
    throw std::runtime_error("font not found: " + path);
  ImGui::StyleColorsLight();
}

}  // namespace

Image RenderFigure(const Figure& figure, int width, int height, const std::string& assets_dir) {
  OffscreenContext ctx(width, height);
  LoadFigureFont(assets_dir);
  ctx.InitBackend();
  std::vector<plot::PlotInfo> infos;
  ui::FigureViewState state;
  auto build = [&] {
    plot::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2((float)width, (float)height));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(255, 255, 255, 255));
    ImGui::Begin("##figure", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    state.fit = true;
    infos = ui::DrawFigure(figure, ImVec2(0, 0), false, &state);
    ImGui::End();
    ImGui::PopStyleColor();
  };
  Image img = ctx.Run(build, 3);
  img.plots = infos;
  return img;
}

namespace {

ui::App::Options WorkbenchOptions(const std::string& assets_dir) {
  return {assets_dir, 1.0f, {{"OSMesa", std::to_string(OSMESA_MAJOR_VERSION) + "." +
                                            std::to_string(OSMESA_MINOR_VERSION) + "." +
                                            std::to_string(OSMESA_PATCH_VERSION)}}};
}

void OpenWithWindows(ui::App& app, const std::string& project_file,
                     const std::vector<std::pair<std::string, bool>>& windows) {
  if (!app.OpenProjectFile(project_file)) throw std::runtime_error(app.log().back().text);
  for (const auto& [title, show] : windows)
    if (!app.ShowWindow(title, show))
      throw InputError(show ? "--show" : "--hide",
                       "a window title (Project, Log, Bode plot, Study results, Mode shapes, Structure editor, ...)",
                       title);
}

}  // namespace

Image RenderWorkbench(const std::string& project_file, int width, int height, const std::string& assets_dir,
                      const std::vector<std::pair<std::string, bool>>& windows) {
  OffscreenContext ctx(width, height);
  ui::App app(WorkbenchOptions(assets_dir));
  app.SetFixedLayout(true);
  app.Setup();
  ctx.InitBackend();
  OpenWithWindows(app, project_file, windows);
  for (const auto& s : app.project()->studies) app.RunStudyNow(s.name);
  return ctx.Run([&] { app.Frame(); }, 4);
}

Image DriveWorkbench(const std::string& project_file, int width, int height, const std::string& assets_dir,
                     const std::vector<std::pair<std::string, bool>>& windows, int frames,
                     const std::function<void(int frame, ui::App& app, ImGuiIO& io)>& input,
                     bool fixed_layout) {
  OffscreenContext ctx(width, height);
  ui::App app(WorkbenchOptions(assets_dir));
  app.SetFixedLayout(fixed_layout);
  app.Setup();
  ctx.InitBackend();
  OpenWithWindows(app, project_file, windows);
  return ctx.Run([&] { app.Frame(); }, frames, [&] { app.AfterRender(width, height); },
                 [&](int f) { input(f, app, ImGui::GetIO()); });
}

void WritePng(const Image& image, const std::string& file) {
  std::vector<uint8_t> px(image.rgba.begin(), image.rgba.end());
  io::WriteFileAtomic(file, ui::platform::EncodePng(px, image.width, image.height));
}

}  // namespace ew::headless
