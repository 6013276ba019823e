// The pdss study's parts (study-local): its settings (pdss_settings.cc), its figures
// (pdss_figures.cc) and the study itself, which samples, fits and validates (pdss_study.cc).
#pragma once

#include <string>
#include <vector>

#include "pdss/pdss_model.h"
#include "pdss/validation.h"
#include "study/registry.h"

namespace ew::pdss_study {

struct PdssSettings {
  std::vector<std::string> names;
  Eigen::MatrixXd points;  // N × np
  std::vector<int> orders;
  pdss::LocalModelOptions local;
  pdss::PdssOptions fit;
  pdss::ValidationOptions validation;
  int validation_points = 0;  // per parameter
  int figure_order = 0;
  int error_curves = 0;
  int nx = 0, ny = 0;
  int threads = 0;
};

/// The fit of one order mo and its validation.
struct OrderResult {
  int mo = 0;
  pdss::PdssModel model;
  pdss::ValidationResult validation;
};

// ---- settings (pdss_settings.cc) ----
/// The structural model the study samples (the mesh setting applied).
io::StructuralModel StudyModel(const io::Project& p, const PdssSettings& w);
const SettingsSchema& Schema();
PdssSettings ReadSettings(const io::Project& p, const io::JsonReader& s);
/// What identifies the sampled structure: the model's JSON without what the samples do not
/// depend on (descriptions, channel names, the values of the swept parameters), plus the mesh.
std::string ModelKey(const io::Project& p, const PdssSettings& w);

// ---- figures (pdss_figures.cc) ----
/// Element behaviour of matrix `which` ('A', 'B', 'C'; figures 3-2 to 3-4, 4-2, 4-3).
Figure ElementFigure(char which, const pdss::PdssModel& pm, int mo, const PdssSettings& w,
                     const std::vector<lti::StateSpace>& local, const Eigen::MatrixXd& vpoints,
                     const std::vector<lti::StateSpace>& vlocal);
/// The mask of eq. (4-21)/(6-7) as a matrix picture.
Figure MaskFigure(const pdss::ElementClassification& e);
/// Table 4-1 / 6-2 / 6-3 as a figure, with the references of the study's validation block.
Figure ValidationFigure(const StudyResult& r, const std::vector<int>& orders, const StudySpec& spec);
/// Figure 4-4: relative error of validation models and the ν-gap against the first parameter.
Figure ErrorFigure(const std::vector<OrderResult>& res, const OrderResult& shown, const PdssSettings& w,
                   const Eigen::MatrixXd& vpoints);
/// Figure 4-6: first eigenfrequency and resonance peak, true versus PDSS.
Figure EigenfrequencyFigure(const OrderResult& shown, const PdssSettings& w, const Eigen::MatrixXd& vpoints);
/// "[1 2 3]"
std::string NumberList(const std::vector<long>& v);

}  // namespace ew::pdss_study
