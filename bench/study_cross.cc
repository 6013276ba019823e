// Whole example studies, timed natively and as WASM (make bench prints the ratio): the
// loop_analysis study of two_mass_loop.json (margins, ‖Wp S‖∞, step responses), which the
// damaged-example tests run hundreds of times. Timed here, not in a unit test (speed is a
// benchmark's business; a timed unit test fails on a loaded machine).
#include <cstdio>
#include <string>

#include "cross_timing.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

int main() {
  const ew::io::Project p =
      ew::LoadProjectFile(ew_test::SourcePath("/assets/examples/two_mass_loop.json"));
  const ew::StudySpec* spec = p.FindStudy("loop_analysis");
  if (!spec) {
    std::fprintf(stderr, "two_mass_loop.json: no study loop_analysis\n");
    return 1;
  }
  bool ok = true;
  ew::bench::Case("study_loop_analysis_two_mass_loop", [&] {
    ok = ok && ew::RunStudy(p, *spec, {}).status == ew::StudyStatus::kOk;
  });
  if (!ok) {
    std::fprintf(stderr, "loop_analysis did not finish with status ok\n");
    return 1;
  }
  return 0;
}
