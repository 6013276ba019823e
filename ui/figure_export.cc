#include "figure_export.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <filesystem>

#include "figure_view.h"
#include "gl_headers.h"
#include "platform.h"
#include "plot/plot.h"

namespace ew::ui {

namespace {

// The export's GL objects, released on every path out.
struct GlTargets {
  GLuint texture = 0, framebuffer = 0, renderbuffer = 0;
  GLint previous_framebuffer = 0;
  ~GlTargets() {
    glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)previous_framebuffer);
    if (renderbuffer) glDeleteRenderbuffers(1, &renderbuffer);
    if (framebuffer) glDeleteFramebuffers(1, &framebuffer);
    if (texture) glDeleteTextures(1, &texture);
  }
};

GLuint FontTexture(ImFontAtlas& atlas) {
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  atlas.GetTexDataAsRGBA32(&pixels, &w, &h);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  atlas.SetTexID((ImTextureID)(intptr_t)tex);
  return tex;
}

}  // namespace

FigureImage RenderFigureOffscreen(const Figure& figure, int width, int height, float scale,
                                  const std::string& font_file) {
  FigureImage out;
  GLint max_edge = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_edge);
  const int limit = std::min(kMaxExportEdge, max_edge > 0 ? (int)max_edge : kMaxExportEdge);
  if (width < 16 || height < 16 || width > limit || height > limit) {
    out.error = "export size " + std::to_string(width) + " x " + std::to_string(height) +
                " px: each side must be between 16 and " + std::to_string(limit) + " px";
    return out;
  }
  if (!(scale >= 0.25f && scale <= 8.0f)) {
    out.error = "export scale " + std::to_string(scale) + ": expected between 0.25 and 8";
    return out;
  }
  ImGuiContext* host = ImGui::GetCurrentContext();
  const ImGuiBackendFlags renderer_flags = ImGui::GetIO().BackendFlags & ImGuiBackendFlags_RendererHasVtxOffset;
  GlTargets gl;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &gl.previous_framebuffer);

  ImFontAtlas atlas;
  ImFontConfig cfg;
  cfg.OversampleH = 2;
  cfg.SizePixels = 15.0f * scale;
  std::error_code ec;
  if (font_file.empty() || !std::filesystem::exists(font_file, ec) ||
      !atlas.AddFontFromFileTTF(font_file.c_str(), cfg.SizePixels, &cfg))
    atlas.AddFontDefault(&cfg);
  gl.texture = FontTexture(atlas);

  ImGuiContext* layout = ImGui::CreateContext(&atlas);
  ImGui::SetCurrentContext(layout);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2((float)width, (float)height);
  io.DeltaTime = 1.0f / 60.0f;
  io.BackendFlags |= renderer_flags;
  ImGui::StyleColorsLight();
  ImGui::GetStyle().ScaleAllSizes(scale);
  ImGui::GetStyle().WindowBorderSize = 0.0f;  // the image is the figure, not a window
  FigureViewState state;
  // A few frames: the layout (axis label widths, legend) settles after the first.
  for (int frame = 0; frame < 3; ++frame) {
    ImGui::NewFrame();
    plot::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(io.DisplaySize);
    ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(255, 255, 255, 255));
    ImGui::Begin("##export_figure", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                                 ImGuiWindowFlags_NoSavedSettings);
    state.fit = true;
    DrawFigure(figure, ImVec2(0, 0), false, &state);
    ImGui::End();
    ImGui::PopStyleColor();
    ImGui::Render();
  }
  ImDrawData* draw = ImGui::GetDrawData();

  glGenFramebuffers(1, &gl.framebuffer);
  glGenRenderbuffers(1, &gl.renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, gl.renderbuffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, gl.framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl.renderbuffer);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    out.error = "export: the GL driver refused a " + std::to_string(width) + " x " + std::to_string(height) +
                " px framebuffer";
  } else {
    glViewport(0, 0, width, height);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui::SetCurrentContext(host);  // its backend draws the layout context's draw lists
    ImGui_ImplOpenGL3_RenderDrawData(draw);
    out.rgba = platform::ReadPixels(0, 0, width, height, height);
    out.width = width;
    out.height = height;
  }
  ImGui::SetCurrentContext(host);
  ImGui::DestroyContext(layout);
  ImGui::SetCurrentContext(host);
  return out;
}

}  // namespace ew::ui
