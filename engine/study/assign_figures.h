// Figures of the study "assign_passive" (assign_study.cc): the receptance FRF before and after
// the modification with the target frequencies (figure 2.2), and the mode-shape comparison of
// each target with the modes before and after.
#pragma once

#include "assign/assignment_report.h"
#include "assign/assignment_spec.h"
#include "study/figure.h"

namespace ew {

/// |H_oi(jω)| at every output o for the input `input`, before and after; eta is the loss factor
/// of the structural damping used for drawing, points the number of frequencies.
Figure AssignFrfFigure(const assign::AssignmentSpec& spec, const assign::AssignmentReport& rep,
                       int input, double eta, int points);
/// One panel per target: the desired shape and the matched modes before and after.
Figure AssignModeComparisonFigure(const assign::AssignmentSpec& spec,
                                  const assign::AssignmentReport& rep);

}  // namespace ew
