// Natural-frequency assignment without spill-over (issue 16, thesis B ch. 4): the study
// "frequency_assignment" of the example projects, direct updating plus the isospectral flow to
// the thesis's T_f (cantilever T_f = 100, 10-mass network T_f = 30, feeder T_f = 100), native and WASM (make bench prints
// the medians and the ratio). The right-hand-side evaluations, accepted steps and the time spent
// in the projections P1, P2 of the last run go to stderr.
#include <cstdio>

#include "cross_timing.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

int main() {
  bool ok = true;
  for (const char* stem : {"spillover_cantilever", "spillover_lumped10", "spillover_feeder13"}) {
    const ew::io::Project p =
        ew::LoadProjectFile(ew_test::SourcePath(std::string("/assets/examples/") + stem + ".json"));
    const ew::StudySpec* spec = p.FindStudy("spillover");
    if (!spec) {
      std::fprintf(stderr, "%s.json: no study spillover\n", stem);
      return 1;
    }
    ew::StudyResult last;
    ew::bench::Case(std::string("study_frequency_assignment_") + stem, [&] {
      last = ew::RunStudy(p, *spec, {});
      ok = ok && last.status == ew::StudyStatus::kOk;
    }, 3);  // each run takes seconds
    const double* rhs = last.Find("rhs_evaluations");
    const double* steps = last.Find("steps");
    const double* proj = last.Find("projection_seconds");
    const double* flow = last.Find("flow_seconds");
    if (rhs && steps && proj && flow)
      std::fprintf(stderr, "%s: %.0f steps, %.0f right-hand sides, projection %.3f s of the flow's %.3f s\n", stem,
                   *steps, *rhs, *proj, *flow);
  }
  if (!ok) {
    std::fprintf(stderr, "frequency_assignment did not finish with status ok\n");
    return 1;
  }
  return 0;
}
