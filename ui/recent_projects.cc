#include "recent_projects.h"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace ew::ui {

void RecentProjects::Touch(RecentProject item) {
  items_.erase(std::remove_if(items_.begin(), items_.end(), [&](const RecentProject& r) { return r.id == item.id; }),
               items_.end());
  items_.insert(items_.begin(), std::move(item));
  if (items_.size() > kCapacity) items_.resize(kCapacity);
}

io::Json RecentProjects::ToJson() const {
  io::Json out = io::Json::array();
  for (const auto& r : items_)
    out.push_back({{"id", r.id}, {"name", r.name}, {"file", r.file}, {"time", r.time_ms}, {"text", r.text}});
  return out;
}

void RecentProjects::FromJson(const std::string& json) {
  items_.clear();
  const io::Json j = io::Json::parse(json, nullptr, false);
  if (!j.is_array()) return;
  for (const auto& e : j) {
    if (!e.is_object() || !e.contains("text") || !e["text"].is_string()) continue;
    RecentProject r;
    r.id = e.value("id", std::string());
    r.name = e.value("name", std::string("project"));
    r.file = e.value("file", std::string());
    r.time_ms = e.value("time", 0.0);
    r.text = e["text"].get<std::string>();
    items_.push_back(std::move(r));
    if (items_.size() == kCapacity) break;
  }
}

std::string FormatLocalTime(double time_ms) {
  std::time_t t = (std::time_t)(time_ms / 1000.0);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", std::localtime(&t));
  return buf;
}

double NowMs() {
  using namespace std::chrono;
  return (double)duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace ew::ui
