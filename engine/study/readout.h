// Read-outs as a reader of MATLAB's output expects them: quantity names with their units
// ("phase_margin_deg" reads "phase margin [deg]"), numbers to a fixed count of significant
// digits, and result tables as tab-separated text (what "Copy as text" puts on the clipboard; a
// spreadsheet or MATLAB's `readtable` takes it as it is). ASCII only: the UI font has no Greek.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "study/study.h"

namespace ew {

/// `value` with `digits` significant digits (%g style: 42.775, 0.00012346, 1.2346e+07); "-" for
/// NaN, "inf" / "-inf".
std::string FormatSignificant(double value, int digits = 5);

/// `value` with `decimals` digits after the point (%.Nf style); "-" for NaN, "inf" / "-inf".
std::string FormatFixed(double value, int decimals);

/// A result key as a label with its unit: the unit suffix (_rad_s, _deg, _db, _s, _pct, _hz,
/// _kg, _m) becomes "[unit]", underscores become spaces, and the keys whose convention needs
/// saying get it ("pm_deg": the headline PM at the first crossover, thesis A Table 5-1).
std::string QuantityLabel(const std::string& key);

/// The unit of a key ("rad/s" for "omega_rad_s"), "" without a known unit suffix.
std::string QuantityUnit(const std::string& key);

/// A table cell as shown: numbers with `digits` significant digits, strings as they are.
std::string FormatCell(const io::Json& cell, int digits = 5);

/// Tab-separated text of a table: one header line of QuantityLabel(column), then one line per
/// row; numbers to `digits` significant digits. Lines end with '\n'.
std::string TableAsText(const Table& table, int digits = 10);

/// The same for the quantities of a result: "quantity\tvalue" and one line per quantity.
std::string QuantitiesAsText(const std::vector<std::pair<std::string, double>>& quantities,
                             int digits = 10);

}  // namespace ew
