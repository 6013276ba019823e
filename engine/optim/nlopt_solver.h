// NLopt backends (native and WASM): one class, three algorithms.
#pragma once

#include "optim/solver.h"

namespace ew::optim {

enum class NloptAlgorithm {
  kSlsqp,   // NLOPT_LD_SLSQP: sequential quadratic programming, gradients
  kCobyla,  // NLOPT_LN_COBYLA: derivative-free, linear approximations of cost and constraints
  kAugLag,  // NLOPT_AUGLAG with NLOPT_LD_LBFGS inside: constraints folded into the cost
};

class NloptSolver final : public Solver {
 public:
  explicit NloptSolver(NloptAlgorithm algorithm) : algorithm_(algorithm) {}
  std::string name() const override;
  bool available() const override { return true; }
  /// Smooth and linear costs, bounds, linear and nonlinear constraints; no LMIs.
  Support Supports(const Problem& problem) const override;

 private:
  void DoSolve(const Problem& problem, const Vec& x0, const SolveOptions& options,
               Result& result) const override;
  NloptAlgorithm algorithm_;
};

}  // namespace ew::optim
