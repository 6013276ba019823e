// Thesis B §2.4.2 (the vibratory feeder, Table 2.4) and chapter 3 (auxiliary subsystems,
// Tables 3.2–3.6): the printed designs rebuilt, what the solver reaches, and the homotopy
// against a plain local solve from the same starts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "assign/assignment_problem.h"
#include "assign/assignment_report.h"
#include "assign/homotopy_assign.h"
#include "assign/thesis_b_problems.h"
#include "optim/multi_start.h"

namespace ew::assign {
namespace {

void ExpectWithinBounds(const AssignmentSpec& s, const Vec& x) {
  for (size_t r = 0; r < s.parameters.size(); ++r) {
    const double tol = 1e-6 * std::max(1.0, std::abs(s.parameters[r].upper));
    EXPECT_GE(x[r], s.parameters[r].lower - tol) << s.parameters[r].name;
    EXPECT_LE(x[r], s.parameters[r].upper + tol) << s.parameters[r].name;
  }
}

// The cost (2.3) of a printed design x with its best unknown entries (x fixed, y solved).
double PrintedCost(AssignmentSpec s, const Vec& x) {
  for (size_t r = 0; r < s.parameters.size(); ++r) s.parameters[r].lower = s.parameters[r].upper = x[r];
  for (size_t r = 0; r < s.parameters.size(); ++r) if (s.parameters[r].upper == 0.0) s.regularization.parameters.erase(
      std::remove(s.regularization.parameters.begin(), s.regularization.parameters.end(), (int)r), s.regularization.parameters.end());
  const AssignOutcome o = SolveAssignment(s);
  return o.residual + o.penalty;
}

void Print(const char* what, const AssignmentReport& rep) {
  for (const MatchedPair& m : rep.after)
    std::printf("%s: %s %.4f Hz (error %+.4f), cosine %.5f\n", what, m.target.c_str(), m.frequency_hz,
                m.error_hz, m.cosine);
}

TEST(AssignFeeder, OriginalSystemHasTheTable24Mode) {
  // FINDINGS.md: built as in thesis_b_problems.h the unmodified feeder has a mode near 40 Hz
  // whose cosine on the 18 upper-beam entries is 0.2395 (§2.4.2: 40.135 Hz).
  const AssignmentSpec s = Feeder();
  ASSERT_EQ(s.dofs(), 39);
  const Modes m = SolveModes(s.M, s.K);
  int near = 0;
  for (int k = 0; k < m.frequency_hz.size(); ++k)
    if (std::abs(m.frequency_hz[k] - 40.0) < std::abs(m.frequency_hz[near] - 40.0)) near = k;
  std::printf("feeder original: %.4f Hz, cosine %.4f\n", m.frequency_hz[near],
              DesiredCosine(s.targets[0], m.shapes.col(near)));
  EXPECT_NEAR(m.frequency_hz[near], 40.135, 0.01);
  EXPECT_NEAR(DesiredCosine(s.targets[0], m.shapes.col(near)), 0.2395, 5e-4);
}

TEST(AssignFeeder, PrintedDesignRebuilt) {
  // Table 2.4's "Optimal values" give 40.00 Hz and cosine 0.9995 (printed to 4 digits).
  const AssignmentSpec s = Feeder();
  const AssignmentReport rep = MakeReport(s, FeederPrintedDesign(), 0.0);
  Print("feeder printed", rep);
  EXPECT_NEAR(rep.after[0].frequency_hz, 40.00, 0.005);
  EXPECT_NEAR(rep.after[0].cosine, 0.9995, 2e-4);
  ExpectWithinBounds(s, FeederPrintedDesign());
}

TEST(AssignFeeder, Table24Assigned) {
  const AssignmentSpec s = Feeder();
  const AssignOutcome o = SolveAssignment(s);
  ASSERT_TRUE(o.ok()) << o.message;
  const AssignmentProblem p(s);
  const AssignmentReport rep = MakeReport(s, o.x, p.BoundsViolation(o.z));
  Print("feeder solved", rep);
  std::printf("feeder: residual %.4g N^2, scaled %.3g, %d solves, %.3f s\n", o.residual, o.cost, o.solves, o.seconds);
  EXPECT_NEAR(rep.after[0].frequency_hz, 40.000, 5e-4);
  EXPECT_GE(rep.after[0].cosine, 0.999);
  EXPECT_LE(rep.bounds_violation, 1e-6);
}

TEST(AssignAuxiliary, Example1PrintedDesignsRebuilt) {
  // Table 3.3: without regularization 50.00 / 60.27 Hz, cosines 0.9999 / 1.0000; with it
  // 49.98 / 60.17 Hz, 0.9998 / 0.9999 (m7, k17, k67 = 0: dof 7 is removed).
  for (bool reg : {false, true}) {
    const AssignmentSpec s = AuxiliaryExample1(reg);
    const AssignmentReport rep = MakeReport(s, AuxiliaryExample1PrintedDesign(reg), 0.0);
    Print(reg ? "ex1 printed (regularized)" : "ex1 printed", rep);
    std::printf("ex1 printed cost %.4g\n", PrintedCost(s, AuxiliaryExample1PrintedDesign(reg)));
    EXPECT_NEAR(rep.after[0].frequency_hz, reg ? 49.98 : 50.00, 0.01);
    EXPECT_NEAR(rep.after[1].frequency_hz, reg ? 60.17 : 60.27, 0.01);
    EXPECT_NEAR(rep.after[0].cosine, reg ? 0.9998 : 0.9999, 1e-4);
    EXPECT_NEAR(rep.after[1].cosine, reg ? 0.9999 : 1.0000, 1e-4);
    EXPECT_EQ(rep.modified.removed.size(), reg ? 1u : 0u);
    // The original system: 52.44 / 64.36 Hz, cosines 0.9930 / 0.9871 (Table 3.3).
    EXPECT_NEAR(rep.before[0].frequency_hz, 52.44, 0.005);
    EXPECT_NEAR(rep.before[1].frequency_hz, 64.36, 0.005);
    EXPECT_NEAR(rep.before[0].cosine, 0.9930, 1e-4);
    EXPECT_NEAR(rep.before[1].cosine, 0.9871, 1e-4);
  }
}

TEST(AssignAuxiliary, Example1AgainstThePrintedDesigns) {
  // The weights α are not stated, so the exact modifications are not a target (FINDINGS.md):
  // with α = 1 the solver must reach a cost (2.3) at least as low as the printed design's (its
  // unknown entries solved for), and frequency errors and cosines at the level of Table 3.3.
  // Without regularization the default start ends at 1.511e7 N² (printed design: 1.441e7); the
  // third start of seed 1 reaches 1.376e7, so 3 starts (docs/validation.md: 20 starts).
  for (bool reg : {false, true}) {
    const AssignmentSpec s = AuxiliaryExample1(reg);
    AssignOptions opt;
    opt.starts = reg ? 1 : 3;
    const AssignOutcome o = SolveAssignment(s, opt);
    ASSERT_TRUE(o.ok()) << o.message;
    const AssignmentProblem p(s);
    const AssignmentReport rep = MakeReport(s, o.x, p.BoundsViolation(o.z));
    Print(reg ? "ex1 solved (regularized)" : "ex1 solved", rep);
    std::printf("ex1: residual %.4g N^2, penalty %.4g, %.3f s\n", o.residual, o.penalty, o.seconds);
    const double printed = PrintedCost(s, AuxiliaryExample1PrintedDesign(reg));
    EXPECT_LE(o.residual + o.penalty, printed * (1 + 1e-3));
    // Table 3.3: |errors| 0.00 / 0.27 Hz and cosines 0.9999 / 1.0000 without regularization;
    // with it 0.02 / 0.17 Hz and 0.9998 / 0.9999. Reached: 0.004 / 0.16 Hz, 0.99993 / 0.99992;
    // regularized 0.022 / 0.167 Hz (the printed design rebuilt: 0.021 / 0.167), 0.99982 / 0.99992.
    EXPECT_LE(std::abs(rep.after[0].error_hz), reg ? 0.025 : 0.005);
    EXPECT_LE(std::abs(rep.after[1].error_hz), reg ? 0.17 : 0.27);
    EXPECT_GE(rep.after[0].cosine, reg ? 0.99975 : 0.99985);
    EXPECT_GE(rep.after[1].cosine, 0.99985);
    EXPECT_LE(rep.bounds_violation, 1e-6);
    // Regularized: m7, k17, k67 driven to zero, which removes dof m7 (every connection ~0).
    // The solver leaves them at 9e-5 kg, 18 N/m and 0 (within 4e-4 of their ranges); the snap
    // sets them to 0 at no cost, so they are exactly zero and dof m7 is removed.
    if (reg) {
      for (int r : {1, 6, 7}) EXPECT_EQ(o.x[r], 0.0) << s.parameters[r].name;
      EXPECT_EQ(rep.modified.removed, std::vector<int>{6});
    }
  }
}

TEST(AssignAuxiliary, Example2PrintedDesignRebuilt) {
  // Table 3.6: proposed 39.03 / 54.96 Hz, cosines 0.9979 / 1.0000; [44] 39.00 / 55.01 Hz,
  // 0.9955 / 0.9910 (FINDINGS.md: the [44] column rebuilds only roughly).
  const AssignmentSpec s = AuxiliaryExample2();
  const AssignmentReport rep = MakeReport(s, AuxiliaryExample2PrintedDesign(), 0.0);
  Print("ex2 printed", rep);
  std::printf("ex2 printed cost %.4g\n", PrintedCost(s, AuxiliaryExample2PrintedDesign()));
  EXPECT_NEAR(rep.after[0].frequency_hz, 39.03, 0.01);
  EXPECT_NEAR(rep.after[1].frequency_hz, 54.96, 0.01);
  EXPECT_NEAR(rep.after[0].cosine, 0.9979, 2e-4);
  EXPECT_NEAR(rep.after[1].cosine, 1.0000, 2e-4);
  const AssignmentReport ref = MakeReport(s, AuxiliaryExample2Reference44(), 0.0);
  Print("ex2 [44]", ref);
}

TEST(AssignAuxiliary, Example2AgainstThePrintedDesign) {
  const AssignmentSpec s = AuxiliaryExample2();
  const AssignOutcome o = SolveAssignment(s);
  ASSERT_TRUE(o.ok()) << o.message;
  const AssignmentProblem p(s);
  const AssignmentReport rep = MakeReport(s, o.x, p.BoundsViolation(o.z));
  Print("ex2 solved", rep);
  std::printf("ex2: residual %.4g N^2, %.3f s; x =", o.residual, o.seconds);
  for (int r = 0; r < o.x.size(); ++r) std::printf(" %.4g", o.x[r]);
  std::printf("\n");
  // With α = 1 the solver's point has less than half the printed design's cost (3.48e7 against
  // 7.58e7 N²) but a larger first frequency error (0.096 Hz against 0.034) and cosine 0.9971
  // against 0.9979: the thesis weighed the eigenpairs differently (α not stated). Asserted: the
  // cost, and the errors and cosines at the level reached (docs/validation.md).
  EXPECT_LE(o.residual, PrintedCost(s, AuxiliaryExample2PrintedDesign()));
  EXPECT_LE(std::abs(rep.after[0].error_hz), 0.1);
  EXPECT_LE(std::abs(rep.after[1].error_hz), 0.05);
  EXPECT_GE(rep.after[0].cosine, 0.997);
  EXPECT_GE(rep.after[1].cosine, 0.9999);
  EXPECT_LE(rep.bounds_violation, 1e-6);
}

}  // namespace
}  // namespace ew::assign

namespace ew::assign {
namespace {

// The thesis's central claim (§2.3.1: homotopy boosts the attainment of the global optimum),
// measured from the same starts (seed 1). Found over 20 starts (assign_success_rate_*.json,
// docs/validation_notes): on the 5-dof problem, which has exact solutions, the plain local solve
// succeeds from 20 of 20 starts and the homotopy from 18; on Example 2 the homotopy from 16 and
// the local solve from 3. Here the first 6 starts of each.
struct Rates {
  int homotopy = 0, local = 0;
};
Rates SuccessRates(const AssignmentSpec& s, int starts, double limit) {
  const AssignmentProblem p(s);
  optim::MultiStartOptions mo;
  mo.starts = starts;
  Rates r;
  for (const Vec& z0 : optim::SampleStarts(p.base(), p.DefaultStart(), mo)) {
    AssignOptions o;
    const AssignOutcome h = SolveFrom(p, z0, o);
    o.method = AssignMethod::kLocal;
    const AssignOutcome l = SolveFrom(p, z0, o);
    r.homotopy += h.ok() && h.residual <= limit;
    r.local += l.ok() && l.residual <= limit;
  }
  return r;
}

TEST(AssignHomotopy, SuccessRateAgainstAPlainLocalSolve) {
  const Rates five = SuccessRates(FiveDofPartial(), 6, 1e-3);
  const Rates ex2 = SuccessRates(AuxiliaryExample2(), 6, 3.49e7);
  std::printf("success of 6 starts: 5-dof homotopy %d, local %d; example 2 homotopy %d, local %d\n", five.homotopy,
              five.local, ex2.homotopy, ex2.local);
  EXPECT_GE(five.homotopy, 5);
  EXPECT_GE(five.local, 5);
  EXPECT_GE(ex2.homotopy, 4);
  EXPECT_GT(ex2.homotopy, ex2.local);
}

}  // namespace
}  // namespace ew::assign
