#include "study/readout.h"

#include <cmath>
#include <cstdio>

namespace ew {

namespace {

struct UnitSuffix {
  const char* suffix;
  const char* unit;
};
// Longest first: "_rad_s" before "_s".
constexpr UnitSuffix kUnits[] = {{"_rad_s", "rad/s"}, {"_deg", "deg"}, {"_db", "dB"}, {"_pct", "%"}, {"_percent", "%"},
                                 {"_hz", "Hz"},       {"_kg", "kg"},   {"_s", "s"},   {"_m", "m"}};

bool EndsWith(const std::string& s, const char* suffix) {
  const std::string t(suffix);
  return s.size() > t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

// Keys whose label says more than their name: conventions a reader must know to compare them.
struct KnownLabel {
  const char* key;
  const char* label;
};
constexpr KnownLabel kKnown[] = {
    {"pm_deg", "PM [deg] (first crossover, in (0, 360]: thesis A Table 5-1)"},
    {"gm_db", "GM [dB] (first phase crossover)"},
    {"wc_gain_rad_s", "PM frequency [rad/s]"},
    {"wc_phase_rad_s", "GM frequency [rad/s]"},
    {"phase_margin_deg", "PM [deg] (allmargin, in (-180, 180])"},
    {"gain_margin_db", "GM [dB]"},
    {"delay_margin_s", "delay margin [s]"},
    {"ms", "Ms = ||S||inf"},
    {"hinf_WpS", "||Wp S||inf"},
    {"hinf_WpS_frequency_rad_s", "||Wp S||inf frequency [rad/s]"},
    {"omega_rad_s", "frequency [rad/s]"},
    {"natural_frequency_rad_s", "natural frequency [rad/s]"},
    {"peak_gain_db", "peak gain [dB]"},
    {"peak_frequency_rad_s", "peak frequency [rad/s]"},
    {"overshoot_pct", "overshoot [%]"},
};

}  // namespace

std::string FormatSignificant(double value, int digits) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", std::max(1, digits), value == 0.0 ? 0.0 : value);
  return buf;
}

std::string FormatFixed(double value, int decimals) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 17), value);
  return buf;
}

std::string QuantityUnit(const std::string& key) {
  for (const UnitSuffix& u : kUnits)
    if (EndsWith(key, u.suffix)) return u.unit;
  return "";
}

std::string QuantityLabel(const std::string& key) {
  for (const KnownLabel& k : kKnown)
    if (key == k.key) return k.label;
  std::string stem = key, unit;
  for (const UnitSuffix& u : kUnits)
    if (EndsWith(key, u.suffix)) {
      stem = key.substr(0, key.size() - std::string(u.suffix).size());
      unit = u.unit;
      break;
    }
  for (char& c : stem)
    if (c == '_') c = ' ';
  return unit.empty() ? stem : stem + " [" + unit + "]";
}

std::string FormatCell(const io::Json& cell, int digits) {
  if (cell.is_number()) return FormatSignificant(cell.get<double>(), digits);
  if (cell.is_string()) return cell.get<std::string>();
  return cell.dump();
}

std::string TableAsText(const Table& table, int digits) {
  std::string out;
  for (size_t j = 0; j < table.columns.size(); ++j)
    out += (j ? "\t" : "") + QuantityLabel(table.columns[j]);
  out += '\n';
  for (const auto& row : table.rows) {
    for (size_t j = 0; j < row.size(); ++j) out += (j ? "\t" : "") + FormatCell(row[j], digits);
    out += '\n';
  }
  return out;
}

std::string QuantitiesAsText(const std::vector<std::pair<std::string, double>>& quantities, int digits) {
  std::string out = "quantity\tvalue\n";
  for (const auto& [k, v] : quantities) out += QuantityLabel(k) + "\t" + FormatSignificant(v, digits) + "\n";
  return out;
}

}  // namespace ew
