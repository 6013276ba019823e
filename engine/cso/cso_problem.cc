#include "cso/cso_problem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <random>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/hinf_norm.h"
#include "lti/interconnect.h"
#include "lti/loop.h"
#include "lti/tunable.h"
#include "optim/bisection.h"
#include "optim/frequency_exchange.h"
#include "optim/line_search.h"
#include "optim/multi_start.h"

namespace ew::cso {

namespace {

using optim::Mat;
using optim::Vec;
using cd = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Num(double v) { return optim::FormatNumber(v); }

// ---------------------------------------------------------------------------------------------
// Variables of the NLPs: [p (if optimized)], log Kp, log ωc, then log ωb (integrated) or the
// epigraph variable t ≥ |Wp S(jω_i)|² (nested inner problem, ωb fixed).
struct Layout {
  bool has_p = false;
  bool inner = false;  // t instead of log ωb
  int ip = -1, ikp = 0, iwc = 1, ilast = 2;
  int n = 3;
};

Layout MakeLayout(bool optimize_p, bool inner) {
  Layout l;
  l.has_p = optimize_p;
  l.inner = inner;
  int k = 0;
  if (optimize_p) l.ip = k++;
  l.ikp = k++;
  l.iwc = k++;
  l.ilast = k++;
  l.n = k;
  return l;
}

DesignPoint Decode(const Layout& l, const Vec& x, const DesignPoint& fixed) {
  DesignPoint d = fixed;
  if (l.has_p) d.p = x[l.ip];
  d.kp = std::exp(x[l.ikp]);
  d.omega_c = std::exp(x[l.iwc]);
  if (!l.inner) d.omega_b = std::exp(x[l.ilast]);
  return d;
}

Vec Encode(const Layout& l, const DesignPoint& d, double t) {
  Vec x(l.n);
  if (l.has_p) x[l.ip] = d.p;
  x[l.ikp] = std::log(d.kp);
  x[l.iwc] = std::log(d.omega_c);
  x[l.ilast] = l.inner ? t : std::log(d.omega_b);
  return x;
}

// Clamps a start point into the bounds (multi-start samples are inside already).
DesignPoint Clamp(const CsoOptions& o, DesignPoint d) {
  d.p = std::clamp(d.p, o.p.lower, o.p.upper);
  d.kp = std::clamp(d.kp, o.kp.lower, o.kp.upper);
  d.omega_c = std::clamp(d.omega_c, o.omega_c.lower, o.omega_c.upper);
  d.omega_b = std::clamp(d.omega_b, o.omega_b.lower, o.omega_b.upper);
  return d;
}

double MassOf(const PlantFamily& f, double p) { return f.mass ? f.mass(p) : p; }
// m̄ of eq. (2-4): the largest mass over the bounds of p ("over-bar refers to the maximum",
// §2-5): at the upper bound for the 2-mass m, at the lower bound for the hole height Hy.
double MassBar(const PlantFamily& f, const CsoOptions& o) {
  return std::max(MassOf(f, o.p.lower), MassOf(f, o.p.upper));
}

// Relative step of the central difference in p (G(p) has no analytic p-derivative for a
// general family; the PDSS and network models are smooth in p).
double StepFor(double p) { return 1e-6 * std::max(1.0, std::abs(p)); }

// ---------------------------------------------------------------------------------------------
// What the constraint rows of one NLP need at an iterate, memoized: the plant at p (its model,
// poles and frequency-response evaluator, and its response on the NLP's sampled frequencies) and
// the closed-loop poles at (p, Kp, ωc). The backends ask for the same point several times
// (values, Jacobian, MaxViolation), the central differences of the stability rows step variables
// the loop does not depend on (t, ωb), and in the nested inner problem p is fixed: the plant is
// then evaluated once per NLP instead of at every evaluation. A few recent entries are kept
// (a central difference visits p − h, p + h and p in turn). One NLP is solved by one thread.
class LoopCache {
 public:
  struct Plant {
    double p = 0.0;
    lti::StateSpace G;
    Eigen::VectorXcd poles;  // lti::Poles(G)
    std::optional<lti::FrequencyResponseEvaluator> response;
    std::vector<cd> sampled;  // G(jω_i) on the NLP's sampled set, filled by SampledLoop
  };

  explicit LoopCache(const PlantFamily& family) : family_(family) {
    plants_.reserve(kPlants);  // no reallocation: entries are returned by reference
    loops_.reserve(kLoops);
  }

  Plant& PlantAt(double p) {
    for (Plant& e : plants_)
      if (e.p == p) return e;
    Plant e;
    e.p = p;
    e.G = family_.plant(p);
    e.poles = lti::Poles(e.G);
    e.response.emplace(e.G);
    return Insert(plants_, next_plant_, kPlants, std::move(e));
  }

  // Poles of the unity-feedback loop of C(Kp, ωc)·G(p), sorted as lti::Poles sorts.
  const Eigen::VectorXcd& ClosedLoopPoles(double p, double kp, double omega_c) {
    for (const Loop& e : loops_)
      if (e.p == p && e.kp == kp && e.omega_c == omega_c) return e.poles;
    const lti::StateSpace C = lti::LeadRollOffController(kp, omega_c).ToStateSpace();
    Loop e{p, kp, omega_c, lti::ClosedLoopPoles(PlantAt(p).G, C)};
    return Insert(loops_, next_loop_, kLoops, std::move(e)).poles;
  }

 private:
  struct Loop {
    double p, kp, omega_c;
    Eigen::VectorXcd poles;
  };
  static constexpr size_t kPlants = 4, kLoops = 8;

  template <class T>
  static T& Insert(std::vector<T>& ring, size_t& next, size_t capacity, T&& e) {
    if (ring.size() < capacity) {
      ring.push_back(std::move(e));
      return ring.back();
    }
    T& slot = ring[next];
    next = (next + 1) % capacity;
    slot = std::move(e);
    return slot;
  }

  const PlantFamily& family_;
  std::vector<Plant> plants_;
  std::vector<Loop> loops_;
  size_t next_plant_ = 0, next_loop_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The sampled constraint rows f_i = |Wp S(jω_i)|² (minus t for the inner problem) with their
// analytic derivatives in the controller and weight parameters and a central difference of
// G(jω_i) in p. Memoizes the last x (backends ask for values and Jacobian separately).
class SampledLoop {
 public:
  SampledLoop(std::shared_ptr<LoopCache> cache, const Layout& layout, const DesignPoint& fixed,
              const CsoOptions& o, std::vector<double> omega)
      : cache_(std::move(cache)), layout_(layout), fixed_(fixed), A_(o.A), M_(o.M),
        omega_(std::move(omega)) {}

  int rows() const { return static_cast<int>(omega_.size()); }

  void Values(const Vec& x, Vec& out) {
    Update(x);
    out = f_;
  }
  void Jacobian(const Vec& x, Vec& values) {
    Update(x);
    values.resize(jac_.size());
    long k = 0;
    for (long i = 0; i < jac_.rows(); ++i)
      for (long j = 0; j < jac_.cols(); ++j) values[k++] = jac_(i, j);
  }

 private:
  // G(jω_i) at p on the sampled set (computed once per plant entry of the cache).
  const std::vector<cd>& Response(double p) {
    LoopCache::Plant& e = cache_->PlantAt(p);
    if (e.sampled.size() != omega_.size()) {
      e.sampled.resize(omega_.size());
      for (size_t i = 0; i < omega_.size(); ++i) e.sampled[i] = e.response->EvaluateEntry(omega_[i], 0, 0);
    }
    return e.sampled;
  }

  void Update(const Vec& x) {
    if (has_ && x.size() == x_.size() && x == x_) return;
    const DesignPoint d = Decode(layout_, x, fixed_);
    const lti::LeadRollOffController C(d.kp, d.omega_c);
    const lti::PerformanceWeight W(d.omega_b, A_, M_);
    const double h = StepFor(d.p);
    // Copies: the cache may replace an entry while the neighbours are computed.
    const std::vector<cd> g = Response(d.p);
    std::vector<cd> gp, gm;
    if (layout_.has_p) {
      gp = Response(d.p + h);
      gm = Response(d.p - h);
    }
    const int m = rows();
    f_.resize(m);
    jac_.setZero(m, layout_.n);
    for (int i = 0; i < m; ++i) {
      const double w = omega_[i];
      const cd c = C.Response(w), wp = W.Response(w);
      const cd s = 1.0 / (1.0 + g[i] * c);
      const cd F = wp * s;
      f_[i] = std::norm(F) - (layout_.inner ? x[layout_.ilast] : 0.0);
      // d|F|² = 2 Re(conj(F) dF); dF = dWp S − Wp S² (dG C + G dC).
      const auto dcs = C.Gradient(w);  // d/dKp, d/dωc
      const cd dF_kp = -wp * s * s * g[i] * dcs[0];
      const cd dF_wc = -wp * s * s * g[i] * dcs[1];
      jac_(i, layout_.ikp) = 2.0 * std::real(std::conj(F) * dF_kp) * d.kp;  // log Kp
      jac_(i, layout_.iwc) = 2.0 * std::real(std::conj(F) * dF_wc) * d.omega_c;
      if (layout_.inner) {
        jac_(i, layout_.ilast) = -1.0;
      } else {
        const cd dF_wb = W.Gradient(w)[0] * s;
        jac_(i, layout_.ilast) = 2.0 * std::real(std::conj(F) * dF_wb) * d.omega_b;
      }
      if (layout_.has_p) {
        const cd dg = (gp[i] - gm[i]) / (2.0 * h);
        const cd dF_p = -wp * s * s * dg * c;
        jac_(i, layout_.ip) = 2.0 * std::real(std::conj(F) * dF_p);
      }
    }
    x_ = x;
    has_ = true;
  }

  std::shared_ptr<LoopCache> cache_;
  Layout layout_;
  DesignPoint fixed_;
  double A_, M_;
  std::vector<double> omega_;
  bool has_ = false;
  Vec x_, f_;
  Mat jac_;
};

// Largest real part of the closed-loop poles of G(p) under C (states of G and C).
double SpectralAbscissa(LoopCache& cache, const DesignPoint& d) {
  const Eigen::VectorXcd& poles = cache.ClosedLoopPoles(d.p, d.kp, d.omega_c);
  double a = -kInf;
  for (long i = 0; i < poles.size(); ++i) a = std::max(a, poles[i].real());
  return a;
}

// The exact ‖Wp S‖∞ and closed-loop stability of a design (no margins: the cheap part of
// CheckDesign, used inside the exchange and the ωb bisection), and the local maxima of
// |Wp S(jω)| above `above` on a grid that resolves the lightly damped poles of the loop.
struct Exact {
  bool evaluated = false;
  bool stable = false;
  double norm = kInf;
  double peak = 0.0;
  std::vector<double> maxima;
  bool feasible() const { return evaluated && stable && norm <= 1.0 + 1e-12; }
};

Exact ExactNorm(const PlantFamily& family, const DesignPoint& d, double A, double M,
                double above = kInf) {
  Exact e;
  try {
    const lti::LeadRollOffController C(d.kp, d.omega_c);
    const lti::PerformanceWeight W(d.omega_b, A, M);
    const lti::StateSpace G = family.plant(d.p);
    const lti::OneDofLoop lp = lti::MakeOneDofLoop(G, C.ToStateSpace());
    e.evaluated = true;
    e.stable = lp.closed_loop_stable;
    if (!e.stable) return e;
    const lti::StateSpace wps = lti::Series(lp.S, W.ToStateSpace());
    const lti::HinfResult h = lti::HinfNorm(wps);
    if (h.status != lti::HinfStatus::kOk) {
      // A pole on the axis, or a norm that did not converge (only a lower bound): feasibility
      // cannot be certified, so the point counts as not admissible.
      e.stable = h.status != lti::HinfStatus::kNotConverged ? false : e.stable;
      e.norm = kInf;
      return e;
    }
    e.norm = h.norm;
    e.peak = h.peak_frequency;
    if (std::isfinite(above)) {
      const std::vector<double> grid = lti::AdaptiveFrequencyGrid(wps, 1e-2, 1e4, 200);
      const lti::FrequencyResponseEvaluator ev(wps);
      std::vector<double> a(grid.size());
      for (size_t i = 0; i < grid.size(); ++i) a[i] = std::abs(ev.EvaluateEntry(grid[i], 0, 0));
      for (size_t i = 1; i + 1 < grid.size(); ++i)
        if (a[i] > above && a[i] >= a[i - 1] && a[i] >= a[i + 1]) e.maxima.push_back(grid[i]);
    }
  } catch (const std::exception&) {
    e.evaluated = false;
  }
  return e;
}

// |Wp S|² on frequency patterns attached to the lightly damped poles λ (upper half plane) of the
// closed loop and of the plant: ω = |λ|(1 + kζ), k = −kPoleSpread … kPoleSpread, ζ = −Re λ/|λ|
// (the pattern of lti::AdaptiveFrequencyGrid). The poles move with x, and so do these samples:
// they follow the narrow resonance peaks that a fixed frequency set misses between iterates.
// Poles by increasing |λ|; rows without a pole are 0 (a pair that becomes real leaves at
// ω → 0, where |Wp S|² → 0 because the loop has integral action: continuous).
constexpr int kPoleSpread = 4;
constexpr double kLightDamping = 0.3;  // poles with ζ above this have no narrow peak

long PoleRows(long plant_states) {
  return ((plant_states + 3) / 2 + plant_states / 2) * (2 * kPoleSpread + 1);
}

void PoleSamples(LoopCache& cache, const DesignPoint& d, double A, double M, bool inner, double t,
                 Vec& out) {
  const lti::LeadRollOffController C(d.kp, d.omega_c);
  const lti::PerformanceWeight W(d.omega_b, A, M);
  std::vector<std::pair<double, double>> poles;  // |λ|, ζ
  auto take = [&poles](const Eigen::VectorXcd& p) {
    const size_t first = poles.size();
    for (long i = 0; i < p.size(); ++i)
      if (p[i].imag() > 0) poles.emplace_back(std::abs(p[i]), -p[i].real() / std::abs(p[i]));
    std::sort(poles.begin() + first, poles.end());
  };
  take(cache.ClosedLoopPoles(d.p, d.kp, d.omega_c));
  const LoopCache::Plant& plant = cache.PlantAt(d.p);
  take(plant.poles);
  const lti::FrequencyResponseEvaluator& ev = *plant.response;
  out.setZero();
  long row = 0;
  for (const auto& [wn, zeta] : poles) {
    for (int k = -kPoleSpread; k <= kPoleSpread && row < out.size(); ++k, ++row) {
      if (zeta > kLightDamping) continue;
      const double w = wn * std::max(0.05, 1.0 + k * std::max(zeta, 1e-4));
      const cd s = 1.0 / (1.0 + ev.EvaluateEntry(w, 0, 0) * C.Response(w));
      out[row] = std::norm(W.Response(w) * s);
    }
  }
  if (inner) out.array() -= t;
}

// ---------------------------------------------------------------------------------------------
// The NLP on a given frequency set.
struct Nlp {
  optim::Problem problem;
  std::shared_ptr<SampledLoop> sampled;
};

Nlp BuildNlp(const PlantFamily& family, const CsoOptions& o, const Layout& l,
             const DesignPoint& fixed, const std::vector<double>& omega) {
  Nlp nlp;
  optim::Problem& pr = nlp.problem;
  if (l.has_p) pr.AddVariable(family.parameter.empty() ? "p" : family.parameter, o.p.lower, o.p.upper);
  pr.AddVariable("log_Kp", std::log(o.kp.lower), std::log(o.kp.upper));
  pr.AddVariable("log_omega_c", std::log(o.omega_c.lower), std::log(o.omega_c.upper));
  if (l.inner) {
    pr.AddVariable("t", 0.0, kInf);
    Vec c = Vec::Zero(l.n);
    c[l.ilast] = 1.0;
    pr.AddLinearCost(c);
  } else {
    pr.AddVariable("log_omega_b", std::log(o.omega_b.lower), std::log(o.omega_b.upper));
    // eq. (2-4): ω̄b/ωb + α m/m̄ with ω̄b, m̄ the upper bounds.
    // Scaled by the objective at the start point (a positive factor: the same minimizer), so
    // that the backend sees a cost of order 1 whatever ω̄b is.
    const double m_bar = MassBar(family, o);
    const double scale = 1.0 / (o.omega_b.upper / fixed.omega_b + o.alpha * MassOf(family, fixed.p) / m_bar);
    const double wb_bar = o.omega_b.upper * scale;
    const double alpha = o.alpha * scale;
    const PlantFamily* fam = &family;
    pr.AddCost(
        "objective (2-4)",
        [l, fixed, wb_bar, m_bar, alpha, fam](const Vec& x) {
          const double p = l.has_p ? x[l.ip] : fixed.p;
          return wb_bar * std::exp(-x[l.ilast]) + alpha * MassOf(*fam, p) / m_bar;
        },
        [l, wb_bar, m_bar, alpha, fam](const Vec& x, Vec& g) {
          g[l.ilast] = -wb_bar * std::exp(-x[l.ilast]);
          if (l.has_p && alpha != 0.0) {
            const double p = x[l.ip], h = StepFor(p);
            g[l.ip] = alpha * (MassOf(*fam, p + h) - MassOf(*fam, p - h)) / (2.0 * h * m_bar);
          }
        });
  }
  auto cache = std::make_shared<LoopCache>(family);
  nlp.sampled = std::make_shared<SampledLoop>(cache, l, fixed, o, omega);
  optim::NonlinearConstraint c;
  c.name = "|Wp S(jw_i)|^2";
  const int m = nlp.sampled->rows();
  c.lower = Vec::Constant(m, -kInf);
  c.upper = Vec::Constant(m, l.inner ? 0.0 : 1.0);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < l.n; ++j) c.pattern.emplace_back(i, j);
  auto s = nlp.sampled;
  c.values = [s](const Vec& x, Vec& out) { s->Values(x, out); };
  c.jacobian = [s](const Vec& x, Vec& v) { s->Jacobian(x, v); };
  pr.AddConstraint(std::move(c));
  pr.AddConstraint("closed-loop spectral abscissa", Vec::Constant(1, -kInf),
                   Vec::Constant(1, -o.stability_margin), [l, fixed, cache](const Vec& x, Vec& out) {
                     out[0] = SpectralAbscissa(*cache, Decode(l, x, fixed));
                   });
  const long pairs = PoleRows(cache->PlantAt(fixed.p).G.states());
  const double A = o.A, M = o.M;
  const int it = l.ilast;
  pr.AddConstraint("|Wp S(j Im lambda_k)|^2", Vec::Constant(pairs, -kInf),
                   Vec::Constant(pairs, l.inner ? 0.0 : 1.0),
                   [l, fixed, cache, A, M, it](const Vec& x, Vec& out) {
                     PoleSamples(*cache, Decode(l, x, fixed), A, M, l.inner, l.inner ? x[it] : 0.0, out);
                   });
  return nlp;
}

// The exchange set of the sampled rows: ω > 0 (the exact H∞ norm is a supremum over all positive
// frequencies, not only over the range of the initial grid); a peak within 1e-9·ω of a sampled
// frequency is sampled already; converged when ‖Wp S‖∞ ≤ bound·(1 + hinf_tolerance).
optim::ExchangeOptions ExchangeOptionsOf(const CsoOptions& o) {
  return {.lower = std::numeric_limits<double>::denorm_min(), .upper = kInf,
          .max_rounds = o.max_exchange_rounds, .relative_tolerance = o.hinf_tolerance,
          .absolute_tolerance = 0.0, .merge_tolerance = 1e-9};
}

// Shared bookkeeping of one method run: backend, counters, progress with cumulative counts.
struct Runner {
  const PlantFamily& family;
  const CsoOptions& o;
  std::unique_ptr<optim::Solver> solver;
  CsoResult& out;
  bool cancelled = false;

  optim::SolveOptions SolveOpts() {
    optim::SolveOptions so;
    so.max_iterations = o.max_iterations;
    so.tolerance = o.tolerance;
    so.constraint_tolerance = 1e-7;
    const int offset = out.iterations;
    so.progress = [this, offset](const optim::Progress& p) {
      if (!o.progress) return true;
      optim::Progress q = p;
      q.iteration += offset;
      const bool go = o.progress(q);
      if (!go) cancelled = true;
      return go;
    };
    return so;
  }
};

double Objective(const PlantFamily& family, const CsoOptions& o, const DesignPoint& d);

// Outcome of one frequency-exchange solve.
struct Exchange {
  CsoStatus status = CsoStatus::kSolverError;
  std::string message;
  DesignPoint x;
  double t = 0.0;  // inner: the sampled bound on |Wp S|²
  Exact exact;
};

// Solves the NLP on a growing frequency set (optim::SolveByFrequencyExchange) until the exact
// ‖Wp S‖∞ of the iterate is within hinf_tolerance of the sampled bound (1 for the integrated
// problem, √t for the inner problem). Each round adds the exact peak frequency and the other local
// maxima of |Wp S| above the bound. An iterate that is unstable after an iteration limit is solved
// again from there (the spectral-abscissa constraint pulls it back); a converged unstable iterate
// ends the exchange.
Exchange SolveWithExchange(Runner& run, const Layout& l, const DesignPoint& start,
                           std::vector<double>& omega) {
  using Round = optim::ExchangeRound;
  const CsoOptions& o = run.o;
  const optim::ExchangeOptions eo = ExchangeOptionsOf(o);
  Exchange ex;
  DesignPoint d = start;
  double t = 0.0;
  if (l.inner) {  // start t above the sampled maximum at the start point
    const Nlp nlp = BuildNlp(run.family, o, l, start, omega);
    Vec f;
    nlp.sampled->Values(Encode(l, start, 0.0), f);
    t = 1.1 * f.maxCoeff() + 1e-3;
  }
  // Seed the set with the exact peak of the start (when the start loop is stable).
  if (const Exact e0 = ExactNorm(run.family, start, o.A, o.M); e0.stable) optim::AddFrequency(omega, e0.peak, eo);
  double previous = kInf;
  int unstable_restarts = 0;
  optim::SolveStatus solved = optim::SolveStatus::kSolverError;  // of the last checked round
  std::string what;                                                // "backend: status" of it
  const optim::ExchangeResult xr =
      optim::SolveByFrequencyExchange(omega, eo, [&](const std::vector<double>& set, int) {
        Nlp nlp = BuildNlp(run.family, o, l, d, set);
        const optim::Result r = run.solver->Solve(nlp.problem, Encode(l, d, t), run.SolveOpts());
        run.out.iterations += r.iterations;
        run.out.evaluations += r.function_evaluations;
        run.out.nlp_solves += 1;
        run.out.exchange_rounds += 1;
        if (r.status == optim::SolveStatus::kCancelled || run.cancelled) {
          ex.status = CsoStatus::kCancelled;
          ex.message = "cancelled";
          return Round::Stop();
        }
        if (r.status == optim::SolveStatus::kInvalidInput || r.x.size() != l.n || !r.x.allFinite()) {
          ex.status = CsoStatus::kSolverError;
          ex.message = r.solver + ": " + optim::ToString(r.status) + " (" + r.backend_message + ")";
          return Round::Stop();
        }
        d = Decode(l, r.x, d);
        if (l.inner) t = r.x[l.ilast];
        const double bound = l.inner ? std::sqrt(std::max(t, 0.0)) : 1.0;
        ex.x = d;
        ex.t = t;
        ex.exact = ExactNorm(run.family, d, o.A, o.M, bound);
        if (!ex.exact.evaluated) {
          ex.status = CsoStatus::kSolverError;
          ex.message = "the plant could not be evaluated at " + run.family.parameter + " = " + Num(d.p);
          return Round::Stop();
        }
        if (ex.exact.stable) unstable_restarts = 0;
        what = r.solver + ": " + optim::ToString(r.status);
        if (!ex.exact.stable) {
          // Restart from an unstable iterate after an iteration limit, a few times in a row.
          if (r.status == optim::SolveStatus::kIterationLimit && ++unstable_restarts <= 3)
            return Round::Retry();
          ex.status = CsoStatus::kInfeasible;
          ex.message = what + "; the closed loop of the solution is unstable";
          return Round::Stop();
        }
        // Converged when the exact norm meets the sampled bound and a solve restarted from the
        // previous solution no longer moves the objective (local backends such as SLSQP can stop
        // early on the kinks of the pole-attached rows; a restart from there continues).
        const double objective = l.inner ? t : Objective(run.family, o, d);
        const bool settled = std::abs(objective - previous) <= 1e-7 * std::abs(objective);
        previous = objective;
        solved = r.status;
        Round round;
        round.worst_value = ex.exact.norm;
        round.bound = bound;
        round.worst_frequency = ex.exact.peak;
        round.other_maxima = ex.exact.maxima;
        round.settled = settled;
        round.at_iteration_limit = r.status == optim::SolveStatus::kIterationLimit;
        return round;
      });
  switch (xr.status) {
    case optim::ExchangeStatus::kStopped:  // ex says why
      break;
    case optim::ExchangeStatus::kConverged:
      ex.status = solved == optim::SolveStatus::kSolved           ? CsoStatus::kOk
                  : solved == optim::SolveStatus::kIterationLimit ? CsoStatus::kNotConverged
                  : solved == optim::SolveStatus::kInfeasible     ? CsoStatus::kInfeasible
                                                                   : CsoStatus::kSolverError;
      ex.message = what + " after " + std::to_string(xr.rounds) + " exchange round(s), " +
                   std::to_string(omega.size()) + " frequencies";
      break;
    case optim::ExchangeStatus::kStalled:
      ex.status = CsoStatus::kNotConverged;
      ex.message = what + "; the exact H-infinity peak at " + Num(ex.exact.peak) +
                   " rad/s is sampled already but exceeds the bound";
      break;
    case optim::ExchangeStatus::kMaxRounds:
      ex.status = CsoStatus::kNotConverged;
      ex.message = "frequency exchange did not converge in " + std::to_string(o.max_exchange_rounds) +
                   " rounds (max_exchange_rounds); ||Wp S||inf = " + Num(ex.exact.norm);
      break;
    case optim::ExchangeStatus::kInvalidInput:  // not after CsoOptions::Validate; never hidden
      ex.status = CsoStatus::kSolverError;
      ex.message = "frequency exchange: " + xr.message;
      break;
  }
  return ex;
}

// ‖Wp S‖∞ grows monotonically with ωb at fixed G and C (|Wp(jω)|² increases with ωb for A < M),
// so the largest exactly feasible ωb below a slightly infeasible one is found by bisection
// (optim::FindMonotoneBound): steps of 0.1 % down from the optimum to bracket it, then bisection
// to 1e-13 relative.
bool RestoreFeasibility(const PlantFamily& family, const CsoOptions& o, DesignPoint& d,
                        const Exact& exact) {
  if (exact.feasible()) return true;
  if (!exact.evaluated || !exact.stable) return false;
  const optim::MonotoneBoundOptions bo{.limit = o.omega_b.lower, .factor = 0.999, .max_bracket_steps = 60,
                                       .relative_tolerance = 1e-13, .max_bisections = 60};
  DesignPoint t = d;
  const optim::BisectionResult b = optim::FindMonotoneBound(d.omega_b, bo, [&](double wb) {
    t.omega_b = wb;
    return ExactNorm(family, t, o.A, o.M).feasible();
  });
  if (!b.found()) return false;
  d.omega_b = b.value;
  return true;
}

double Objective(const PlantFamily& family, const CsoOptions& o, const DesignPoint& d) {
  return o.omega_b.upper / d.omega_b + o.alpha * MassOf(family, d.p) / MassBar(family, o);
}

// Validation of the family and options common to both methods; false with out filled.
bool Prepare(const PlantFamily& family, const CsoOptions& o, CsoResult& out) {
  if (auto bad = o.Validate()) {
    out.status = CsoStatus::kInvalidInput;
    out.message = bad->field + ": " + bad->message;
    return false;
  }
  if (!family.plant) {
    out.status = CsoStatus::kInvalidInput;
    out.message = "plant family: expected a plant function, got none";
    return false;
  }
  try {
    const lti::StateSpace g = family.plant(o.start.p);
    g.Validate("plant");
    if (g.inputs() != 1 || g.outputs() != 1)
      throw InputError("plant", "a SISO model", std::to_string(g.outputs()) + "x" +
                                                    std::to_string(g.inputs()) + " outputs x inputs");
  } catch (const std::exception& e) {
    out.status = CsoStatus::kInvalidInput;
    out.message = family.name + " at " + family.parameter + " = " + Num(o.start.p) + ": " + e.what();
    return false;
  }
  return true;
}

std::unique_ptr<optim::Solver> PickSolver(const CsoOptions& o, const optim::Problem& pr,
                                          std::string* why) {
  if (o.solver == "auto") return optim::ChooseSolver(pr, why);
  for (auto& s : optim::AllSolvers())
    if (s->name() == o.solver) {
      if (!s->available()) {
        *why = "solver: " + o.solver + " is not available in this build";
        return nullptr;
      }
      if (auto sup = s->Supports(pr); !sup) {
        *why = "solver: " + o.solver + " does not support the CSO problem: " + sup.explanation;
        return nullptr;
      }
      return std::move(s);
    }
  *why = "solver: expected \"auto\" or a backend name, got \"" + o.solver + "\"";
  return nullptr;
}

void Finish(const PlantFamily& family, const CsoOptions& o, CsoResult& out,
            std::chrono::steady_clock::time_point t0) {
  out.objective = out.check.evaluated ? Objective(family, o, out.x) : 0.0;
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// ---------------------------------------------------------------------------------------------

const char* ToString(CsoStatus s) {
  switch (s) {
    case CsoStatus::kOk: return "ok";
    case CsoStatus::kInfeasible: return "infeasible";
    case CsoStatus::kNotConverged: return "not converged";
    case CsoStatus::kCancelled: return "cancelled";
    case CsoStatus::kInvalidInput: return "invalid input";
    case CsoStatus::kSolverError: return "solver error";
  }
  return "solver error";
}

std::optional<OptionError> CsoOptions::Validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  const std::pair<const char*, const Interval*> bounds[] = {
      {"p", &p}, {"Kp", &kp}, {"omega_c", &omega_c}, {"omega_b", &omega_b}};
  for (const auto& [name, b] : bounds) {
    if (!finite(b->lower) || !finite(b->upper))
      return OptionError{std::string("bounds.") + name,
                         "expected finite bounds, got [" + Num(b->lower) + ", " + Num(b->upper) + "]"};
    if (!(b->upper > b->lower))
      return OptionError{std::string("bounds.") + name,
                         "expected lower < upper, got [" + Num(b->lower) + ", " + Num(b->upper) + "]"};
    if (std::string(name) != "p" && !(b->lower > 0))
      return OptionError{std::string("bounds.") + name + ".lower",
                         "expected a positive number, got " + Num(b->lower)};
  }
  const std::pair<const char*, double> starts_[] = {
      {"start.p", start.p}, {"start.Kp", start.kp}, {"start.omega_c", start.omega_c},
      {"start.omega_b", start.omega_b}};
  for (const auto& [name, v] : starts_)
    if (!finite(v)) return OptionError{name, "expected a finite number, got " + Num(v)};
  if (!(start.p >= p.lower && start.p <= p.upper))
    return OptionError{"start.p", "expected a value in bounds.p [" + Num(p.lower) + ", " +
                                      Num(p.upper) + "], got " + Num(start.p)};
  for (const auto& [name, v] : {std::pair{"start.Kp", start.kp}, std::pair{"start.omega_c", start.omega_c},
                                std::pair{"start.omega_b", start.omega_b}})
    if (!(v > 0)) return OptionError{name, "expected a positive number, got " + Num(v)};
  if (!finite(alpha) || alpha < 0)
    return OptionError{"alpha", "expected a finite number >= 0, got " + Num(alpha)};
  if (!finite(A) || !(A > 0)) return OptionError{"weight.A", "expected a positive number, got " + Num(A)};
  if (!finite(M) || !(M > A))
    return OptionError{"weight.M", "expected a finite number > weight.A = " + Num(A) + ", got " + Num(M)};
  if (!finite(w_min) || !(w_min > 0)) return OptionError{"w_min", "expected a positive number, got " + Num(w_min)};
  if (!finite(w_max) || !(w_max > w_min))
    return OptionError{"w_max", "expected a finite number > w_min = " + Num(w_min) + ", got " + Num(w_max)};
  if (initial_frequencies < 2 || initial_frequencies > 10000)
    return OptionError{"initial_frequencies", "expected an integer in [2, 10000], got " +
                                                  std::to_string(initial_frequencies)};
  if (max_exchange_rounds < 1 || max_exchange_rounds > 1000)
    return OptionError{"max_exchange_rounds", "expected an integer in [1, 1000], got " +
                                                  std::to_string(max_exchange_rounds)};
  if (!finite(hinf_tolerance) || !(hinf_tolerance > 0) || hinf_tolerance > 1e-2)
    return OptionError{"hinf_tolerance", "expected a number in (0, 0.01], got " + Num(hinf_tolerance)};
  if (!finite(stability_margin) || stability_margin < 0)
    return OptionError{"stability_margin", "expected a finite number >= 0, got " + Num(stability_margin)};
  if (max_iterations < 1)
    return OptionError{"max_iterations", "expected a positive integer, got " + std::to_string(max_iterations)};
  if (!finite(tolerance) || !(tolerance > 0))
    return OptionError{"tolerance", "expected a positive number, got " + Num(tolerance)};
  if (starts < 1 || starts > 10000)
    return OptionError{"starts", "expected an integer in [1, 10000], got " + std::to_string(starts)};
  if (!finite(lambda) || !(lambda > 0 && lambda < 1))
    return OptionError{"lambda", "expected a number in (0, 1), got " + Num(lambda)};
  if (!finite(step0) || !(step0 > 0)) return OptionError{"step0", "expected a positive number, got " + Num(step0)};
  if (!finite(delta) || !(delta > 0) || !(delta < step0))
    return OptionError{"delta", "expected a positive number below step0 = " + Num(step0) + ", got " + Num(delta)};
  if (max_line_iterations < 1)
    return OptionError{"max_line_iterations", "expected a positive integer, got " +
                                                  std::to_string(max_line_iterations)};
  return std::nullopt;
}

std::string CsoResult::BriefReport() const {
  std::string s = method + " (" + (solver.empty() ? "no solver" : solver) + "): " + ToString(status);
  if (check.evaluated)
    s += ", p " + Num(x.p) + ", omega_b " + Num(x.omega_b) + ", omega_c " + Num(x.omega_c) +
         ", Kp " + Num(x.kp) + ", ||Wp S||inf " + Num(check.hinf_norm) + ", PM " +
         Num(check.pm_deg) + " deg, GM " + Num(check.gm_db) + " dB";
  s += ", " + std::to_string(iterations) + " NLP iterations in " + std::to_string(nlp_solves) +
       " solves, " + std::to_string(exchange_rounds) + " exchange rounds";
  if (method == "nested") s += ", " + std::to_string(line_iterations) + " line-search steps";
  if (!message.empty()) s += "; " + message;
  return s;
}

CsoCheck CheckDesign(const PlantFamily& family, const DesignPoint& x, double A, double M) {
  CsoCheck c;
  try {
    const lti::LeadRollOffController C(x.kp, x.omega_c);
    const lti::PerformanceWeight W(x.omega_b, A, M);
    const lti::LoopAnalysis a = lti::AnalyzeLoop(family.plant(x.p), C, W);
    c.evaluated = true;
    c.stable = a.loop.closed_loop_stable;
    c.spectral_abscissa = -kInf;
    for (long i = 0; i < a.loop.closed_loop_poles.size(); ++i)
      c.spectral_abscissa = std::max(c.spectral_abscissa, a.loop.closed_loop_poles[i].real());
    c.hinf_norm = (c.stable && a.wps.status == lti::HinfStatus::kOk) ? a.wps.norm : kInf;
    c.peak_frequency = a.wps.peak_frequency;
    c.margin = 1.0 - c.hinf_norm;
    c.pm_deg = a.margins.pm_deg;
    c.gm_db = a.margins.gm_db;
    c.gm_min_db = a.margins.gm_db;
    for (const lti::PhaseCrossover& x : a.margins.phase_crossovers)
      if (std::abs(x.gain_margin_db) < std::abs(c.gm_min_db)) c.gm_min_db = x.gain_margin_db;
    c.ms = a.margins.ms;
  } catch (const std::exception&) {
    c.evaluated = false;
  }
  return c;
}

CsoResult OptimizeIntegrated(const PlantFamily& family, const CsoOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CsoResult out;
  out.method = "integrated";
  if (!Prepare(family, o, out)) return out;
  const Layout l = MakeLayout(o.optimize_p, false);
  const DesignPoint start = Clamp(o, o.start);
  std::vector<double> omega = optim::LogGrid(o.w_min, o.w_max, o.initial_frequencies);
  Nlp proto = BuildNlp(family, o, l, start, omega);
  std::string why;
  Runner run{family, o, PickSolver(o, proto.problem, &why), out};
  if (!run.solver) {
    out.status = why.rfind("solver:", 0) == 0 ? CsoStatus::kInvalidInput : CsoStatus::kSolverError;
    out.message = why.empty() ? "no backend of this build supports the CSO problem" : why;
    return out;
  }
  out.solver = run.solver->name();
  optim::MultiStartOptions ms;
  ms.starts = o.starts;
  ms.seed = o.seed;
  const std::vector<Vec> starts = optim::SampleStarts(proto.problem, Encode(l, start, 0.0), ms);
  bool have = false;
  std::string last_message;
  CsoStatus last_status = CsoStatus::kInfeasible;
  for (const Vec& s : starts) {
    out.starts += 1;
    Exchange ex = SolveWithExchange(run, l, Decode(l, s, start), omega);
    if (ex.status == CsoStatus::kCancelled) {
      out.status = CsoStatus::kCancelled;
      out.message = "cancelled after " + std::to_string(out.starts) + " start(s)";
      Finish(family, o, out, t0);
      return out;
    }
    last_message = ex.message;
    last_status = ex.status;
    if (ex.status != CsoStatus::kOk && ex.status != CsoStatus::kNotConverged) continue;
    DesignPoint d = ex.x;
    if (!RestoreFeasibility(family, o, d, ex.exact)) continue;
    if (!have || Objective(family, o, d) < Objective(family, o, out.x)) {
      have = true;
      out.x = d;
      out.status = ex.status;
      out.message = ex.message;
    }
  }
  out.frequencies = omega;
  if (have) {
    out.check = CheckDesign(family, out.x, o.A, o.M);
    if (!out.check.feasible()) {  // cannot happen after RestoreFeasibility; never hidden
      out.status = CsoStatus::kSolverError;
      out.message = "the re-check of the optimum failed: ||Wp S||inf = " + Num(out.check.hinf_norm);
    }
  }
  if (!have) {
    // A local method cannot prove infeasibility: "infeasible" is "no feasible design found".
    out.status = last_status == CsoStatus::kSolverError ? last_status : CsoStatus::kInfeasible;
    out.message = "no feasible design from " + std::to_string(out.starts) + " start(s) with " +
                  family.name + " (bounds.omega_b = [" + Num(o.omega_b.lower) + ", " +
                  Num(o.omega_b.upper) + "]): " + last_message;
  }
  Finish(family, o, out, t0);
  return out;
}

CsoResult OptimizeNested(const PlantFamily& family, const CsoOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CsoResult out;
  out.method = "nested";
  if (!Prepare(family, o, out)) return out;
  const Layout l = MakeLayout(o.optimize_p, true);
  DesignPoint design = Clamp(o, o.start);
  std::vector<double> omega = optim::LogGrid(o.w_min, o.w_max, o.initial_frequencies);
  std::string why;
  Runner run{family, o, PickSolver(o, BuildNlp(family, o, l, design, omega).problem, &why), out};
  if (!run.solver) {
    out.status = why.rfind("solver:", 0) == 0 ? CsoStatus::kInvalidInput : CsoStatus::kSolverError;
    out.message = why.empty() ? "no backend of this build supports the CSO problem" : why;
    return out;
  }
  out.solver = run.solver->name();

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  // Figure 5-4: the line search on ωb (optim::FeasibilityLineSearch); a new ωb is feasible when
  // the inner problem min ‖Wp S‖∞ over p, x_c has an exactly feasible solution.
  // Above the bounds of ωb: treated as infeasible, nothing to solve.
  const optim::LineSearchOptions lo{.step0 = o.step0, .lambda = o.lambda, .delta = o.delta,
                                    .max_iterations = o.max_line_iterations,
                                    .upper = o.omega_b.upper, .reuse_tolerance = 1e-12};
  bool have = false;
  LineStep inner;             // the inner solve of the current step (norm, iterations)
  std::string start_failure;  // the inner solve's message when the start ωb is infeasible
  int stopped_at = 0;         // k of a cancel
  const auto solve_inner = [&](int k, double wb) {
    inner = LineStep{};
    DesignPoint x0 = design;
    x0.omega_b = wb;
    const int it0 = out.iterations;
    Exchange ex = SolveWithExchange(run, l, x0, omega);
    // The inner problem is not convex in x_c: when the start design is infeasible at the
    // start bandwidth (e.g. it does not stabilize this structure), try the seeded starts
    // (log-uniform in the bounds of Kp, ωc; hinfstruct's random starts) and keep the first
    // feasible one, or the lowest norm. Later steps warm-start from the last feasible design.
    for (int j = 1; j < o.starts && !have && ex.status != CsoStatus::kCancelled && !ex.exact.feasible(); ++j) {
      DesignPoint xs = x0;
      if (l.has_p) xs.p = o.p.lower + (o.p.upper - o.p.lower) * uniform(rng);
      xs.kp = o.kp.lower * std::pow(o.kp.upper / o.kp.lower, uniform(rng));
      xs.omega_c = o.omega_c.lower * std::pow(o.omega_c.upper / o.omega_c.lower, uniform(rng));
      Exchange e = SolveWithExchange(run, l, xs, omega);
      const auto norm = [](const Exchange& z) {
        return z.exact.evaluated && z.exact.stable ? z.exact.norm : kInf;
      };
      if (e.status == CsoStatus::kCancelled || e.exact.feasible() || norm(e) < norm(ex)) ex = e;
    }
    inner.inner_iterations = out.iterations - it0;
    if (ex.status == CsoStatus::kCancelled) {
      stopped_at = k;
      return optim::LineVerdict::kStop;
    }
    inner.hinf_norm = ex.exact.evaluated && ex.exact.stable ? ex.exact.norm : kInf;
    // The exact re-check decides: a stable design with ‖Wp S‖∞ ≤ 1 makes this ωb feasible
    // however the NLP ended (SLSQP can report "infeasible" on the kinks of the pole rows
    // from a point whose exact norm is well below 1).
    if (!ex.exact.feasible()) {
      if (!have) start_failure = std::move(ex.message);
      return optim::LineVerdict::kInfeasible;
    }
    design = ex.x;
    out.x = ex.x;
    out.message = ex.message;
    have = true;
    return optim::LineVerdict::kFeasible;
  };
  const auto record = [&](const optim::LinePoint& pt) {
    LineStep step = pt.reused ? LineStep{} : inner;
    step.k = pt.k;
    step.omega_b = pt.x;
    step.step = pt.step;
    step.feasible = pt.feasible;
    step.reused = pt.reused;
    out.history.push_back(step);
    out.line_iterations = pt.k + 1;
    if (o.progress) {
      optim::Progress pr;
      pr.iteration = out.iterations;
      pr.cost = o.omega_b.upper / pt.x;
      pr.infeasibility = std::max(0.0, step.hinf_norm - 1.0);
      if (!o.progress(pr)) {
        stopped_at = pt.k;
        return false;
      }
    }
    return true;
  };
  const optim::LineSearchResult ls = optim::FeasibilityLineSearch(design.omega_b, lo, solve_inner, record);
  out.line_iterations = ls.iterations;
  if (ls.status == optim::LineSearchStatus::kStopped) {
    out.status = CsoStatus::kCancelled;
    out.message = "cancelled at line-search step " + std::to_string(stopped_at);
    Finish(family, o, out, t0);
    return out;
  }
  if (ls.status == optim::LineSearchStatus::kInfeasibleStart) {
    inner.omega_b = design.omega_b;
    inner.step = o.step0;
    out.history.push_back(inner);
    out.status = CsoStatus::kInfeasible;
    out.message = "the start bandwidth start.omega_b = " + Num(design.omega_b) + " is infeasible: " +
                  (std::isfinite(inner.hinf_norm) ? "min ||Wp S||inf = " + Num(inner.hinf_norm)
                                                  : std::string("no stabilizing design found")) +
                  " (" + start_failure + ")";
    Finish(family, o, out, t0);
    return out;
  }
  if (ls.status == optim::LineSearchStatus::kInvalidInput) {  // not after CsoOptions::Validate
    out.status = CsoStatus::kInvalidInput;
    out.message = ls.message;
    Finish(family, o, out, t0);
    return out;
  }
  out.status = CsoStatus::kOk;
  out.check = CheckDesign(family, out.x, o.A, o.M);
  if (!out.check.feasible()) {  // the line search keeps only exactly feasible points
    out.status = CsoStatus::kSolverError;
    out.message = "the re-check of the optimum failed: ||Wp S||inf = " + Num(out.check.hinf_norm);
  }
  if (ls.status == optim::LineSearchStatus::kIterationLimit) {
    out.status = CsoStatus::kNotConverged;
    out.message = "line search stopped at max_line_iterations = " +
                  std::to_string(o.max_line_iterations) + " with step " + Num(ls.step);
  }
  out.frequencies = omega;
  Finish(family, o, out, t0);
  return out;
}

}  // namespace ew::cso
