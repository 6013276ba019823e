// Settings that the study types of parametric structures (pdss, cso, pareto, modal_sweep) share, declared once for their schemas
// (study/settings_schema.h) and read once: the block's mesh, the CSO problem's bounds, weight,
// frequency exchange, backend and seed (thesis A §2-5, Table 5-2), and the PDSS model of the
// structure (thesis A ch. 4); and the names of the PDSS enums, which settings, tables and
// figures share.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cso/cso_problem.h"
#include "cso/plant_family.h"
#include "io/project.h"
#include "pdss/pdss_model.h"
#include "pdss/sampling.h"
#include "study/settings_schema.h"

namespace ew {

/// A table of the names of an enum's values, in the order the documentation lists them.
template <class E>
using EnumNames = std::vector<std::pair<E, std::string>>;

const EnumNames<pdss::ModeOrder>& ModeOrderNames();          // "frequency", "shape"
const EnumNames<pdss::ModeScaling>& ModeScalingNames();      // "mass", "first_entry"
const EnumNames<pdss::Underdetermined>& UnderdeterminedNames();  // "minimum_norm", ...

template <class E>
std::vector<std::string> NamesOf(const EnumNames<E>& t) {
  std::vector<std::string> n;
  for (const auto& [v, name] : t) n.push_back(name);
  return n;
}
template <class E>
const std::string& NameOf(const EnumNames<E>& t, E value) {
  for (const auto& [v, name] : t)
    if (v == value) return name;
  return t.front().second;  // unreachable for a complete table
}
/// The value named `name` (a name the schema checked).
template <class E>
E ValueOf(const EnumNames<E>& t, const std::string& name) {
  for (const auto& [v, n] : t)
    if (n == name) return v;
  return t.front().first;
}

/// `mesh`: [nx, ny] of a block_with_hole (odd integers >= 3), declared and read: leaves *nx, *ny
/// unchanged without it; rejected for other model kinds.
void AddBlockMeshSetting(SettingsSchema& s);
void ReadBlockMesh(const io::Project& p, const io::JsonReader& s, int* nx, int* ny);

/// The project's structural model with the block's mesh set to nx × ny (nx = 0: unchanged).
model::StructuralModel StructuralModelOnMesh(const io::Project& p, int nx, int ny);

/// `bounds` {<parameter>, Kp, omega_c, omega_b}, `weight` {A, M}, `exchange` {w_min, w_max,
/// initial_frequencies, max_exchange_rounds, hinf_tolerance}, `solver` and `seed`, with the
/// defaults of `d` (the study's CsoOptions before its settings).
void AddCsoCommonSettings(SettingsSchema& s, const cso::CsoOptions& d);
void ReadCsoCommon(const StudySettings& in, cso::CsoOptions& o);

/// The `pdss` block {samples, order, modes, scaling, underdetermined, and `ordering` if
/// with_ordering} of the PDSS plant family, with the defaults of `d`; samples_text and modes_text,
/// when given, describe defaults that depend on the model (the study fills them in).
void AddPdssFamilySettings(SettingsSchema& s, const cso::PdssFamilyOptions& d, bool with_ordering,
                           const std::string& samples_text = "", const std::string& modes_text = "");
/// Reads the `pdss` block into `o`, which holds the defaults (samples are kept when not given);
/// the samples and modes are checked on `model`.
void ReadPdssFamily(const StudySettings& in, const model::StructuralModel& model,
                    const std::string& parameter, bool with_ordering, cso::PdssFamilyOptions& o);

/// The backends a `solver` setting may name: "auto" and every backend of engine/optim.
std::vector<std::string> SolverChoices();

}  // namespace ew
