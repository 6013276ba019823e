// What differs between the native and the browser build of the UI: file access and the
// graphics read-back. platform_native.cc and platform_web.cc implement it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ew::ui::platform {

/// True in the browser build: files are uploaded/downloaded instead of opened by path.
bool IsBrowser();

/// Browser: opens the browser's file picker; the chosen file arrives later through
/// App::OpenProjectText (web/main.cc routes it). Native: not used (ImGui file dialog).
void RequestUpload();
/// Browser: offers `bytes` as a download named `name`. Native: writes the file atomically.
/// Throws ew::InputError if a native file cannot be written.
void SaveBytes(const std::string& name, const std::string& mime, const std::string& bytes);
/// Browser: stores the open project (and its file name) in IndexedDB so it survives a reload.
/// Native: no-op.
void Autosave(const std::string& file_name, const std::string& project_text);
/// Keeps File > Recent (RecentProjects::ToJson). Browser: IndexedDB (`file` unused). Native:
/// writes `file` (its folder is created); "" keeps nothing. Throws ew::InputError natively.
void StoreRecent(const std::string& file, const std::string& json);

/// Reads an RGBA8 rectangle of the current framebuffer, rows top to bottom. (x, y) is the top-left
/// corner in framebuffer pixels measured from the top.
std::vector<uint8_t> ReadPixels(int x, int y, int w, int h, int framebuffer_height);

/// PNG encoding of RGBA8 pixels (rows top to bottom).
std::string EncodePng(const std::vector<uint8_t>& rgba, int w, int h);

/// Versions of the UI-side libraries (ImGui, GLFW, GL renderer string) for Help > About.
std::vector<std::pair<std::string, std::string>> UiDependencyVersions();

}  // namespace ew::ui::platform
