// Controller-structure optimization (CSO) of thesis A §2-5 and chapter 5 for one structural
// design parameter p (the mass m of the 2-mass showcase, §2-6):
//
//   minimize    ω̄b/ωb + α·m(p)/m̄                                     eq. (2-4)
//   subject to  ‖Wp S‖∞ < 1, closed loop internally stable           eq. (2-6), (2-8)
//               bounds on p, Kp, ωc, ωb                              eq. (2-7), (2-16)
//
// with S = (1 + G(p) C)⁻¹ (figure 5-1), C the lead/roll-off controller of eq. (2-1) (x_c =
// {Kp, ωc}) and Wp the weight of eq. (2-8) (A, M fixed). ω̄b and m̄ are the upper bounds of ωb
// and p ("over-bar refers to the maximum", §2-5).
//
// The non-smooth semi-infinite constraint is handled by frequency exchange: the NLP sees the
// smooth constraints |Wp S(jω_i)|² ≤ 1 on a finite set {ω_i} (a log grid at the start); after
// each solve the exact H∞ peak of the iterate (lti::HinfNorm) is added to the set and the NLP is
// solved again from there, until the exact norm is within `hinf_tolerance` of the bound. A final
// bisection on ωb alone (‖Wp S‖∞ grows monotonically with ωb at fixed G, C) makes the reported
// point satisfy ‖Wp S‖∞ ≤ 1 exactly. Closed-loop stability is an explicit constraint on the
// spectral abscissa of the closed-loop A. Every result is re-checked (exact H∞ norm, poles,
// margins) and carries a status and a message; numerical outcomes are never thrown.
//
// Methods: integrated (§5-2): all variables in one NLP, seeded multi-start; nested (§5-3,
// figure 5-4): a line search on ωb with step reduction λ and, at each ωb, the inner problem
// min_{p, x_c} ‖Wp S‖∞ (the scheme of hinfstruct), feasible when the minimum is below 1.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lti/state_space.h"
#include "optim/solver.h"

namespace ew::cso {

/// The structure side: the plant G(p) (SISO, force → measured position) for a design parameter
/// value p. `plant` may throw ew::InputError for a p outside its admissible set; the solvers
/// report that as a failed evaluation.
struct PlantFamily {
  std::string name;       // for messages: "true model", "PDSS model (mo = 3)"
  std::string parameter;  // "m"
  std::function<lti::StateSpace(double p)> plant;
  /// Mass of the structure at p for the α term of eq. (2-4); empty: the mass is p itself (§2-6).
  std::function<double(double p)> mass;
};

struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

/// A design point x_d = {p, Kp, ωc} with its bandwidth ωb.
struct DesignPoint {
  double p = 0.0;
  double kp = 0.0;
  double omega_c = 0.0;
  double omega_b = 0.0;
};

/// What went wrong with an option: the option's name and a message "expected …, got …".
struct OptionError {
  std::string field;
  std::string message;
};

struct CsoOptions {
  // Bounds, eq. (2-16) (Kp, ωc ∈ [0, ∞] in the thesis; the controller needs them positive, and
  // the NLP works on log Kp, log ωc, log ωb, so they are bounded away from 0 and ∞).
  Interval p{0.35, 1.4};
  Interval kp{1e-2, 1e4};
  Interval omega_c{1e-2, 1e3};
  Interval omega_b{1e-2, 1e3};
  /// false: p stays at start.p (thesis A Table 5-1 "True model" / "PDSS model" columns).
  bool optimize_p = true;
  /// Start point (Table 5-2 gives ωb(0); the controller start is the manual design of Table 5-1).
  DesignPoint start{0.875, 4.3146, 3.0, 1.0};
  double alpha = 0.0;  // weight of the mass term in eq. (2-4)
  double A = 0.001;    // Wp of eq. (2-8): low-frequency bound on |S|
  double M = 2.0;      //                  high-frequency bound on |S| (Ms < 2, §5-1)

  // Frequency exchange.
  double w_min = 1e-2;  // rad/s, initial log grid
  double w_max = 1e4;
  int initial_frequencies = 60;
  int max_exchange_rounds = 40;
  /// Relative excess of the exact ‖Wp S‖∞ over the sampled bound accepted before the ωb
  /// bisection makes the point exactly feasible.
  double hinf_tolerance = 1e-6;
  /// Closed-loop spectral abscissa ≤ −stability_margin (rad/s).
  double stability_margin = 1e-6;

  // NLP backend ("auto": optim::ChooseSolver, Ipopt natively, NLopt SLSQP in WASM).
  std::string solver = "auto";
  int max_iterations = 1000;  // per NLP solve (Table 5-2 "maximum iterations")
  double tolerance = 1e-9;    // NLP optimality tolerance

  // Seeded multi-start (Tables 5-2, 6-5 "random start"). Integrated: `starts` runs, the first
  // from `start`. Nested: when the inner solve from `start` is infeasible at the start
  // bandwidth, up to starts − 1 more inner solves there from random x_c.
  int starts = 1;
  std::uint64_t seed = 1;

  // Nested method (figure 5-4, Table 5-2).
  double lambda = 0.5;          // step reduction: 0.5 dichotomous, (√5 − 1)/2 golden (eq. (5-4))
  double step0 = 5.0;           // s(0), rad/s
  double delta = 0.1;           // stop when the step is below δ, rad/s
  int max_line_iterations = 100;

  /// Reported once per NLP iteration (cumulative iteration count over all solves of a method;
  /// cost: the backend's, i.e. eq. (2-4) relative to its value at the solve's start point, or the
  /// bound t on |Wp S|² of the nested inner problem); return false to cancel. For the nested
  /// method also once per line-search step, with cost = ω̄b/ωb(k) and infeasibility =
  /// max(0, ‖Wp S‖∞ − 1).
  optim::ProgressCallback progress;

  /// Empty when valid, otherwise the first invalid option.
  std::optional<OptionError> Validate() const;
};

enum class CsoStatus {
  kOk,             // a feasible optimum, re-checked
  kInfeasible,     // no feasible point found (e.g. the ωb lower bound is above any achievable)
  kNotConverged,   // frequency exchange or NLP did not settle; the point is the best feasible
  kCancelled,
  kInvalidInput,   // an option or the plant family is invalid (message names the field)
  kSolverError,
};
const char* ToString(CsoStatus s);

/// The exact re-check of a design point.
struct CsoCheck {
  bool evaluated = false;
  double hinf_norm = 0.0;       // ‖Wp S‖∞ by lti::HinfNorm (inf when unstable)
  double peak_frequency = 0.0;  // rad/s
  double margin = 0.0;          // 1 − ‖Wp S‖∞
  bool stable = false;          // all closed-loop poles in the open left half plane
  double spectral_abscissa = 0.0;
  double pm_deg = 0.0;          // L = CG, first gain crossover (the thesis tables' convention)
  double gm_db = 0.0;           // first phase crossover
  /// The smallest |GM| over all phase crossovers, with its sign (MATLAB's `margin`; what thesis
  /// A's chapter 6 tables report: with one phase crossover, as in Table 5-1, it is gm_db).
  double gm_min_db = 0.0;
  double ms = 0.0;              // ‖S‖∞
  bool feasible() const { return evaluated && stable && hinf_norm <= 1.0 + 1e-12; }
};

/// One step k of the nested line search (figures 5-5, 5-6).
struct LineStep {
  int k = 0;
  double omega_b = 0.0;
  double step = 0.0;       // s(k)
  bool feasible = false;
  double hinf_norm = 0.0;  // min over x_d of ‖Wp S‖∞ at this ωb (inner optimum)
  bool reused = false;     // ωb examined before (figure 5-4's check): no inner solve
  int inner_iterations = 0;
};

struct CsoResult {
  CsoStatus status = CsoStatus::kSolverError;
  std::string message;
  std::string method;  // "integrated", "nested"
  std::string solver;  // backend name
  DesignPoint x;
  double objective = 0.0;  // eq. (2-4) at x
  CsoCheck check;
  int iterations = 0;        // NLP iterations, all solves of the method together
  int evaluations = 0;       // NLP cost evaluations
  int nlp_solves = 0;
  int exchange_rounds = 0;   // frequency-exchange rounds, all solves together
  int line_iterations = 0;   // nested: outer steps k
  int starts = 0;            // integrated: multi-start runs
  std::vector<double> frequencies;  // the final exchange set (rad/s, sorted)
  std::vector<LineStep> history;    // nested
  double wall_seconds = 0.0;
  bool ok() const { return status == CsoStatus::kOk; }
  /// One line: "integrated (Ipopt): ok, m 0.88, ωb 4.21, ..., 12 iterations, 3 rounds".
  std::string BriefReport() const;
};

/// Exact analysis of G(p), C(Kp, ωc), Wp(ωb): ‖Wp S‖∞, stability, PM, GM. A plant that throws
/// gives evaluated = false.
CsoCheck CheckDesign(const PlantFamily& family, const DesignPoint& x, double A = 0.001,
                     double M = 2.0);

/// §5-2: all of p (if optimize_p), Kp, ωc, ωb in one NLP with frequency exchange; `starts`
/// seeded starts (the first is options.start), the best feasible is returned.
CsoResult OptimizeIntegrated(const PlantFamily& family, const CsoOptions& options);

/// §5-3, figure 5-4: line search on ωb from start.omega_b with step0 and reduction lambda; the
/// inner problem at each new ωb minimizes ‖Wp S‖∞ over p (if optimize_p) and x_c, warm-started
/// from the last feasible design. The result is the last feasible ωb with its inner optimum.
CsoResult OptimizeNested(const PlantFamily& family, const CsoOptions& options);

/// The golden step reduction of eq. (5-4).
inline constexpr double kGoldenLambda = 0.6180339887498949;

}  // namespace ew::cso
