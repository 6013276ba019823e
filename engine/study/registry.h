// The study types compiled into the engine. Each lives in its own file next to its domain.
#pragma once

#include "study/study.h"

namespace ew {

StudyType BodeStudyType();   // study/bode_study.cc
StudyType ModalStudyType();  // study/modal_study.cc
StudyType ModalSweepStudyType();  // study/modal_sweep_study.cc
StudyType OptimizationStudyType();  // study/optimization_study.cc

}  // namespace ew
