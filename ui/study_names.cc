#include "study_names.h"

#include <algorithm>

namespace ew::ui {

bool IsInternalStudy(const std::string& name) { return name.rfind("__", 0) == 0; }

std::string StudyDisplayName(const std::string& name) {
  if (!IsInternalStudy(name)) return name;
  const size_t start = name.find_first_not_of('_');
  std::string shown = start == std::string::npos ? "" : name.substr(start);
  std::replace(shown.begin(), shown.end(), '_', ' ');
  return shown.empty() ? "view" : shown;
}

}  // namespace ew::ui
