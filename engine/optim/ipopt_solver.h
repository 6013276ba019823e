// Ipopt backend (interior point, native only; Ipopt's linear solvers need Fortran, so the WASM
// build compiles the stub). Hessian by limited-memory BFGS: the problem carries no Hessians.
#pragma once

#include "optim/solver.h"

namespace ew::optim {

class IpoptSolver final : public Solver {
 public:
  std::string name() const override { return "Ipopt"; }
  bool available() const override;
  /// In the WASM build: Ipopt's sparse linear solver is Fortran (docs/optim.md, "Ipopt in the
  /// browser").
  std::string unavailable_reason() const override;
  /// Smooth and linear costs, bounds, linear and nonlinear constraints; no LMIs.
  Support Supports(const Problem& problem) const override;

 private:
  void DoSolve(const Problem& problem, const Vec& x0, const SolveOptions& options,
               Result& result) const override;
};

}  // namespace ew::optim
