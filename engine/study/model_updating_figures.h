// Figures of the model_updating study (thesis B §5.5.4): the MAC matrix before and after (figure
// 5.8), the signed frequency errors (5.26) before and after as paired bars, the cost of (5.24)
// along the iterations, and the measured mode shapes over the model's before and after. The
// workbench's updating panel (ui/views/update_panel.cc) draws the same figures.
#pragma once

#include <vector>

#include "study/figure.h"
#include "update/model_updating.h"

namespace ew {

/// The MAC matrix as a heat map (rows: measured modes with a shape, columns: model modes).
Panel MacPanel(const Eigen::MatrixXd& mac, const std::string& title);
Figure MacFigure(const update::UpdatingResult& r);
Figure FrequencyErrorFigure(const update::UpdatingResult& r);
Figure CostFigure(const update::UpdatingResult& r);
/// One panel per measured mode with a shape (at most `max_modes`): the measured shape (markers,
/// over the model coordinates) and the paired model modes before and after (lines), each scaled
/// to the measured one by least squares. Empty (no panels) when no mode has a shape.
Figure ModeShapeOverlayFigure(const update::UpdatingProblem& p, const update::UpdatingResult& r, int max_modes = 8);

/// Every figure above that has content, in the order of the study's `figures`.
std::vector<Figure> UpdatingFigures(const update::UpdatingProblem& p, const update::UpdatingResult& r);

}  // namespace ew
