// Thesis B chapters 2–3 (issue 15): median solve time of each assignment problem (one start:
// the homotopy of Table 2.1 with N_λ = 11 and the polish, NLopt SLSQP, which is in both builds),
// its homotopy steps and result, and the success rate over 20 starts (seed 1) of the homotopy
// against a plain local solve from the same starts. Goal: under 2 s natively for each problem.
// Built natively and to WASM; make bench prints both medians and their ratio.
//
// Each problem is timed three times under the same load (the shared 2-core machine's timings move
// by 2x with other builds running): with the defaults of AssignOptions (the alternating
// least-squares polish on), as "<name>_no_ls_polish" (polish_ls_sweeps = 0: the configuration
// before it) and as "<name>_steps_1e-6" (homotopy_tolerance = 1e-6, the opt-in speed-up for
// exactly assignable problems, homotopy_assign.h).
#include <cstdio>
#include <string>
#include <vector>

#include "assign/assignment_problem.h"
#include "assign/assignment_report.h"
#include "assign/homotopy_assign.h"
#include "assign/thesis_b_problems.h"
#include "cross_timing.h"
#include "optim/multi_start.h"

namespace {

using namespace ew::assign;

struct Case {
  std::string name;
  AssignmentSpec spec;
  double success_residual;  // N²: exact (5-dof, feeder) or within ~0.3 % of the best found
};

}  // namespace

int main() {
  std::vector<Case> cases = {{"assign_5dof_tables_2_2_2_3", FiveDofPartial(), 1e-3},
                             {"assign_feeder_table_2_4", Feeder(), 1e-3},
                             {"assign_auxiliary_ex1_tables_3_2_3_3", AuxiliaryExample1(false), 1.38e7},
                             {"assign_auxiliary_ex2_tables_3_5_3_6", AuxiliaryExample2(), 3.49e7}};
  for (const Case& c : cases) {
    AssignOutcome last;
    ew::bench::Case(c.name, [&] { last = SolveAssignment(c.spec); }, 5, 30.0);
    AssignOptions no_ls, loose;
    no_ls.polish_ls_sweeps = 0;
    loose.homotopy_tolerance = 1e-6;
    AssignOutcome a, b;
    ew::bench::Case(c.name + "_no_ls_polish", [&] { a = SolveAssignment(c.spec, no_ls); }, 5, 30.0);
    ew::bench::Case(c.name + "_steps_1e-6", [&] { b = SolveAssignment(c.spec, loose); }, 5, 30.0);
    std::printf("  residual N^2: defaults %.4g, no_ls_polish %.4g, steps_1e-6 %.4g\n", last.residual + last.penalty,
                a.residual + a.penalty, b.residual + b.penalty);
    const AssignmentProblem p(c.spec);
    const AssignmentReport rep = MakeReport(c.spec, last.x, p.BoundsViolation(last.z));
    std::printf("  %s: %s; homotopy solves %d, residual %.4g N^2", c.name.c_str(), last.ok() ? "solved" : "failed",
                last.homotopy_steps, last.residual);
    for (const MatchedPair& m : rep.after) std::printf(", %.4f Hz cos %.5f", m.frequency_hz, m.cosine);
    std::printf("\n");
    ew::optim::MultiStartOptions mo;
    mo.starts = 20;
    int hom = 0, loc = 0;
    for (const Vec& z0 : ew::optim::SampleStarts(p.base(), p.DefaultStart(), mo)) {
      AssignOptions o;
      const AssignOutcome h = SolveFrom(p, z0, o);
      o.method = AssignMethod::kLocal;
      const AssignOutcome l = SolveFrom(p, z0, o);
      hom += h.ok() && h.residual + h.penalty <= c.success_residual;
      loc += l.ok() && l.residual + l.penalty <= c.success_residual;
    }
    std::printf("  %s: success over 20 starts: homotopy %d, plain local solve %d\n", c.name.c_str(), hom, loc);
    std::fflush(stdout);
  }
  return 0;
}
