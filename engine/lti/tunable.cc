#include "lti/tunable.h"

#include <cmath>

#include "core/input_error.h"

namespace ew::lti {

namespace {
using cd = std::complex<double>;

void RequirePositive(double v, const std::string& name) {
  if (!(v > 0) || !std::isfinite(v))
    throw InputError(name, "a finite positive number", std::to_string(v));
}
void RequireCount(const std::vector<double>& v, size_t n) {
  if (v.size() != n)
    throw InputError("parameters", std::to_string(n) + " values", std::to_string(v.size()));
}

}  // namespace

// ---- Controller of eq. (2-1) ----

LeadRollOffController::LeadRollOffController(double kp, double omega_c) { Set(kp, omega_c); }

void LeadRollOffController::Set(double kp, double omega_c) {
  RequirePositive(kp, "Kp");
  RequirePositive(omega_c, "omega_c");
  kp_ = kp;
  omega_c_ = omega_c;
}

void LeadRollOffController::SetParameters(const std::vector<double>& v) {
  RequireCount(v, 2);
  Set(v[0], v[1]);
}

StateSpace LeadRollOffController::ToStateSpace() const {
  // Kp · lead · roll-off in series (states [x_lead; x_rolloff], the realization lti::Series
  // gives), each section (a s + 1)/(b s + 1) as a/b + (1 − a/b)/(b s + 1), written out: the
  // optimizers build this at every evaluation.
  const double a1 = 3.0 / omega_c_, b1 = 1.0 / (3.0 * omega_c_);  // lead (a1 s + 1)/(b1 s + 1)
  const double b2 = 1.0 / (5.0 * omega_c_);                      // roll-off 1/(b2 s + 1)
  const double c1 = (1.0 - a1 / b1) / b1, d1 = a1 / b1;
  const double c2 = 1.0 / b2;
  StateSpace s;
  s.A.resize(2, 2);
  s.A << -1.0 / b1, 0.0, c1, -1.0 / b2;
  s.B.resize(2, 1);
  s.B << 1.0, d1;
  s.C.resize(1, 2);
  s.C << 0.0, kp_ * c2;
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

cd LeadRollOffController::Response(double omega) const {
  const cd s(0.0, omega);
  const double a = 3.0 / omega_c_, b = 1.0 / (3.0 * omega_c_), c = 1.0 / (5.0 * omega_c_);
  return kp_ * (a * s + 1.0) / ((b * s + 1.0) * (c * s + 1.0));
}

std::vector<cd> LeadRollOffController::ResponseGradient(double omega) const {
  const std::array<cd, 2> g = Gradient(omega);
  return {g[0], g[1]};
}

std::array<cd, 2> LeadRollOffController::Gradient(double omega) const {
  // a, b, c ∝ 1/ωc, so d a/dωc = −a/ωc and d log C/dωc = −(1/ωc)(as/(as+1) − bs/(bs+1) − cs/(cs+1)).
  const cd s(0.0, omega);
  const double a = 3.0 / omega_c_, b = 1.0 / (3.0 * omega_c_), c = 1.0 / (5.0 * omega_c_);
  const cd C = Response(omega);
  const cd dlog = -(a * s / (a * s + 1.0) - b * s / (b * s + 1.0) - c * s / (c * s + 1.0)) / omega_c_;
  return {C / kp_, C * dlog};
}

// ---- Weight of eq. (2-8) ----

PerformanceWeight::PerformanceWeight(double omega_b, double A, double M) { Set(omega_b, A, M); }

void PerformanceWeight::Set(double omega_b, double A, double M) {
  RequirePositive(omega_b, "omega_b");
  RequirePositive(A, "A");
  RequirePositive(M, "M");
  omega_b_ = omega_b;
  A_ = A;
  M_ = M;
}

void PerformanceWeight::SetParameters(const std::vector<double>& v) {
  RequireCount(v, 3);
  Set(v[0], v[1], v[2]);
}

StateSpace PerformanceWeight::ToStateSpace() const {
  // (s/M + ωb)/(s + Aωb) = 1/M + ωb (1 − A/M) / (s + Aωb)
  StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, -A_ * omega_b_);
  s.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  s.C = Eigen::MatrixXd::Constant(1, 1, omega_b_ * (1.0 - A_ / M_));
  s.D = Eigen::MatrixXd::Constant(1, 1, 1.0 / M_);
  return s;
}

cd PerformanceWeight::Response(double omega) const {
  const cd s(0.0, omega);
  return (s / M_ + omega_b_) / (s + A_ * omega_b_);
}

std::vector<cd> PerformanceWeight::ResponseGradient(double omega) const {
  const std::array<cd, 3> g = Gradient(omega);
  return {g[0], g[1], g[2]};
}

std::array<cd, 3> PerformanceWeight::Gradient(double omega) const {
  const cd s(0.0, omega);
  const cd den = s + A_ * omega_b_;
  const cd num = s / M_ + omega_b_;
  return {
      (den - num * A_) / (den * den),       // ∂/∂ωb = s(1 − A/M)/(s + Aωb)²
      -num * omega_b_ / (den * den),        // ∂/∂A
      -s / (M_ * M_) / den,                 // ∂/∂M
  };
}

}  // namespace ew::lti
