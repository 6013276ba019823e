#include "edit_history.h"

#include <algorithm>
#include <vector>

#include "core/json_reader.h"

namespace ew::ui {

void EditHistory::Reset() {
  undo_.clear();
  redo_.clear();
  current_ = saved_ = 0;
  next_ = 1;
  last_key_.clear();
  last_time_ = -1e300;
}

void EditHistory::Record(std::string before, const std::string& key, double now) {
  redo_.clear();
  const bool merge = !key.empty() && key == last_key_ && now - last_time_ < merge_seconds_ && !undo_.empty();
  if (!merge) {
    undo_.push_back({std::move(before), current_});
    while (undo_.size() > capacity_) undo_.pop_front();
  }
  current_ = next_++;  // a merged edit is still a new state (not the saved one)
  last_key_ = key;
  last_time_ = now;
}

std::optional<std::string> EditHistory::Undo(std::string current) {
  if (undo_.empty()) return std::nullopt;
  Step step = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back({std::move(current), current_});
  current_ = step.id;
  last_key_.clear();  // the next edit starts a step of its own
  return std::move(step.text);
}

std::optional<std::string> EditHistory::Redo(std::string current) {
  if (redo_.empty()) return std::nullopt;
  Step step = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back({std::move(current), current_});
  current_ = step.id;
  last_key_.clear();
  return std::move(step.text);
}

std::string EditKey(const std::string& before, const std::string& after) {
  const io::Json a = io::Json::parse(before, nullptr, false), b = io::Json::parse(after, nullptr, false);
  if (a.is_discarded() || b.is_discarded()) return "";
  std::vector<std::string> paths;
  for (const auto& op : io::Json::diff(a, b)) paths.push_back(op.value("path", std::string()));
  std::sort(paths.begin(), paths.end());
  std::string key;
  for (const auto& p : paths) key += (key.empty() ? "" : " ") + p;
  return key;
}

}  // namespace ew::ui
