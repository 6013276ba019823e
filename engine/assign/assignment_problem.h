// The least-squares problem of thesis B eq. (2.3) (and (3.7) for auxiliary subsystems, which
// are dofs of the same base system here) in the variables z = [x̂; y]:
//
//   r_h(x, y) = √α_h [ω_h² (M + Σ x_r dM_r) − (K + Σ x_r dK_r)] u_h(y),   u_h(y) = u0_h + E_h y,
//
// is affine in z and in the products w_i = x̂_r y_s of the bilinear terms (eq. (2.5)):
//   r = r0 + Jz z + Jw w,
// so the lifted problem (McCormick envelopes (2.6), homotopy map (2.8)) is exact data here, and
// the Jacobians are constant matrices. Scaling, so that SLSQP and Ipopt see O(1) numbers:
// x_r = s_r x̂_r with s_r = max(|x_r^L|, |x_r^U|) (1 when both are 0); every residual row is
// divided by ρ = max_h max(ω_h² max|M|, max|K|) (N per unit amplitude), so the optimizer's cost is
// f / ρ². The penalty of §3.4.1 adds rows √γ x_r / x_r^U (also divided by ρ).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "assign/assignment_spec.h"
#include "optim/mccormick.h"
#include "optim/problem.h"

namespace ew::assign {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

/// An unknown y_s: the target it belongs to and the entries that share it.
struct Unknown {
  int target = 0;
  std::vector<int> entries;
  double lower = 0.0, upper = 0.0;
  std::string name;  // "u[h][j]" (thesis: u_{h,j}, from 0 here) or the shared label
};

class AssignmentProblem {
 public:
  explicit AssignmentProblem(const AssignmentSpec& spec);  // spec must be valid

  int nx() const { return nx_; }
  int ny() const { return static_cast<int>(unknowns_.size()); }
  int nz() const { return nx_ + ny(); }
  const std::vector<Unknown>& unknowns() const { return unknowns_; }
  const std::vector<optim::BilinearTerm>& terms() const { return terms_; }
  double residual_scale() const { return rho_; }
  const Vec& x_scale() const { return scale_; }

  /// Variables z with their bounds and the linear constraints of eq. (2.1), scaled.
  const optim::Problem& base() const { return base_; }
  /// min ‖r(z, z_x z_y)‖² over Γ (Table 2.1 step 12, and the plain local solve).
  optim::Problem Original() const;
  /// The lifted homotopy family over Γ' (eqs. (2.5)–(2.8)).
  optim::McCormickHomotopy Homotopy() const;

  /// x (SI) and y of a point z.
  Vec X(const Vec& z) const { return scale_.cwiseProduct(z.head(nx_)); }
  Vec Y(const Vec& z) const { return z.tail(ny()); }
  Vec Z(const Vec& x, const Vec& y) const;
  /// u_h(y) for every target (N each).
  std::vector<Vec> Vectors(const Vec& z) const;
  /// Σ α_h ‖r_h‖² in N² (eq. (2.3) without the penalty) and the penalty γ Σ (x_r/x_r^U)², from
  /// the spec's matrices (not the scaled data), so they check the scaled formulation.
  double Residual(const Vec& z) const;
  double Penalty(const Vec& z) const;
  /// Largest violation of the bounds and linear constraints of eq. (2.1), in the variables' own
  /// units (kg, N/m, eigenvector entries).
  double BoundsViolation(const Vec& z) const;
  /// The start of Table 2.1 step 6 when none is given: no modification (x = 0 clipped to the
  /// bounds) and every unknown at the middle of its interval.
  Vec DefaultStart() const;

  /// For fixed unknown entries y the scaled residual is affine in x̂ (and for fixed x̂ in y): the
  /// issue's "linear least squares in x for fixed y". A block of z is replaced by the optimum of
  /// that bounded, linearly constrained least squares (bounded_least_squares.h), the other block
  /// held. From a feasible point the scaled cost never rises; from an infeasible one (a random
  /// start) the block is clipped to its bounds and a row of eq. (2.1) it violates is not violated
  /// more.
  Vec SolveXGivenY(const Vec& z) const;
  Vec SolveYGivenX(const Vec& z) const;
  /// Alternating sweeps x | y, then y | x, until the scaled cost falls by less than `rel_tol`
  /// (relative) in a sweep or reaches `abs_tol`, at most `sweeps`; returns the point, *done the
  /// sweeps made.
  Vec AlternatingLeastSquares(const Vec& z, int sweeps, double rel_tol = 1e-6, double abs_tol = 0.0,
                              int* done = nullptr) const;
  /// ‖r(z)‖², the optimizer's scaled cost (residual and penalty) / ρ², from the lifted data.
  double ScaledCost(const Vec& z) const;

 private:
  const AssignmentSpec* spec_;
  int nx_ = 0;
  Vec scale_;
  std::vector<Unknown> unknowns_;
  std::vector<std::vector<int>> unknown_of_;  // [h][j] → s, or −1 for a prescribed entry
  double rho_ = 1.0;
  Vec r0_;
  Mat Jz_, Jw_;
  std::vector<optim::BilinearTerm> terms_;
  optim::Problem base_;
  // Linear constraints of eq. (2.1) on scaled z (0 rows when none).
  Mat Ac_;
  Vec ac_lo_, ac_hi_;
  // r = b + A v with v the x̂ block (x_block) or the y block of z, the other block held.
  void Affine(const Vec& z, bool x_block, Mat& A, Vec& b) const;
  Vec SolveBlock(const Vec& z, bool x_block) const;
};

}  // namespace ew::assign
