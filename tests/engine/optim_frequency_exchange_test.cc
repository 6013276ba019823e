// optim::SolveByFrequencyExchange on semi-infinite problems with closed-form answers:
//   min x s.t. x ≥ c·sin ω on [0, π]: x* = c, active frequency π/2;
//   the Chebyshev (minimax) line of e^ω on [0, 1], an LP on each set solved by a backend:
//   b = e − 1, a = (e − (e − 1) ln(e − 1))/2, error E = 1 − a, active at 0, ln(e − 1), 1;
// and every way the exchange can end (max rounds, stall, retry, stop, invalid input).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "optim/frequency_exchange.h"
#include "optim/solver.h"

namespace ew::optim {
namespace {

constexpr double kPi = std::numbers::pi;

// arg max of f on [a, b]: the best point of a dense grid, refined by golden-section search on
// the neighbouring cells (the "dense grid and refinement" of a generic worst-case search). The
// argument of a smooth maximum is found to about √ε relative.
template <class F>
double ArgMax(F f, double a, double b, int n = 1001) {
  const std::vector<double> grid = LinearGrid(a, b, n);
  size_t best = 0;
  for (size_t i = 1; i < grid.size(); ++i)
    if (f(grid[i]) > f(grid[best])) best = i;
  double lo = grid[best > 0 ? best - 1 : 0], hi = grid[std::min(best + 1, grid.size() - 1)];
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int k = 0; k < 100 && hi - lo > 1e-14; ++k) {
    const double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
    (f(x1) < f(x2) ? lo : hi) = f(x1) < f(x2) ? x1 : x2;
  }
  const double x = 0.5 * (lo + hi);
  return f(x) >= f(grid[best]) ? x : grid[best];
}

// min x s.t. g(x, ω) = c·sin ω − x ≤ 0 for ω ∈ [0, π]. On a finite set the solution is
// x = c·max_i sin ω_i; the worst frequency of x on [0, π] is found by ArgMax.
struct SinProblem {
  double c = 2.5;
  double x = 0.0;
  ExchangeRound Round(const std::vector<double>& omega) {
    x = -INFINITY;
    for (double w : omega) x = std::max(x, c * std::sin(w));
    ExchangeRound r;
    const auto g = [this](double w) { return c * std::sin(w) - x; };
    r.worst_frequency = ArgMax(g, 0.0, kPi);
    r.worst_value = g(r.worst_frequency);
    r.bound = 0.0;
    return r;
  }
};

ExchangeOptions SinOptions() {
  ExchangeOptions o;
  o.lower = 0.0;
  o.upper = kPi;
  o.relative_tolerance = 0.0;
  o.absolute_tolerance = 1e-12;
  return o;
}

TEST(FrequencyExchange, SinConstraintConvergesToCAtHalfPi) {
  SinProblem p;
  std::vector<double> omega = LinearGrid(0.0, kPi, 4);  // 0, π/3, 2π/3, π: misses the peak
  int calls = 0;
  const ExchangeResult r = SolveByFrequencyExchange(omega, SinOptions(), [&](const std::vector<double>& w, int round) {
    EXPECT_EQ(round, calls++);
    return p.Round(w);
  });
  ASSERT_EQ(r.status, ExchangeStatus::kConverged) << r.message;
  EXPECT_TRUE(r.message.empty());
  // Round 1 solves on the grid (x = c·sin(π/3)) and adds ω* ≈ π/2; round 2 meets the bound.
  EXPECT_EQ(r.rounds, 2);
  EXPECT_EQ(r.added, 1);
  ASSERT_EQ(omega.size(), 5u);
  EXPECT_NEAR(omega[2], kPi / 2, 1e-7);  // the active frequency (a maximum: √ε accuracy)
  EXPECT_NEAR(p.x, p.c, 1e-12);          // x* = c
  EXPECT_LE(p.x, p.c);
}

TEST(FrequencyExchange, ChebyshevLineOfExpByLpOnEachSet) {
  const double e = std::numbers::e;
  const double b_star = e - 1.0, a_star = (e - (e - 1.0) * std::log(e - 1.0)) / 2.0;
  const double E_star = 1.0 - a_star, xi = std::log(e - 1.0);
  std::vector<double> omega = LinearGrid(0.0, 1.0, 3);
  ExchangeOptions o;
  o.lower = 0.0;
  o.upper = 1.0;
  o.relative_tolerance = 1e-7;
  Vec z = Vec::Zero(3);  // a, b, t
  std::string backend;
  const ExchangeResult r = SolveByFrequencyExchange(omega, o, [&](const std::vector<double>& w, int) {
    // min t s.t. −t ≤ e^ω_i − a − b ω_i ≤ t: rows [1 ω_i 1]·z ≥ e^ω_i, [1 ω_i −1]·z ≤ e^ω_i.
    const long m = static_cast<long>(w.size());
    Mat A(2 * m, 3);
    Vec lower(2 * m), upper(2 * m);
    for (long i = 0; i < m; ++i) {
      A.row(i) << 1.0, w[i], 1.0;
      lower[i] = std::exp(w[i]);
      upper[i] = kInf;
      A.row(m + i) << 1.0, w[i], -1.0;
      lower[m + i] = -kInf;
      upper[m + i] = std::exp(w[i]);
    }
    Problem pr;
    pr.AddVariable("a");
    pr.AddVariable("b");
    pr.AddVariable("t", 0.0, kInf);
    pr.AddLinearCost(Eigen::Vector3d(0.0, 0.0, 1.0));
    pr.AddLinearConstraint("|e^w - a - b w| <= t", A, lower, upper);
    std::string why;
    const auto solver = ChooseSolver(pr, &why);
    if (!solver) {
      ADD_FAILURE() << "no backend for an LP: " << why;
      return ExchangeRound::Stop();
    }
    SolveOptions so;
    so.tolerance = 1e-12;
    const Result res = solver->Solve(pr, z, so);
    backend = res.solver;
    if (res.status != SolveStatus::kSolved) {
      ADD_FAILURE() << res.solver << ": " << ToString(res.status) << " " << res.backend_message;
      return ExchangeRound::Stop();
    }
    z = res.x;
    // |e(ω)| with e(ω) = e^ω − a − bω is extreme at 0, 1 and where e^ω = b (closed form).
    const auto err = [&](double v) { return std::abs(std::exp(v) - z[0] - z[1] * v); };
    ExchangeRound round;
    round.worst_frequency = 0.0;
    for (double v : {1.0, z[1] > 1.0 && z[1] < e ? std::log(z[1]) : 0.0})
      if (err(v) > err(round.worst_frequency)) round.worst_frequency = v;
    round.worst_value = err(round.worst_frequency);
    round.bound = z[2];
    return round;
  });
  ASSERT_EQ(r.status, ExchangeStatus::kConverged) << r.message << " (" << backend << ")";
  std::printf("Chebyshev line of exp by %s: %d rounds, %zu frequencies\n", backend.c_str(), r.rounds, omega.size());
  EXPECT_LE(r.rounds, 10);
  // The LP solution on the final set, to the backend's accuracy (1e-6 with the tolerances above).
  EXPECT_NEAR(z[0], a_star, 1e-6) << backend;
  EXPECT_NEAR(z[1], b_star, 1e-6) << backend;
  EXPECT_NEAR(z[2], E_star, 1e-6) << backend;
  // The interior active frequency ln(e − 1) is in the final set.
  double nearest = INFINITY;
  for (double w : omega) nearest = std::min(nearest, std::abs(w - xi));
  EXPECT_LT(nearest, 1e-6);  // b = e − 1 already on {0, ½, 1}: ln b is ξ to the LP accuracy
}

TEST(FrequencyExchange, MaxRoundsReached) {
  SinProblem p;
  std::vector<double> omega = LinearGrid(0.0, kPi, 4);
  ExchangeOptions o = SinOptions();
  o.max_rounds = 1;
  const ExchangeResult r = SolveByFrequencyExchange(omega, o, [&](const std::vector<double>& w, int) { return p.Round(w); });
  EXPECT_EQ(r.status, ExchangeStatus::kMaxRounds);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_EQ(r.added, 1);  // the first round's worst frequency is added all the same
  EXPECT_EQ(r.message, "no convergence in max_rounds = 1 rounds");
  EXPECT_STREQ(ToString(r.status), "max rounds reached");
}

TEST(FrequencyExchange, WorstFrequencyAlreadySampledStalls) {
  std::vector<double> omega = {1.0, 2.0};
  ExchangeRound violated;
  violated.worst_frequency = 2.0 * (1.0 + 1e-12);  // within merge_tolerance of 2
  violated.worst_value = 3.0;
  violated.bound = 1.0;
  const ExchangeResult r = SolveByFrequencyExchange(omega, {}, [&](const std::vector<double>&, int) { return violated; });
  EXPECT_EQ(r.status, ExchangeStatus::kStalled);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_EQ(omega, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(r.message, "the worst frequency 2 is sampled already (or outside [0, inf]) but its value 3 exceeds the bound 1");
  // A solve at its iteration limit or not settled is continued instead, up to max_rounds.
  for (const bool limit : {true, false}) {
    violated.at_iteration_limit = limit;
    violated.settled = limit;
    ExchangeOptions o;
    o.max_rounds = 5;
    const ExchangeResult c = SolveByFrequencyExchange(omega, o, [&](const std::vector<double>&, int) { return violated; });
    EXPECT_EQ(c.status, ExchangeStatus::kMaxRounds);
    EXPECT_EQ(c.rounds, 5);
  }
}

TEST(FrequencyExchange, OtherMaximaAreAddedAfterTheWorst) {
  std::vector<double> omega = {1.0};
  const std::vector<double> others = {3.0, 0.5, 1.0, 7.0};  // 1 is there already, 7 outside Ω
  ExchangeOptions o;
  o.upper = 5.0;
  o.max_rounds = 1;
  const ExchangeResult r = SolveByFrequencyExchange(omega, o, [&](const std::vector<double>&, int) {
    ExchangeRound round;
    round.worst_frequency = 2.0;
    round.other_maxima = others;
    round.worst_value = 2.0;
    round.bound = 1.0;
    return round;
  });
  EXPECT_EQ(r.status, ExchangeStatus::kMaxRounds);
  EXPECT_EQ(r.added, 3);
  EXPECT_EQ(omega, (std::vector<double>{0.5, 1.0, 2.0, 3.0}));
}

TEST(FrequencyExchange, RetryRepeatsTheRoundWithoutExchangeAndStopEndsIt) {
  SinProblem p;
  std::vector<double> omega = LinearGrid(0.0, kPi, 4);
  std::vector<size_t> sizes;
  const ExchangeResult r = SolveByFrequencyExchange(omega, SinOptions(), [&](const std::vector<double>& w, int round) {
    sizes.push_back(w.size());
    if (round < 2) return ExchangeRound::Retry();
    if (round == 3) return ExchangeRound::Stop();
    return p.Round(w);
  });
  EXPECT_EQ(r.status, ExchangeStatus::kStopped);
  EXPECT_EQ(r.rounds, 4);
  EXPECT_EQ(r.message, "stopped by the round callback in round 4");
  EXPECT_EQ(sizes, (std::vector<size_t>{4, 4, 4, 5}));  // retries exchange nothing
}

TEST(FrequencyExchange, WithinToleranceIsAcceptedOnlyOnceTheSolveHasSettled) {
  std::vector<double> omega = {1.0};
  std::vector<double> rounds;
  const ExchangeResult r = SolveByFrequencyExchange(omega, {}, [&](const std::vector<double>&, int round) {
    ExchangeRound within;
    within.worst_frequency = 1.0;
    within.worst_value = 1.0 + 0.5e-6;  // b·(1 + 1e-6) with b = 1: inside
    within.bound = 1.0;
    within.settled = round >= 2;
    rounds.push_back(round);
    return within;
  });
  EXPECT_EQ(r.status, ExchangeStatus::kConverged);
  EXPECT_EQ(r.rounds, 3);
  EXPECT_EQ(r.added, 0);
  // Just outside the relative tolerance is not accepted (1e-6 is the default).
  omega = {1.0};
  ExchangeOptions o;
  o.max_rounds = 2;
  const ExchangeResult out = SolveByFrequencyExchange(omega, o, [&](const std::vector<double>&, int) {
    ExchangeRound above;
    above.worst_frequency = 2.0;
    above.worst_value = 1.0 + 2e-6;
    above.bound = 1.0;
    return above;
  });
  EXPECT_EQ(out.status, ExchangeStatus::kStalled);  // 2 was added in round 1, then found again
  EXPECT_EQ(out.rounds, 2);
}

TEST(FrequencyExchange, NonFiniteWorstValueNeverConverges) {
  std::vector<double> omega = {1.0};
  ExchangeOptions o;
  o.max_rounds = 3;
  int k = 0;
  const ExchangeResult r = SolveByFrequencyExchange(omega, o, [&](const std::vector<double>&, int) {
    ExchangeRound round;
    round.worst_value = std::nan("");
    round.bound = 1.0;
    round.worst_frequency = 2.0 + k++;
    return round;
  });
  EXPECT_EQ(r.status, ExchangeStatus::kMaxRounds);
  EXPECT_EQ(omega.size(), 4u);
}

TEST(FrequencyExchange, InvalidInputIsReportedBeforeAnySolve) {
  int calls = 0;
  const auto never = [&](const std::vector<double>&, int) {
    ++calls;
    return ExchangeRound::Stop();
  };
  std::vector<double> with_nan = {0.5, std::nan(""), 2.0};
  ExchangeResult r = SolveByFrequencyExchange(with_nan, SinOptions(), never);
  EXPECT_EQ(r.status, ExchangeStatus::kInvalidInput);
  EXPECT_EQ(r.message, "omega[1]: expected a finite frequency in [0, 3.14159265359], got nan");
  std::vector<double> outside = {0.5, 4.0};
  r = SolveByFrequencyExchange(outside, SinOptions(), never);
  EXPECT_EQ(r.message, "omega[1]: expected a finite frequency in [0, 3.14159265359], got 4");
  std::vector<double> unsorted = {2.0, 1.0};
  r = SolveByFrequencyExchange(unsorted, SinOptions(), never);
  EXPECT_EQ(r.message, "omega[1]: expected a sorted set, got 1 after 2");
  std::vector<double> fine = {1.0};
  ExchangeOptions o = SinOptions();
  o.relative_tolerance = INFINITY;
  r = SolveByFrequencyExchange(fine, o, never);
  EXPECT_EQ(r.message, "exchange.relative_tolerance: expected a finite number >= 0, got inf");
  o = SinOptions();
  o.max_rounds = 0;
  EXPECT_EQ(o.Validate().value_or(""), "exchange.max_rounds: expected a positive integer, got 0");
  o = SinOptions();
  o.upper = std::nan("");
  EXPECT_NE(o.Validate().value_or("").find("exchange.lower, exchange.upper"), std::string::npos);
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(ExchangeOptions{}.Validate());
}

TEST(FrequencyExchange, AddFrequencyKeepsTheSetSortedWithinTheDomain) {
  ExchangeOptions o;
  o.lower = std::numeric_limits<double>::denorm_min();  // ω > 0, as the CSO exchange uses it
  std::vector<double> set = {1.0, 10.0};
  EXPECT_FALSE(AddFrequency(set, 0.0, o));
  EXPECT_FALSE(AddFrequency(set, -1.0, o));
  EXPECT_FALSE(AddFrequency(set, INFINITY, o));
  EXPECT_FALSE(AddFrequency(set, std::nan(""), o));
  EXPECT_FALSE(AddFrequency(set, 10.0 * (1 + 5e-10), o));  // within 1e-9·ω of 10
  EXPECT_TRUE(AddFrequency(set, 10.0 * (1 + 2e-9), o));
  EXPECT_TRUE(AddFrequency(set, 1e-300, o));
  EXPECT_TRUE(AddFrequency(set, 3.0, o));
  EXPECT_EQ(set, (std::vector<double>{1e-300, 1.0, 3.0, 10.0, 10.0 * (1 + 2e-9)}));
}

TEST(FrequencyExchange, Grids) {
  const std::vector<double> g = LogGrid(1e-2, 1e4, 7);
  ASSERT_EQ(g.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(g[i], std::pow(10.0, i - 2.0), 1e-12 * g[i]);
  EXPECT_EQ(g.front(), 1e-2);
  EXPECT_EQ(LogGrid(2.0, 3.0, 1), std::vector<double>{2.0});
  EXPECT_EQ(LinearGrid(0.0, 1.0, 5), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_TRUE(LinearGrid(0.0, 1.0, 0).empty());
}

}  // namespace
}  // namespace ew::optim
