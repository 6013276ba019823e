// A thin wrapper around Boost.Odeint's Rosenbrock4 with step-size control (header-only, Debian
// libboost-dev), used by the isospectral flow (isospectral_flow.h). Kept in its own translation
// unit, compiled as C++17 (engine/CMakeLists.txt): Boost 1.74's uBLAS storage calls
// std::allocator::construct, which C++20 removed (GCC 12's libstdc++ and libc++ alike). The header
// itself is plain C++ with no Boost types.
#pragma once

#include <functional>
#include <memory>
#include <vector>

namespace ew::assign {

class RosenbrockStepper {
 public:
  /// f(x, dxdt) writes dx/dt (autonomous system); J(x, jac) writes ∂f/∂x, column-major n × n.
  using Rhs = std::function<void(const double* x, double* dxdt)>;
  using Jacobian = std::function<void(const double* x, double* jac)>;
  RosenbrockStepper(int n, Rhs f, Jacobian J, double abs_tol, double rel_tol);
  ~RosenbrockStepper();
  /// One controlled step from (x, t) with trial size dt. Accepted: x, t advanced, dt the next
  /// proposal, returns true. Rejected: x, t unchanged, dt reduced, returns false.
  bool TryStep(std::vector<double>& x, double& t, double& dt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ew::assign
