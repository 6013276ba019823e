// Thesis B §7.4.2 (issue 19): the 30-dof N_B sweep of figure 7.2, both rank-minimization
// algorithms (Algorithm 1 from initial guess 2, NLopt SLSQP; Algorithm 2, CSDP), each N_B timed
// once (a whole sweep takes about 75 s natively on the shared 2-core machine, so no repetitions),
// plus the totals and the passive design that initial guess 2 shares across N_B. Built natively
// and to WASM (a *_cross program: make bench prints both and their ratio); the cosines are printed
// beside the times so the two builds can be compared for the same designs.
#include <cstdio>
#include <string>

#include "cross_timing.h"
#include "hybrid/hybrid_pipelines.h"
#include "hybrid/thesis_b_hybrid.h"

int main() {
  using namespace ew::hybrid;
  const int n_max = 30;
  double t0 = ew::bench::Now();
  const RankMinResult passive = PassiveAssignment(ThirtyDof(1));
  const double t_passive = ew::bench::Now() - t0;
  std::printf("BENCH\thybrid_30dof_passive_design\t%.9g\t1\n", t_passive);
  if (!passive.ok) {
    std::printf("passive design failed: %s\n", passive.status.c_str());
    return 1;
  }
  double total1 = 0, total2 = 0;
  for (int nb = 1; nb <= n_max; ++nb) {
    const HybridSpec s = ThirtyDof(nb);
    t0 = ew::bench::Now();
    const RankMinResult a1 = MinimizeRankNonconvexFrom(s, passive.x);
    const double t1 = ew::bench::Now() - t0;
    t0 = ew::bench::Now();
    const RankMinResult a2 = MinimizeRankTrace(s);
    const double t2 = ew::bench::Now() - t0;
    total1 += t1;
    total2 += t2;
    char name[64];
    std::snprintf(name, sizeof name, "hybrid_30dof_alg1_nb%02d", nb);
    std::printf("BENCH\t%s\t%.9g\t1\n", name, t1);
    std::snprintf(name, sizeof name, "hybrid_30dof_alg2_nb%02d", nb);
    std::printf("BENCH\t%s\t%.9g\t1\n", name, t2);
    const double c1 = ProjectionCosines(s, s.ModifiedMass(a1.x), s.ModifiedStiffness(a1.x)).minCoeff();
    const double c2 = ProjectionCosines(s, s.ModifiedMass(a2.x), s.ModifiedStiffness(a2.x)).minCoeff();
    std::printf("  N_B = %2d: cos Algorithm 1 %.4f (%s), Algorithm 2 %.4f (%s)\n", nb, c1, a1.status.c_str(),
                c2, a2.status.c_str());
    std::fflush(stdout);
  }
  std::printf("BENCH\thybrid_30dof_sweep_alg1_total\t%.9g\t1\n", total1);
  std::printf("BENCH\thybrid_30dof_sweep_alg2_total\t%.9g\t1\n", total2);
  return 0;
}
