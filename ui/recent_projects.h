// File > Recent: the last projects worked on, newest first, each with its name, file name, the
// time it was last changed and its text (so that it opens again without the file: the browser
// has no paths). Kept as JSON by the platform: IndexedDB in the browser (web/shell.html), a file
// under the user's config folder natively (ui/desktop_main.cc), nowhere in tests and headless.
#pragma once

#include <string>
#include <vector>

#include "core/json_reader.h"

namespace ew::ui {

struct RecentProject {
  std::string id;    // one per opened project (a session of edits updates its entry)
  std::string name;  // the project's own name
  std::string file;  // its file name
  double time_ms = 0;  // last change, ms since 1970 (UTC)
  std::string text;  // the project as last changed
};

class RecentProjects {
 public:
  static constexpr size_t kCapacity = 10;

  /// Puts the entry of `item.id` first (new or updated); keeps the newest kCapacity.
  void Touch(RecentProject item);
  const std::vector<RecentProject>& items() const { return items_; }

  io::Json ToJson() const;
  /// Replaces the list by `json` (as ToJson writes it); malformed entries are skipped, and a
  /// text that is no JSON array leaves the list empty.
  void FromJson(const std::string& json);

 private:
  std::vector<RecentProject> items_;
};

/// "2026-12-18 10:25" in local time, for the menu.
std::string FormatLocalTime(double time_ms);
/// Milliseconds since 1970 now.
double NowMs();

}  // namespace ew::ui
