// Platform pieces shared by every build: framebuffer read-back and PNG encoding.
#include <imgui.h>

#include "gl_headers.h"
#include "platform.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace ew::ui::platform {

std::vector<uint8_t> ReadPixels(int x, int y, int w, int h, int fb_h) {
  std::vector<uint8_t> flipped((size_t)w * h * 4), out((size_t)w * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // GL's origin is bottom-left; callers think top-left.
  glReadPixels(x, fb_h - y - h, w, h, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
  for (int r = 0; r < h; ++r)
    std::copy(flipped.begin() + (size_t)(h - 1 - r) * w * 4, flipped.begin() + (size_t)(h - r) * w * 4,
              out.begin() + (size_t)r * w * 4);
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;  // opaque PNGs
  return out;
}

std::string EncodePng(const std::vector<uint8_t>& rgba, int w, int h) {
  std::string png;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), (size_t)size);
      },
      &png, w, h, 4, rgba.data(), w * 4);
  return png;
}

std::vector<std::pair<std::string, std::string>> UiDependencyVersions() {
  std::vector<std::pair<std::string, std::string>> v;
  v.emplace_back("Dear ImGui", IMGUI_VERSION);
  v.emplace_back("stb_image_write", "Debian libstb");
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  v.emplace_back("OpenGL", std::string(version ? version : "?") + " (" + (renderer ? renderer : "?") + ")");
  return v;
}

}  // namespace ew::ui::platform
