// Every backend runs every reference problem it supports (engine/optim/reference_problems.h); the ones it does not
// support must say why.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "optim/csdp_solver.h"
#include "optim/ipopt_solver.h"
#include "optim/nlopt_solver.h"
#include "optim/reference_problems.h"

namespace ew::optim {
namespace {

// Accuracy each backend is held to on the fixtures. Gradient-based and interior-point methods
// converge to the optimality tolerance (1e-8) and reach the published digits; COBYLA builds
// linear models from function values only and stops at trust radius ~tolerance, so it is held
// to 1e-5 relative in cost and 1e-3 in x.
struct Accuracy {
  double cost_rel;
  double x_abs;
};
Accuracy AccuracyOf(const Solver& s) {
  if (s.name() == "NLopt COBYLA") return {1e-5, 1e-3};
  return {1e-6, 1e-4};
}

SolveOptions FixtureOptions() {
  SolveOptions o;
  o.max_iterations = 20000;  // NLopt counts evaluations; COBYLA needs thousands on Rosenbrock
  return o;
}

class BackendFixtureTest : public ::testing::TestWithParam<int> {};

TEST_P(BackendFixtureTest, SolvesEveryFixtureItSupports) {
  const auto solvers = AllSolvers();
  const Solver& solver = *solvers[GetParam()];
  if (!solver.available()) {
    EXPECT_FALSE(solver.Supports(fixtures::Hs071().problem));
    GTEST_SKIP() << solver.name() << " is not compiled into this build";
  }
  int solved_fixtures = 0;
  for (const fixtures::Reference& ref : fixtures::All()) {
    SCOPED_TRACE(solver.name() + " on " + ref.name + " (" + ref.source + ")");
    const Support support = solver.Supports(ref.problem);
    if (!support) {
      EXPECT_FALSE(support.explanation.empty());
      const Result r = solver.Solve(ref.problem, ref.x0, FixtureOptions());
      EXPECT_EQ(r.status, SolveStatus::kInvalidInput);
      EXPECT_EQ(r.backend_message, support.explanation);
      continue;
    }
    ++solved_fixtures;
    const Result r = solver.Solve(ref.problem, ref.x0, FixtureOptions());
    SCOPED_TRACE(r.BriefReport());
    std::printf("  %-22s %s\n", ref.name.c_str(), r.BriefReport().c_str());
    ASSERT_EQ(r.status, ref.expected) << ToString(r.status);
    EXPECT_EQ(r.solver, solver.name());
    EXPECT_GE(r.wall_seconds, 0.0);
    EXPECT_FALSE(r.backend_message.empty());
    if (ref.expected != SolveStatus::kSolved) continue;
    const Accuracy acc = AccuracyOf(solver);
    EXPECT_NEAR(r.cost, ref.f_star, acc.cost_rel * std::max(1.0, std::abs(ref.f_star)));
    EXPECT_LE(r.constraint_violation, 1e-6);
    if (ref.x_star.size() > 0) EXPECT_LE((r.x - ref.x_star).cwiseAbs().maxCoeff(), acc.x_abs);
  }
  EXPECT_GT(solved_fixtures, 0) << solver.name() << " supports none of the fixtures";
}

std::string BackendName(const ::testing::TestParamInfo<int>& info) {
  std::string n = AllSolvers()[info.param]->name();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, BackendFixtureTest,
                         ::testing::Range(0, static_cast<int>(AllSolvers().size())), BackendName);

TEST(LyapunovLmi, CsdpReturnsTheLyapunovSolution) {
  CsdpSolver csdp;
  ASSERT_TRUE(csdp.available()) << "CSDP is compiled into every build (EIGENWORK_HAVE_CSDP)";
  const fixtures::Reference ref = fixtures::LyapunovLmi();
  const Result r = csdp.Solve(ref.problem, ref.x0);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  // Rebuild X and check the Lyapunov residual ‖AᵀX + XA + I‖ rather than stored digits only.
  const Mat& A = fixtures::StableA();
  const auto E = fixtures::SymmetricBasis(3);
  Mat X = Mat::Zero(3, 3);
  for (size_t k = 0; k < E.size(); ++k) X += r.x[k] * E[k];
  const Mat residual = A.transpose() * X + X * A + Mat::Identity(3, 3);
  EXPECT_LT(residual.norm(), 1e-5) << residual;
  EXPECT_NEAR(X.trace(), ref.f_star, 1e-6 * ref.f_star);
  // The closed form itself: P solves the Lyapunov equation.
  const Mat P = fixtures::LyapunovSolution(A);
  EXPECT_LT((A.transpose() * P + P * A + Mat::Identity(3, 3)).norm(), 1e-12);
}

// Two threads solving LMIs at once (a study's job and a sweep's worker): each solve returns its
// own optimum, and the process's stdout, which CSDP's quiet mode redirects while it runs, is the
// same file afterwards (unguarded, one thread's saved descriptor can be the other's /dev/null;
// natively only). In WASM the solves' stdout swaps run on the main thread while it waits in join.
TEST(Csdp, TwoThreadsSolveAtOnce) {
  CsdpSolver csdp;
  ASSERT_TRUE(csdp.available());
#ifndef __EMSCRIPTEN__  // node's raw file system gives the standard streams no file to stat
  struct stat before {};
  ASSERT_EQ(fstat(1, &before), 0);
#endif
  const fixtures::Reference ref = fixtures::LyapunovLmi();
  constexpr int kThreads = 2, kSolvesEach = 4;
  std::vector<double> cost(kThreads * kSolvesEach, -1.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int s = 0; s < kSolvesEach; ++s) {
        const Result r = csdp.Solve(ref.problem, ref.x0);
        cost[t * kSolvesEach + s] = r.ok() ? r.cost : -1.0;
      }
    });
  }
  for (auto& th : threads) th.join();
  for (size_t i = 0; i < cost.size(); ++i)
    EXPECT_NEAR(cost[i], ref.f_star, 1e-6 * ref.f_star) << "solve " << i;
#ifndef __EMSCRIPTEN__
  struct stat after {};
  ASSERT_EQ(fstat(1, &after), 0);
  EXPECT_EQ(after.st_dev, before.st_dev);
  EXPECT_EQ(after.st_ino, before.st_ino) << "stdout is not the file it was before the solves";
#endif
}

TEST(LyapunovLmi, NlpBackendsExplainThatTheyTakeNoLmi) {
  const fixtures::Reference ref = fixtures::LyapunovLmi();
  EXPECT_EQ(NloptSolver(NloptAlgorithm::kSlsqp).Supports(ref.problem).explanation,
            "NLopt SLSQP does not handle linear matrix inequalities (lmis[0] \"-(A'X + XA + I) >= "
            "0\"); use an SDP backend (CSDP)");
}

TEST(Csdp, ExplainsSmoothCosts) {
  EXPECT_EQ(CsdpSolver().Supports(fixtures::Hs071().problem).explanation,
            CsdpSolver().available()
                ? "CSDP needs a linear cost; costs[0] \"x1 x4 (x1+x2+x3) + x3\" is a general smooth "
                  "cost (use Ipopt or NLopt)"
                : "CSDP is not compiled into this build (configured without EIGENWORK_HAVE_CSDP)");
}

TEST(Csdp, InfeasibleLmiIsReportedInfeasible) {
  CsdpSolver csdp;
  ASSERT_TRUE(csdp.available()) << "CSDP is compiled into every build (EIGENWORK_HAVE_CSDP)";
  // x ≥ 1 (as a 1×1 LMI x − 1 ⪰ 0) and x ≤ 0 (bound) cannot both hold.
  Problem p;
  p.AddVariable("x", -kInf, 0.0);
  p.AddLinearCost(Vec::Ones(1));
  p.AddLmi({"x - 1 >= 0", -Mat::Ones(1, 1), {0}, {Mat::Ones(1, 1)}});
  const Result r = csdp.Solve(p, Vec::Zero(1));
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.BriefReport();
}

TEST(Csdp, LmiWithLinearInequalityAndBounds) {
  CsdpSolver csdp;
  ASSERT_TRUE(csdp.available()) << "CSDP is compiled into every build (EIGENWORK_HAVE_CSDP)";
  // min 2x + y  s.t.  [[x−1, 1.5], [1.5, x−1]] ⪰ 0 (eigenvalues x − 1 ± 1.5, so x ≥ 2.5),
  // x + y ≥ 3, y ≤ 1. Closed form: 2x + y = x + (x + y) ≥ 2.5 + 3 = 5.5, attained at
  // x = 2.5, y = 0.5 (which meets y ≤ 1): both the LMI and the linear row are active.
  Problem p;
  p.AddVariable("x");
  p.AddVariable("y", -kInf, 1.0);
  p.AddLinearCost(Eigen::Vector2d(2.0, 1.0));
  Mat F0(2, 2);
  F0 << -1, 1.5, 1.5, -1;
  p.AddLmi({"x >= 2.5 as an LMI", F0, {0}, {Mat::Identity(2, 2)}});
  p.AddLinearConstraint("x + y >= 3", Eigen::RowVector2d(1, 1), Vec::Constant(1, 3.0),
                        Vec::Constant(1, kInf));
  const Result r = csdp.Solve(p, Vec::Zero(2));
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  EXPECT_NEAR(r.cost, 5.5, 1e-6) << r.BriefReport();
  EXPECT_NEAR(r.x[0], 2.5, 1e-6);
  EXPECT_NEAR(r.x[1], 0.5, 1e-6);
  EXPECT_LE(r.constraint_violation, 1e-6);
}

TEST(Csdp, ExplainsEqualities) {
  Problem p;
  p.AddVariable("x");
  p.AddLinearCost(Vec::Ones(1));
  p.AddLinearEquality("x = 1", Mat::Ones(1, 1), Vec::Ones(1));
  ASSERT_TRUE(CsdpSolver().available()) << "CSDP is compiled into every build (EIGENWORK_HAVE_CSDP)";
  EXPECT_EQ(CsdpSolver().Supports(p).explanation,
            "the CSDP backend does not take linear equalities (eliminate them by parameterizing "
            "the affine set)");
}

TEST(ChooseSolver, PicksByFeatures) {
  std::string why;
  auto nlp = ChooseSolver(fixtures::Hs071().problem, &why);
  ASSERT_NE(nlp, nullptr) << why;
#ifdef EIGENWORK_HAVE_IPOPT
  EXPECT_EQ(nlp->name(), "Ipopt");
#else
  EXPECT_EQ(nlp->name(), "NLopt SLSQP");
#endif
  auto sdp = ChooseSolver(fixtures::LyapunovLmi().problem, &why);
  if (CsdpSolver().available()) {
    ASSERT_NE(sdp, nullptr) << why;
    EXPECT_EQ(sdp->name(), "CSDP");
  } else {
    EXPECT_EQ(sdp, nullptr);
  }
  // An LMI with a smooth cost fits no backend: every one explains itself.
  Problem mixed = fixtures::LyapunovLmi().problem;
  mixed.AddCost("smooth", [](const Vec& x) { return x.squaredNorm(); });
  EXPECT_EQ(ChooseSolver(mixed, &why), nullptr);
  EXPECT_NE(why.find("Ipopt"), std::string::npos) << why;
  EXPECT_NE(why.find("CSDP"), std::string::npos) << why;
  EXPECT_NE(why.find("NLopt COBYLA"), std::string::npos) << why;
}

}  // namespace
}  // namespace ew::optim
