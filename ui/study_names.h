// Names of studies as the user sees them. The views run studies of their own under internal
// names starting with "__" (the Bode plot's "__bode_view"); those names are keys, never shown:
// the Solver progress panel and the log use the display name instead.
#pragma once

#include <string>

namespace ew::ui {

/// Whether `name` is a view's own study (not one of the project's).
bool IsInternalStudy(const std::string& name);
/// A project study's name unchanged; an internal one without its "__" and with spaces for
/// underscores ("__bode_view" → "bode view").
std::string StudyDisplayName(const std::string& name);

}  // namespace ew::ui
