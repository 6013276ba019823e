#include "hybrid/hybrid_pipelines.h"

#include <algorithm>
#include <cmath>

#include "assign/assignment_report.h"
#include "core/input_error.h"
#include "hybrid/allowable_subspace.h"

namespace ew::hybrid {

std::string PipelinePrefix(Pipeline p) {
  switch (p) {
    case Pipeline::kActive: return "active_";
    case Pipeline::kDsm: return "dsm_";
    case Pipeline::kDsmActive: return "dsm_active_";
    case Pipeline::kAlg1Guess1: return "alg1_ig1_";
    case Pipeline::kAlg1Guess2: return "alg1_ig2_";
    case Pipeline::kAlg2: return "alg2_";
  }
  return "";
}

std::string PipelineTitle(Pipeline p) {
  switch (p) {
    case Pipeline::kActive: return "Active control [35]";
    case Pipeline::kDsm: return "DSM [23]";
    case Pipeline::kDsmActive: return "DSM + active control";
    case Pipeline::kAlg1Guess1: return "Algorithm 1, initial guess 1";
    case Pipeline::kAlg1Guess2: return "Algorithm 1, initial guess 2";
    case Pipeline::kAlg2: return "Algorithm 2";
  }
  return "";
}

bool PipelineIsActive(Pipeline p) { return p != Pipeline::kDsm; }

Eigen::VectorXd ProjectionCosines(const HybridSpec& s, const Eigen::MatrixXd& M,
                                  const Eigen::MatrixXd& K) {
  const Eigen::MatrixXd B = s.InputMatrix();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(s.targets.size());
  for (size_t i = 0; i < s.targets.size(); ++i) {
    try {
      const Eigen::MatrixXd Q = AllowableBasis(M, K, B, 2 * M_PI * s.targets[i].frequency_hz);
      c(i) = ProjectOnto(Q, s.targets[i].u).cosine;
    } catch (const InputError&) {
      c(i) = 0.0;  // ω_i is an eigenfrequency of (M̂, K̂): no receptance
    }
  }
  return c;
}

PipelineReport EvaluateDesign(const HybridSpec& spec, Pipeline pipeline, const Eigen::VectorXd& x,
                              const std::string& field) {
  spec.Validate();
  const HybridSpec s = spec.Reduced();
  if (x.size() != static_cast<Eigen::Index>(s.parameters.size()))
    throw InputError(field, std::to_string(s.parameters.size()) + " modifications (one per parameter)",
                     std::to_string(x.size()));
  PipelineReport r;
  r.pipeline = pipeline;
  r.x = x;
  r.M = s.ModifiedMass(x);
  r.K = s.ModifiedStiffness(x);
  r.B = s.InputMatrix();
  r.norm_dM = (r.M - s.M).norm();
  r.norm_dK = (r.K - s.K).norm();
  r.cos_before = ProjectionCosines(s, s.M, s.K);
  r.cos_after = ProjectionCosines(s, r.M, r.K);
  const int ne = static_cast<int>(s.targets.size());
  r.freq_error_hz = Eigen::VectorXd::Zero(ne);
  r.cosine = Eigen::VectorXd::Zero(ne);
  r.obtained_hz = Eigen::VectorXd::Zero(ne);
  if (!PipelineIsActive(pipeline)) {
    const assign::AssignmentSpec as = s.ToAssignment();
    const assign::Modes modes = assign::SolveModes(r.M, r.K);
    if (!modes.error.empty()) {
      r.message = modes.error;
      return r;
    }
    const auto match = assign::MatchTargets(as, modes);
    for (int i = 0; i < ne; ++i) {
      r.obtained_hz(i) = match[i].frequency_hz;
      r.freq_error_hz(i) = std::abs(match[i].error_hz);
      r.cosine(i) = match[i].cosine;
    }
    r.ok = true;
    return r;
  }
  std::vector<ActiveTarget> targets;
  for (const auto& t : s.targets) targets.push_back({t.frequency_hz, t.u});
  r.active = AssignActive(r.M, r.K, r.B, targets, "hybrid");
  if (!r.active.ok) {
    r.message = "active assignment: " + r.active.message;
    return r;
  }
  r.G = r.active.G;
  r.norm_G = r.G.jacobiSvd().singularValues()(0);
  for (int i = 0; i < ne; ++i) {
    r.obtained_hz(i) = r.active.obtained_hz(i);
    r.freq_error_hz(i) = std::abs(r.active.obtained_hz(i) - s.targets[i].frequency_hz);
    r.cosine(i) = r.active.obtained_cosine(i);
  }
  r.ok = true;
  return r;
}

std::vector<PipelineReport> RunPipelines(const HybridSpec& spec, const RankMinOptions& options) {
  spec.Validate();
  const HybridSpec s = spec.Reduced();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.parameters.size());
  const RankMinResult passive = PassiveAssignment(spec, options);
  std::vector<PipelineReport> out;
  auto add = [&](Pipeline p, const RankMinResult& design, bool designed) {
    PipelineReport r = EvaluateDesign(spec, p, designed && design.ok ? design.x : zero);
    r.design = design;
    if (designed && !design.ok) {
      r.ok = false;
      r.message = PipelineTitle(p) + ": the design failed: " + design.status;
    }
    out.push_back(std::move(r));
  };
  RankMinResult none;
  none.ok = true;
  none.x = zero;
  for (Pipeline p : kAllPipelines) {
    switch (p) {
      case Pipeline::kActive: add(p, none, false); break;
      case Pipeline::kDsm:
      case Pipeline::kDsmActive: add(p, passive, true); break;
      case Pipeline::kAlg1Guess1:
        add(p, MinimizeRankNonconvex(spec, InitialGuess::kZero, options), true);
        break;
      case Pipeline::kAlg1Guess2: {
        if (!passive.ok) {
          RankMinResult failed = passive;
          failed.ok = false;
          failed.status = "initial guess 2: the passive assignment failed: " + passive.status;
          add(p, failed, true);
          break;
        }
        RankMinResult d = MinimizeRankNonconvexFrom(spec, passive.x, options);
        d.seconds += passive.seconds;
        add(p, d, true);
        break;
      }
      case Pipeline::kAlg2: add(p, MinimizeRankTrace(spec, options), true); break;
    }
  }
  return out;
}

SweepResult SweepActuators(const HybridSpec& spec, const std::vector<int>& nb_values,
                           const RankMinOptions& options) {
  spec.Validate();
  SweepResult out;
  const RankMinResult passive = PassiveAssignment(spec, options);
  out.passive_seconds = passive.seconds;
  out.passive_status = passive.status;
  for (size_t k = 0; k < nb_values.size(); ++k) {
    const int nb = nb_values[k];
    if (nb < 1 || nb > spec.dofs())
      throw InputError("hybrid_sweep.nb_values[" + std::to_string(k) + "]",
                       "a number of actuators in 1.." + std::to_string(spec.dofs()), std::to_string(nb));
    HybridSpec s = spec;
    s.actuators.clear();
    for (int a = 0; a < nb; ++a) s.actuators.push_back(a);
    SweepRow row;
    row.nb = nb;
    const HybridSpec red = s.Reduced();
    row.cos_open = ProjectionCosines(red, red.M, red.K).minCoeff();
    const RankMinResult a1 = passive.ok ? MinimizeRankNonconvexFrom(s, passive.x, options) : passive;
    row.status_alg1 = passive.ok ? a1.status : "initial guess 2 failed: " + passive.status;
    row.seconds_alg1 = passive.ok ? a1.seconds : 0.0;
    row.cos_alg1 = passive.ok && a1.ok
                       ? ProjectionCosines(red, red.ModifiedMass(a1.x), red.ModifiedStiffness(a1.x)).minCoeff()
                       : 0.0;
    const RankMinResult a2 = MinimizeRankTrace(s, options);
    row.status_alg2 = a2.status;
    row.seconds_alg2 = a2.seconds;
    row.cos_alg2 = a2.ok ? ProjectionCosines(red, red.ModifiedMass(a2.x), red.ModifiedStiffness(a2.x)).minCoeff()
                         : 0.0;
    out.rows.push_back(std::move(row));
  }
  return out;
}

}  // namespace ew::hybrid
