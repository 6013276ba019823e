// The pareto study's parts (study-local): its settings (pareto_settings.cc), what is read off
// the fronts (pareto_readoff.cc), loops at chosen designs (pareto_designs.cc) and the study itself, which computes the fronts
// (pareto_study.cc).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cso/pareto.h"
#include "cso/plant_family.h"
#include "pdss/sampling.h"
#include "study/registry.h"

namespace ew::pareto_study {

struct FixedController {
  bool enabled = false;
  double at = std::nan("");  // a value of the front whose optimum gives Kp, ωc, ωb
  double kp = 0.0, omega_c = 0.0, omega_b = 0.0;
  std::vector<double> values;
};

struct ParetoSettings {
  std::string parameter = "Hy_percent";
  cso::ParetoOptions front;
  cso::PdssFamilyOptions pdss;
  std::vector<pdss::ModeOrder> orderings;
  std::vector<double> true_values;
  std::vector<double> alphas;      // listed α: quantities and table
  std::vector<double> alpha_grid;  // the α sweep figure
  double contour_alpha = 0;
  FixedController fixed;
  int nx = 0, ny = 0;  // 0: the model's mesh
};

/// The front of one mode ordering of the PDSS model.
struct Front {
  std::string name;  // "shape", "frequency"
  cso::PlantFamily family;
  cso::ParetoFront result;
  std::vector<cso::ModeSwitch> switches;
};

/// The structure's mass at a parameter value (the value itself where the model has no mass
/// function: the 2-mass p is the mass m).
using MassOf = std::function<double(double)>;

const char* OrderingName(pdss::ModeOrder o);
/// A value as a quantity-name suffix: 36 -> "36", 35.5 -> "35.5", 0.4 -> "0.4".
std::string Tag(double v);
/// Hy_opt_percent for the hole height (issue 6's name), <parameter>_opt otherwise.
std::string OptName(const std::string& parameter);

// ---- settings (pareto_settings.cc) ----
io::StructuralModel StudyModel(const io::Project& p, const ParetoSettings& w);
const SettingsSchema& Schema();
ParetoSettings ReadSettings(const io::Project& p, const io::JsonReader& s);
std::string ModelKey(const io::Project& p, const StudySpec& spec);

// ---- read off the fronts (pareto_readoff.cc) and loops at designs (pareto_designs.cc) ----
/// true_front_error_<ordering>: how well each PDSS front follows the true model (figure 6-6).
void CompareWithTrueModel(const std::vector<Front>& fronts, const cso::ParetoFront& truth, StudyResult& r);
/// The headline quantities of each front's optimum, the tables front and optimum (Table 6-4).
void ReportFronts(const std::vector<Front>& fronts, const cso::ParetoFront& truth, const ParetoSettings& w,
                  const MassOf& mass, StudyResult& r);
/// Figure 6-6 / 6-10 / 6-14: ωb* against m with the mode switches; mode_switches.
void AddParetoFigure(const std::vector<Front>& fronts, const cso::ParetoFront& truth, const ParetoSettings& w,
                     const MassOf& mass, StudyResult& r);
/// Figures 6-7 / 6-11 (m*(α)), the alpha table and figure 6-12 (contours at contour_alpha),
/// read off the first front.
void ReadOffAlpha(const std::vector<Front>& fronts, const ParetoSettings& w, double wb_bar, double m_bar,
                  StudyResult& r);
/// The optimum inspected: L = CG with its crossovers, |S| against 1/|Wp| and |Wp S|, step and
/// input-disturbance responses (the CSO panel's buttons).
void InspectOptimum(const cso::PlantFamily& family, const cso::ParetoPoint& pt, const cso::CsoOptions& o,
                    const std::string& parameter, StudyResult& r);
/// §6-7, figure 6-15: one controller on several structures.
void FixedControllerFigure(const std::vector<Front>& fronts, const ParetoSettings& w, const MassOf& mass,
                           StudyResult& r);

}  // namespace ew::pareto_study
