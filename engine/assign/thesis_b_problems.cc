#include "assign/thesis_b_problems.h"

#include <string>
#include <vector>

#include "structure/beam.h"
#include "structure/lumped.h"

namespace ew::assign {

namespace {

using Bounds = std::pair<double, double>;

SystemBuilder LumpedBase(const structure::LumpedNetwork& net) {
  const structure::LumpedMatrices m = structure::AssembleLumped(net);
  std::vector<std::string> names;
  for (const auto& mass : net.masses) names.push_back(mass.name);
  return SystemBuilder(m.M, m.K, names);
}

TargetSpec Target(std::string name, double hz, std::vector<EntrySpec> entries) {
  TargetSpec t;
  t.name = std::move(name);
  t.frequency_hz = hz;
  t.entries = std::move(entries);
  return t;
}

// Primary entries prescribed, `aux` auxiliary entries unknown in [−2, 2] (thesis B §3.4).
TargetSpec AuxTarget(std::string name, double hz, const std::vector<double>& primary, int aux) {
  std::vector<EntrySpec> e;
  for (double v : primary) e.push_back(EntrySpec::Prescribed(v));
  for (int a = 0; a < aux; ++a) e.push_back(EntrySpec::Unknown(-2, 2));
  return Target(std::move(name), hz, std::move(e));
}

}  // namespace

AssignmentSpec FiveDofPartial() {
  const structure::LumpedNetwork net = structure::ThesisBTable22();
  SystemBuilder b = LumpedBase(net);
  for (int i = 0; i < 5; ++i)  // the existing masses and ground springs are modified, not added
    b.AddMass("m" + std::to_string(i + 1), i, 0.0, Bounds{0, 1.08});
  for (int i = 0; i < 5; ++i) b.AddSpring("kg" + std::to_string(i + 1), i, SystemBuilder::kGround, 0.0, Bounds{0, 144.9e3});
  AssignmentSpec s = b.Build();
  const double m0[5] = {1.727, 5.123, 8.214, 2.609, 1.339};
  for (int i = 0; i < 5; ++i) {
    s.parameters[i].original = m0[i];
    s.parameters[5 + i].original = 94.26e3;
  }
  using E = EntrySpec;
  s.targets.push_back(Target("mode 1", 50.0,
                             {E::Prescribed(1.0), E::Unknown(-0.5455, -0.1818, kNoValue, {}, -0.3636),
                              E::Prescribed(0.0545), E::Unknown(-0.0364, -0.0182, kNoValue, {}, -0.0273),
                              E::Prescribed(-0.0455)}));
  s.targets.push_back(Target("mode 2", 60.0,
                             {E::Prescribed(0.0048), E::Unknown(-0.0190, -0.0019, kNoValue, {}, -0.0095),
                              E::Prescribed(0.0571), E::Unknown(-0.9524, -0.3810, kNoValue, {}, -0.7143),
                              E::Prescribed(1.0)}));
  return s;
}

Eigen::VectorXd FiveDofPrintedDesign() {
  Eigen::VectorXd x(10);
  x << 0.8829, 0.4977, 0.0013, 0.4784, 0.9841, 63.4018e3, 78.5887e3, 125.4621e3, 39.8018e3, 102.3471e3;
  return x;
}

Eigen::VectorXd FiveDofPrintedFullAssignment() {
  Eigen::VectorXd x(10);
  x << 1.0800, 0.1103, 0.9819, 0.0360, 1.0800, 80.3229e3, 62.5002e3, 144.9000e3, 0.0, 106.5498e3;
  return x;
}

AssignmentSpec Feeder() {
  // Two free–free beams of 8 elements of 0.25 m (consistent mass): dofs w_i = 2i, θ_i = 2i + 1.
  auto beam = [](double EJ, double rhoA) {
    structure::BeamModel m;
    for (int e = 0; e < 8; ++e) m.elements.push_back({0.25, rhoA, EJ});
    return m;
  };
  structure::BeamModel upper = beam(4.5e3, 12.7), lower = beam(4.5e4, 16.0);
  lower.springs.push_back({0, 50.0, 0.0});  // kf1, kf2 to the frame
  lower.springs.push_back({8, 50.0, 0.0});
  const structure::AssembledModel U = structure::AssembleBeam(upper), L = structure::AssembleBeam(lower);
  std::vector<std::string> names;
  for (int i = 0; i < 9; ++i) {
    names.push_back("zU" + std::to_string(i));
    names.push_back("thU" + std::to_string(i));
  }
  SystemBuilder b(Eigen::MatrixXd(U.M), Eigen::MatrixXd(U.K), names);
  const int l0 = b.AddComponent(Eigen::MatrixXd(L.M), Eigen::MatrixXd(L.K), "L");
  std::vector<int> cw;
  for (int a = 0; a < 3; ++a) cw.push_back(b.AddDof("zcw" + std::to_string(a + 1)));
  for (int a = 0; a < 3; ++a) b.AddMass("m" + std::to_string(a + 1), cw[a], 20.0, Bounds{0, 50});
  const int nodes[6] = {0, 1, 3, 5, 7, 8};  // x = 0, 0.25, 0.75, 1.25, 1.75, 2 m
  const double k0[6] = {8e3, 8e3, 40e3, 40e3, 8e3, 8e3};
  for (int s = 0; s < 6; ++s) {
    const Bounds bd = (s == 2 || s == 3) ? Bounds{-30e3, 200e3} : Bounds{-7e3, 200e3};
    b.AddSpring("k" + std::to_string(s + 1), 2 * nodes[s], l0 + 2 * nodes[s], k0[s], bd);
  }
  for (int a = 0; a < 3; ++a)  // actuators at x = 0.5, 1, 1.5 m (upper nodes 2, 4, 6)
    b.AddSpring("k" + std::to_string(a + 7), 2 * (2 + 2 * a), cw[a], 270e3, Bounds{-200e3, 200e3});
  AssignmentSpec s = b.Build();
  std::vector<EntrySpec> e;
  for (int i = 0; i < 9; ++i) {
    e.push_back(EntrySpec::Prescribed(1.0));
    e.push_back(EntrySpec::Unknown(-3, 3, 0.0));  // rotation: unknown, 0 in the cosine
  }
  for (int j = 0; j < 18; ++j) e.push_back(EntrySpec::Unknown(-3, 3));
  for (int a = 0; a < 3; ++a) e.push_back(EntrySpec::Unknown(-3, -1e-8, kNoValue, "zcw"));
  s.targets.push_back(Target("tray mode", 40.0, std::move(e)));
  return s;
}

Eigen::VectorXd FeederPrintedDesign() {
  Eigen::VectorXd x(12);
  x << 0.3070, 0.9649, 0.3070, 106.2e3, 187.5e3, 67.64e3, 67.64e3, 187.5e3, 106.2e3, -102.1e3, -96.62e3, -102.1e3;
  return x;
}

AssignmentSpec AuxiliaryExample1(bool regularized) {
  SystemBuilder b = LumpedBase(structure::ThesisBTable22());
  int d[4];
  for (int a = 0; a < 4; ++a) d[a] = b.AddDof("m" + std::to_string(a + 6));
  for (int a = 0; a < 4; ++a) b.AddMass("m" + std::to_string(a + 6), d[a], 0.0, Bounds{0, 8});
  const Bounds k{0, 50e3};
  b.AddSpring("k26", 1, d[0], 0.0, k);
  b.AddSpring("k46", 3, d[0], 0.0, k);
  b.AddSpring("k17", 0, d[1], 0.0, k);
  b.AddSpring("k67", d[0], d[1], 0.0, k);
  b.AddSpring("k18", 0, d[2], 0.0, k);
  b.AddSpring("k38", 2, d[2], 0.0, k);
  b.AddSpring("k39", 2, d[3], 0.0, k);
  b.AddSpring("k59", 4, d[3], 0.0, k);
  AssignmentSpec s = b.Build();
  LinearConstraintSpec total;
  total.name = "total added mass";
  for (int a = 0; a < 4; ++a) total.terms.push_back({a, -1, -1, 1.0});
  total.upper = 20.0;
  s.constraints.push_back(total);
  s.targets.push_back(AuxTarget("mode 1", 50.0, {1.0, -0.3636, 0.0545, -0.0273, -0.0455}, 4));
  s.targets.push_back(AuxTarget("mode 2", 60.0, {0.0048, -0.0095, 0.0571, -0.7143, 1.0}, 4));
  if (regularized) s.regularization = {1e9, {1, 6, 7}};  // m7, k17, k67
  return s;
}

Eigen::VectorXd AuxiliaryExample1PrintedDesign(bool regularized) {
  Eigen::VectorXd x(12);
  if (regularized)
    x << 1.5874, 0.0, 0.1331, 0.1765, 38.8636e3, 0.0, 0.0, 0.0, 26.2731e3, 0.0, 0.9090e3, 50e3;
  else
    x << 0.2658, 0.1994, 1.3873, 0.1865, 21.0401e3, 0.0, 44.9824e3, 4.6473e3, 0.0, 50e3, 2.8485e3, 50e3;
  return x;
}

AssignmentSpec AuxiliaryExample2() {
  SystemBuilder b = LumpedBase(structure::ThesisBTable34());
  int d[5];
  for (int a = 0; a < 5; ++a) d[a] = b.AddDof("m" + std::to_string(a + 6));
  for (int a = 0; a < 5; ++a) b.AddMass("m" + std::to_string(a + 6), d[a], 0.0, Bounds{0, 2});
  for (int a = 0; a < 5; ++a)
    b.AddSpring("k" + std::to_string(a + 1) + std::to_string(a + 6), a, d[a], 0.0, Bounds{0, 200e3});
  AssignmentSpec s = b.Build();
  s.targets.push_back(AuxTarget("mode 1", 39.0, {1.00, -0.55, 0.20, 0.0, 0.05}, 5));
  s.targets.push_back(AuxTarget("mode 2", 55.0, {0.0, 0.01, -0.10, 0.80, 1.00}, 5));
  return s;
}

Eigen::VectorXd AuxiliaryExample2PrintedDesign() {
  Eigen::VectorXd x(10);
  x << 0.9033, 1.0483, 2.0000, 1.2472, 0.2562, 107.8799e3, 200e3, 49.2394e3, 74.8915e3, 18.1657e3;
  return x;
}

Eigen::VectorXd AuxiliaryExample2Reference44() {
  Eigen::VectorXd x(10);
  x << 0.9044, 0.7336, 0.7187, 0.9962, 1.5344, 108.62e3, 93.94e3, 73.46e3, 61.78e3, 38.81e3;
  return x;
}

}  // namespace ew::assign
