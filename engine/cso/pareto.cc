#include "cso/pareto.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>

#include "optim/problem.h"
#include "core/parallel.h"

namespace ew::cso {

namespace {

std::string Num(double v) { return optim::FormatNumber(v); }

double MassOf(const PlantFamily& f, double p) { return f.mass ? f.mass(p) : p; }

// The family frozen at one value: the plant is evaluated once (a true-model plant is an
// eigen-solve of the structure, which the optimizers would otherwise repeat per evaluation).
PlantFamily Frozen(const PlantFamily& family, double p, const lti::StateSpace& g) {
  PlantFamily f;
  f.name = family.name;
  f.parameter = family.parameter;
  auto shared = std::make_shared<const lti::StateSpace>(g);
  f.plant = [shared, p](double q) {
    if (q != p) throw std::logic_error("frozen plant family evaluated off its value");
    return *shared;
  };
  f.mass = family.mass;
  return f;
}

// Modal frequencies of a plant in the form of eq. (3-4): ω_r = sqrt(−A(n + r, r)).
std::vector<double> SlotFrequencies(const lti::StateSpace& g) {
  const long n = g.A.rows() / 2;
  std::vector<double> w(n);
  for (long r = 0; r < n; ++r) w[r] = std::sqrt(std::max(0.0, -g.A(n + r, r)));
  return w;
}

}  // namespace

std::optional<OptionError> ParetoOptions::Validate() const {
  if (values.empty()) return OptionError{"values", "expected at least one parameter value, got none"};
  for (size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k]))
      return OptionError{"values[" + std::to_string(k) + "]", "expected a finite number, got " + Num(values[k])};
    if (values[k] < cso.p.lower || values[k] > cso.p.upper)
      return OptionError{"values[" + std::to_string(k) + "]",
                         "expected a value in the bounds [" + Num(cso.p.lower) + ", " + Num(cso.p.upper) +
                             "], got " + Num(values[k])};
  }
  if (threads < 1 || threads > 64)
    return OptionError{"threads", "expected an integer in [1, 64], got " + std::to_string(threads)};
  CsoOptions o = cso;
  o.start.p = values[0];
  return o.Validate();
}

ParetoFront ComputeParetoFront(const PlantFamily& family, const ParetoOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ParetoFront front;
  if (auto bad = options.Validate()) {
    front.status = CsoStatus::kInvalidInput;
    front.message = bad->field + ": " + bad->message;
    return front;
  }
  if (!family.plant) {
    front.status = CsoStatus::kInvalidInput;
    front.message = "plant family: expected a plant function, got none";
    return front;
  }
  const size_t n = options.values.size();
  front.points.resize(n);
  std::atomic<bool> cancelled{false};
  std::mutex mu;
  size_t done = 0;
  core::Control control;
  control.cancelled = [&cancelled] { return cancelled.load(); };
  core::ParallelFor(n, options.threads, [&](size_t k) {
    ParetoPoint& pt = front.points[k];
    pt.p = options.values[k];
    CsoOptions o = options.cso;
    o.optimize_p = false;
    o.start.p = pt.p;
    // Progress of a point is not forwarded (points run concurrently); cancel is.
    o.progress = [&cancelled](const optim::Progress&) { return !cancelled.load(); };
    try {
      pt.mass = MassOf(family, pt.p);
      const PlantFamily frozen = Frozen(family, pt.p, family.plant(pt.p));
      pt.result = options.nested ? OptimizeNested(frozen, o) : OptimizeIntegrated(frozen, o);
    } catch (const std::exception& e) {
      pt.result.status = CsoStatus::kSolverError;
      pt.result.message = family.name + " at " + family.parameter + " = " + Num(pt.p) + ": " + e.what();
    }
    std::lock_guard<std::mutex> lock(mu);
    ++done;
    if (options.progress && !options.progress(done, n, pt)) cancelled.store(true);
  }, control);

  double best = -1.0;
  for (size_t k = 0; k < n; ++k) {
    const ParetoPoint& pt = front.points[k];
    front.iterations += pt.result.iterations;
    front.evaluations += pt.result.evaluations;
    if (pt.result.status == CsoStatus::kCancelled) cancelled.store(true);
    if (!pt.ok()) {
      ++front.failed;
      continue;
    }
    if (pt.result.x.omega_b > best) {
      best = pt.result.x.omega_b;
      front.best = (long)k;
    }
  }
  front.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (cancelled.load()) {
    front.status = CsoStatus::kCancelled;
    front.message = "cancelled after " + std::to_string(done) + " of " + std::to_string(n) + " points";
  } else if (front.best < 0) {
    front.status = CsoStatus::kInfeasible;
    // The first point's reason stands for all (they usually fail alike).
    front.message = "no feasible design at any of the " + std::to_string(n) + " values; at " +
                    family.parameter + " = " + Num(front.points[0].p) + ": " +
                    front.points[0].result.message;
  } else {
    front.status = CsoStatus::kOk;
    front.message = std::to_string(n - front.failed) + " of " + std::to_string(n) + " points feasible";
  }
  return front;
}

std::vector<ModeSwitch> ModeSwitches(const PlantFamily& family, const std::vector<double>& values) {
  std::vector<ModeSwitch> out;
  std::vector<int> prev_rank;
  for (size_t k = 0; k < values.size(); ++k) {
    const std::vector<double> w = SlotFrequencies(family.plant(values[k]));
    std::vector<int> order(w.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&w](int a, int b) { return w[a] < w[b]; });
    std::vector<int> rank(w.size());
    for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = (int)i;
    if (k > 0 && rank.size() == prev_rank.size()) {
      for (size_t a = 0; a < rank.size(); ++a)
        for (size_t b = a + 1; b < rank.size(); ++b)
          if ((prev_rank[a] < prev_rank[b]) != (rank[a] < rank[b]))
            out.push_back({values[k - 1], values[k], (int)a, (int)b});
    }
    prev_rank = std::move(rank);
  }
  return out;
}

std::vector<AlphaChoice> AlphaSweep(const ParetoFront& front, const std::vector<double>& alphas,
                                    double wb_bar, double m_bar) {
  std::vector<AlphaChoice> out;
  for (double a : alphas) {
    AlphaChoice c;
    c.alpha = a;
    for (size_t k = 0; k < front.points.size(); ++k) {
      const ParetoPoint& pt = front.points[k];
      if (!pt.ok()) continue;
      const double obj = wb_bar / pt.result.x.omega_b + a * pt.mass / m_bar;
      if (c.index < 0 || obj < c.objective) {
        c.index = (long)k;
        c.objective = obj;
      }
    }
    out.push_back(c);
  }
  return out;
}

std::vector<ContourLevel> ObjectiveLocalMinima(const ParetoFront& front, double alpha,
                                               double wb_bar, double m_bar) {
  std::vector<long> idx;
  std::vector<double> obj;
  for (size_t k = 0; k < front.points.size(); ++k) {
    const ParetoPoint& pt = front.points[k];
    if (!pt.ok()) continue;
    idx.push_back((long)k);
    obj.push_back(wb_bar / pt.result.x.omega_b + alpha * pt.mass / m_bar);
  }
  std::vector<ContourLevel> out;
  for (size_t i = 0; i < obj.size(); ++i) {
    const bool left = i == 0 || obj[i] < obj[i - 1];
    const bool right = i + 1 == obj.size() || obj[i] <= obj[i + 1];
    if (left && right) out.push_back({idx[i], obj[i]});
  }
  std::sort(out.begin(), out.end(),
            [](const ContourLevel& a, const ContourLevel& b) { return a.objective < b.objective; });
  return out;
}

}  // namespace ew::cso
