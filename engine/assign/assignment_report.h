// What an assignment achieved: the modified system, its eigenpairs, each target matched to the
// obtained mode with the best cosine on the target's desired entries (not the nearest
// frequency: a spurious mode can sit within 0.03 Hz of the assigned one), frequency errors, the
// final residual and the frequency responses before and after (thesis B Tables 2.2–2.4, 3.2–3.6,
// figure 2.2).
//
// Modes of a system with massless dofs (an auxiliary mass driven to zero): a dof whose mass row
// and stiffness row are both zero (every connection zero) is removed; a massless dof that is
// still connected is condensed statically (exact for massless dofs); the remaining M is positive
// definite. Removed dofs get 0 in the expanded modes and are listed.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "assign/assignment_spec.h"

namespace ew::assign {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

struct Modes {
  Vec frequency_hz;           // ascending
  Mat shapes;                 // N × modes (full numbering, removed dofs 0), mass-normalized
  std::vector<int> removed;   // dofs without mass or connection
  std::string error;          // empty when solved
};

/// M(x) = M + Σ x_r dM_r and K(x) likewise.
Mat ModifiedMass(const AssignmentSpec& spec, const Vec& x);
Mat ModifiedStiffness(const AssignmentSpec& spec, const Vec& x);
Modes SolveModes(const Mat& M, const Mat& K);

/// Cosine |aᵀb| / (‖a‖‖b‖) of a target's desired entries with the same entries of `u` (0 when
/// either is zero).
double DesiredCosine(const TargetSpec& target, const Vec& u);

struct MatchedPair {
  std::string target;
  double target_hz = 0.0;
  int mode = -1;              // index into Modes (ascending frequency)
  double frequency_hz = 0.0;
  double error_hz = 0.0;      // obtained − desired
  double cosine = 0.0;        // on the desired entries
  /// The obtained vector scaled to the desired entries (least squares), N entries.
  Vec vector;
};

/// For each target the mode with the best cosine (ties: the nearer frequency) among the modes
/// within ±band·ω_h of the target (all modes when none is): best cosine alone would match the
/// feeder's 0.14 Hz bounce on its frame springs, a uniform translation of the tray too.
std::vector<MatchedPair> MatchTargets(const AssignmentSpec& spec, const Modes& modes, double band = 0.1);

/// |H_ij(f)| with H = [K(1 + iη) − ω² M]⁻¹ (structural damping η for clarity, figure 2.2), rows
/// `outputs`, one input `input`, at frequencies `hz`: |outputs| × |hz|, in m/N. Dofs without mass
/// and stiffness (auxiliary dofs not added) respond with 0.
Mat FrequencyResponse(const Mat& M, const Mat& K, const std::vector<int>& outputs, int input,
                      const Vec& hz, double eta = 0.01);

struct AssignmentReport {
  Mat M, K;                          // modified system, SI
  Modes original, modified;
  std::vector<MatchedPair> before;   // targets matched on the original system
  std::vector<MatchedPair> after;    // ... and on the modified one
  double bounds_violation = 0.0;     // largest violation of eq. (2.1) (0: feasible)
};

/// The report of x (SI) and the unknown entries' point z of `problem`'s numbering is done by the
/// caller through AssignmentProblem::BoundsViolation; here from x only.
AssignmentReport MakeReport(const AssignmentSpec& spec, const Vec& x, double bounds_violation,
                            double band = 0.1);

}  // namespace ew::assign
