// The frequency_assignment study's parts (study-local, thesis B ch. 4): its settings and the
// specification they give (spillover_settings.cc), its figures (spillover_figures.cc) and the
// study itself: direct updating, the isospectral flow, the tables (spillover_study.cc). The
// workbench's frequency-assignment panel runs the study through RunFrequencyAssignment to see
// every sample of the flow while it runs.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "assign/isospectral_flow.h"
#include "study/registry.h"

namespace ew::spillover_study {

/// One modifiable parameter: a mass-side (dM) or a stiffness-side (dK) topology of (4.9).
struct Parameter {
  std::string name, unit, path;
  double original = std::numeric_limits<double>::quiet_NaN();  // NaN when unknown
  double lower = 0, upper = 0;  // bounds of the modification (±inf allowed)
  Eigen::MatrixXd dM, dK;
};

struct Spec {
  Eigen::MatrixXd M0, K0;
  std::vector<Parameter> params;
  std::vector<int> modes;  // 0-based
  Eigen::VectorXd mu;      // targets (rad²/s²)
  assign::AffineFamily mass, stiffness;
  std::vector<int> mass_index, stiffness_index;  // family coefficient → params index
  /// Modification of parameter k in a flow's (x, y).
  double Coefficient(size_t k, const Eigen::VectorXd& x, const Eigen::VectorXd& y) const;
  /// Whether parameter k is a mass-side one, and its index in its family.
  std::pair<bool, long> Side(size_t k) const;
};

// ---- settings (spillover_settings.cc) ----
const SettingsSchema& Schema();
/// The specification of studies[i].settings `s`; throws InputError naming the path and the
/// reason (targets that reorder the spectrum are found by the direct updating, bounds that
/// exclude the start by assign::CheckFeasibleSpace: Validate does both).
Spec ReadSpec(const io::Project& p, const io::JsonReader& s);
/// Everything that can be refused before a solve.
void Validate(const io::Project& p, const io::JsonReader& s);

// ---- figures (spillover_figures.cc) ----
/// F(P(t)) of the history (every `stride`-th sample).
Figure FlowDistanceFigure(const std::vector<assign::FlowSample>& history, size_t stride);
/// The projected system's (4.20) eigenvalue errors to `wanted` along the flow (percent).
Figure FlowEigenvaluesFigure(const std::vector<assign::FlowSample>& history, const Eigen::VectorXd& wanted,
                             const std::vector<bool>& assigned, size_t stride);
/// Relative errors of (M0, K0), (Ms, Ks), (M, K) per mode (percent; Tables 4.2, 4.4, 4.6).
Figure EigenvalueComparisonFigure(const Eigen::VectorXd& e0, const Eigen::VectorXd& es, const Eigen::VectorXd& ef);

// ---- the study (spillover_study.cc) ----
/// The study run; `on_sample` (may be empty) sees every sample of the flow as it is accepted.
StudyResult RunFrequencyAssignment(const io::Project& p, const StudySpec& study, const RunControl& control,
                                   const std::function<void(const assign::FlowSample&)>& on_sample = {});

}  // namespace ew::spillover_study
