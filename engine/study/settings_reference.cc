#include "study/settings_reference.h"

#include "study/study.h"

namespace ew {

namespace {

std::string OpenMarker(const std::string& type) {
  return "<!-- settings:" + type + " (generated from the engine's schema by `make docs`; do not edit) -->";
}
std::string CloseMarker(const std::string& type) { return "<!-- /settings:" + type + " -->"; }

}  // namespace

SettingsReferenceUpdate UpdateSettingsReference(const std::string& document) {
  SettingsReferenceUpdate u;
  u.text = document;
  for (const StudyType& t : StudyTypes()) {
    if (t.settings.empty()) continue;
    const std::string open = OpenMarker(t.type), close = CloseMarker(t.type);
    const size_t a = u.text.find(open);
    const size_t b = a == std::string::npos ? a : u.text.find(close, a);
    if (b == std::string::npos) {
      u.missing.push_back(t.type);
      continue;
    }
    const size_t body = a + open.size();
    u.text.replace(body, b - body, "\n" + t.settings.Markdown());
  }
  const std::string prefix = "<!-- settings:";
  for (size_t at = u.text.find(prefix); at != std::string::npos; at = u.text.find(prefix, at + 1)) {
    const size_t end = u.text.find_first_of(" >", at + prefix.size());
    const std::string type = u.text.substr(at + prefix.size(), end - at - prefix.size());
    const StudyType* t = FindStudyType(type);
    if (!t || t->settings.empty()) u.unknown.push_back(type);
  }
  return u;
}

}  // namespace ew
