// The Studies table's note for a study that names a backend this build lacks (the browser build
// has no Ipopt): "needs Ipopt" with the reason as tooltip, and the one-click switch to the
// alternative (engine/study/backend_needs.h).
#pragma once

#include <string>

#include "study/backend_needs.h"

namespace ew::ui {

/// The status cell: "needs <backend>" in orange; hovering shows why and what to do.
void MissingBackendNote(const MissingBackend& missing);
/// The action cell: "Use <alternative>"; true when pressed.
bool UseAlternativeButton(const MissingBackend& missing);
/// The button's label ("Use NLopt SLSQP"), also the key under which browser tests find it.
std::string UseAlternativeLabel(const MissingBackend& missing);

}  // namespace ew::ui
