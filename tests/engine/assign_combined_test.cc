// Thesis B chapter 3 with both kinds of modification at once (eq. (3.2)–(3.11)): the auxiliary
// subsystem of Example 1 (4 masses, 8 springs with a user-defined topology) coupled to the
// Table 3.1 system whose masses and ground springs are also modifiable (the bounds of §2.4.1),
// one total-mass constraint over primary and auxiliary masses, and the penalty of §3.4.1 on m7,
// k17, k67. The removal rule: a parameter driven to zero removes its spring, and a mass whose
// every connection is zero removes its dof, so the reported M stays positive definite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "assign/assignment_problem.h"
#include "assign/assignment_report.h"
#include "assign/homotopy_assign.h"
#include "structure/lumped.h"

namespace ew::assign {
namespace {

using Bounds = std::pair<double, double>;

struct Combined {
  AssignmentSpec spec;
  std::vector<int> aux_dofs;            // 5..8 (m6..m9)
  std::vector<std::vector<int>> links;  // parameters acting on each auxiliary dof
  std::vector<int> aux_mass;            // parameter of each auxiliary mass
};

Combined CombinedSpec() {
  const structure::LumpedNetwork net = structure::ThesisBTable22();
  const structure::LumpedMatrices lm = structure::AssembleLumped(net);
  std::vector<std::string> names;
  for (const auto& m : net.masses) names.push_back(m.name);
  SystemBuilder b(lm.M, lm.K, names);
  Combined c;
  for (int i = 0; i < 5; ++i) b.AddMass("dm" + std::to_string(i + 1), i, 0.0, Bounds{0, 1.08});
  for (int i = 0; i < 5; ++i) b.AddSpring("dkg" + std::to_string(i + 1), i, SystemBuilder::kGround, 0.0, Bounds{0, 144.9e3});
  for (int a = 0; a < 4; ++a) c.aux_dofs.push_back(b.AddDof("m" + std::to_string(a + 6)));
  for (int a = 0; a < 4; ++a) c.aux_mass.push_back(b.AddMass("m" + std::to_string(a + 6), c.aux_dofs[a], 0.0, Bounds{0, 8}));
  c.links.assign(4, {});
  const Bounds k{0, 50e3};
  const struct { const char* name; int i, j; } springs[8] = {{"k26", 1, 5}, {"k46", 3, 5}, {"k17", 0, 6}, {"k67", 5, 6},
                                                             {"k18", 0, 7}, {"k38", 2, 7}, {"k39", 2, 8}, {"k59", 4, 8}};
  for (const auto& sp : springs) {
    const int r = b.AddSpring(sp.name, sp.i, sp.j, 0.0, k);
    for (int a = 0; a < 4; ++a)
      if (sp.i == c.aux_dofs[a] || sp.j == c.aux_dofs[a]) c.links[a].push_back(r);
  }
  for (int a = 0; a < 4; ++a) c.links[a].push_back(c.aux_mass[a]);
  c.spec = b.Build();
  LinearConstraintSpec total;
  total.name = "total added mass (primary and auxiliary)";
  for (int r = 0; r < 5; ++r) total.terms.push_back({r, -1, -1, 1.0});
  for (int r : c.aux_mass) total.terms.push_back({r, -1, -1, 1.0});
  total.upper = 20.0;
  c.spec.constraints.push_back(total);
  // Example 1's targets: the primary entries prescribed (the full vectors of [9]), the auxiliary
  // entries unknown in [−2, 2].
  auto target = [](const char* name, double hz, std::vector<double> primary) {
    TargetSpec t;
    t.name = name;
    t.frequency_hz = hz;
    for (double v : primary) t.entries.push_back(EntrySpec::Prescribed(v));
    for (int a = 0; a < 4; ++a) t.entries.push_back(EntrySpec::Unknown(-2, 2));
    return t;
  };
  c.spec.targets.push_back(target("mode 1", 50.0, {1.0, -0.3636, 0.0545, -0.0273, -0.0455}));
  c.spec.targets.push_back(target("mode 2", 60.0, {0.0048, -0.0095, 0.0571, -0.7143, 1.0}));
  const int m7 = c.aux_mass[1];
  int k17 = -1, k67 = -1;
  for (size_t r = 0; r < c.spec.parameters.size(); ++r) {
    if (c.spec.parameters[r].name == "k17") k17 = static_cast<int>(r);
    if (c.spec.parameters[r].name == "k67") k67 = static_cast<int>(r);
  }
  c.spec.regularization = {1e9, {m7, k17, k67}};
  return c;
}

TEST(AssignCombined, PrimaryAndAuxiliaryModificationTogether) {
  const Combined c = CombinedSpec();
  const AssignmentSpec& s = c.spec;
  ASSERT_NO_THROW(s.Validate());
  ASSERT_EQ(s.dofs(), 9);
  ASSERT_EQ(s.parameters.size(), 22u);
  AssignOptions opt;
  const AssignOutcome o = SolveAssignment(s, opt);
  ASSERT_TRUE(o.ok()) << o.message;
  const AssignmentProblem p(s);
  const AssignmentReport rep = MakeReport(s, o.x, p.BoundsViolation(o.z));
  std::printf("combined: residual %.4g N^2, penalty %.4g, %.3f s; x =", o.residual, o.penalty, o.seconds);
  for (int r = 0; r < o.x.size(); ++r) std::printf(" %s %.4g", s.parameters[r].name.c_str(), o.x[r]);
  std::printf("\n");
  for (const MatchedPair& m : rep.after)
    std::printf("combined: %s %.5f Hz, cosine %.6f\n", m.target.c_str(), m.frequency_hz, m.cosine);
  // With the primary system modifiable as well, the residual falls far below Example 1's
  // (1.376e7 N² at best with the auxiliary subsystem alone, docs/validation_notes/
  // auxiliary_ex1.md): reached 1.04e4 N² from the default start, 50.0002 / 59.9999 Hz, cosines
  // 0.999999 / 1.000000 (5.39e4 N² with homotopy_tolerance = 1e-6). It does not reach zero: the complete vectors of [9] are prescribed on
  // all five primary dofs and the printed full assignment of [9] is not exact either (FINDINGS).
  EXPECT_LE(o.residual + o.penalty, 1e5);
  ASSERT_EQ(rep.after.size(), 2u);
  EXPECT_NEAR(rep.after[0].frequency_hz, 50.0, 1e-3);
  EXPECT_NEAR(rep.after[1].frequency_hz, 60.0, 1e-3);
  EXPECT_GE(rep.after[0].cosine, 0.99999);
  EXPECT_GE(rep.after[1].cosine, 0.99999);
  // Bounds and the total-mass row (eq. (3.3)), in kg and N/m.
  EXPECT_LE(rep.bounds_violation, 1e-6);
  for (size_t r = 0; r < s.parameters.size(); ++r) {
    EXPECT_GE(o.x[r], s.parameters[r].lower - 1e-6 * s.parameters[r].upper) << s.parameters[r].name;
    EXPECT_LE(o.x[r], s.parameters[r].upper * (1 + 1e-6)) << s.parameters[r].name;
  }
  double total = 0.0;
  for (int r = 0; r < 5; ++r) total += o.x[r];
  for (int r : c.aux_mass) total += o.x[r];
  EXPECT_LE(total, 20.0 + 1e-6);
  // The penalized m7, k17, k67 are driven to exactly zero (the snap of homotopy_assign.h).
  for (int r : s.regularization.parameters) EXPECT_EQ(o.x[r], 0.0) << s.parameters[r].name;
  // Removal rule on the report: an auxiliary dof is removed exactly when its mass and every
  // spring on it are zero; the remaining system has positive masses (M non-singular: one mode
  // per remaining dof, all finite and positive).
  std::vector<int> expect_removed;
  for (int a = 0; a < 4; ++a) {
    const bool all_zero = std::all_of(c.links[a].begin(), c.links[a].end(), [&](int r) { return o.x[r] == 0.0; });
    if (all_zero) expect_removed.push_back(c.aux_dofs[a]);
  }
  EXPECT_EQ(rep.modified.removed, expect_removed);
  EXPECT_TRUE(std::find(expect_removed.begin(), expect_removed.end(), c.aux_dofs[1]) != expect_removed.end())
      << "m7 and its springs k17, k67 are zero, so dof m7 is removed";
  EXPECT_TRUE(rep.modified.error.empty()) << rep.modified.error;
  EXPECT_TRUE(rep.modified.frequency_hz.allFinite());
  EXPECT_GT(rep.modified.frequency_hz.minCoeff(), 0.0);
  for (int j : rep.modified.removed) EXPECT_EQ(rep.modified.shapes.row(j).norm(), 0.0);
}

TEST(AssignCombined, RemovalRuleOnAHandMadeDesign) {
  // The printed full assignment of [9] on the primary system (Table 2.2), plus: m6 = 1 kg on
  // k26 = 10 kN/m (an active auxiliary subsystem), m7 and every spring on it zero (removed),
  // m8 zero but k18 = 5 kN/m (massless and connected: condensed statically, not removed), m9 and
  // its springs zero (removed). The report's M on the remaining dofs must be non-singular.
  const Combined c = CombinedSpec();
  const AssignmentSpec& s = c.spec;
  Vec x = Vec::Zero(static_cast<int>(s.parameters.size()));
  const double full[10] = {1.0800, 0.1103, 0.9819, 0.0360, 1.0800, 80.3229e3, 62.5002e3, 144.9000e3, 0.0, 106.5498e3};
  for (int r = 0; r < 10; ++r) x[r] = full[r];
  auto param = [&](const std::string& name) {
    for (size_t r = 0; r < s.parameters.size(); ++r)
      if (s.parameters[r].name == name) return static_cast<int>(r);
    return -1;
  };
  x[param("m6")] = 1.0;
  x[param("k26")] = 10e3;
  x[param("k18")] = 5e3;
  const AssignmentReport rep = MakeReport(s, x, 0.0);
  EXPECT_EQ(rep.modified.removed, (std::vector<int>{6, 8}));  // m7, m9
  ASSERT_TRUE(rep.modified.error.empty()) << rep.modified.error;
  // 9 dofs − 2 removed − 1 massless condensed = 6 modes, all finite and positive.
  EXPECT_EQ(rep.modified.frequency_hz.size(), 6);
  EXPECT_TRUE(rep.modified.frequency_hz.allFinite());
  EXPECT_GT(rep.modified.frequency_hz.minCoeff(), 0.0);
  // The report's full matrices keep all 9 dofs (the JSON tables): rows of removed dofs are zero.
  EXPECT_EQ(rep.M.rows(), 9);
  EXPECT_EQ(rep.M.row(6).norm() + rep.K.row(6).norm() + rep.M.row(8).norm() + rep.K.row(8).norm(), 0.0);
  // Both targets are still matched on the reduced system.
  EXPECT_EQ(rep.after.size(), 2u);
}

}  // namespace
}  // namespace ew::assign
