// The CSO result view (study "cso", thesis A Table 5-1): one row per optimization method with its
// optimum, the exact re-check (‖Wp S‖∞, margin left, closed-loop stability) and the margins of the
// controller on the true structure, beside the published column where one exists.
#pragma once

#include "study/study.h"

namespace ew::ui {

/// Draws the summary of a `cso` study result into the current window (a table; nothing for other
/// study types). Returns false when `r` is not a cso result.
bool DrawCsoSummary(const StudyResult& r);

}  // namespace ew::ui
