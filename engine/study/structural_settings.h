// Settings shared by the studies of parametric structures (pdss, cso, pareto): the block's mesh
// override, and the CSO problem's bounds, weight, frequency exchange, backend and PDSS model.
// Each reader throws ew::InputError at the JSON path of the offending value.
#pragma once

#include <string>

#include "cso/cso_problem.h"
#include "cso/plant_family.h"
#include "io/project.h"

namespace ew {

/// `mesh`: [nx, ny] of a block_with_hole (odd integers >= 3); leaves *nx, *ny unchanged without
/// it. Rejected for other model types.
void ReadBlockMesh(const io::Project& p, const io::JsonReader& s, int* nx, int* ny);

/// The project's structural model with the block's mesh set to nx × ny (nx = 0: unchanged).
model::StructuralModel StructuralModelOnMesh(const io::Project& p, int nx, int ny);

/// [lower, upper] with lower < upper.
cso::Interval ReadInterval(const io::JsonReader& r);

/// The keys `bounds` {parameter, Kp, omega_c, omega_b}, `weight` {A, M}, `exchange` {w_min,
/// w_max, initial_frequencies, max_exchange_rounds, hinf_tolerance}, `solver` ("auto" or a
/// backend name) and `seed`, into `o`.
void ReadCsoCommon(const io::JsonReader& s, const std::string& parameter, cso::CsoOptions& o);

/// The `pdss` block {samples, order, modes, scaling, underdetermined, and `ordering` if
/// with_ordering} of the PDSS plant family; samples are checked on `model`.
void ReadPdssFamily(const io::JsonReader& q, const model::StructuralModel& model,
                    const std::string& parameter, bool with_ordering, cso::PdssFamilyOptions& o);

}  // namespace ew
