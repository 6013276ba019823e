// McCormick relaxation of bilinear terms and the homotopy map of thesis B §2.3.2–2.3.4.
//
// Each bilinear term x_r·y_s is replaced by an auxiliary variable t_i (eq. 2.5) constrained by
// the four McCormick inequalities for x_r ∈ [x_r^L, x_r^U], y_s ∈ [y_s^L, y_s^U] (eq. 2.6):
//   t_i ≥ x^L y + y^L x − x^L y^L        t_i ≤ x^U y + y^L x − x^U y^L
//   t_i ≥ x^U y + y^U x − x^U y^U        t_i ≤ x^L y + y^U x − x^L y^U
// which together with the original feasible set Γ define Γ' (eq. 2.7). The homotopy map replaces
// each product by (1 − λ) t_i + λ x_r y_s (eq. 2.8): λ = 0 gives the convex relaxation f_c when the
// residual is affine in (variables, products), λ = 1 gives the original cost f.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optim/homotopy.h"
#include "optim/problem.h"

namespace ew::optim {

/// The product of variables x and y (indices into the problem; x may equal y only if you accept
/// the McCormick envelope of a square, which is valid but not tight).
struct BilinearTerm {
  int x = 0;
  int y = 0;
};

/// Adds t_i with bounds [min, max] of the four corner products and the inequalities (2.6) as one
/// linear constraint block named `name` (4 rows per term). Returns the indices of the t_i. The
/// bounds of x_r and y_s must be finite: otherwise returns nullopt and fills `error` with
/// `name[i]: expected finite bounds on "x", got [lo, hi]`.
std::optional<std::vector<int>> AddMcCormickEnvelopes(Problem& problem,
                                                      const std::vector<BilinearTerm>& terms,
                                                      const std::string& name = "mccormick",
                                                      std::string* error = nullptr);

/// A residual r(z, w) ∈ R^m of the variables z and the products w_i = z[x_i]·z[y_i].
struct BilinearResidual {
  int residuals = 0;
  std::function<void(const Vec& z, const Vec& w, Vec& r)> value;
  /// ∂r/∂z (m × n) and ∂r/∂w (m × N_t), both arriving sized and zeroed. Empty: central
  /// differences of the composed residual.
  std::function<void(const Vec& z, const Vec& w, Mat& dz, Mat& dw)> jacobian;
};

/// The least-squares problem min Σ r(z, w(z))² over a base problem's feasible set, and its
/// lifted homotopy family over (z, t) ∈ Γ'. The base problem supplies variables, bounds and any
/// constraints or extra costs (they see only z).
class McCormickHomotopy {
 public:
  McCormickHomotopy(Problem base, std::vector<BilinearTerm> terms, BilinearResidual residual);

  /// Empty when the base problem's bounds allow the envelopes; otherwise the reason, which
  /// Original() and Lifted() also carry (their solves end as "invalid input" with it).
  const std::optional<std::string>& error() const { return error_; }
  int num_original() const { return base_.num_variables(); }

  /// min Σ r(z, z_x z_y)² over Γ (no t): the problem as stated.
  Problem Original() const;
  /// min Σ r(z, (1 − λ) t + λ z_x z_y)² over Γ' (eqs. 2.5–2.8).
  Problem Lifted(double lambda) const;
  ProblemFamily Family() const;
  /// (z, t) with t_i = z[x_i]·z[y_i]: a consistent lifted point for a start z.
  Vec Lift(const Vec& z) const;
  Vec Products(const Vec& z) const;

 private:
  Problem base_;
  std::vector<BilinearTerm> terms_;
  BilinearResidual residual_;
  std::optional<std::string> error_;
};

}  // namespace ew::optim
