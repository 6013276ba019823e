#include "model/structural_model.h"

#include "modal/modal_json.h"
#include "structure/structure_json.h"

namespace ew::model {

namespace {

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
  JsonReader type = m.Required("type");
  s.kind = ReadModelKind(type);
  if (s.kind == ModelKind::kStateSpace) type.Fail("a structural model type (lumped, beam, block_with_hole, mechanism)");
  const std::vector<std::string> common = {"type", "modal", "input_names", "output_names", "description"};
  auto keys = [&](const char* own) {
    std::vector<std::string> k = common;
    k.push_back(own);
    return k;
  };
  if (s.kind == ModelKind::kLumped) {
    m.RejectUnknownKeys(keys("network"));
    s.spec = structure::ParseLumped(m.Required("network"));
  } else if (s.kind == ModelKind::kBeam) {
    m.RejectUnknownKeys(keys("beam"));
    s.spec = structure::ParseBeam(m.Required("beam"));
  } else if (s.kind == ModelKind::kMechanism) {
    m.RejectUnknownKeys(keys("mechanism"));
    s.spec = mechanism::ParseMechanism(m.Required("mechanism"));
  } else {
    m.RejectUnknownKeys(keys("block"));
    s.spec = structure::ParseBlockWithHole(m.Required("block"));
  }
  const bool block = s.kind == ModelKind::kBlockWithHole;
  JsonReader modal = m.Required("modal");
  if (s.kind == ModelKind::kMechanism && modal.Has("damping"))
    modal.Required("damping").FailMessage("a mechanism is damped by Rayleigh alpha, beta (model.mechanism.damping), not modal ratios");
  s.modal = ParseModalSetup(modal, block);
  // Dof numbers are checked against the model's size now (cheap), so a bad dof fails at open.
  if (s.kind == ModelKind::kLumped) {
    const auto& net = std::get<structure::LumpedNetwork>(s.spec);
    const long n = (long)net.masses.size();
    for (size_t i = 0; i < s.modal.actuator_dofs.size(); ++i)
      if (s.modal.actuator_dofs[i] >= n)
        modal.Required("actuators").At(i).Fail("a mass index in [0, " + std::to_string(n - 1) + "]");
    for (size_t i = 0; i < s.modal.sensors.size(); ++i)
      if (s.modal.sensors[i].dof >= n)
        modal.Required("sensors").At(i).Required("dof").Fail("a mass index in [0, " + std::to_string(n - 1) + "]");
  } else if (s.kind == ModelKind::kBeam) {
    const auto& beam = std::get<structure::BeamModel>(s.spec);
    const long n = 2L * beam.nodes();
    for (size_t i = 0; i < s.modal.actuator_dofs.size(); ++i)
      if (s.modal.actuator_dofs[i] >= n)
        modal.Required("actuators").At(i).Fail("a dof in [0, " + std::to_string(n - 1) + "] (2 per node: w, theta)");
    for (size_t i = 0; i < s.modal.sensors.size(); ++i)
      if (s.modal.sensors[i].dof >= n)
        modal.Required("sensors").At(i).Required("dof").Fail("a dof in [0, " + std::to_string(n - 1) + "] (2 per node: w, theta)");
  } else if (s.kind == ModelKind::kMechanism) {
    // Full dofs (mechanism/mechanism.h): nodal dofs, then q. Cheap to rebuild here (tiny meshes).
    const mechanism::LinearizedMechanism lin = mechanism::Linearize(std::get<mechanism::MechanismSpec>(s.spec));
    const long n = (long)lin.full_names.size();
    auto check = [&](const JsonReader& v, long d, bool sensor) {
      if (d >= n) v.Fail("a dof in [0, " + std::to_string(n - 1) + "] (" + lin.full_names.front() + " ... " + lin.full_names.back() + ")");
      if (sensor && lin.full_to_free[d] < 0) v.Fail("a model coordinate (not fixed or zeroed), not " + lin.full_names[d]);
      if (!sensor && lin.full_to_free[d] < 0 && lin.S.row(d).isZero(0.0)) v.Fail("a dof that moves, not " + lin.full_names[d]);
    };
    for (size_t i = 0; i < s.modal.actuator_dofs.size(); ++i)
      check(modal.Required("actuators").At(i), s.modal.actuator_dofs[i], false);
    for (size_t i = 0; i < s.modal.sensors.size(); ++i)
      check(modal.Required("sensors").At(i).Required("dof"), s.modal.sensors[i].dof, true);
  }
  return s;
}

long StructuralInputs(const StructuralModel& s) {
  return s.kind == ModelKind::kBlockWithHole ? 1 : (long)s.modal.actuator_dofs.size();
}
long StructuralOutputs(const StructuralModel& s) {
  return s.kind == ModelKind::kBlockWithHole ? 1 : (long)s.modal.sensors.size();
}

}  // namespace ew::model
