// The cso study's parts (study-local): its settings (cso_settings.cc) and the study itself,
// which runs the methods of Table 5-1 (cso_study.cc).
#pragma once

#include <string>
#include <vector>

#include "cso/cso_problem.h"
#include "cso/plant_family.h"
#include "study/registry.h"

namespace ew::cso_study {

/// The methods, the columns of Table 5-1 in their default order.
extern const std::vector<std::string> kMethods;

struct Method {
  std::string name;
  bool pdss = false;    // plant family
  bool nested = false;
  cso::CsoOptions options;
};

struct CsoSettings {
  int nx = 0, ny = 0;  // block_with_hole: the study's mesh (0: the model's)
  std::string parameter = "m";
  long input = 0, output = 0;
  cso::PdssFamilyOptions pdss;
  std::vector<Method> methods;
};

io::StructuralModel StudyModel(const io::Project& p, const CsoSettings& w);
const SettingsSchema& Schema();
CsoSettings ReadSettings(const io::Project& p, const io::JsonReader& s);
/// What identifies the model for the result (RunStudy's cache adds the settings): the model's
/// JSON without what the optimization does not depend on (descriptions, channel names, the
/// value of the design parameter, which is optimized or set by the settings).
std::string ModelKey(const io::Project& p, const StudySpec& spec);

}  // namespace ew::cso_study
