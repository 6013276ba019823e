// Linear least squares with bounds and linear inequality constraints, the subproblem of thesis B
// eq. (2.3) for fixed unknown entries y (linear in the modifications x) and for fixed x (linear
// in y):
//
//   minimize ‖A v + b‖²   subject to   lower ≤ v ≤ upper,   c_lo ≤ C v ≤ c_hi.
//
// A primal active-set method (Nocedal & Wright, Numerical Optimization, Algorithm 16.3) that
// works on the least-squares form (never AᵀA): each equality-constrained step is the minimum-norm
// solution of ‖A Z p + r‖ on the null space Z of the working set (complete orthogonal
// decomposition), so a rank-deficient A (non-unique optimum: the 5-dof and feeder problems have
// families of exact solutions) gives the step of least length, i.e. the optimum nearest the start
// along that family. It starts from the given point clipped to the bounds; a row of C the start
// violates is relaxed to the start's value (the result never violates it more than the start),
// so an infeasible start (a random sample) still gives a defined, no-worse point.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace ew::assign {

struct BoundedLeastSquaresResult {
  Eigen::VectorXd v;
  double cost = 0.0;        // ‖A v + b‖²
  int iterations = 0;
  bool converged = false;   // KKT conditions met (else: iteration limit; v is still feasible)
  std::string message;
};

/// C may have 0 rows (then c_lo, c_hi are empty). Bounds may be infinite; lower ≤ upper.
BoundedLeastSquaresResult SolveBoundedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                                   const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                                   const Eigen::MatrixXd& C, const Eigen::VectorXd& c_lo,
                                                   const Eigen::VectorXd& c_hi, const Eigen::VectorXd& start,
                                                   int max_iterations = 0);

}  // namespace ew::assign
