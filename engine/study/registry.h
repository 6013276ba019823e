// What a study file needs to add a study type to the engine. Each type lives in its own file and
// registers itself there (no list of types anywhere else):
//
//   StudyType StaticGainStudyType() { StudyType t; t.type = "static_gain"; ...; return t; }
//   EW_REGISTER_STUDY_TYPE(StaticGainStudyType);
//
// The engine's library is linked whole (engine/CMakeLists.txt), so a registering file is never
// dropped by the linker for having no other referenced symbol.
#pragma once

#include "study/study.h"

/// Registers the StudyType returned by `factory` (a function in namespace ew or at global scope)
/// during static initialization; place it after the factory, at namespace scope.
#define EW_REGISTER_STUDY_TYPE(factory)                      \
  [[maybe_unused]] static const bool ew_registered_##factory = \
      ::ew::RegisterStudyType(&factory, __FILE__)

namespace ew {

/// Settings helper shared by the study types: a channel given as an index from 0 or as one of
/// the model's input/output `names`; `what` is "inputs" or "outputs" for the message.
/// Optional settings `w_min`, `w_max` [rad/s]: both or neither (then left unchanged), positive,
/// w_max > w_min, at most 12 decades.
void ReadFrequencyRange(const io::JsonReader& s, double* w_min, double* w_max);
long ChannelIndex(const io::JsonReader& r, long count, const std::vector<std::string>& names, const char* what);

}  // namespace ew
