// The study types compiled into the engine. Each lives in its own file next to its domain.
#pragma once

#include "study/study.h"

namespace ew {

StudyType BodeStudyType();  // study/bode_study.cc
StudyType LoopAnalysisStudyType();  // study/loop_study.cc

}  // namespace ew
