#include "model/structural_analysis.h"

#include <Eigen/SparseLU>
#include <chrono>
#include <numeric>

#include "core/input_error.h"
#include "mechanism/mechanism_parameters.h"

namespace ew::model {

namespace {

using Triplets = structure::Triplets;

// Full dof number -> free index of an assembled model, with the JSON path for messages.
long FreeIndexOrThrow(const std::vector<long>& full_to_free, long dof, const std::string& path) {
  if (dof < 0 || dof >= (long)full_to_free.size())
    throw InputError(path, "a dof number in [0, " + std::to_string(full_to_free.size() - 1) + "]",
                     std::to_string(dof));
  long f = full_to_free[dof];
  if (f < 0) throw InputError(path, "a dof that is not fixed by a support", "fixed dof " + std::to_string(dof));
  return f;
}

SparseMatrix FromTriplets(long n, const Triplets& t) {
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// A link of value v between masses i and j (or i and the ground) in K or C, as AssembleLumped
// adds it (thesis A eq. (3-13)).
void AddLink(Triplets& t, const structure::LumpedLink& link, double v) {
  t.emplace_back(link.i, link.i, v);
  if (link.j != structure::kGround) {
    t.emplace_back(link.j, link.j, v);
    t.emplace_back(link.i, link.j, -v);
    t.emplace_back(link.j, link.i, -v);
  }
}

// ΔK, ΔM, ΔC of every named parameter of a network: the springs, masses and dampers naming it,
// per unit value.
std::vector<ParameterBasis> LumpedBases(const structure::LumpedNetwork& net) {
  const std::map<std::string, double> values = structure::EvaluateParameters(net);
  const long n = (long)net.masses.size();
  std::vector<ParameterBasis> out;
  for (const auto& q : net.parameters) {
    Triplets k, m, c;
    for (long i = 0; i < n; ++i)
      if (net.masses[i].mass.parameter == q.name) m.emplace_back(i, i, 1.0);
    for (const auto& l : net.springs)
      if (l.value.parameter == q.name) AddLink(k, l, 1.0);
    for (const auto& l : net.dampers)
      if (l.value.parameter == q.name) AddLink(c, l, 1.0);
    ParameterBasis b;
    b.name = q.name;
    b.value = values.at(q.name);
    if (!k.empty()) b.dK = FromTriplets(n, k);
    if (!m.empty()) b.dM = FromTriplets(n, m);
    if (!c.empty()) b.dC = FromTriplets(n, c);
    out.push_back(std::move(b));
  }
  return out;
}

// Thesis B eq. (4.9): ΔM = M_e per unit ρA, ΔK = K_e per unit EJ of every element.
std::vector<ParameterBasis> BeamBases(const structure::BeamModel& beam) {
  const structure::BeamElementBasis e = structure::BeamElementMatrices(beam);
  std::vector<ParameterBasis> out;
  for (size_t i = 0; i < beam.elements.size(); ++i) {
    const std::string prefix = "elements[" + std::to_string(i) + "].";
    ParameterBasis rho{prefix + "rhoA", beam.elements[i].rhoA, {}, e.M[i].sparseView(), {}};
    ParameterBasis ej{prefix + "EJ", beam.elements[i].EJ, e.K[i].sparseView(), {}, {}};
    out.push_back(std::move(rho));
    out.push_back(std::move(ej));
  }
  return out;
}

// A + Σ_p (x_p − x0_p) dA_p over the parameters whose dA (member `which`) is not empty.
SparseMatrix Affine(const SparseMatrix& A, const std::vector<ParameterBasis>& bases,
                    SparseMatrix ParameterBasis::*which, const Eigen::VectorXd& x) {
  if (x.size() != (long)bases.size())
    throw InputError("parameters", std::to_string(bases.size()) + " parameter values",
                     std::to_string(x.size()));
  SparseMatrix out = A;
  for (size_t p = 0; p < bases.size(); ++p) {
    const SparseMatrix& d = bases[p].*which;
    const double dx = x((long)p) - bases[p].value;
    if (d.size() == 0 || dx == 0.0) continue;
    out += dx * d;
  }
  return out;
}

}  // namespace

long StructuralAnalysis::FindParameter(const std::string& name) const {
  for (size_t p = 0; p < parameters.size(); ++p)
    if (parameters[p].name == name) return (long)p;
  return -1;
}

Eigen::VectorXd StructuralAnalysis::ParameterValues() const {
  Eigen::VectorXd x((long)parameters.size());
  for (size_t p = 0; p < parameters.size(); ++p) x((long)p) = parameters[p].value;
  return x;
}

SparseMatrix StructuralAnalysis::Stiffness(const Eigen::VectorXd& x) const {
  return Affine(matrices.K, parameters, &ParameterBasis::dK, x);
}
SparseMatrix StructuralAnalysis::Mass(const Eigen::VectorXd& x) const {
  return Affine(matrices.M, parameters, &ParameterBasis::dM, x);
}
SparseMatrix StructuralAnalysis::Damping(const Eigen::VectorXd& x) const {
  if (matrices.C.size() == 0) return {};
  return Affine(matrices.C, parameters, &ParameterBasis::dC, x);
}

Eigen::MatrixXcd StructuralAnalysis::Receptance(std::complex<double> s, const std::vector<long>& outputs,
                                                const std::vector<long>& inputs) const {
  return model::Receptance(matrices.K, matrices.C, matrices.M, s, outputs, inputs);
}

Eigen::VectorXd ParameterValues(const StructuralModel& s, const StructuralAnalysis& a,
                                const std::map<std::string, double>& overrides) {
  Eigen::VectorXd x = a.ParameterValues();
  if (s.kind == ModelKind::kLumped) {
    const std::map<std::string, double> v =
        structure::EvaluateParameters(std::get<structure::LumpedNetwork>(s.spec), overrides);
    for (size_t p = 0; p < a.parameters.size(); ++p) x((long)p) = v.at(a.parameters[p].name);
    return x;
  }
  for (const auto& [name, value] : overrides) {
    const long p = a.FindParameter(name);
    if (p < 0) throw InputError("parameters", "a parameter of the model", "\"" + name + "\"");
    x(p) = value;
  }
  return x;
}

Eigen::MatrixXcd Receptance(const SparseMatrix& K, const SparseMatrix& C, const SparseMatrix& M,
                            std::complex<double> s, const std::vector<long>& outputs,
                            const std::vector<long>& inputs) {
  const long n = K.rows();
  for (long d : outputs)
    if (d < 0 || d >= n) throw InputError("receptance", "an output dof in [0, " + std::to_string(n - 1) + "]", std::to_string(d));
  for (long d : inputs)
    if (d < 0 || d >= n) throw InputError("receptance", "an input dof in [0, " + std::to_string(n - 1) + "]", std::to_string(d));
  using ComplexSparse = Eigen::SparseMatrix<std::complex<double>>;
  ComplexSparse Z = K.cast<std::complex<double>>() + (s * s) * M.cast<std::complex<double>>();
  if (C.size() != 0) Z += s * C.cast<std::complex<double>>();
  Z.makeCompressed();
  Eigen::SparseLU<ComplexSparse, Eigen::COLAMDOrdering<int>> lu(Z);
  if (lu.info() != Eigen::Success)
    throw InputError("receptance", "K + sC + s²M is singular at s = (" + std::to_string(s.real()) + ", " +
                                       std::to_string(s.imag()) + ")");
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, (long)inputs.size());
  for (size_t j = 0; j < inputs.size(); ++j) rhs(inputs[j], (long)j) = 1.0;
  const Eigen::MatrixXcd x = lu.solve(rhs);
  Eigen::MatrixXcd H((long)outputs.size(), (long)inputs.size());
  for (size_t i = 0; i < outputs.size(); ++i) H.row((long)i) = x.row(outputs[i]);
  return H;
}

StructuralAnalysis AnalyzeStructure(const StructuralModel& s) {
  StructuralAnalysis a;
  a.kind = s.kind;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<modal::ModalSensor> sensors = s.modal.sensors;
  modal::ModalOptions solver = s.modal.solver;
  if (s.kind == ModelKind::kMechanism) {
    auto lin = std::make_shared<mechanism::LinearizedMechanism>(
        mechanism::Linearize(std::get<mechanism::MechanismSpec>(s.spec)));
    a.mass_kg = lin->total_mass;
    a.free_dofs = lin->size();
    a.matrices.K = lin->K.sparseView();
    a.matrices.M = lin->M.sparseView();
    a.matrices.C = lin->C.sparseView();
    a.full_to_free = lin->full_to_free;
    a.free_to_full = lin->free_to_full;
    for (size_t i = 0; i < sensors.size(); ++i) sensors[i].dof = lin->full_to_free[sensors[i].dof];
    a.actuators.clear();
    for (long d : s.modal.actuator_dofs) a.actuators.push_back(lin->full_to_free[d]);  // −1: a zeroed dof
    a.assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a.modes = modal::ComputeModes(lin->K, lin->M, solver);
    a.poles = lin->Poles();
    a.sensors = sensors;
    const long n = lin->size();
    const Eigen::MatrixXd L = lin->InputMatrix(s.modal.actuator_dofs);
    const auto lu = lin->M.lu();
    a.state_space.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    a.state_space.A.topRightCorner(n, n).setIdentity();
    a.state_space.A.bottomLeftCorner(n, n) = -lu.solve(lin->K);
    a.state_space.A.bottomRightCorner(n, n) = -lu.solve(lin->C);
    a.state_space.B = Eigen::MatrixXd::Zero(2 * n, L.cols());
    a.state_space.B.bottomRows(n) = lu.solve(L);
    a.state_space.C = Eigen::MatrixXd::Zero((long)sensors.size(), 2 * n);
    for (size_t i = 0; i < sensors.size(); ++i)
      a.state_space.C((long)i, sensors[i].dof + (sensors[i].kind == modal::SensorKind::kVelocity ? n : 0)) = 1.0;
    a.state_space.D = Eigen::MatrixXd::Zero((long)sensors.size(), L.cols());
    for (auto& d : mechanism::ParameterDerivatives(std::get<mechanism::MechanismSpec>(s.spec)))
      a.parameters.push_back({d.name, d.value, d.dK.sparseView(), d.dM.sparseView(), d.dC.sparseView()});
    a.mechanism = std::move(lin);
    return a;
  }
  if (s.kind == ModelKind::kLumped) {
    const auto& net = std::get<structure::LumpedNetwork>(s.spec);
    structure::LumpedMatrices lm = structure::AssembleLumped(net);
    a.mass_kg = lm.total_mass;
    a.free_dofs = lm.M.rows();
    a.matrices.K = lm.K.sparseView();
    a.matrices.M = lm.M.sparseView();
    a.matrices.C = lm.C.sparseView();
    a.full_to_free.resize(a.free_dofs);
    std::iota(a.full_to_free.begin(), a.full_to_free.end(), 0L);
    a.free_to_full = a.full_to_free;
    a.actuators = s.modal.actuator_dofs;
    a.parameters = LumpedBases(net);
    a.assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a.modes = modal::ComputeModes(lm.K, lm.M, solver);
  } else {
    structure::AssembledModel fe;
    if (s.kind == ModelKind::kBeam) {
      const auto& beam = std::get<structure::BeamModel>(s.spec);
      fe = structure::AssembleBeam(beam);
      for (size_t i = 0; i < s.modal.actuator_dofs.size(); ++i)
        a.actuators.push_back(FreeIndexOrThrow(fe.full_to_free, s.modal.actuator_dofs[i],
                                               "model.modal.actuators[" + std::to_string(i) + "]"));
      for (size_t i = 0; i < sensors.size(); ++i)
        sensors[i].dof = FreeIndexOrThrow(fe.full_to_free, sensors[i].dof,
                                          "model.modal.sensors[" + std::to_string(i) + "].dof");
      a.parameters = BeamBases(beam);
    } else {
      structure::BlockWithHoleModel b = structure::BuildBlockWithHole(std::get<structure::BlockWithHoleSpec>(s.spec));
      // The grid's nested dissection: less fill than AMD (docs/validation_notes/block_with_hole.md).
      if (solver.ordering.empty()) solver.ordering = b.NestedDissectionOrdering();
      fe = std::move(b.fe);
      a.actuators = {b.actuator_dof};
      sensors = {modal::ModalSensor{b.sensor_dof, modal::SensorKind::kDisplacement}};
      a.block_solid = std::move(b.solid);
      a.block_actuator_node = b.actuator_node;
      a.block_sensor_node = b.sensor_node;
    }
    a.mass_kg = fe.mass;
    a.free_dofs = fe.size();
    a.full_to_free = std::move(fe.full_to_free);
    a.free_to_full = std::move(fe.free_dofs);
    a.matrices.K.swap(fe.K);
    a.matrices.M.swap(fe.M);
    a.assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a.modes = modal::ComputeModes(a.matrices.K, a.matrices.M, solver);
  }
  a.sensors = sensors;
  if (!a.modes.ok()) return a;
  modal::ModalBasis basis = modal::BasisFromResult(a.modes);
  Eigen::VectorXd zeta = s.modal.damping.size() == 1
                             ? Eigen::VectorXd::Constant(basis.omega.size(), s.modal.damping[0])
                             : s.modal.damping;
  a.state_space = modal::BuildModalStateSpace(basis, zeta, modal::UnitForces(basis.modes.rows(), a.actuators), sensors);
  return a;
}

}  // namespace ew::model
