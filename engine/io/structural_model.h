// Structural model types of a project ("lumped", "beam", "block_with_hole") and their modal
// reduction to a state-space model (thesis A eq. (3-4)–(3-7)). Parsing only validates; the
// (possibly expensive) assembly and eigen-solve happen in AnalyzeStructure.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "io/json_reader.h"
#include "lti/state_space.h"
#include "modal/modal_analysis.h"
#include "modal/modal_state_space.h"
#include "structure/beam.h"
#include "structure/block_with_hole.h"
#include "structure/lumped.h"

namespace ew::io {

/// How a structure becomes a modal state-space model.
struct ModalSetup {
  modal::ModalOptions solver;           // number of modes, method, ...
  Eigen::VectorXd damping;              // ζ per mode, or one value for all (rigid modes: none)
  std::vector<long> actuator_dofs;      // full dof numbers (block: its actuator)
  std::vector<modal::ModalSensor> sensors;  // full dof numbers (block: its sensor)
};

struct StructuralModel {
  std::string type;  // "lumped", "beam", "block_with_hole"
  std::variant<structure::LumpedNetwork, structure::BeamModel, structure::BlockWithHoleSpec> spec;
  ModalSetup modal;
};

/// Everything a structural study needs: mass, modes and the modal state-space model.
struct StructuralAnalysis {
  double mass_kg = 0.0;
  long free_dofs = 0;
  modal::ModalResult modes;
  lti::StateSpace state_space;
  double assembly_seconds = 0.0;
  /// What a drawing of the modes needs (study/mode_shapes.h): the free index of every full dof
  /// (−1 where fixed or unused; empty for lumped networks, whose dof i is mass i), and for the
  /// block the solid flag of every element and its actuator and sensor nodes.
  std::vector<long> full_to_free;
  std::vector<bool> block_solid;
  int block_actuator_node = -1, block_sensor_node = -1;
};

/// Reads a structural model (`m` is the "model" object). Throws InputError naming the path.
StructuralModel ParseStructuralModel(const JsonReader& m);
/// Number of inputs and outputs the model will have (known without solving).
long StructuralInputs(const StructuralModel& s);
long StructuralOutputs(const StructuralModel& s);
/// Assembles, solves the eigenproblem and builds the modal state-space model. A solver failure
/// comes back in `modes.status`; the state space is then empty.
StructuralAnalysis AnalyzeStructure(const StructuralModel& s);

}  // namespace ew::io
