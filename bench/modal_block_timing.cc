// Hand-run benchmark and check of the block with a hole (thesis A chapter 6):
//   modal_block_timing [nx ny [Hy [modes]]]        one model: assembly / factorization / solve
//   modal_block_timing --sweep nx ny [from to step] mode switches along Hy (threads: 2)
// Prints times, frequencies, residuals, and for the sweep the frequency table (Hz) in
// ascending order plus the mode switches found by MAC on the outer-boundary dofs.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "modal/block_sweep.h"
#include "modal/modal_analysis.h"
#include "modal/mode_ordering.h"
#include "structure/block_with_hole.h"

using namespace ew;

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int Single(int nx, int ny, double hy, int k) {
  structure::BlockWithHoleSpec spec;
  spec.nx = nx;
  spec.ny = ny;
  spec.Hy_percent = hy;
  double t0 = Now();
  structure::BlockWithHoleModel m = structure::BuildBlockWithHole(spec);
  double t1 = Now();
  modal::ModalOptions opt;
  opt.num_modes = k;
  opt.method = modal::ModalMethod::kShiftInvert;
  modal::ModalResult amd = modal::ComputeModes(m.fe.K, m.fe.M, opt);
  std::printf("AMD ordering: factorization %.3f s, eigensolve %.3f s\n",
              amd.factorization_seconds, amd.solve_seconds);
  double t2 = Now();
  opt.ordering = m.NestedDissectionOrdering();
  double t3 = Now();
  modal::ModalResult r = modal::ComputeModes(m.fe.K, m.fe.M, opt);
  std::printf("nested dissection: ordering %.3f s, ", t3 - t2);
  std::printf("mesh %d x %d, Hy %.1f %%: %ld free dofs (%d before constraints), mass %.3f kg\n",
              nx, ny, hy, m.fe.size(), 2 * nx * ny, m.fe.mass);
  std::printf("assembly %.3f s, factorization %.3f s, eigensolve %.3f s (%d restarts), %s\n",
              t1 - t0, r.factorization_seconds, r.solve_seconds, r.iterations, r.message.c_str());
  if (!r.ok()) return 1;
  for (long i = 0; i < r.omega.size(); ++i)
    std::printf("  mode %ld: omega %.6g rad/s (%.4f Hz), relative residual %.2e\n", i + 1,
                r.omega(i), r.omega(i) / (2 * M_PI), r.relative_residuals(i));
  return 0;
}

int Sweep(int nx, int ny, double from, double to, double step) {
  modal::BlockSweepOptions o;
  o.base.nx = nx;
  o.base.ny = ny;
  for (double h = from; h <= to + 1e-9; h += step) o.hy_percent.push_back(h);
  modal::BlockSweepResult r = modal::SweepBlockWithHole(o);
  if (!r.ok()) {
    std::printf("%s\n", r.message.c_str());
    return 1;
  }
  std::printf("sweep of %zu samples on %d x %d: %.1f s (%d threads)\n", r.hy_percent.size(), nx,
              ny, r.seconds, o.threads);
  for (size_t s = 0; s < r.hy_percent.size(); ++s) {
    std::printf("Hy %5.1f  mass %7.2f kg  f [Hz]:", r.hy_percent[s], r.mass[s]);
    for (long i = 0; i < r.modes[s].omega.size(); ++i)
      std::printf(" %9.2f", r.modes[s].omega(i) / (2 * M_PI));
    std::printf("   shape order:");
    for (int p : r.shape_order[s]) std::printf(" %d", p + 1);
    std::printf("\n");
  }
  std::printf("max relative residual %.2e\n", r.residual_max);
  for (const auto& sw : r.switches)
    std::printf("mode switch between Hy %.1f and %.1f %%: modes %d <-> %d (MAC %.3f)\n",
                r.hy_percent[sw.sample], r.hy_percent[sw.sample + 1], sw.mode_a + 1,
                sw.mode_b + 1, sw.mac);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--sweep") == 0) {
    int nx = argc > 2 ? std::atoi(argv[2]) : 101, ny = argc > 3 ? std::atoi(argv[3]) : 201;
    double from = argc > 4 ? std::atof(argv[4]) : 5, to = argc > 5 ? std::atof(argv[5]) : 85;
    double step = argc > 6 ? std::atof(argv[6]) : 1;
    return Sweep(nx, ny, from, to, step);
  }
  int nx = argc > 1 ? std::atoi(argv[1]) : 201, ny = argc > 2 ? std::atoi(argv[2]) : 401;
  double hy = argc > 3 ? std::atof(argv[3]) : 5;
  int k = argc > 4 ? std::atoi(argv[4]) : 8;
  return Single(nx, ny, hy, k);
}
