// Whole example studies, timed natively and as WASM (make bench prints the ratio): the
// loop_analysis study of two_mass_loop.json (margins, ‖Wp S‖∞, step responses), which the
// damaged-example tests run hundreds of times, and the thesis-B studies whose issues ask for
// native and WASM medians (pole placement on the four-bar, model updating, hybrid assignment,
// the piezo beam). Timed here, not in a unit test (speed is a benchmark's business; a timed
// unit test fails on a loaded machine).
#include <cstdio>
#include <string>

#include "cross_timing.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace {

struct StudyCase {
  const char* project;  // stem in assets/examples/
  const char* study;
  int reps;
};

constexpr StudyCase kCases[] = {
    {"two_mass_loop", "loop_analysis", 11},
    {"pole_placement_fourbar", "placement", 5},
    {"pole_placement_5dof", nullptr, 5},
    {"updating_chain", "exact", 7},
    {"updating_chain", "noisy", 7},
    {"updating_fourbar", "exact", 5},
    {"updating_fourbar", "noisy", 5},
    {"hybrid_5dof", "hybrid", 3},
    {"piezo_beam", "ch8", 5},
};

}  // namespace

int main() {
  int failures = 0;
  for (const StudyCase& c : kCases) {
    const ew::io::Project p =
        ew::LoadProjectFile(ew_test::SourcePath(std::string("/assets/examples/") + c.project + ".json"));
    const ew::StudySpec* spec = c.study ? p.FindStudy(c.study) : &p.studies.at(0);
    if (!spec) {
      std::fprintf(stderr, "%s.json: no study %s\n", c.project, c.study);
      return 1;
    }
    bool ok = true;
    std::string message;
    ew::bench::Case(
        "study_" + spec->name + "_" + c.project,
        [&] {
          const ew::StudyResult r = ew::RunStudy(p, *spec, {});
          if (r.status != ew::StudyStatus::kOk) ok = false, message = r.message;
        },
        c.reps);
    if (!ok) {
      std::fprintf(stderr, "%s/%s did not finish with status ok: %s\n", c.project, spec->name.c_str(),
                   message.c_str());
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
