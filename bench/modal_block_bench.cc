// Hand-run benchmark and check of the block with a hole (thesis A chapter 6):
//   modal_block_bench [nx ny [Hy [modes]]]        one model: assembly / factorization / solve
//   modal_block_bench --sweep nx ny [from to step] mode switches along Hy (threads: 2)
// Prints times, frequencies, residuals, and for the sweep the frequency table (Hz) in
// ascending order plus the mode switches found by MAC on the outer-boundary dofs.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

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
  modal::ModalResult r = modal::ComputeModes(m.fe.K, m.fe.M, opt);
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
  std::vector<double> hys;
  for (double h = from; h <= to + 1e-9; h += step) hys.push_back(h);
  const int kKeep = 4, kTrack = 6;
  std::vector<modal::ModalResult> results(hys.size());
  std::vector<std::vector<long>> boundary(hys.size());
  double t0 = Now();
  auto work = [&](size_t first) {
    for (size_t s = first; s < hys.size(); s += 2) {
      structure::BlockWithHoleSpec spec;
      spec.nx = nx;
      spec.ny = ny;
      spec.Hy_percent = hys[s];
      structure::BlockWithHoleModel m = structure::BuildBlockWithHole(spec);
      modal::ModalOptions opt;
      opt.num_modes = kTrack;
      opt.method = modal::ModalMethod::kShiftInvert;
      results[s] = modal::ComputeModes(m.fe.K, m.fe.M, opt);
      // Outer-boundary dofs are numbered identically for every Hy (hole nodes are interior), so
      // restricted shapes are comparable across samples.
      boundary[s] = m.outer_boundary_dofs;
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  std::printf("sweep of %zu samples on %d x %d: %.1f s (2 threads)\n", hys.size(), nx, ny,
              Now() - t0);
  std::vector<Eigen::MatrixXd> shapes;
  double worst = 0;
  for (size_t s = 0; s < hys.size(); ++s) {
    if (!results[s].ok()) {
      std::printf("Hy %.1f: %s\n", hys[s], results[s].message.c_str());
      return 1;
    }
    worst = std::max(worst, results[s].residual_max);
    shapes.push_back(modal::RestrictToDofs(results[s].modes, boundary[s]));
    std::printf("Hy %5.1f  f [Hz]:", hys[s]);
    for (long i = 0; i < results[s].omega.size(); ++i)
      std::printf(" %9.2f", results[s].omega(i) / (2 * M_PI));
    // Thesis ordering (FINDINGS.md): the 4 lowest modes re-ordered by MAC against Hy = first.
    std::vector<int> p = modal::OrderByShape(shapes.back().leftCols(kKeep),
                                             shapes.front().leftCols(kKeep));
    std::printf("   shape order:");
    for (int r : p) std::printf(" %d", r + 1);
    std::printf("\n");
  }
  std::printf("max relative residual %.2e\n", worst);
  for (const auto& sw : modal::DetectModeSwitches(shapes))
    std::printf("mode switch between Hy %.1f and %.1f %%: modes %d <-> %d (MAC %.3f)\n",
                hys[sw.sample], hys[sw.sample + 1], sw.mode_a + 1, sw.mode_b + 1, sw.mac);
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
