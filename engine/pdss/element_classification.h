// Fixed and varying elements of a set of coherent local models (thesis A §4-2, eq. (4-8),
// (4-9)): the augmented matrices Q_k = [A B; C D] of the N samples are compared entry by entry,
// with mean ē_n and standard deviation σ(e_n) (1/(N−1) normalization, as printed) over k:
//   |ē_n| < zero_tolerance          → fixed at 0
//   else σ(e_n) < sigma_tolerance   → fixed at ē_n
//   else                            → varying (interpolated by the PDSS model)
// The thesis words it as "fixed when σ < 1e-4; otherwise varying unless the value is extremely
// small (ē < 1e-4), then fixed at zero", and fixes small constant entries at zero too (eq. (4-21)
// has no 1e-17 round-off entries), which is the same rule. With `relative`, sigma_tolerance is
// taken relative to |ē_n| (a coefficient of variation) and zero_tolerance relative to the largest
// |entry| of the same block (A, B, C or D) over the samples, which makes the test independent of
// units (the thesis's absolute 1e-4 is in the units of the model: rad²/s² for −ω², 1/√kg for
// mass-normalized B).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "lti/state_space.h"

namespace ew::pdss {

struct ClassificationOptions {
  double sigma_tolerance = 1e-4;  // thesis A §4-2
  double zero_tolerance = 1e-4;   // thesis A §4-2
  bool relative = false;
  /// Empty if valid, otherwise the option and the violated constraint.
  std::string Validate() const;
};

enum class ElementKind { kZero, kFixed, kVarying };

struct ElementClassification {
  long states = 0, inputs = 0, outputs = 0;
  Eigen::MatrixXd mean, stddev;   // (n + p) × (n + m), the augmented Q of eq. (4-8)
  Eigen::MatrixXd fixed_value;    // ē_n of fixed entries, 0 for zero and varying ones
  std::vector<ElementKind> kind;  // column-major over Q, kind[i + (n + p) j]

  ElementKind Kind(long i, long j) const { return kind[i + (states + outputs) * j]; }
  /// Varying entries of A, B, C numbered as in eq. (4-20): 1-based, top to bottom, then left to
  /// right (column-major) inside each matrix.
  std::vector<long> VaryingA() const;
  std::vector<long> VaryingB() const;
  std::vector<long> VaryingC() const;
  /// (row, column) in Q of every varying entry, in column-major order of Q.
  std::vector<std::pair<long, long>> Varying() const;
  /// Eq. (4-21) / (6-7) as text: fixed values, 0 and '*' for varying entries, with the A|B and
  /// C|D partition lines, one row of Q per line.
  std::string MaskText() const;
};

/// Throws ew::InputError when fewer than 2 samples are given or their shapes differ.
ElementClassification ClassifyElements(const std::vector<lti::StateSpace>& samples,
                                       const ClassificationOptions& options = {});

}  // namespace ew::pdss
