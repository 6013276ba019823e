// Pareto front of bandwidth against mass (thesis A §6-5, figures 6-6, 6-10, 6-14) and what is
// read off it: the optimal mass as a function of the weight α of eq. (2-4) (figures 6-7, 6-11),
// and the objective contours of eq. (6-10), (6-11) (figure 6-12).
//
// The front ωb*(p) is the largest bandwidth a controller x_c = {Kp, ωc} of eq. (2-1) reaches on
// the structure at each fixed value p of the design parameter (the hole height Hy): one nested
// optimization (§5-3, figure 5-4, hinfstruct's scheme) or one integrated optimization over
// {Kp, ωc, ωb} per point. The points are independent and run in parallel.
//
// Since eq. (2-4) only involves ωb and m(p), its minimizer for any α is a point of the front
// (§6-5: "the solution ... can already be determined without using any optimization algorithm").
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cso/cso_problem.h"

namespace ew::cso {

struct ParetoPoint {
  double p = 0.0;
  double mass = 0.0;  // m(p) of the family (p itself when the family has no mass function)
  CsoResult result;   // x.omega_b is ωb*(p) when ok()
  bool ok() const {
    return result.check.feasible() &&
           (result.status == CsoStatus::kOk || result.status == CsoStatus::kNotConverged);
  }
};

struct ParetoOptions {
  /// Parameter values of the front (e.g. Hy = 5, 6, …, 85 %).
  std::vector<double> values;
  /// Bounds, weight, controller start and the nested or integrated settings; optimize_p is
  /// ignored (p is fixed at each value), start.p is overwritten.
  CsoOptions cso;
  bool nested = true;  // false: integrated optimization over {Kp, ωc, ωb} at each p
  int threads = 2;  // points solved in parallel (natively and in WASM)
  /// Called after each finished point (from a worker thread, under a lock): points done, total,
  /// the point just finished. Return false to cancel.
  std::function<bool(size_t done, size_t total, const ParetoPoint& point)> progress;

  /// Empty when valid, otherwise the first invalid option.
  std::optional<OptionError> Validate() const;
};

struct ParetoFront {
  CsoStatus status = CsoStatus::kSolverError;
  std::string message;
  std::vector<ParetoPoint> points;  // in the order of options.values
  long best = -1;                   // index of the largest ωb* (the α = 0 optimum), −1: none
  int failed = 0;                   // points without a feasible design
  int iterations = 0;               // NLP iterations, all points
  int evaluations = 0;              // NLP cost evaluations, all points
  double wall_seconds = 0.0;
  bool ok() const { return status == CsoStatus::kOk; }
};

/// The front over options.values of `family` (nested or integrated at each point). A point that
/// fails is kept with its status (the front reports it in `failed`); status kOk when at least
/// one point is feasible, kCancelled when cancelled, kInvalidInput for bad options.
ParetoFront ComputeParetoFront(const PlantFamily& family, const ParetoOptions& options);

/// The mode switches along a front: consecutive values p_k, p_{k+1} between which the order of
/// the modal frequencies of the plant changes (for the shape-ordered PDSS model: two slots
/// cross; for a frequency-ordered model: a slot's shape changes, which the caller detects
/// otherwise). The plant must be in the modal form of eq. (3-4) (A = [0 I; −Ω² −2ZΩ]).
struct ModeSwitch {
  double p_before = 0.0, p_after = 0.0;
  int slot_a = 0, slot_b = 0;  // the two slots (0-based) whose frequencies cross
};
std::vector<ModeSwitch> ModeSwitches(const PlantFamily& family, const std::vector<double>& values);

/// One α of the sweep (figures 6-7, 6-11): the front point minimizing eq. (2-4),
/// ω̄b/ωb*(p) + α·m(p)/m̄.
struct AlphaChoice {
  double alpha = 0.0;
  long index = -1;  // into front.points; −1 when no point is feasible
  double objective = 0.0;
};
/// `wb_bar`, `m_bar`: the normalizations of eq. (2-4) (the upper bound of ωb, the largest mass).
std::vector<AlphaChoice> AlphaSweep(const ParetoFront& front, const std::vector<double>& alphas,
                                    double wb_bar, double m_bar);

/// Figure 6-12 at one α: the front translated to y = ω̄b/ωb*(m) against x = m/m̄ … as masses, and
/// the local minima of obj = y + α·m/m̄ along it (eq. (6-10)); each gives the contour line
/// y = obj − α·m/m̄ of eq. (6-11) that touches the front from below.
struct ContourLevel {
  long index = -1;  // front point of the local minimum
  double objective = 0.0;
};
/// The local minima of obj along the feasible points of the front (in the order of the values),
/// sorted by increasing objective (the first is the global optimum).
std::vector<ContourLevel> ObjectiveLocalMinima(const ParetoFront& front, double alpha,
                                               double wb_bar, double m_bar);

}  // namespace ew::cso
