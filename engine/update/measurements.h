// Measured modal data for model updating: frequencies and mode shapes at named dofs, read from
// JSON or CSV with any normalization of the shapes, checked row by row, and mapped onto the
// model's free dofs; measured beam translations are expanded to every free dof (rotations
// included) by least-squares fitting with the Hermite shape functions of the beam elements
// (thesis B §5.3.1, §5.5.2).
//
// JSON: {"dofs": ["m1", "m2", …], "modes": [{"frequency_hz": 13.39, "shape": [..], "weight": 1}, …]}
//       ("shape" may be left out: frequency only; "weight" defaults to 1)
// CSV:  a header `frequency_hz[,weight],<dof>,<dof>,…` then one row per mode; lines starting with
//       '#' and blank lines are skipped; a row with only the frequency (and weight) has no shape.
// Dof names: a lumped network's mass names; a beam's `w<i>`, `th<i>` (node i) or `x=<metres>`
// (a translation at that distance from node 0, for the expansion); a mechanism's channels
// `<link>:<s>:X|Y|x|y` or nodal dofs in the physical frame (mechanism/measured_frame.h, §5.3.2),
// or every coordinate of its linearized model by name (`q:<link>` included: already ERLS).
// Errors name the file, the row (CSV: "row 4" counting lines from 1; JSON: "modes[2]") and the
// reason: wrong lengths, unknown or duplicate dofs, non-finite values, duplicate modes.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model/structural_analysis.h"
#include "model/structural_model.h"
#include "update/model_updating.h"

namespace ew::update {

struct MeasurementRow {
  double frequency_hz = 0.0;
  double weight = 1.0;
  Eigen::VectorXd values;  // one per dof, or empty (frequency only)
  std::string where;       // "file: row 4" / "file: modes[2]", for messages
};

struct MeasurementSet {
  std::string file;
  std::vector<std::string> dofs;
  std::vector<MeasurementRow> modes;
};

/// Throws InputError (path "<file>: row N" or "<file>: modes[i].…") for malformed data.
MeasurementSet ParseMeasurementsJson(const std::string& text, const std::string& file);
MeasurementSet ParseMeasurementsCsv(const std::string& text, const std::string& file);
/// JSON when the text starts with '{', CSV otherwise.
MeasurementSet ParseMeasurements(const std::string& text, const std::string& file);

/// Rows of the Hermite shape functions at positions `x` (m from node 0): w(x) = Φ u, Φ is
/// |x| × n_free (fixed dofs dropped). Throws InputError (path `where`) for a position outside the beam.
Eigen::MatrixXd BeamTranslationBasis(const structure::BeamModel& beam, const std::vector<long>& full_to_free,
                                     long n_free, const std::vector<double>& x, const std::string& where);

/// The measured modes on the model's free dofs: direct where every free dof is measured by name,
/// expanded by least squares for beams (§5.5.2), for mechanisms transformed from the physical
/// frame into the ERLS coordinates and expanded by least squares (§5.3.2, §5.5.2). Throws InputError for an unknown or fixed dof, a
/// lumped model with unmeasured dofs, or too few measured points for the expansion.
/// `inextensible`: a mechanism's fit assumes links that do not stretch (mechanism/measured_frame.h).
std::vector<MeasuredMode> MapToModel(const MeasurementSet& set, const model::StructuralModel& s,
                                     const model::StructuralAnalysis& a, bool inextensible = false);

/// The updating parameter p whose sub-matrices are those of the analysis' basis parameters
/// `members` (model/structural_analysis.h: lumped named parameters, beam "elements[e].rhoA" /
/// "elements[e].EJ"; "elements[*].EJ" names all elements), all scaled in proportion to p:
/// ∂M/∂p = Σ_k (x0_k / p⁰) ∂M/∂x_k. `nominal` ≤ 0: the single member's value (required for a
/// group). dmass from the element lengths (beam ρA) or 1ᵀ ∂M 1 (lumped). Throws InputError (path
/// `where`) for an unknown member.
UpdatingParameter ParameterFromBasis(const model::StructuralModel& s, const model::StructuralAnalysis& a,
                                     const std::string& name, std::vector<std::string> members, double nominal,
                                     const std::string& where);

}  // namespace ew::update
