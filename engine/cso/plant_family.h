// Plant families G(p) for the CSO problem (cso_problem.h) from a project's structural model:
// the true model (the structure re-solved at every p, thesis A §2-6: the 2-mass network with
// k(m) of eq. (2-14)) and the PDSS model fitted to local models at sample points (chapter 4),
// evaluated frozen at p (eq. (4-2)).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cso/cso_problem.h"
#include "model/structural_model.h"
#include "pdss/pdss_model.h"
#include "pdss/sampling.h"

namespace ew::cso {

/// m(p) for the α term of eq. (2-4): the block's mass as a function of Hy_percent; empty (the
/// mass is p itself, §2-6) for other models and parameters.
std::function<double(double)> MassFunction(const model::StructuralModel& model,
                                           const std::string& parameter);

/// The true model: the structure with `parameter` set to p, all its computed modes (frequency
/// order, mass-normalized, pdss::TrueModel), channel (output, input). Throws ew::InputError when
/// the parameter cannot be sampled on this model; evaluating an inadmissible p throws too (the
/// optimizers report that as a failed evaluation).
PlantFamily TrueModelFamily(const model::StructuralModel& model, const std::string& parameter,
                            long output = 0, long input = 0);

struct PdssFamilyOptions {
  std::vector<double> samples;  // parameter values of the local models (increasing, ≥ 2)
  int order = 3;                // mo
  pdss::LocalModelOptions local;  // modes, ordering, scaling of the local models
  pdss::PdssOptions fit;          // max_order is overwritten by `order`
  int threads = 2;
};

/// The PDSS model of the structure in `parameter` and its family P(p) (channel (output, input)).
/// `fitted` (if not null) receives the model for reports. Throws ew::InputError for invalid
/// options; a failed sample solve throws std::runtime_error with the solver's message.
PlantFamily PdssModelFamily(const model::StructuralModel& model, const std::string& parameter,
                            const PdssFamilyOptions& options, long output = 0, long input = 0,
                            std::shared_ptr<const pdss::PdssModel>* fitted = nullptr);

}  // namespace ew::cso
