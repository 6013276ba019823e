// Seeded, reproducible multi-start: the same seed gives the same start points on every platform
// (own uniform mapping of std::mt19937_64 output; std::uniform_real_distribution differs between
// standard libraries).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "optim/solver.h"

namespace ew::optim {

struct MultiStartOptions {
  int starts = 10;           // number of local solves (x0 counts as one when include_x0)
  std::uint64_t seed = 1;
  bool include_x0 = true;
  /// Variables with an infinite bound are sampled in x0_i ± spread·max(1, |x0_i|), clipped to
  /// the finite bound if there is one.
  double unbounded_spread = 1.0;
  std::optional<std::string> Validate() const;
};

struct MultiStartResult {
  Result best;               // lowest cost among solved runs; else the least infeasible run
  int best_index = -1;
  std::vector<Vec> starts;
  std::vector<Result> runs;  // one per start actually solved (fewer when cancelled)
};

/// Start points: x0 first (if include_x0), then uniform samples in the bounds.
std::vector<Vec> SampleStarts(const Problem& problem, const Vec& x0, const MultiStartOptions& options);

/// Runs `solver` from each start. Invalid options → best.status kInvalidInput; a cancelled run
/// ends the whole driver with best.status kCancelled.
MultiStartResult SolveMultiStart(const Solver& solver, const Problem& problem, const Vec& x0,
                                 const MultiStartOptions& options = {},
                                 const SolveOptions& solve_options = {});

}  // namespace ew::optim
