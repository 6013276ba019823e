// Sampling a parametric structure into coherent local modal models (thesis A §2-3, §3-2, §3-3,
// eq. (4-8)). Each parameter point p gives one StructuralSample: the eigen-solution of the
// structure at p, kept only where the models need it (mode values at the actuator and sensor
// dofs, at the characteristic dofs for ordering by shape, frequencies). From a set of samples,
// the local models Q_k keep `modes` modes in the chosen order and scaling:
//   * order kFrequency: the lowest modes in ascending frequency;
//   * order kShape: the lowest modes re-ordered by their MAC match on the characteristic dofs
//     against the lowest modes of a reference sample (FINDINGS.md; the block uses its outer
//     boundary dofs, as block_sweep's shape ordering does; lumped networks all dofs);
//   * scaling kMass: φᵀMφ = 1 (§3-2); kFirstEntry: first significant entry 1 (the scaling of
//     eq. (3-14)/(3-15), under which the 2-mass C = [1 −1 0 0] is fixed as in eq. (4-21)).
// The "true" models of the validation (§4-4) use every computed mode in frequency order.
//
// Parameters by model type: lumped networks: any plain (not derived) parameter of the network
// (e.g. "m" of thesis A §2-6; k(m) follows); block_with_hole: "Hy_percent" and "Hx_percent".
#pragma once

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "model/structural_model.h"
#include "lti/state_space.h"
#include "modal/modal_state_space.h"
#include "core/parallel.h"

namespace ew::pdss {

/// The eigen-solution of a structure at one parameter point, reduced to what models need.
struct StructuralSample {
  Eigen::VectorXd p;
  double mass_kg = 0.0;
  Eigen::VectorXd omega;        // rad/s of every computed mode, ascending
  Eigen::VectorXd zeta;         // damping ratio of every computed mode (ModalSetup)
  Eigen::MatrixXd io_modes;     // mass-normalized Φ at the io dofs (see SampleIo), n_io × k
  Eigen::VectorXd first_entry;  // φ_r at its first significant entry (FirstSignificantEntry)
  Eigen::MatrixXd shapes;       // Φ at the characteristic dofs, n_ch × k
  double residual_max = 0.0;    // relative eigen-residual (ModalResult::residual_max)
  double solve_seconds = 0.0;
};

/// Where the io dofs of the samples sit: B = μ⁻¹ Φ_ioᵀ L_io and C from `sensors` (dof = row of
/// io_modes). The same for every sample of a model.
struct SampleIo {
  Eigen::MatrixXd L;                        // n_io × inputs
  std::vector<modal::ModalSensor> sensors;  // dof: row of io_modes
};

/// The io layout of a structural model (lumped, block_with_hole). Throws ew::InputError for a
/// model type that has no parameters to sample (beam).
SampleIo SampleIoOf(const model::StructuralModel& model);

/// The parameter names a model type accepts, for messages.
std::vector<std::string> SampleableParameters(const model::StructuralModel& model);
/// Empty if `name` can be sampled on this model, else what was expected (for an InputError).
std::string CheckParameterName(const model::StructuralModel& model, const std::string& name);

/// Throws ew::InputError (path `path`) when `names`/`p` cannot be applied to the model: unknown or
/// derived parameter, a mass that becomes non-positive, a hole that is not on the mesh (cheap,
/// no solve).
void CheckParameterPoint(const model::StructuralModel& model, const std::vector<std::string>& names,
                         const Eigen::VectorXd& p, const std::string& path);

/// Solves the structure at p (num_modes of the model's modal setup). A solver failure is
/// reported in `*message` and returns nullptr.
std::shared_ptr<const StructuralSample> SolveSample(const model::StructuralModel& model,
                                                    const std::vector<std::string>& names,
                                                    const Eigen::VectorXd& p, std::string* message);

/// Process-wide memo of solved samples, keyed by a description of the model and the point, so
/// the studies of one project (and repeated runs) share their expensive eigen-solves.
class SampleCache {
 public:
  static SampleCache& Global();
  std::shared_ptr<const StructuralSample> Find(const std::string& key) const;
  void Insert(const std::string& key, std::shared_ptr<const StructuralSample> sample);
  void Clear();
  size_t size() const;

 private:
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<const StructuralSample>> map_;
};

struct SamplingOptions {
  int threads = 2;
  /// Identifies the model (e.g. its JSON); empty: no caching.
  std::string cache_key;
  SampleCache* cache = &SampleCache::Global();
};

struct SampleSet {
  bool ok = true;
  bool cancelled = false;
  std::string message;
  std::vector<std::string> names;  // parameter names
  Eigen::MatrixXd points;          // N × np
  SampleIo io;
  std::vector<std::shared_ptr<const StructuralSample>> samples;
  double seconds = 0.0;
  int solved = 0;  // samples solved here (the others came from the cache)
};

/// Solves the structure at every row of `points` (in parallel, cached). Call CheckParameterPoint
/// first for input errors with JSON paths; a solver failure or a cancel comes back in the set.
SampleSet SampleStructure(const model::StructuralModel& model, const std::vector<std::string>& names,
                          const Eigen::MatrixXd& points, const SamplingOptions& options = {},
                          const core::Control& control = {}, double progress_from = 0.0,
                          double progress_to = 1.0);

enum class ModeOrder { kFrequency, kShape };
enum class ModeScaling { kMass, kFirstEntry };

struct LocalModelOptions {
  int modes = 0;  // modes kept per local model; 0: all computed
  ModeOrder order = ModeOrder::kFrequency;
  ModeScaling scaling = ModeScaling::kMass;
  size_t reference_sample = 0;  // kShape: the sample whose lowest modes are the reference
  /// kShape: reference shapes (n_ch × modes) to use instead of a sample of the set, e.g. those of
  /// the fitting samples when the local models of a validation grid are ordered alike.
  Eigen::MatrixXd reference_shapes;
};

/// Per sample: the frequency positions of the kept modes, in slot order (kShape: slot r holds
/// the mode that matches reference mode r). Throws ew::InputError for more modes than computed
/// or a reference index out of range.
std::vector<std::vector<int>> SelectModes(const SampleSet& set, const LocalModelOptions& options);

/// The modal state-space model (eq. (3-4)–(3-7)) of sample s with the given modes, in that order.
lti::StateSpace LocalModel(const SampleSet& set, size_t s, const std::vector<int>& modes,
                           ModeScaling scaling);
/// The local models Q_k of eq. (4-8) of every sample.
std::vector<lti::StateSpace> LocalModels(const SampleSet& set, const LocalModelOptions& options);
/// The "true" model of sample s: every computed mode, frequency order, mass-normalized.
lti::StateSpace TrueModel(const SampleSet& set, size_t s);

/// Equally spaced points: the tensor grid of `counts[i]` values in [lo[i], hi[i]] (first
/// parameter fastest, as the basis of eq. (4-6)); counts[i] = 1 gives lo[i].
Eigen::MatrixXd TensorGrid(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                           const std::vector<int>& counts);
/// The tensor grid of given per-parameter value lists.
Eigen::MatrixXd TensorGrid(const std::vector<std::vector<double>>& values);

}  // namespace ew::pdss
