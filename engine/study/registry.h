// The study types compiled into the engine. Each lives in its own file next to its domain.
#pragma once

#include "study/study.h"

namespace ew {

StudyType BodeStudyType();   // study/bode_study.cc
StudyType ModalStudyType();  // study/modal_study.cc
StudyType ModalSweepStudyType();  // study/modal_sweep_study.cc
StudyType OptimizationStudyType();  // study/optimization_study.cc
StudyType LoopAnalysisStudyType();  // study/loop_study.cc
StudyType PdssStudyType();  // study/pdss_study.cc
StudyType CsoStudyType();  // study/cso_study.cc
StudyType ParetoStudyType();  // study/pareto_study.cc

/// Settings helper shared by the study types: a channel given as an index from 0 or as one of
/// the model's input/output `names`; `what` is "inputs" or "outputs" for the message.
/// Optional settings `w_min`, `w_max` [rad/s]: both or neither (then left unchanged), positive,
/// w_max > w_min, at most 12 decades.
void ReadFrequencyRange(const io::JsonReader& s, double* w_min, double* w_max);
long ChannelIndex(const io::JsonReader& r, long count, const std::vector<std::string>& names, const char* what);

}  // namespace ew
