// Ordering modes by shape and detecting mode switches along a parameter sweep (thesis A §3-3).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace ew::modal {

/// Modal Assurance Criterion cos²σ = (φaᵀφb)² / (|φa|² |φb|²) ∈ [0, 1] (thesis A §3-3, item 1).
double Mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
/// MAC of every column of A (rows of the result) against every column of B (columns).
Eigen::MatrixXd MacMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// r_φ = Σ ||φ1| − |φ2|| (thesis A eq. (3-12)); both modes normalized by the rules of §3-2.
double ShapeResidual(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// The rows `dofs` of every mode: the characteristic dofs φ_ch of §3-3.
Eigen::MatrixXd RestrictToDofs(const Eigen::MatrixXd& modes, const std::vector<long>& dofs);

/// How two shapes are compared (thesis A §3-3): the MAC (larger is closer) or the residual r_φ of
/// eq. (3-12) (smaller is closer; needs modes normalized by the rules of §3-2).
enum class ShapeMeasure { kMac, kResidual };

/// The permutation p that places modes p[r] in slot r so that the total similarity to reference
/// slot r is best (exhaustive for up to 8 modes, greedy on the best pair beyond). `modes` and
/// `reference` have the same number of columns and are restricted to the same dofs.
std::vector<int> OrderByShape(const Eigen::MatrixXd& modes, const Eigen::MatrixXd& reference,
                              ShapeMeasure measure = ShapeMeasure::kMac);

/// Applies a permutation from OrderByShape to the columns of a mode matrix / entries of a vector.
Eigen::MatrixXd PermuteColumns(const Eigen::MatrixXd& modes, const std::vector<int>& p);
Eigen::VectorXd PermuteEntries(const Eigen::VectorXd& v, const std::vector<int>& p);

/// Between samples `sample` and `sample + 1` the shapes at frequency positions `mode_a` < `mode_b`
/// (0-based, ascending frequency) exchanged places.
struct ModeSwitch {
  int sample = 0;
  int mode_a = 0, mode_b = 0;
  double mac = 0.0;  // MAC of the matched pair across the switch (how sure the match is)
};

/// Mode switches along a sweep. `samples[s]` holds the modes of sample s in ascending frequency,
/// restricted to the characteristic dofs. Consecutive samples are matched by OrderByShape; every
/// position whose best match sits at another position is a switch. Compute one or two modes more
/// than you keep, so a mode entering from above is seen as a switch, not as a lost shape.
std::vector<ModeSwitch> DetectModeSwitches(const std::vector<Eigen::MatrixXd>& samples);

}  // namespace ew::modal
