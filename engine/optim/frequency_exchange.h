// A semi-infinite constraint by frequency exchange. The problem
//
//   minimize f(x)   subject to   g(x, ω) ≤ b(x)   for every ω ∈ Ω = [lower, upper]
//
// (one constraint per frequency ω, infinitely many) is solved as a sequence of ordinary NLPs in
// which the constraint is sampled on a finite set {ω_i} ⊂ Ω, the exchange set:
//
//   1. solve the NLP on the set (from the previous solution x_k);
//   2. find the worst frequency ω* = arg max_{ω ∈ Ω} g(x_k, ω) of the solution on all of Ω (a
//      dense grid with refinement, or an exact peak such as that of an H∞ norm);
//   3. stop when g(x_k, ω*) ≤ b(x_k)·(1 + relative_tolerance) + absolute_tolerance and the solve
//      has settled; otherwise add ω* (and any other local maxima above the bound) and repeat,
//      at most max_rounds times.
//
// This is the exchange method of semi-infinite programming (Hettich & Kortanek, SIAM Review 35,
// 1993). The NLP is not fixed here: steps 1 and 2 are the caller's round callback, which knows its
// solver, warm start and worst-case analysis; the driver owns the set (sorted, no duplicates), the
// stopping rules and the status. The thesis A use is cso/cso_problem.cc: g = |Wp S(jω)|², the
// bound 1 (or the epigraph variable t), ω* the peak frequency of the exact ‖Wp S‖∞.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "optim/function_ref.h"

namespace ew::optim {

struct ExchangeOptions {
  /// Ω. A candidate frequency outside [lower, upper] (or not finite) is not added. For the open
  /// ω > 0 of a frequency response, lower = std::numeric_limits<double>::denorm_min().
  double lower = 0.0;
  double upper = std::numeric_limits<double>::infinity();
  int max_rounds = 40;  // round callbacks at most (a retry counts as a round)
  /// Acceptance of the worst value: g(x_k, ω*) ≤ b·(1 + relative_tolerance) + absolute_tolerance
  /// (relative for a bound of order 1 such as ‖Wp S‖∞ ≤ 1, absolute for a bound of 0).
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 0.0;
  /// A candidate within merge_tolerance·ω of a member of the set is in the set already (a peak
  /// found again to rounding would otherwise add a row identical to an existing one).
  double merge_tolerance = 1e-9;
  /// Empty when valid, otherwise "name: expected …, got …".
  std::optional<std::string> Validate() const;
};

/// What the round callback found: the NLP on the current set was solved and its solution checked
/// on all of Ω (kChecked), or the round is to be repeated on the same set without an exchange
/// (kRetry: e.g. a solve that stopped at its iteration limit in a point it should continue from),
/// or the exchange ends now (kStop: a cancel, a failed solve; the caller keeps the reason).
struct ExchangeRound {
  enum class Kind { kChecked, kRetry, kStop };
  Kind kind = Kind::kChecked;
  /// kChecked: max_{ω ∈ Ω} g(x_k, ω) and b(x_k). A worst value that is not finite (a norm that
  /// could not be certified) is never accepted.
  double worst_value = std::numeric_limits<double>::infinity();
  double bound = 0.0;
  /// ω*, added first; then the other local maxima of g(x_k, ·) above the bound, in this order.
  double worst_frequency = std::numeric_limits<double>::quiet_NaN();
  std::span<const double> other_maxima;
  /// The solve is final: a restart from x_k would not move the cost. Acceptance needs it.
  bool settled = true;
  /// The solve stopped at its iteration limit: a round that adds no frequency is then continued
  /// on the same set instead of ending as kStalled.
  bool at_iteration_limit = false;

  static ExchangeRound Retry() { return WithKind(Kind::kRetry); }
  static ExchangeRound Stop() { return WithKind(Kind::kStop); }

 private:
  static ExchangeRound WithKind(Kind k) {
    ExchangeRound r;
    r.kind = k;
    return r;
  }
};

enum class ExchangeStatus {
  kConverged,     // the worst value of the last round is within tolerance of its bound
  kStalled,       // the worst frequency is in the set already, yet its value exceeds the bound
  kMaxRounds,     // max_rounds rounds without convergence
  kStopped,       // the round callback returned kStop
  kInvalidInput,  // invalid options or initial set (message says which)
};
const char* ToString(ExchangeStatus s);

struct ExchangeResult {
  ExchangeStatus status = ExchangeStatus::kInvalidInput;
  std::string message;  // what ended the exchange; empty when converged
  int rounds = 0;  // round callbacks made
  int added = 0;   // frequencies added to the set
};

/// The round callback: solve on `omega` (sorted, in Ω), check the solution on Ω. `round` counts
/// from 0.
using ExchangeRoundFn = FunctionRef<ExchangeRound(const std::vector<double>& omega, int round)>;

/// Runs the exchange on `omega`, which must be sorted, finite and inside Ω (an initial grid, see
/// LogGrid/LinearGrid; it may be empty, then the first round's worst frequency seeds it); the grown
/// set is left there. A converged exchange allocates nothing beyond the growth of `omega`.
ExchangeResult SolveByFrequencyExchange(std::vector<double>& omega, const ExchangeOptions& options,
                                        ExchangeRoundFn solve_and_check);

/// Inserts ω into the sorted set unless it is not finite, outside Ω or within merge_tolerance·ω
/// of a member. Returns whether it was added.
bool AddFrequency(std::vector<double>& set, double omega, const ExchangeOptions& options);

/// n points a·(b/a)^(i/(n−1)), i = 0 … n − 1 (a, b > 0; n = 1 gives {a}).
std::vector<double> LogGrid(double a, double b, int n);
/// n points a + (b − a)·i/(n − 1), i = 0 … n − 1 (n = 1 gives {a}).
std::vector<double> LinearGrid(double a, double b, int n);

}  // namespace ew::optim
