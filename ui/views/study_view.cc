#include "views/study_view.h"

#include <algorithm>
#include <utility>

namespace ew::ui {
namespace {

std::vector<std::pair<std::string, StudyViewFactory>>& Registry() {
  static std::vector<std::pair<std::string, StudyViewFactory>> r;  // reachable from initializers
  return r;
}

}  // namespace

bool RegisterStudyView(StudyViewFactory factory, const char* where) {
  auto& r = Registry();
  r.emplace_back(where, factory);
  std::stable_sort(r.begin(), r.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return true;
}

std::vector<std::unique_ptr<StudyView>> MakeStudyViews() {
  std::vector<std::unique_ptr<StudyView>> views;
  for (const auto& [where, factory] : Registry()) views.push_back(factory());
  return views;
}

}  // namespace ew::ui
