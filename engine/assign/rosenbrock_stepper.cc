#include "assign/rosenbrock_stepper.h"

#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_controller.hpp>

namespace ew::assign {

namespace ublas = boost::numeric::ublas;
namespace odeint = boost::numeric::odeint;

struct RosenbrockStepper::Impl {
  int n;
  Rhs f;
  Jacobian J;
  odeint::rosenbrock4_controller<odeint::rosenbrock4<double>> controller;
  std::vector<double> jac;  // column-major scratch
  Impl(int n_, Rhs f_, Jacobian J_, double a, double r)
      : n(n_), f(std::move(f_)), J(std::move(J_)), controller(a, r), jac(static_cast<size_t>(n_) * n_) {}
};

RosenbrockStepper::RosenbrockStepper(int n, Rhs f, Jacobian J, double abs_tol, double rel_tol)
    : impl_(new Impl(n, std::move(f), std::move(J), abs_tol, rel_tol)) {}
RosenbrockStepper::~RosenbrockStepper() = default;

bool RosenbrockStepper::TryStep(std::vector<double>& x, double& t, double& dt) {
  Impl& m = *impl_;
  const int n = m.n;
  auto system = [&m](const ublas::vector<double>& s, ublas::vector<double>& dsdt, double) { m.f(&s[0], &dsdt[0]); };
  auto jacobian = [&m, n](const ublas::vector<double>& s, ublas::matrix<double>& Jm, double, ublas::vector<double>& dfdt) {
    m.J(&s[0], m.jac.data());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) Jm(i, j) = m.jac[static_cast<size_t>(j) * n + i];
    for (int i = 0; i < n; ++i) dfdt[i] = 0.0;
  };
  ublas::vector<double> s(n);
  for (int i = 0; i < n; ++i) s[i] = x[i];
  const odeint::controlled_step_result res = m.controller.try_step(std::make_pair(system, jacobian), s, t, dt);
  if (res != odeint::success) return false;
  for (int i = 0; i < n; ++i) x[i] = s[i];
  return true;
}

}  // namespace ew::assign
