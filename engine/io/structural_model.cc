#include "io/structural_model.h"

#include <chrono>

#include "modal/modal_json.h"
#include "structure/structure_json.h"

namespace ew::io {

namespace {

// Full dof number -> free index of an assembled model, with the JSON path for messages.
long FreeIndexOrThrow(const std::vector<long>& full_to_free, long dof, const std::string& path) {
  if (dof < 0 || dof >= (long)full_to_free.size())
    throw InputError(path, "a dof number in [0, " + std::to_string(full_to_free.size() - 1) + "]",
                     std::to_string(dof));
  long f = full_to_free[dof];
  if (f < 0) throw InputError(path, "a dof that is not fixed by a support", "fixed dof " + std::to_string(dof));
  return f;
}

ModalSetup ParseModalSetup(const JsonReader& r, bool io_fixed_by_model) {
  r.RejectUnknownKeys({"solver", "damping", "actuators", "sensors"});
  ModalSetup s;
  if (auto v = r.Optional("solver")) s.solver = modal::ParseModalOptions(*v);
  if (auto v = r.Optional("damping")) {
    if (v->value().is_array()) {
      s.damping = v->Vector();
      if (s.damping.size() == 0) v->Fail("at least one damping ratio");
      if ((long)s.damping.size() != 1 && (long)s.damping.size() != s.solver.num_modes)
        v->Fail("one damping ratio, or one per mode (" + std::to_string(s.solver.num_modes) + ")");
      for (long i = 0; i < s.damping.size(); ++i)
        if (s.damping[i] < 0 || s.damping[i] >= 1) v->At(i).Fail("a damping ratio in [0, 1)");
    } else {
      s.damping = Eigen::VectorXd::Constant(1, v->NumberInRange(0.0, 0.999999));
    }
  } else {
    s.damping = Eigen::VectorXd::Zero(1);
  }
  if (io_fixed_by_model) {
    if (r.Has("actuators") || r.Has("sensors"))
      r.FailMessage("actuators and sensors of the block are set by block.sensor (thesis A figures 6-1, 6-8)");
    return s;
  }
  JsonReader act = r.Required("actuators");
  for (size_t i = 0; i < act.ArraySize(); ++i) s.actuator_dofs.push_back((long)act.At(i).IntegerInRange(0, 1 << 30));
  if (s.actuator_dofs.empty()) act.Fail("at least one actuator dof");
  JsonReader sen = r.Required("sensors");
  for (size_t i = 0; i < sen.ArraySize(); ++i) {
    JsonReader e = sen.At(i);
    e.RejectUnknownKeys({"dof", "kind"});
    modal::ModalSensor ms;
    ms.dof = (long)e.Required("dof").IntegerInRange(0, 1 << 30);
    if (auto k = e.Optional("kind"))
      ms.kind = k->OneOf({"displacement", "velocity"}) == "velocity" ? modal::SensorKind::kVelocity
                                                                      : modal::SensorKind::kDisplacement;
    s.sensors.push_back(ms);
  }
  if (s.sensors.empty()) sen.Fail("at least one sensor");
  return s;
}

}  // namespace

StructuralModel ParseStructuralModel(const JsonReader& m) {
  StructuralModel s;
  s.type = m.Required("type").String();
  const std::vector<std::string> common = {"type", "modal", "input_names", "output_names", "description"};
  auto keys = [&](const char* own) {
    std::vector<std::string> k = common;
    k.push_back(own);
    return k;
  };
  if (s.type == "lumped") {
    m.RejectUnknownKeys(keys("network"));
    s.spec = structure::ParseLumped(m.Required("network"));
  } else if (s.type == "beam") {
    m.RejectUnknownKeys(keys("beam"));
    s.spec = structure::ParseBeam(m.Required("beam"));
  } else {
    m.RejectUnknownKeys(keys("block"));
    s.spec = structure::ParseBlockWithHole(m.Required("block"));
  }
  const bool block = s.type == "block_with_hole";
  JsonReader modal = m.Required("modal");
  s.modal = ParseModalSetup(modal, block);
  // Dof numbers are checked against the model's size now (cheap), so a bad dof fails at open.
  if (s.type == "lumped") {
    const auto& net = std::get<structure::LumpedNetwork>(s.spec);
    const long n = (long)net.masses.size();
    for (size_t i = 0; i < s.modal.actuator_dofs.size(); ++i)
      if (s.modal.actuator_dofs[i] >= n)
        modal.Required("actuators").At(i).Fail("a mass index in [0, " + std::to_string(n - 1) + "]");
    for (size_t i = 0; i < s.modal.sensors.size(); ++i)
      if (s.modal.sensors[i].dof >= n)
        modal.Required("sensors").At(i).Required("dof").Fail("a mass index in [0, " + std::to_string(n - 1) + "]");
  } else if (s.type == "beam") {
    const auto& beam = std::get<structure::BeamModel>(s.spec);
    const long n = 2L * beam.nodes();
    for (size_t i = 0; i < s.modal.actuator_dofs.size(); ++i)
      if (s.modal.actuator_dofs[i] >= n)
        modal.Required("actuators").At(i).Fail("a dof in [0, " + std::to_string(n - 1) + "] (2 per node: w, theta)");
    for (size_t i = 0; i < s.modal.sensors.size(); ++i)
      if (s.modal.sensors[i].dof >= n)
        modal.Required("sensors").At(i).Required("dof").Fail("a dof in [0, " + std::to_string(n - 1) + "] (2 per node: w, theta)");
  }
  return s;
}

long StructuralInputs(const StructuralModel& s) {
  return s.type == "block_with_hole" ? 1 : (long)s.modal.actuator_dofs.size();
}
long StructuralOutputs(const StructuralModel& s) {
  return s.type == "block_with_hole" ? 1 : (long)s.modal.sensors.size();
}

StructuralAnalysis AnalyzeStructure(const StructuralModel& s) {
  StructuralAnalysis a;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<long> act;
  std::vector<modal::ModalSensor> sensors = s.modal.sensors;
  if (s.type == "lumped") {
    structure::LumpedMatrices lm = structure::AssembleLumped(std::get<structure::LumpedNetwork>(s.spec));
    a.mass_kg = lm.total_mass;
    a.free_dofs = lm.M.rows();
    a.assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a.modes = modal::ComputeModes(lm.K, lm.M, s.modal.solver);
    act = s.modal.actuator_dofs;
  } else {
    structure::AssembledModel fe;
    modal::ModalOptions solver = s.modal.solver;
    if (s.type == "beam") {
      fe = structure::AssembleBeam(std::get<structure::BeamModel>(s.spec));
      for (size_t i = 0; i < s.modal.actuator_dofs.size(); ++i)
        act.push_back(FreeIndexOrThrow(fe.full_to_free, s.modal.actuator_dofs[i],
                                       "model.modal.actuators[" + std::to_string(i) + "]"));
      for (size_t i = 0; i < sensors.size(); ++i)
        sensors[i].dof = FreeIndexOrThrow(fe.full_to_free, sensors[i].dof,
                                          "model.modal.sensors[" + std::to_string(i) + "].dof");
    } else {
      structure::BlockWithHoleModel b = structure::BuildBlockWithHole(std::get<structure::BlockWithHoleSpec>(s.spec));
      // The grid's nested dissection: less fill than AMD (docs/validation_notes/block_with_hole.md).
      if (solver.ordering.empty()) solver.ordering = b.NestedDissectionOrdering();
      fe = std::move(b.fe);
      act = {b.actuator_dof};
      sensors = {modal::ModalSensor{b.sensor_dof, modal::SensorKind::kDisplacement}};
      a.block_solid = std::move(b.solid);
      a.block_actuator_node = b.actuator_node;
      a.block_sensor_node = b.sensor_node;
    }
    a.full_to_free = fe.full_to_free;
    a.mass_kg = fe.mass;
    a.free_dofs = fe.size();
    a.assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a.modes = modal::ComputeModes(fe.K, fe.M, solver);
  }
  if (!a.modes.ok()) return a;
  modal::ModalBasis basis = modal::BasisFromResult(a.modes);
  Eigen::VectorXd zeta = s.modal.damping.size() == 1
                             ? Eigen::VectorXd::Constant(basis.omega.size(), s.modal.damping[0])
                             : s.modal.damping;
  a.state_space = modal::BuildModalStateSpace(basis, zeta, modal::UnitForces(basis.modes.rows(), act), sensors);
  return a;
}

}  // namespace ew::io
