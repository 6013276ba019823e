// A study that names a backend this build lacks is found before it runs, with the reason and an
// alternative (engine/study/backend_needs.h); one that names "auto" or a compiled-in backend is
// not. The native build has Ipopt, the WASM build (this test also runs there) does not.
#include <gtest/gtest.h>

#include "optim/solver.h"
#include "study/backend_needs.h"

namespace ew {
namespace {

io::StudySpec OptimizationStudy(const std::string& solver) {
  io::StudySpec s;
  s.name = "hs071";
  s.type = "optimization";
  s.settings = {{"problem", "HS071"}, {"solver", solver}};
  return s;
}

TEST(BackendNeeds, AutoAndCompiledInBackendsNeedNothing) {
  EXPECT_FALSE(FindMissingBackend(OptimizationStudy("auto")));
  EXPECT_FALSE(FindMissingBackend(OptimizationStudy("NLopt SLSQP")));
  EXPECT_FALSE(FindMissingBackend(OptimizationStudy("CSDP")));
  io::StudySpec none = OptimizationStudy("auto");
  none.settings.erase("solver");
  EXPECT_FALSE(FindMissingBackend(none));
}

TEST(BackendNeeds, IpoptIsMissingExactlyWhenCompiledOut) {
  const auto ipopt = optim::FindSolver("Ipopt");
  ASSERT_TRUE(ipopt);
  const auto missing = FindMissingBackend(OptimizationStudy("Ipopt"));
  if (ipopt->available()) {
    EXPECT_FALSE(missing);
    EXPECT_EQ(ipopt->unavailable_reason(), "");
    return;
  }
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->backend, "Ipopt");
  EXPECT_EQ(missing->setting, "solver");
  EXPECT_EQ(missing->alternative, "NLopt SLSQP");
  EXPECT_NE(missing->reason.find("MUMPS"), std::string::npos) << missing->reason;
  const io::Json fixed = WithAlternativeBackend(OptimizationStudy("Ipopt").settings, *missing);
  EXPECT_EQ(fixed["solver"], "NLopt SLSQP");
  EXPECT_EQ(fixed["problem"], "HS071");
}

TEST(BackendNeeds, FindSolverKnowsEveryBackendByName) {
  for (const auto& s : optim::AllSolvers()) {
    const auto found = optim::FindSolver(s->name());
    ASSERT_TRUE(found) << s->name();
    EXPECT_EQ(found->name(), s->name());
    EXPECT_EQ(found->unavailable_reason().empty(), found->available()) << s->name();
  }
  EXPECT_FALSE(optim::FindSolver("auto"));
  EXPECT_FALSE(optim::FindSolver("no such backend"));
}

}  // namespace
}  // namespace ew
