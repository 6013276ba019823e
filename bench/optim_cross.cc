// Every optimization backend of this build on every reference problem it supports
// (engine/optim/reference_problems.h), median of repeated solves from the fixture's start (issue 7).
// Ipopt is native only; NLopt SLSQP/COBYLA/AUGLAG and CSDP run natively and in WASM, where CSDP
// sits on Eigen's BLAS/LAPACK instead of Debian's reference BLAS/LAPACK. Beyond the fixtures, a
// Lyapunov LMI of order 12 (78 variables) times CSDP where its dense linear algebra dominates.
// Each case also prints its result against the known optimum, so a wrong answer is visible next
// to its time. Built natively and to WASM; make bench prints both medians and their ratio.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cross_timing.h"
#include "optim/reference_problems.h"

namespace {

using ew::optim::Mat;

// Stable by construction: the symmetric part −2I + (E + Eᵀ)/4 (E the unit superdiagonal) has
// eigenvalues in [−2.5, −1.5], and a skew-symmetric S does not change it.
Mat StableOfOrder(int n) {
  Mat A = -2.0 * Mat::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double s = 0.5 * std::sin(1.0 + i + 2.0 * j);
      A(i, j) += s;
      A(j, i) -= s;
    }
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) += 0.5;
  return A;
}

std::string Slug(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

// The accuracy tests/engine/optim_backends_test.cc holds each backend to on the fixtures.
double CostTolerance(const std::string& solver) { return solver == "NLopt COBYLA" ? 1e-5 : 1e-6; }

}  // namespace

int main() {
  using namespace ew::optim;
  std::vector<fixtures::Reference> problems = fixtures::All();
  problems.push_back(fixtures::LyapunovLmi(StableOfOrder(12), "Lyapunov LMI order 12"));
  SolveOptions options;
  options.max_iterations = 20000;  // as the fixture tests: COBYLA needs thousands on Rosenbrock

  for (const auto& solver : AllSolvers()) {
    if (!solver->available()) {
      std::printf("%s: not in this build\n", solver->name().c_str());
      continue;
    }
    for (const fixtures::Reference& ref : problems) {
      if (!solver->Supports(ref.problem)) continue;
      const std::string name = "optim_" + Slug(solver->name()) + "__" + Slug(ref.name);
      Result r;
      ew::bench::Case(name, [&] { r = solver->Solve(ref.problem, ref.x0, options); }, 21, 10.0);
      std::string verdict;
      if (r.status != ref.expected) {
        verdict = std::string("WRONG: expected ") + ToString(ref.expected);
      } else if (ref.expected == SolveStatus::kSolved) {
        const double err = std::abs(r.cost - ref.f_star);
        char buf[96];
        const bool right = err <= CostTolerance(solver->name()) * std::max(1.0, std::abs(ref.f_star));
        std::snprintf(buf, sizeof buf, "%s: |cost - f*| = %.1e", right ? "ok" : "WRONG", err);
        verdict = buf;
      } else {
        verdict = "ok";
      }
      std::printf("  %-50s %s  [%s]\n", name.c_str(), r.BriefReport().c_str(), verdict.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
