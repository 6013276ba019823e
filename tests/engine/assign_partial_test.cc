// Partial eigenvector assignment (thesis B ch. 2): the 5-dof problem of Tables 2.2–2.3, the
// printed designs rebuilt, the complete assignment beside it, the specification's refusals, and
// the scaled lifted formulation checked against the residual computed from the matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "assign/assignment_problem.h"
#include "assign/assignment_report.h"
#include "assign/homotopy_assign.h"
#include "assign/thesis_b_problems.h"
#include "core/input_error.h"

namespace ew::assign {
namespace {

// Checks x against the spec's bounds (SI) with a tolerance of 1e-6 of each bound's scale.
void ExpectWithinBounds(const AssignmentSpec& s, const Vec& x) {
  for (size_t r = 0; r < s.parameters.size(); ++r) {
    const double tol = 1e-6 * std::max(1.0, std::abs(s.parameters[r].upper));
    EXPECT_GE(x[r], s.parameters[r].lower - tol) << s.parameters[r].name;
    EXPECT_LE(x[r], s.parameters[r].upper + tol) << s.parameters[r].name;
  }
}

TEST(AssignPartial, LiftedResidualEqualsTheMatrixResidual) {
  // r0 + Jz z + Jw w with exact products is eq. (2.3): the optimizer's cost times ρ² equals the
  // residual formed from M + ΔM(x), K + ΔK(x) and u_h(y) at an arbitrary point.
  const AssignmentSpec s = FiveDofPartial();
  const AssignmentProblem p(s);
  EXPECT_EQ(p.nx(), 10);
  EXPECT_EQ(p.ny(), 4);
  EXPECT_EQ(p.terms().size(), 8u);  // Δm_j y and Δkg_j y for each unknown entry j ∈ {2, 4}
  Vec z = p.DefaultStart();
  for (int i = 0; i < z.size(); ++i) z[i] += 0.01 * (i + 1) * (i % 2 ? 1 : -1) * 0.3;
  const optim::Problem orig = p.Original();
  const double rho = p.residual_scale();
  EXPECT_NEAR(orig.EvalCost(z) * rho * rho, p.Residual(z), 1e-9 * p.Residual(z));
}

TEST(AssignPartial, FiveDofTables22And23) {
  const AssignmentSpec s = FiveDofPartial();
  const AssignOutcome o = SolveAssignment(s);
  ASSERT_TRUE(o.ok()) << o.message;
  const AssignmentProblem p(s);
  const AssignmentReport rep = MakeReport(s, o.x, p.BoundsViolation(o.z));
  // Exact partial assignment: 50.00 and 60.00 Hz, cosine 1.0000 on dofs 1, 3, 5 (Table 2.3).
  ASSERT_EQ(rep.after.size(), 2u);
  EXPECT_NEAR(rep.after[0].frequency_hz, 50.0, 5e-3);
  EXPECT_NEAR(rep.after[1].frequency_hz, 60.0, 5e-3);
  EXPECT_GT(rep.after[0].cosine, 0.99995);
  EXPECT_GT(rep.after[1].cosine, 0.99995);
  // All bounds held, the unknown entries in Table 2.3's intervals.
  EXPECT_LE(rep.bounds_violation, 1e-6);
  ExpectWithinBounds(s, o.x);
  // Residual in N² (Σ ‖r_h‖², α_h = 1); the thesis prints 5.834e-9 without units or weights.
  // Relative to ρ² (ρ = ω_2² max M, about 1.3e6 N): the scaled cost.
  EXPECT_LT(o.cost, 1e-10) << o.message;
  std::printf("5-dof partial: residual %.4g N^2 (scaled %.3g), %.4f / %.4f Hz, cos %.6f / %.6f, %d homotopy solves, %.3f s\n",
              o.residual, o.cost, rep.after[0].frequency_hz, rep.after[1].frequency_hz, rep.after[0].cosine,
              rep.after[1].cosine, o.homotopy_steps, o.seconds);
  EXPECT_GE(o.homotopy_steps, 11);
}

TEST(AssignPartial, FiveDofPrintedDesignRebuilt) {
  // Table 2.2's "Proposed method" column gives Table 2.3's 50.00 / 60.00 Hz and cosines 1.0000
  // (printed to 4 decimals: the modification's rounding moves the frequencies by < 0.01 Hz).
  const AssignmentSpec s = FiveDofPartial();
  const AssignmentReport rep = MakeReport(s, FiveDofPrintedDesign(), 0.0);
  EXPECT_NEAR(rep.after[0].frequency_hz, 50.00, 0.01);
  EXPECT_NEAR(rep.after[1].frequency_hz, 60.00, 0.01);
  EXPECT_GT(rep.after[0].cosine, 0.99995);
  EXPECT_GT(rep.after[1].cosine, 0.99995);
  ExpectWithinBounds(s, FiveDofPrintedDesign());
  // Its unassigned entries lie in Table 2.3's intervals (the printed entries −0.3443, −0.0208,
  // −0.0090, −0.6091 belong to another feasible point: only the bounds are tested).
  for (int h = 0; h < 2; ++h)
    for (int j : {1, 3}) {
      const EntrySpec& e = s.targets[h].entries[j];
      EXPECT_GE(rep.after[h].vector[j], e.lower - 1e-4) << h << "," << j;
      EXPECT_LE(rep.after[h].vector[j], e.upper + 1e-4) << h << "," << j;
    }
  // The original system (Table 3.3's "Original system" columns: 52.44, 64.36 Hz).
  EXPECT_NEAR(rep.before[0].frequency_hz, 52.44, 0.005);
  EXPECT_NEAR(rep.before[1].frequency_hz, 64.36, 0.005);
}

TEST(AssignPartial, CompleteAssignmentBesideIt) {
  // Every entry prescribed (the vectors of [9]): linear least squares, which misses the targets
  // because of the bounds (Table 2.3's "Full assignment [9]" column: 49.68 / 60.13 Hz, cosines
  // 0.9998 / 0.9990, which FINDINGS.md found not reproducible from the printed data).
  const AssignmentSpec partial = FiveDofPartial();
  const AssignmentSpec complete = partial.Completed();
  const AssignOutcome o = SolveAssignment(complete);
  ASSERT_TRUE(o.ok()) << o.message;
  EXPECT_EQ(o.homotopy_steps, 0);  // no bilinear term: one convex solve
  const AssignmentReport rep = MakeReport(partial, o.x, 0.0);
  ExpectWithinBounds(partial, o.x);
  const AssignOutcome po = SolveAssignment(partial);
  // The partial assignment reaches a residual far below the complete one's, and the frequency
  // errors of the complete one are not zero.
  EXPECT_GT(o.residual, 1e3 * std::max(po.residual, 1e-12));
  EXPECT_GT(std::abs(rep.after[0].error_hz) + std::abs(rep.after[1].error_hz), 0.01);
  // The printed [9] design rebuilt: what its frequencies and cosines really are.
  const AssignmentReport full9 = MakeReport(partial, FiveDofPrintedFullAssignment(), 0.0);
  EXPECT_GT(full9.after[0].cosine, 0.99);
  std::printf("complete: %.4f / %.4f Hz, cos %.5f / %.5f; printed [9] design: %.4f / %.4f Hz, cos %.5f / %.5f\n",
              rep.after[0].frequency_hz, rep.after[1].frequency_hz, rep.after[0].cosine, rep.after[1].cosine,
              full9.after[0].frequency_hz, full9.after[1].frequency_hz, full9.after[0].cosine, full9.after[1].cosine);
}

TEST(AssignPartial, FrequencyResponsePeaksAtTheAssignedFrequencies) {
  // Figure 2.2: |H_i,5| of the modified system peaks at 50 and 60 Hz, the original's do not.
  const AssignmentSpec s = FiveDofPartial();
  const AssignOutcome o = SolveAssignment(s);
  ASSERT_TRUE(o.ok()) << o.message;
  const Mat M = ModifiedMass(s, o.x), K = ModifiedStiffness(s, o.x);
  const Vec hz = Vec::LinSpaced(2001, 40.0, 70.0);  // 0.015 Hz apart
  const Mat H = FrequencyResponse(M, K, {4}, 4, hz, 1e-3), H0 = FrequencyResponse(s.M, s.K, {4}, 4, hz, 1e-3);
  ASSERT_TRUE(H.allFinite());
  auto peak_near = [&](const Mat& A, double f) {
    int best = 0;
    for (int k = 0; k < hz.size(); ++k)
      if (std::abs(hz[k] - f) < 2.0 && (std::abs(hz[best] - f) >= 2.0 || A(0, k) > A(0, best))) best = k;
    return hz[best];
  };
  EXPECT_NEAR(peak_near(H, 50.0), 50.0, 0.02);
  EXPECT_NEAR(peak_near(H, 60.0), 60.0, 0.02);
  EXPECT_GT(std::abs(peak_near(H0, 50.0) - 50.0), 1.0);  // the original misses the targets
  // A system with auxiliary dofs not (yet) connected: finite responses, zero on those dofs.
  const AssignmentSpec aux = AuxiliaryExample1(false);
  const Mat Ha = FrequencyResponse(aux.M, aux.K, {0, 5}, 4, hz, 1e-3);
  EXPECT_TRUE(Ha.allFinite());
  EXPECT_EQ(Ha.row(1).cwiseAbs().maxCoeff(), 0.0);
}

TEST(AssignPartial, InconsistentSpecificationsAreRefused) {
  const auto message = [](const AssignmentSpec& s) {
    try {
      s.Validate("settings");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  AssignmentSpec s = FiveDofPartial();
  EXPECT_EQ(message(s), "accepted");
  AssignmentSpec a = s;
  a.parameters[2].lower = 2.0;
  EXPECT_EQ(message(a), "settings.parameters[2].bounds: expected lower <= upper, got [2, 1.08]");
  a = s;
  a.parameters[5].dK = Eigen::MatrixXd::Zero(4, 4);
  EXPECT_EQ(message(a), "settings.parameters[5].dK: expected a 5 x 5 matrix, got 4 x 4");
  a = s;
  a.parameters[5].dK(0, 1) = 3.0;
  EXPECT_EQ(message(a), "settings.parameters[5].dK: expected a symmetric matrix, got an unsymmetric one");
  a = s;
  a.targets[1].entries.pop_back();
  EXPECT_EQ(message(a), "settings.targets[1].entries: expected 5 entries (one per dof), got 4");
  a = s;
  a.targets[0].entries[1].upper = -0.6;
  EXPECT_EQ(message(a), "settings.targets[0].entries[1].bounds: expected lower <= upper, got [-0.5455, -0.6]");
  a = s;
  for (int j : {0, 2, 4}) a.targets[0].entries[j].value = 0.0;
  EXPECT_EQ(message(a),
            "settings.targets[0].entries: expected at least one nonzero prescribed entry (otherwise u = 0 "
            "solves eq. (2.2)), got none");
  a = s;
  a.parameters[0].upper = optim::kInf;
  EXPECT_EQ(message(a),
            "settings.parameters[0].bounds: expected finite bounds [lower, upper] (the McCormick envelopes of "
            "eq. (2.6) need them), got [0, inf]");
}

// The default backend is SLSQP (in every build); Ipopt, natively, reaches the same assignment,
// slowly (its limited-memory Hessian on this degenerate least-squares problem: about 7 s with 3
// homotopy steps), so the test is not part of `make test`: run it with
// --gtest_also_run_disabled_tests --gtest_filter='AssignPartial.*Ipopt*'.
TEST(AssignPartial, DISABLED_IpoptReachesTheSameAssignment) {
#ifndef EIGENWORK_HAVE_IPOPT
  GTEST_SKIP() << "Ipopt is not in this build";
#endif
  const AssignmentSpec s = FiveDofPartial();
  AssignOptions opt;
  opt.solver = "Ipopt";
  opt.homotopy_steps = 3;
  const AssignOutcome o = SolveAssignment(s, opt);
  ASSERT_TRUE(o.ok()) << o.message;
  const AssignmentReport rep = MakeReport(s, o.x, 0.0);
  EXPECT_NEAR(rep.after[0].frequency_hz, 50.0, 0.01) << o.message;
  EXPECT_NEAR(rep.after[1].frequency_hz, 60.0, 0.01) << o.message;
  EXPECT_GT(rep.after[0].cosine, 0.9999);
  EXPECT_GT(rep.after[1].cosine, 0.9999);
}

// The plain local solve has no path over λ: it reports one point (λ = 1) per start, and a cancel
// from that report ends the whole run as cancelled even though an earlier start had a result.
TEST(AssignPartial, LocalSolveReportsEachStartAndCancels) {
  const AssignmentSpec spec = FiveDofPartial();
  AssignOptions o;
  o.method = AssignMethod::kLocal;
  o.starts = 3;
  std::vector<double> lambdas;
  o.on_step = [&](double lambda, double cost) {
    lambdas.push_back(lambda);
    EXPECT_TRUE(std::isfinite(cost));
    return true;
  };
  const AssignOutcome all = SolveAssignment(spec, o);
  ASSERT_TRUE(all.ok()) << all.message;
  EXPECT_EQ(lambdas, std::vector<double>(3, 1.0));

  int calls = 0;
  o.on_step = [&](double, double) { return ++calls < 2; };  // cancel at the second start
  const AssignOutcome cancelled = SolveAssignment(spec, o);
  EXPECT_EQ(cancelled.status, optim::SolveStatus::kCancelled);
  EXPECT_EQ(cancelled.best_start, 1);
  EXPECT_NE(cancelled.message.find("cancelled during start 2 of 3"), std::string::npos) << cancelled.message;
}

}  // namespace
}  // namespace ew::assign
