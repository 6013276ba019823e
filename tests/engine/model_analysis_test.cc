// The kept matrices of a structural analysis (model/structural_analysis.h): receptances from
// K, C, M against the modal state-space model, and K(x), M(x) from the parameter bases against a
// re-assembly at the changed values.
#include "model/structural_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/input_error.h"
#include "model/model_kind.h"
#include "structure/beam.h"
#include "structure/lumped.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew::model {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");
using Complex = std::complex<double>;

// C = M Φ diag(2 ζ_r ω_r) Φᵀ M: the viscous damping whose modal form is the ζ of the modal
// state-space model (Φ mass-normalized, all modes kept, so Φ⁻¹ = Φᵀ M).
SparseMatrix ModalDamping(const StructuralAnalysis& a, const Eigen::VectorXd& zeta) {
  const Eigen::MatrixXd M = Eigen::MatrixXd(a.matrices.M);
  const Eigen::MatrixXd& phi = a.modes.modes;
  const Eigen::VectorXd d = 2.0 * zeta.cwiseProduct(a.modes.omega);
  const Eigen::MatrixXd C = M * phi * d.asDiagonal() * phi.transpose() * M;
  return C.sparseView();
}

Eigen::VectorXd Zeta(const StructuralModel& s, long modes) {
  return s.modal.damping.size() == 1 ? Eigen::VectorXd::Constant(modes, s.modal.damping(0))
                                     : Eigen::VectorXd(s.modal.damping);
}

// G(jω) = C (jωI − A)⁻¹ B + D of the modal state-space model.
Eigen::MatrixXcd StateSpaceResponse(const lti::StateSpace& ss, double w) {
  const long n = ss.A.rows();
  const Eigen::MatrixXcd Z = Complex(0, w) * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<Complex>();
  return ss.C.cast<Complex>() * Z.partialPivLu().solve(ss.B.cast<Complex>()) + ss.D.cast<Complex>();
}

std::vector<long> SensorDofs(const StructuralAnalysis& a) {
  std::vector<long> out;
  for (const auto& s : a.sensors) out.push_back(s.dof);
  return out;
}

// The receptance H(jω) at the sensors × actuators equals the modal model's displacement
// response when every mode is kept and C is the modal damping of the state space.
void ExpectReceptanceMatchesStateSpace(const io::Project& p, const std::vector<double>& omegas) {
  const StructuralModel& s = *p.model.structure;
  const StructuralAnalysis& a = p.model.Analysis();
  ASSERT_TRUE(a.modes.ok()) << a.modes.message;
  ASSERT_EQ(a.modes.modes.cols(), a.free_dofs) << "the test needs every mode";
  const SparseMatrix C = ModalDamping(a, Zeta(s, a.free_dofs));
  for (double w : omegas) {
    const Eigen::MatrixXcd H =
        Receptance(a.matrices.K, C, a.matrices.M, Complex(0, w), SensorDofs(a), a.actuators);
    const Eigen::MatrixXcd G = StateSpaceResponse(a.state_space, w);
    ASSERT_EQ(H.rows(), G.rows());
    ASSERT_EQ(H.cols(), G.cols());
    EXPECT_LE((H - G).norm(), 1e-9 * G.norm()) << "omega = " << w << "\nH = " << H << "\nG = " << G;
  }
}

TEST(ModelAnalysis, KeepsTheAssembledMatricesOfALumpedNetwork) {
  const io::Project p = ew::LoadProjectFile(kExamples + "two_mass.json");
  ASSERT_EQ(p.model.kind, ModelKind::kLumped);
  const StructuralAnalysis& a = p.model.Analysis();
  const structure::LumpedMatrices lm =
      structure::AssembleLumped(std::get<structure::LumpedNetwork>(p.model.structure->spec));
  EXPECT_EQ(Eigen::MatrixXd(a.matrices.K), lm.K);
  EXPECT_EQ(Eigen::MatrixXd(a.matrices.M), lm.M);
  EXPECT_EQ(Eigen::MatrixXd(a.matrices.C), lm.C);  // no dampers: 2 × 2 zeros
  EXPECT_EQ(a.free_to_full, (std::vector<long>{0, 1}));
  EXPECT_EQ(a.full_to_free, (std::vector<long>{0, 1}));
  EXPECT_EQ(a.actuators, (std::vector<long>{0}));
  EXPECT_EQ(SensorDofs(a), (std::vector<long>{1}));
}

TEST(ModelAnalysis, TwoMassReceptanceEqualsTheModalModel) {
  // Rigid-body mode undamped, flexible mode ζ = 0.02 (two_mass.json); ω ≈ 42.7 rad/s flexible.
  const io::Project p = ew::LoadProjectFile(kExamples + "two_mass.json");
  ExpectReceptanceMatchesStateSpace(p, {0.3, 1.0, 10.0, 40.0, 42.7, 100.0, 1000.0});
}

TEST(ModelAnalysis, BeamReceptanceEqualsTheModalModel) {
  // Three clamped Hermite elements: 6 free dofs, 6 modes, ζ = 0.01 (cantilever_3el.json).
  const io::Project p = ew::LoadProjectFile(kExamples + "cantilever_3el.json");
  ASSERT_EQ(p.model.kind, ModelKind::kBeam);
  ExpectReceptanceMatchesStateSpace(p, {0.05, 0.19, 0.5, 1.2, 3.0, 10.0});
}

TEST(ModelAnalysis, UndampedReceptanceIsTheInverseOfTheDynamicStiffness) {
  const io::Project p = ew::LoadProjectFile(kExamples + "two_mass.json");
  const StructuralAnalysis& a = p.model.Analysis();
  const double w = 7.0;
  const Eigen::MatrixXd Z = Eigen::MatrixXd(a.matrices.K) - w * w * Eigen::MatrixXd(a.matrices.M);
  const Eigen::MatrixXcd H = a.Receptance(Complex(0, w), {0, 1}, {0, 1});
  EXPECT_LE((H.real() - Z.inverse()).norm(), 1e-12 * Z.inverse().norm());
  EXPECT_EQ(H.imag().norm(), 0.0);  // C = 0
}

TEST(ModelAnalysis, LumpedStiffnessAndMassFromTheBasesEqualAReassembly) {
  const io::Project p = ew::LoadProjectFile(kExamples + "two_mass.json");
  const StructuralModel& s = *p.model.structure;
  const StructuralAnalysis& a = p.model.Analysis();
  ASSERT_EQ(a.parameters.size(), 2u);  // m (masses) and k(m) (the spring)
  EXPECT_EQ(a.parameters[0].name, "m");
  EXPECT_EQ(a.parameters[1].name, "k");
  EXPECT_EQ(a.parameters[0].dK.size(), 0);
  EXPECT_EQ(a.parameters[1].dM.size(), 0);
  // At x0 the matrices as assembled.
  EXPECT_EQ(Eigen::MatrixXd(a.Stiffness(a.ParameterValues())), Eigen::MatrixXd(a.matrices.K));
  const auto& net = std::get<structure::LumpedNetwork>(s.spec);
  for (double m : {0.5, 0.8944, 1.0, 1.7}) {
    const Eigen::VectorXd x = ParameterValues(s, a, {{"m", m}});
    const structure::LumpedMatrices re = structure::AssembleLumped(net, {{"m", m}});
    EXPECT_LE((Eigen::MatrixXd(a.Stiffness(x)) - re.K).norm(), 1e-13 * re.K.norm()) << "m = " << m;
    EXPECT_LE((Eigen::MatrixXd(a.Mass(x)) - re.M).norm(), 1e-15 * re.M.norm()) << "m = " << m;
    EXPECT_LE((Eigen::MatrixXd(a.Damping(x)) - re.C).norm(), 0.0) << "m = " << m;
  }
  EXPECT_THROW(ParameterValues(s, a, {{"k", 900.0}}), InputError);  // derived: follows m
}

TEST(ModelAnalysis, LumpedDamperBasis) {
  structure::LumpedNetwork net = structure::TwoMassSystem(0.9, 3.0);  // c is a named parameter
  StructuralModel s;
  s.kind = ModelKind::kLumped;
  s.spec = net;
  s.modal.solver.num_modes = 2;
  s.modal.damping = Eigen::VectorXd::Zero(1);
  s.modal.actuator_dofs = {0};
  s.modal.sensors = {modal::ModalSensor{1, modal::SensorKind::kDisplacement}};
  const StructuralAnalysis a = AnalyzeStructure(s);
  const long c = a.FindParameter("c");
  ASSERT_GE(c, 0);
  Eigen::VectorXd x = a.ParameterValues();
  x(c) = 5.0;
  const structure::LumpedMatrices re = structure::AssembleLumped(net, {{"c", 5.0}});
  EXPECT_LE((Eigen::MatrixXd(a.Damping(x)) - re.C).norm(), 1e-15 * re.C.norm());
  EXPECT_LE((Eigen::MatrixXd(a.Stiffness(x)) - re.K).norm(), 1e-15 * re.K.norm());
}

TEST(ModelAnalysis, BeamStiffnessAndMassFromTheBasesEqualAReassembly) {
  const io::Project p = ew::LoadProjectFile(kExamples + "cantilever_3el.json");
  const StructuralModel& s = *p.model.structure;
  const StructuralAnalysis& a = p.model.Analysis();
  const auto& beam = std::get<structure::BeamModel>(s.spec);
  ASSERT_EQ(a.parameters.size(), 2 * beam.elements.size());
  const Eigen::VectorXd x =
      ParameterValues(s, a, {{"elements[1].EJ", 40.0}, {"elements[0].rhoA", 2.5}, {"elements[2].EJ", 13.0}});
  structure::BeamModel changed = beam;
  changed.elements[1].EJ = 40.0;
  changed.elements[0].rhoA = 2.5;
  changed.elements[2].EJ = 13.0;
  const structure::AssembledModel re = structure::AssembleBeam(changed);
  const Eigen::MatrixXd K = Eigen::MatrixXd(re.K), M = Eigen::MatrixXd(re.M);
  EXPECT_LE((Eigen::MatrixXd(a.Stiffness(x)) - K).norm(), 1e-13 * K.norm());
  EXPECT_LE((Eigen::MatrixXd(a.Mass(x)) - M).norm(), 1e-13 * M.norm());
  EXPECT_EQ(a.Damping(x).size(), 0);  // modal damping only
  EXPECT_THROW(ParameterValues(s, a, {{"elements[3].EJ", 1.0}}), InputError);
}

TEST(ModelAnalysis, ReceptanceRejectsDofsOutOfRange) {
  const io::Project p = ew::LoadProjectFile(kExamples + "two_mass.json");
  const StructuralAnalysis& a = p.model.Analysis();
  try {
    a.Receptance(Complex(0, 1), {2}, {0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "receptance: expected an output dof in [0, 1], got 2");
  }
}

TEST(ModelKind, NamesRoundTrip) {
  for (ModelKind k : {ModelKind::kStateSpace, ModelKind::kLumped, ModelKind::kBeam, ModelKind::kBlockWithHole,
                     ModelKind::kMechanism})
    EXPECT_EQ(ParseModelKind(ToString(k)), k);
  EXPECT_EQ(ParseModelKind("lumped "), std::nullopt);
  EXPECT_EQ(ModelKindNames(), (std::vector<std::string>{"statespace", "lumped", "beam", "block_with_hole", "mechanism"}));
}

}  // namespace
}  // namespace ew::model
