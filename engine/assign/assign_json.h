// The assignment specification as written in a project (study "assign_passive", docs/schema.md):
//
//   "components": [{"type": "beam", "beam": {...}} | {"type": "lumped", "network": {...}}]
//       structures appended block-diagonally after the project model's free dofs (the feeder's
//       tray); their dofs are numbered on (a beam's w_i = 2i, θ_i = 2i + 1 of its free dofs)
//   "auxiliary_dofs": ["m6", ...]          new dofs after those (thesis B ch. 3)
//   "elements": [{"name": "kg1", "spring": [0, "ground"], "value": 0, "bounds": [0, 144900],
//                 "original": 94260},
//                {"name": "m6", "mass": "m6", "bounds": [0, 8]}]
//       a spring between two dofs (or "ground") or a point mass on a dof; `value` (default 0) is
//       added to the base system, `bounds` make its modification a parameter, `original` is what
//       the parameters table shows as the value before modification (default: `value`)
//   "parameters": [{"name": "p", "dM": [[...]], "dK": [[...]], "bounds": [lo, hi], "unit": ""}]
//       explicit topology matrices over all dofs
//   "targets": [{"name": "mode 1", "frequency_hz": 50, "weight": 1,
//                "entries": [1.0, {"bounds": [lo, hi], "desired": 0, "complete": -0.36,
//                                  "shared": "zcw"}, {"value": 0.05}, ...]}]
//   "constraints": [{"name": "total added mass", "coefficients": {"m6": 1, ...},
//                    "lower": ..., "upper": 20}]
//       coefficients of modifiable parameters (by name, SI) and of unknown entries (by
//       "targets[h].entries[j]")
//   "regularization": {"gamma": 1e9, "parameters": ["m7", "k17", "k67"]}
// A dof is an index (0-based: the model's free dofs, the components', the auxiliary ones) or the
// name of an auxiliary dof. Every mistake is an InputError naming its path.
#pragma once

#include <Eigen/Dense>

#include "assign/assignment_spec.h"
#include "core/json_reader.h"

namespace ew::assign {

/// `settings` is the study's settings object (path e.g. "studies[0].settings"); M, K the
/// project model's free-dof matrices and `names` its dof names.
AssignmentSpec ReadAssignmentSpec(const JsonReader& settings, const Eigen::MatrixXd& M,
                                  const Eigen::MatrixXd& K, const std::vector<std::string>& names);

}  // namespace ew::assign
