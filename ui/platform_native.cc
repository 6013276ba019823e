#include <filesystem>

#include "io/project.h"
#include "platform.h"

namespace ew::ui::platform {

bool IsBrowser() { return false; }
void RequestUpload() {}
void SaveBytes(const std::string& name, const std::string&, const std::string& bytes) {
  io::WriteFileAtomic(name, bytes);
}
void Autosave(const std::string&, const std::string&) {}
void StoreRecent(const std::string& file, const std::string& json) {
  if (file.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(file).parent_path(), ec);
  io::WriteFileAtomic(file, json);
}

}  // namespace ew::ui::platform
