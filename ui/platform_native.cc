#include "io/project.h"
#include "platform.h"

namespace ew::ui::platform {

bool IsBrowser() { return false; }
void RequestUpload() {}
void SaveBytes(const std::string& name, const std::string&, const std::string& bytes) {
  io::WriteFileAtomic(name, bytes);
}
void Autosave(const std::string&) {}

}  // namespace ew::ui::platform
