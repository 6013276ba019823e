#include "optim/frequency_exchange.h"

#include <algorithm>
#include <cmath>

#include "optim/problem.h"

namespace ew::optim {

namespace {

std::string Num(double v) { return FormatNumber(v); }

bool InDomain(double w, const ExchangeOptions& o) {
  return std::isfinite(w) && w >= o.lower && w <= o.upper;
}

}  // namespace

const char* ToString(ExchangeStatus s) {
  switch (s) {
    case ExchangeStatus::kConverged: return "converged";
    case ExchangeStatus::kStalled: return "stalled";
    case ExchangeStatus::kMaxRounds: return "max rounds reached";
    case ExchangeStatus::kStopped: return "stopped";
    case ExchangeStatus::kInvalidInput: return "invalid input";
  }
  return "invalid input";
}

std::optional<std::string> ExchangeOptions::Validate() const {
  if (std::isnan(lower) || std::isnan(upper) || !(lower <= upper) || lower == kInf || upper == -kInf)
    return "exchange.lower, exchange.upper: expected lower <= upper, not nan and a non-empty range, got [" +
           Num(lower) + ", " + Num(upper) + "]";
  if (max_rounds < 1)
    return "exchange.max_rounds: expected a positive integer, got " + std::to_string(max_rounds);
  if (!std::isfinite(relative_tolerance) || relative_tolerance < 0)
    return "exchange.relative_tolerance: expected a finite number >= 0, got " + Num(relative_tolerance);
  if (!std::isfinite(absolute_tolerance) || absolute_tolerance < 0)
    return "exchange.absolute_tolerance: expected a finite number >= 0, got " + Num(absolute_tolerance);
  if (!std::isfinite(merge_tolerance) || merge_tolerance < 0)
    return "exchange.merge_tolerance: expected a finite number >= 0, got " + Num(merge_tolerance);
  return std::nullopt;
}

bool AddFrequency(std::vector<double>& set, double w, const ExchangeOptions& o) {
  if (!InDomain(w, o)) return false;
  for (double v : set)
    if (std::abs(v - w) <= o.merge_tolerance * w) return false;
  set.insert(std::lower_bound(set.begin(), set.end(), w), w);
  return true;
}

ExchangeResult SolveByFrequencyExchange(std::vector<double>& omega, const ExchangeOptions& o,
                                        ExchangeRoundFn solve_and_check) {
  ExchangeResult out;
  if (auto bad = o.Validate()) {
    out.message = *bad;
    return out;
  }
  for (size_t i = 0; i < omega.size(); ++i) {
    if (!InDomain(omega[i], o))
      return {ExchangeStatus::kInvalidInput,
              "omega[" + std::to_string(i) + "]: expected a finite frequency in [" + Num(o.lower) + ", " +
                  Num(o.upper) + "], got " + Num(omega[i])};
    if (i > 0 && omega[i] < omega[i - 1])
      return {ExchangeStatus::kInvalidInput, "omega[" + std::to_string(i) +
                                                 "]: expected a sorted set, got " + Num(omega[i]) +
                                                 " after " + Num(omega[i - 1])};
  }
  for (int round = 0; round < o.max_rounds; ++round) {
    const ExchangeRound r = solve_and_check(omega, round);
    out.rounds = round + 1;
    if (r.kind == ExchangeRound::Kind::kStop) {
      out.status = ExchangeStatus::kStopped;
      out.message = "stopped by the round callback in round " + std::to_string(round + 1);
      return out;
    }
    if (r.kind == ExchangeRound::Kind::kRetry) continue;
    // Written as b·(1 + rtol) + atol so that atol = 0 gives exactly the relative test.
    if (r.worst_value <= r.bound * (1.0 + o.relative_tolerance) + o.absolute_tolerance && r.settled) {
      out.status = ExchangeStatus::kConverged;
      return out;
    }
    bool added = AddFrequency(omega, r.worst_frequency, o);
    out.added += added;
    for (double w : r.other_maxima) {
      const bool a = AddFrequency(omega, w, o);
      out.added += a;
      added |= a;
    }
    if (!added && r.settled && !r.at_iteration_limit) {
      out.status = ExchangeStatus::kStalled;
      out.message = "the worst frequency " + Num(r.worst_frequency) + " is sampled already (or outside [" +
                    Num(o.lower) + ", " + Num(o.upper) + "]) but its value " + Num(r.worst_value) +
                    " exceeds the bound " + Num(r.bound);
      return out;
    }
  }
  out.status = ExchangeStatus::kMaxRounds;
  out.message = "no convergence in max_rounds = " + std::to_string(o.max_rounds) + " rounds";
  return out;
}

std::vector<double> LogGrid(double a, double b, int n) {
  std::vector<double> w(std::max(n, 0));
  for (int i = 0; i < n; ++i) w[i] = a * std::pow(b / a, n > 1 ? i / (n - 1.0) : 0.0);
  return w;
}

std::vector<double> LinearGrid(double a, double b, int n) {
  std::vector<double> w(std::max(n, 0));
  for (int i = 0; i < n; ++i) w[i] = n > 1 ? a + (b - a) * (i / (n - 1.0)) : a;
  return w;
}

}  // namespace ew::optim
