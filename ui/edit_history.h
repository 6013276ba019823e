// Undo/redo of project edits as snapshots: every edit of the open project (structure editor,
// settings form, CSO panel, JSON editor) records the serialized project it replaced. Bounded (the
// oldest step is dropped), a new edit clears redo, and consecutive edits of the same fields within
// a short time are one step (the +/- buttons of a number, a slider held down). Each state has an
// id, so "edited since saved" stays exact through undo and redo.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>

namespace ew::ui {

class EditHistory {
 public:
  /// At most `capacity` undo steps; edits of the same `key` closer than `merge_seconds` merge.
  explicit EditHistory(size_t capacity = 100, double merge_seconds = 1.0)
      : capacity_(capacity), merge_seconds_(merge_seconds) {}

  /// A new project was opened: no steps, and it counts as saved.
  void Reset();
  /// Call when an edit replaced the project whose text was `before`. `key` names what changed
  /// (EditKey); "" never merges. `now` is in seconds on any monotonic clock.
  void Record(std::string before, const std::string& key, double now);
  /// The text to restore for undo (redo), given the current text; nullopt when there is none.
  std::optional<std::string> Undo(std::string current);
  std::optional<std::string> Redo(std::string current);

  bool CanUndo() const { return !undo_.empty(); }
  bool CanRedo() const { return !redo_.empty(); }
  size_t undo_steps() const { return undo_.size(); }
  size_t redo_steps() const { return redo_.size(); }
  size_t capacity() const { return capacity_; }

  /// The current state was saved (or downloaded); Dirty() is whether it changed since.
  void MarkSaved() { saved_ = current_; }
  bool Dirty() const { return current_ != saved_; }

 private:
  struct Step {
    std::string text;
    long id;
  };
  size_t capacity_;
  double merge_seconds_;
  std::deque<Step> undo_, redo_;
  long current_ = 0, saved_ = 0, next_ = 1;
  std::string last_key_;
  double last_time_ = -1e300;
};

/// What changed between two project documents (JSON texts): the sorted JSON-pointer paths of the
/// changed values ("/model/masses/0/mass"), joined by spaces. Edits with the same key merge.
std::string EditKey(const std::string& before, const std::string& after);

}  // namespace ew::ui
