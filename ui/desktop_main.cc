// Desktop runner: GLFW window + OpenGL 3, a plain loop around App::Frame.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "app.h"
#include "gl_headers.h"

namespace {

// File > Recent lives in $XDG_CONFIG_HOME/eigenwork (else ~/.config/eigenwork); none without a home.
std::string RecentFile() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg) return std::string(xdg) + "/eigenwork/recent.json";
  if (home && *home) return std::string(home) + "/.config/eigenwork/recent.json";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  std::string assets = EW_ASSETS_DIR;
  std::string open_file;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help")) {
      std::printf("usage: eigenwork [--assets DIR] [PROJECT.json]\n  The eigenwork desktop workbench.\n");
      return 0;
    }
    if (!std::strcmp(argv[i], "--assets") && i + 1 < argc) assets = argv[++i];
    else open_file = argv[i];
  }
  if (!glfwInit()) {
    std::fprintf(stderr, "eigenwork: cannot initialize GLFW (is there a display?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(1400, 900, "eigenwork", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "eigenwork: cannot create an OpenGL 3.3 window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(window, &sx, &sy);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ew::ui::App app({assets, sx, {{"GLFW", glfwGetVersionString()}}, RecentFile()});
  if (std::FILE* f = std::fopen(RecentFile().c_str(), "rb")) {
    std::string json;
    char buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) json.append(buf, n);
    std::fclose(f);
    app.LoadRecent(json);
  }
  app.Setup();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  if (!open_file.empty()) app.OpenProjectFile(open_file);
  else {
    auto examples = app.ExampleFiles();
    for (const auto& e : examples)
      if (e.find("statespace_bode") != std::string::npos) app.OpenProjectFile(e);
  }
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    float nx = 1.0f, ny = 1.0f;
    glfwGetWindowContentScale(window, &nx, &ny);
    if (app.SetUiScale(nx)) {
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    app.Frame();
    ImGui::Render();
    int w, h;
    glfwGetFramebufferSize(window, &w, &h);
    glViewport(0, 0, w, h);
    glClearColor(0.94f, 0.94f, 0.94f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    app.AfterRender(w, h);
    glfwSwapBuffers(window);
  }
  app.Teardown();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}
