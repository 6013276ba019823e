// Read-outs of the plot layer: the units a hover read-out names and where the legend goes. Helpers
// of plot.cc (namespace detail); plot.h declares what callers and tests use.
#pragma once

#include <string>

#include "plot/plot.h"

namespace ew::plot::detail {

/// The unit of an axis for read-outs: the "[...]" of its label ("Frequency [rad/s]" -> "rad/s"),
/// else what its tick convention implies ("dB", "deg"), else "".
std::string AxisUnitText(const std::string& label, Unit unit);

/// A hovered coordinate: five significant digits (whole numbers on an integer axis) and the unit.
std::string ReadoutValue(double v, const std::string& unit_text, Unit unit);

}  // namespace ew::plot::detail
