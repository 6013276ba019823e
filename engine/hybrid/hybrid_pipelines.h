// The pipelines of thesis B Table 7.5 and their report: passive only (DSM, chapter 2 method of
// engine/assign), active only (partial_assignment.h), DSM then active, Algorithm 1 (initial
// guesses 1 and 2) then active, Algorithm 2 then active (rank_minimization.h).
//
// Per target i: the frequency error |f_i,des − f_i,obt| (Hz) and the cosine |u_desᵀ u_obt| /
// (‖u_des‖ ‖u_obt‖). With active control f_obt, u_obt are the closed-loop eigenpair of
// K̂ − B Gᵀ nearest to the target (u_obt = the projection (7.22) onto Ψ̂(ω_i)); for DSM only,
// the mode of (M̂, K̂) with the best cosine within ±10 % of the target (assign::MatchTargets).
// Norms: ‖ΔM‖_F, ‖ΔK‖_F (N/m) and the spectral norm ‖G‖_2 (N/m), 0 for a pipeline without one.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "hybrid/hybrid_spec.h"
#include "hybrid/partial_assignment.h"
#include "hybrid/rank_minimization.h"

namespace ew::hybrid {

enum class Pipeline { kActive, kDsm, kDsmActive, kAlg1Guess1, kAlg1Guess2, kAlg2 };
constexpr Pipeline kAllPipelines[] = {Pipeline::kDsm,        Pipeline::kActive,
                                      Pipeline::kDsmActive,  Pipeline::kAlg1Guess1,
                                      Pipeline::kAlg1Guess2, Pipeline::kAlg2};  // Table 7.5 order
/// "active_", "dsm_", "dsm_active_", "alg1_ig1_", "alg1_ig2_", "alg2_".
std::string PipelinePrefix(Pipeline p);
/// "DSM [23]", "Active control [35]", … (Table 7.5's column heads).
std::string PipelineTitle(Pipeline p);
bool PipelineIsActive(Pipeline p);

struct PipelineReport {
  Pipeline pipeline = Pipeline::kActive;
  bool ok = false;
  std::string message;                // why not (design or gain failure), or the design's status
  Eigen::VectorXd x;                  // modifications (SI), one per parameter
  Eigen::MatrixXd M, K, B, G;         // modified system, input matrix, gain (N × N_B; empty: none)
  Eigen::VectorXd freq_error_hz, cosine, obtained_hz;  // per target
  Eigen::VectorXd cos_before, cos_after;  // projection cosines onto Ψ(ω_i) and Ψ̂(ω_i)
  double norm_dM = 0, norm_dK = 0, norm_G = 0;
  RankMinResult design;               // how x was computed (empty for "active only")
  ActiveAssignment active;            // the gain computation (active pipelines)
};

/// The report of a pipeline for given modifications x (Table 7.5 from Table 7.4's columns):
/// no design step. Validates the spec (InputError naming the path); x of the wrong size is an
/// InputError at `field`.
PipelineReport EvaluateDesign(const HybridSpec& spec, Pipeline pipeline, const Eigen::VectorXd& x,
                              const std::string& field = "hybrid.x");

/// Every pipeline of Table 7.5 (the DSM design computed once and shared by "DSM", "DSM then
/// active" and Algorithm 1's initial guess 2).
std::vector<PipelineReport> RunPipelines(const HybridSpec& spec, const RankMinOptions& options = {});

/// Projection cosine of each target onto Ψ̂(ω_i) of M̂, K̂ (0 where the receptance does not exist).
Eigen::VectorXd ProjectionCosines(const HybridSpec& spec, const Eigen::MatrixXd& M,
                                  const Eigen::MatrixXd& K);

/// One row of the N_B sweep (§7.4.2, figure 7.2): the first N_B dofs actuated.
struct SweepRow {
  int nb = 0;
  double cos_open = 0;                 // before modification
  double cos_alg1 = 0, cos_alg2 = 0;   // min over targets of the cosine onto Ψ̂ after the design
  double seconds_alg1 = 0, seconds_alg2 = 0;
  std::string status_alg1, status_alg2;
};
/// For N_B in nb_values: spec with actuators 0 … N_B − 1, Algorithm 1 from initial guess 2 (the
/// passive design computed once: it does not depend on B; its time is `passive_seconds`) and
/// Algorithm 2.
struct SweepResult {
  std::vector<SweepRow> rows;
  double passive_seconds = 0;
  std::string passive_status;
};
SweepResult SweepActuators(const HybridSpec& spec, const std::vector<int>& nb_values,
                           const RankMinOptions& options = {});

}  // namespace ew::hybrid
