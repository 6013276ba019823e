// Timing harness of the cross-build benchmarks (bench/*_cross.cc). The same program is built
// natively and to WASM; scripts/run-bench.sh runs both (the WASM one under node) and prints their
// medians side by side with the WASM/native ratio, plus the ratio to any reference tool the
// program timed itself (Octave, SciPy: lines tagged REF).
//
// Output protocol, one line per case, tab-separated:
//   BENCH <name> <median seconds> <repetitions>
//   REF   <name> <tool> <median seconds> <repetitions>
// Anything else a program prints is passed through as commentary.
#ifndef EIGENWORK_BENCH_CROSS_TIMING_H_
#define EIGENWORK_BENCH_CROSS_TIMING_H_

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace ew::bench {

/// Wall-clock seconds of a monotonic clock.
inline double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// Median wall time of `fn` over `reps` runs after one warm-up run. If one run takes longer than
/// `budget_s`, fewer repetitions are made (at least 3).
inline double MedianSeconds(const std::function<void()>& fn, int reps, double budget_s = 20.0,
                            int* reps_done = nullptr) {
  fn();  // warm-up (caches, lazy initialization)
  std::vector<double> t;
  const double start = Now();
  for (int i = 0; i < reps; ++i) {
    const double t0 = Now();
    fn();
    t.push_back(Now() - t0);
    if (static_cast<int>(t.size()) >= 3 && Now() - start > budget_s) break;
  }
  std::sort(t.begin(), t.end());
  if (reps_done) *reps_done = static_cast<int>(t.size());
  const size_t n = t.size();
  return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

/// Times `fn` and prints its BENCH line.
inline double Case(const std::string& name, const std::function<void()>& fn, int reps = 11,
                   double budget_s = 20.0) {
  int done = 0;
  const double med = MedianSeconds(fn, reps, budget_s, &done);
  std::printf("BENCH\t%s\t%.9g\t%d\n", name.c_str(), med, done);
  std::fflush(stdout);
  return med;
}

/// Prints the REF line of a reference tool's own median for case `name`.
inline void Reference(const std::string& name, const std::string& tool, double median_s,
                      int reps) {
  std::printf("REF\t%s\t%s\t%.9g\t%d\n", name.c_str(), tool.c_str(), median_s, reps);
  std::fflush(stdout);
}

/// True when the program runs as the WASM build (reference tools are native-only).
constexpr bool kWasm =
#ifdef __EMSCRIPTEN__
    true;
#else
    false;
#endif

}  // namespace ew::bench

#endif  // EIGENWORK_BENCH_CROSS_TIMING_H_
