// CSDP backend (primal-dual interior point for semidefinite programs; natively on Debian's libsdp,
// in WASM on CSDP built with Eigen's BLAS/LAPACK by scripts/build-wasm-deps.sh; a build configured
// without EIGENWORK_HAVE_CSDP compiles the stub). The problem must be a linear SDP:
//   minimize cᵀx  subject to  F0 + Σ x_i F_i ⪰ 0,  b_lo ≤ A x ≤ b_hi,  lower ≤ x ≤ upper,
// which is CSDP's dual form with y = x, a = c, and one block per LMI plus one diagonal block for
// the scalar inequalities (CSDP's user guide, "the SDP problem").
#pragma once

#include "optim/solver.h"

namespace ew::optim {

class CsdpSolver final : public Solver {
 public:
  std::string name() const override { return "CSDP"; }
  bool available() const override;
  /// Linear cost, LMIs, linear inequalities, bounds. No smooth costs, no nonlinear constraints,
  /// no equalities or fixed variables (they leave the dual without an interior point).
  /// Progress: once at the start, then once per CSDP iteration through CSDP's `user_exit` hook
  /// (defined in csdp_solver.cc, overriding libsdp's default), which also stops the solve.
  /// CSDP's own tolerances and iteration limit apply (defaults or a param.csdp in the working
  /// directory): SolveOptions::tolerance and max_iterations do not reach easy_sdp.
  Support Supports(const Problem& problem) const override;

 private:
  void DoSolve(const Problem& problem, const Vec& x0, const SolveOptions& options,
               Result& result) const override;
};

}  // namespace ew::optim
