// Structural models of a project (kinds lumped, beam, block_with_hole, mechanism) as read from the file:
// the structure and how it is reduced to modes. Parsing only validates; the (possibly expensive)
// assembly and eigen-solve happen in AnalyzeStructure (model/structural_analysis.h).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <variant>
#include <vector>

#include "core/json_reader.h"
#include "model/model_kind.h"
#include "modal/modal_analysis.h"
#include "mechanism/mechanism.h"
#include "modal/modal_state_space.h"
#include "structure/beam.h"
#include "structure/block_with_hole.h"
#include "structure/lumped.h"

namespace ew::model {

/// How a structure becomes a modal state-space model.
struct ModalSetup {
  modal::ModalOptions solver;           // number of modes, method, ...
  Eigen::VectorXd damping;              // ζ per mode, or one value for all (rigid modes: none)
  std::vector<long> actuator_dofs;      // full dof numbers (block: its actuator)
  std::vector<modal::ModalSensor> sensors;  // full dof numbers (block: its sensor)
};

struct StructuralModel {
  ModelKind kind = ModelKind::kLumped;  // never kStateSpace
  std::variant<structure::LumpedNetwork, structure::BeamModel, structure::BlockWithHoleSpec,
               mechanism::MechanismSpec>
      spec;
  ModalSetup modal;
};

/// Reads a structural model (`m` is the "model" object). Throws InputError naming the path.
StructuralModel ParseStructuralModel(const JsonReader& m);
/// Number of inputs and outputs the model will have (known without solving).
long StructuralInputs(const StructuralModel& s);
long StructuralOutputs(const StructuralModel& s);

}  // namespace ew::model
