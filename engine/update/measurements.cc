#include "update/measurements.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/input_error.h"
#include "core/json_reader.h"
#include "mechanism/measured_frame.h"

namespace ew::update {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

double ParseCell(const std::string& cell, const std::string& where, const std::string& column) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != cell.size())
    throw InputError(where + ", column " + column, "a number", "\"" + cell + "\"");
  if (!std::isfinite(v)) throw InputError(where + ", column " + column, "a finite number", "\"" + cell + "\"");
  return v;
}

// Refuses repeated dof names, non-positive frequencies and duplicate modes (equal frequency or
// shapes that are the same vector up to scale).
void CheckSet(const MeasurementSet& set) {
  std::set<std::string> seen;
  for (const auto& d : set.dofs) {
    if (d.empty()) throw InputError(set.file + ": dofs", "a dof name in every column", "an empty name");
    if (!seen.insert(d).second) throw InputError(set.file + ": dofs", "each dof once", "\"" + d + "\" twice");
  }
  for (size_t i = 0; i < set.modes.size(); ++i) {
    const auto& m = set.modes[i];
    if (!(m.frequency_hz > 0)) throw InputError(m.where + ": frequency_hz", "a positive frequency", std::to_string(m.frequency_hz));
    if (!(m.weight > 0)) throw InputError(m.where + ": weight", "a positive weight", std::to_string(m.weight));
    if (m.values.size() && m.values.size() != static_cast<long>(set.dofs.size()))
      throw InputError(m.where, std::to_string(set.dofs.size()) + " shape values (one per dof)", std::to_string(m.values.size()));
    if (m.values.size() && m.values.cwiseAbs().maxCoeff() == 0.0)
      throw InputError(m.where, "a mode shape with a non-zero entry", "all zeros");
    for (size_t j = 0; j < i; ++j) {
      const auto& o = set.modes[j];
      if (std::abs(o.frequency_hz - m.frequency_hz) <= 1e-9 * m.frequency_hz)
        throw InputError(m.where, "distinct modes", "the same frequency as " + o.where + " (duplicate mode)");
      if (m.values.size() && o.values.size()) {
        const double c = m.values.dot(o.values);
        if (c * c >= (1 - 1e-10) * m.values.squaredNorm() * o.values.squaredNorm())
          throw InputError(m.where, "distinct modes", "the same shape as " + o.where + " (duplicate mode)");
      }
    }
  }
  if (set.modes.empty()) throw InputError(set.file, "at least one measured mode", "none");
}

// ∂(total mass)/∂p of a mechanism parameter (mechanism/mechanism_parameters.h names): a link's
// length for its ρA, 1 for a joint mass, 0 for the rest.
double MechanismMassPerUnit(const mechanism::MechanismSpec& s, const std::string& name) {
  if (name.rfind("joints[", 0) == 0 && name.size() > 5 && name.compare(name.size() - 5, 5, ".mass") == 0) return 1.0;
  if (name.rfind("links[", 0) == 0 && name.size() > 5 && name.compare(name.size() - 5, 5, ".rhoA") == 0) {
    const int l = s.FindLink(name.substr(6, name.size() - 6 - 6));
    return l >= 0 ? s.links[l].length : 0.0;
  }
  return 0.0;
}

}  // namespace

MeasurementSet ParseMeasurementsJson(const std::string& text, const std::string& file) {
  const Json doc = ParseJsonText(text, file);
  const JsonReader in(doc, file + ":");
  in.RejectUnknownKeys({"dofs", "modes", "description"});
  MeasurementSet set;
  set.file = file;
  if (in.Has("dofs")) set.dofs = in.Required("dofs").StringArray();
  const JsonReader modes = in.Required("modes");
  for (size_t i = 0; i < modes.ArraySize(); ++i) {
    const JsonReader m = modes.At(i);
    m.RejectUnknownKeys({"frequency_hz", "shape", "weight", "label"});
    MeasurementRow row;
    row.where = m.path();
    row.frequency_hz = m.Required("frequency_hz").Number();
    if (m.Has("weight")) row.weight = m.Required("weight").Number();
    if (auto s = m.Optional("shape")) row.values = s->Vector();
    set.modes.push_back(std::move(row));
  }
  CheckSet(set);
  return set;
}

MeasurementSet ParseMeasurementsCsv(const std::string& text, const std::string& file) {
  MeasurementSet set;
  set.file = file;
  std::stringstream ss(text);
  std::string line;
  int row_no = 0;
  bool header = false, has_weight = false;
  while (std::getline(ss, line)) {
    ++row_no;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(t);
    const std::string where = file + ": row " + std::to_string(row_no);
    if (!header) {
      if (cells.empty() || cells[0] != "frequency_hz")
        throw InputError(where, "a header starting with frequency_hz", "\"" + t + "\"");
      has_weight = cells.size() > 1 && cells[1] == "weight";
      set.dofs.assign(cells.begin() + (has_weight ? 2 : 1), cells.end());
      header = true;
      continue;
    }
    const size_t lead = has_weight ? 2 : 1;
    if (cells.size() != lead && cells.size() != lead + set.dofs.size())
      throw InputError(where, std::to_string(lead + set.dofs.size()) + " columns (as the header) or " + std::to_string(lead) +
                                  " (frequency only)",
                       std::to_string(cells.size()) + " columns");
    MeasurementRow r;
    r.where = where;
    r.frequency_hz = ParseCell(cells[0], where, "frequency_hz");
    if (has_weight) r.weight = ParseCell(cells[1], where, "weight");
    if (cells.size() > lead) {
      r.values.resize(static_cast<long>(set.dofs.size()));
      for (size_t j = 0; j < set.dofs.size(); ++j) r.values[static_cast<long>(j)] = ParseCell(cells[lead + j], where, set.dofs[j]);
    }
    set.modes.push_back(std::move(r));
  }
  if (!header) throw InputError(file, "a CSV header `frequency_hz,<dof>,...`", "no header");
  CheckSet(set);
  return set;
}

MeasurementSet ParseMeasurements(const std::string& text, const std::string& file) {
  const size_t a = text.find_first_not_of(" \t\r\n");
  if (a != std::string::npos && text[a] == '{') return ParseMeasurementsJson(text, file);
  return ParseMeasurementsCsv(text, file);
}

MatrixXd BeamTranslationBasis(const structure::BeamModel& beam, const std::vector<long>& full_to_free, long n_free,
                              const std::vector<double>& x, const std::string& where) {
  double total = 0;
  for (const auto& e : beam.elements) total += e.length;
  MatrixXd Phi = MatrixXd::Zero(static_cast<long>(x.size()), n_free);
  for (size_t k = 0; k < x.size(); ++k) {
    if (!(x[k] >= -1e-12 * total && x[k] <= total * (1 + 1e-12)))
      throw InputError(where, "a position on the beam, in [0, " + std::to_string(total) + "] m", std::to_string(x[k]));
    double start = 0;
    size_t e = 0;
    while (e + 1 < beam.elements.size() && x[k] > start + beam.elements[e].length) start += beam.elements[e++].length;
    const double l = beam.elements[e].length, xi = std::clamp((x[k] - start) / l, 0.0, 1.0);
    // Hermite cubics, θ = dw/dx (the convention of structure::BeamElementStiffness).
    const double N[4] = {1 - 3 * xi * xi + 2 * xi * xi * xi, l * (xi - 2 * xi * xi + xi * xi * xi), 3 * xi * xi - 2 * xi * xi * xi,
                         l * (xi * xi * xi - xi * xi)};
    const long dofs[4] = {2 * static_cast<long>(e), 2 * static_cast<long>(e) + 1, 2 * static_cast<long>(e) + 2,
                          2 * static_cast<long>(e) + 3};
    for (int c = 0; c < 4; ++c) {
      const long f = full_to_free.at(dofs[c]);
      if (f >= 0) Phi(static_cast<long>(k), f) += N[c];
    }
  }
  return Phi;
}

namespace {

// Mechanisms: channels of the physical frame fitted into the ERLS coordinates (mechanism/measured_frame.h).
std::vector<MeasuredMode> MapMechanismToModel(const MeasurementSet& set, const mechanism::MechanismSpec& spec,
                                              const mechanism::LinearizedMechanism& lin, bool inextensible) {
  const std::string dofs_path = set.file + ": dofs";
  const long n = lin.size();
  // Already in model coordinates (every dof of the linearized model by name, q included): as is.
  std::vector<long> direct;
  for (const auto& d : set.dofs) {
    const auto it = std::find(lin.dof_names.begin(), lin.dof_names.end(), d);
    direct.push_back(it == lin.dof_names.end() ? -1 : static_cast<long>(it - lin.dof_names.begin()));
  }
  std::set<long> covered(direct.begin(), direct.end());
  const bool complete = !covered.count(-1) && static_cast<long>(covered.size()) == n && static_cast<long>(direct.size()) == n;
  mechanism::ChannelFit fit;
  bool any_shape = false;
  for (const auto& m : set.modes) any_shape = any_shape || m.values.size() > 0;
  if (!complete && any_shape) {
    std::vector<mechanism::Channel> channels;
    for (const auto& d : set.dofs) channels.push_back(mechanism::ParseChannel(spec, lin, d, dofs_path));
    fit = mechanism::FitChannels(lin, channels, dofs_path, inextensible);
  }
  std::vector<MeasuredMode> out;
  for (size_t i = 0; i < set.modes.size(); ++i) {
    const auto& r = set.modes[i];
    MeasuredMode m;
    m.label = "mode " + std::to_string(i + 1);
    m.frequency_hz = r.frequency_hz;
    m.weight = r.weight;
    if (r.values.size()) {
      if (complete) {
        m.shape = VectorXd::Zero(n);
        for (size_t j = 0; j < direct.size(); ++j) m.shape[direct[j]] = r.values[static_cast<long>(j)];
      } else {
        m.shape = fit.fit * r.values;  // §5.3.2 and §5.5.2: physical frame → ERLS coordinates, least squares
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

std::vector<MeasuredMode> MapToModel(const MeasurementSet& set, const model::StructuralModel& s,
                                     const model::StructuralAnalysis& a, bool inextensible) {
  if (const auto* mech = std::get_if<mechanism::MechanismSpec>(&s.spec))
    return MapMechanismToModel(set, *mech, *a.mechanism, inextensible);
  const long n = a.free_dofs;
  const std::string dofs_path = set.file + ": dofs";
  std::vector<long> direct;           // free index per column (name mapping)
  std::vector<double> positions;      // beam: position per column (expansion)
  bool any_shape = false;
  for (const auto& m : set.modes) any_shape = any_shape || m.values.size() > 0;
  const auto* beam = std::get_if<structure::BeamModel>(&s.spec);
  const auto* net = std::get_if<structure::LumpedNetwork>(&s.spec);
  bool by_position = false;
  for (const auto& d : set.dofs) {
    long full = -1;
    double x = std::nan("");
    if (net) {
      for (size_t i = 0; i < net->masses.size(); ++i)
        if (net->masses[i].name == d) full = static_cast<long>(i);
    } else if (beam) {
      auto node_of = [&](const std::string& rest) {
        if (rest.empty() || rest.find_first_not_of("0123456789") != std::string::npos) return -1L;
        const long i = std::stol(rest);
        return i <= static_cast<long>(beam->elements.size()) ? i : -1L;
      };
      if (d.rfind("x=", 0) == 0) {
        try {
          size_t used = 0;
          x = std::stod(d.substr(2), &used);
          if (used != d.size() - 2) x = std::nan("");
        } catch (...) {
        }
        if (!std::isfinite(x)) throw InputError(dofs_path, "x=<position in m>", "\"" + d + "\"");
        by_position = true;
      } else if (d.rfind("th", 0) == 0 && node_of(d.substr(2)) >= 0) {
        full = 2 * node_of(d.substr(2)) + 1;
      } else if (d.rfind("w", 0) == 0 && node_of(d.substr(1)) >= 0) {
        const long i = node_of(d.substr(1));
        full = 2 * i;
        double pos = 0;
        for (long e = 0; e < i; ++e) pos += beam->elements[e].length;
        x = pos;
      }
    }
    if (full < 0 && !std::isfinite(x))
      throw InputError(dofs_path, net ? "a mass name of the model" : beam ? "w<node>, th<node> or x=<m>" : "a lumped or beam model",
                       "unknown dof \"" + d + "\"");
    if (full >= 0 && a.full_to_free.at(full) < 0)
      throw InputError(dofs_path, "a free dof", "\"" + d + "\", which is fixed by a support");
    direct.push_back(full >= 0 ? a.full_to_free.at(full) : -1);
    positions.push_back(x);
  }
  std::set<long> covered(direct.begin(), direct.end());
  covered.erase(-1);
  const bool complete = !by_position && static_cast<long>(covered.size()) == n && static_cast<long>(direct.size()) == n;
  MatrixXd Phi;
  if (any_shape && !complete) {
    if (!beam)
      throw InputError(dofs_path, "every one of the model's " + std::to_string(n) + " dofs (no expansion for this model kind)",
                       std::to_string(covered.size()) + " of them");
    for (size_t j = 0; j < set.dofs.size(); ++j)
      if (!std::isfinite(positions[j]))
        throw InputError(dofs_path, "translations (w<node> or x=<m>) for the expansion by shape functions (§5.5.2)",
                         "\"" + set.dofs[j] + "\"");
    Phi = BeamTranslationBasis(*beam, a.full_to_free, n, positions, dofs_path);
    Eigen::ColPivHouseholderQR<MatrixXd> qr(Phi);
    qr.setThreshold(1e-10);
    if (qr.rank() < n)
      throw InputError(dofs_path, "measured translations that determine all " + std::to_string(n) +
                                      " free dofs of the beam (at least two points per element, spread along it)",
                       std::to_string(set.dofs.size()) + " points determining " + std::to_string(qr.rank()));
  }
  std::vector<MeasuredMode> out;
  for (size_t i = 0; i < set.modes.size(); ++i) {
    const auto& r = set.modes[i];
    MeasuredMode m;
    m.label = "mode " + std::to_string(i + 1);
    m.frequency_hz = r.frequency_hz;
    m.weight = r.weight;
    if (r.values.size()) {
      if (complete) {
        m.shape = VectorXd::Zero(n);
        for (size_t j = 0; j < direct.size(); ++j) m.shape[direct[j]] = r.values[static_cast<long>(j)];
      } else {
        m.shape = Phi.colPivHouseholderQr().solve(r.values);  // least-squares fit (§5.5.2)
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

UpdatingParameter ParameterFromBasis(const model::StructuralModel& s, const model::StructuralAnalysis& a,
                                     const std::string& name, std::vector<std::string> members, double nominal,
                                     const std::string& where) {
  // Expand "elements[*].X" to every element.
  std::vector<std::string> names;
  for (const auto& m : members) {
    const size_t star = m.find("[*]");
    if (star == std::string::npos) {
      names.push_back(m);
      continue;
    }
    for (const auto& p : a.parameters)
      if (p.name.size() > star && p.name.compare(0, star + 1, m, 0, star + 1) == 0 &&
          p.name.substr(p.name.find(']', star) + 1) == m.substr(star + 3))
        names.push_back(p.name);
  }
  if (names.empty()) throw InputError(where, "the name of a model parameter", "none matches");
  std::vector<long> idx;
  for (const auto& m : names) {
    const long k = a.FindParameter(m);
    if (k < 0) {
      std::string known;
      for (size_t i = 0; i < a.parameters.size() && i < 6; ++i) known += (i ? ", " : "") + a.parameters[i].name;
      throw InputError(where, "a parameter of the model (" + known + (a.parameters.size() > 6 ? ", ..." : "") + ")",
                       "\"" + m + "\"");
    }
    idx.push_back(k);
  }
  if (!(nominal > 0)) {
    if (idx.size() != 1) throw InputError(where, "a nominal value for a parameter that scales several model parameters", "none");
    nominal = a.parameters[idx[0]].value;
  }
  UpdatingParameter q;
  q.name = name;
  q.nominal = nominal;
  q.reference = nominal != 0 ? nominal : 1.0;
  const long n = a.free_dofs;
  const auto* beam = std::get_if<structure::BeamModel>(&s.spec);
  const auto* mech = std::get_if<mechanism::MechanismSpec>(&s.spec);
  for (long k : idx) {
    const auto& b = a.parameters[k];
    const double scale = b.value / nominal;  // x_k = scale · p
    if (b.dM.nonZeros()) {
      if (!q.dM.size()) q.dM = MatrixXd::Zero(n, n);
      q.dM += scale * MatrixXd(b.dM);
      if (beam && b.name.rfind("elements[", 0) == 0) {
        const long e = std::stol(b.name.substr(9));
        q.dmass += scale * beam->elements[e].length;
      } else if (mech) {
        q.dmass += scale * MechanismMassPerUnit(*mech, b.name);
      } else {
        q.dmass += scale * MatrixXd(b.dM).sum();
      }
    }
    if (b.dK.nonZeros()) {
      if (!q.dK.size()) q.dK = MatrixXd::Zero(n, n);
      q.dK += scale * MatrixXd(b.dK);
    }
  }
  return q;
}

}  // namespace ew::update
