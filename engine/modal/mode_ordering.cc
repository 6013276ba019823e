#include "modal/mode_ordering.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace ew::modal {

double Mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double ab = a.dot(b);
  const double den = a.squaredNorm() * b.squaredNorm();
  return den > 0 ? ab * ab / den : 0.0;
}

Eigen::MatrixXd MacMatrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  Eigen::MatrixXd out(A.cols(), B.cols());
  for (long i = 0; i < A.cols(); ++i)
    for (long j = 0; j < B.cols(); ++j) out(i, j) = Mac(A.col(i), B.col(j));
  return out;
}

double ShapeResidual(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a.cwiseAbs() - b.cwiseAbs()).cwiseAbs().sum();
}

Eigen::MatrixXd RestrictToDofs(const Eigen::MatrixXd& modes, const std::vector<long>& dofs) {
  Eigen::MatrixXd out(static_cast<long>(dofs.size()), modes.cols());
  for (size_t i = 0; i < dofs.size(); ++i) out.row(static_cast<long>(i)) = modes.row(dofs[i]);
  return out;
}

std::vector<int> OrderByShape(const Eigen::MatrixXd& modes, const Eigen::MatrixXd& reference,
                              ShapeMeasure measure) {
  const int k = static_cast<int>(std::min(modes.cols(), reference.cols()));
  // mac(slot, candidate): a similarity, larger is better (−r_φ for the residual measure).
  Eigen::MatrixXd mac = MacMatrix(reference, modes);
  if (measure == ShapeMeasure::kResidual)
    for (int r = 0; r < k; ++r)
      for (int c = 0; c < k; ++c) mac(r, c) = -ShapeResidual(reference.col(r), modes.col(c));
  std::vector<int> best(k);
  std::iota(best.begin(), best.end(), 0);
  if (k <= 8) {
    std::vector<int> p = best;
    double best_score = -std::numeric_limits<double>::infinity();
    do {
      double score = 0;
      for (int r = 0; r < k; ++r) score += mac(r, p[r]);
      if (score > best_score + 1e-14) {
        best_score = score;
        best = p;
      }
    } while (std::next_permutation(p.begin(), p.end()));
    return best;
  }
  std::vector<bool> slot_done(k, false), cand_done(k, false);
  for (int step = 0; step < k; ++step) {
    int br = -1, bc = -1;
    double bv = -std::numeric_limits<double>::infinity();
    for (int r = 0; r < k; ++r)
      for (int c = 0; c < k; ++c)
        if (!slot_done[r] && !cand_done[c] && mac(r, c) > bv) {
          bv = mac(r, c);
          br = r;
          bc = c;
        }
    best[br] = bc;
    slot_done[br] = cand_done[bc] = true;
  }
  return best;
}

Eigen::MatrixXd PermuteColumns(const Eigen::MatrixXd& modes, const std::vector<int>& p) {
  Eigen::MatrixXd out(modes.rows(), static_cast<long>(p.size()));
  for (size_t r = 0; r < p.size(); ++r) out.col(static_cast<long>(r)) = modes.col(p[r]);
  return out;
}

Eigen::VectorXd PermuteEntries(const Eigen::VectorXd& v, const std::vector<int>& p) {
  Eigen::VectorXd out(static_cast<long>(p.size()));
  for (size_t r = 0; r < p.size(); ++r) out(static_cast<long>(r)) = v(p[r]);
  return out;
}

std::vector<ModeSwitch> DetectModeSwitches(const std::vector<Eigen::MatrixXd>& samples) {
  std::vector<ModeSwitch> out;
  for (size_t s = 0; s + 1 < samples.size(); ++s) {
    // p[r]: position in sample s+1 of the shape that sat at position r in sample s.
    const std::vector<int> p = OrderByShape(samples[s + 1], samples[s]);
    for (int r = 0; r < static_cast<int>(p.size()); ++r) {
      if (p[r] <= r) continue;  // each exchanged pair (or cycle edge) reported once, upward
      out.push_back({static_cast<int>(s), r, p[r],
                     Mac(samples[s].col(r), samples[s + 1].col(p[r]))});
    }
  }
  return out;
}

}  // namespace ew::modal
