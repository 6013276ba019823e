// Help > Help (F1): getting started, what each study type computes (the registry's own
// descriptions, engine/study/study.h) and the keyboard shortcuts.
#pragma once

#include <vector>

namespace ew::ui {

struct ShortcutDoc {
  const char* keys;
  const char* action;
};
/// The workbench's keyboard shortcuts (ui/app_habits.cc handles them), for Help and the menus.
const std::vector<ShortcutDoc>& ShortcutDocs();

/// Draws the Help window while *open (its close button clears it).
void DrawHelpWindow(bool* open, float ui_scale);

}  // namespace ew::ui
