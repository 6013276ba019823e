#include "lti/tunable.h"

#include <cmath>

#include "core/input_error.h"
#include "lti/interconnect.h"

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

// First-order section (a s + 1) / (b s + 1) = a/b + (1 − a/b) / (b s + 1).
StateSpace FirstOrder(double a, double b) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, -1.0 / b);
  s.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  s.C = Eigen::MatrixXd::Constant(1, 1, (1.0 - a / b) / b);
  s.D = Eigen::MatrixXd::Constant(1, 1, a / b);
  return s;
}
}  // namespace

// ---- Controller of eq. (2-1) ----

LeadRollOffController::LeadRollOffController(double kp, double omega_c) {
  SetParameters({kp, omega_c});
}

void LeadRollOffController::SetParameters(const std::vector<double>& v) {
  RequireCount(v, 2);
  RequirePositive(v[0], "Kp");
  RequirePositive(v[1], "omega_c");
  kp_ = v[0];
  omega_c_ = v[1];
}

StateSpace LeadRollOffController::ToStateSpace() const {
  const StateSpace lead = FirstOrder(3.0 / omega_c_, 1.0 / (3.0 * omega_c_));
  const StateSpace rolloff = FirstOrder(0.0, 1.0 / (5.0 * omega_c_));
  return Scale(Series(lead, rolloff), kp_);
}

cd LeadRollOffController::Response(double omega) const {
  const cd s(0.0, omega);
  const double a = 3.0 / omega_c_, b = 1.0 / (3.0 * omega_c_), c = 1.0 / (5.0 * omega_c_);
  return kp_ * (a * s + 1.0) / ((b * s + 1.0) * (c * s + 1.0));
}

std::vector<cd> LeadRollOffController::ResponseGradient(double omega) const {
  // a, b, c ∝ 1/ωc, so d a/dωc = −a/ωc and d log C/dωc = −(1/ωc)(as/(as+1) − bs/(bs+1) − cs/(cs+1)).
  const cd s(0.0, omega);
  const double a = 3.0 / omega_c_, b = 1.0 / (3.0 * omega_c_), c = 1.0 / (5.0 * omega_c_);
  const cd C = Response(omega);
  const cd dlog = -(a * s / (a * s + 1.0) - b * s / (b * s + 1.0) - c * s / (c * s + 1.0)) / omega_c_;
  return {C / kp_, C * dlog};
}

// ---- Weight of eq. (2-8) ----

PerformanceWeight::PerformanceWeight(double omega_b, double A, double M) {
  SetParameters({omega_b, A, M});
}

void PerformanceWeight::SetParameters(const std::vector<double>& v) {
  RequireCount(v, 3);
  RequirePositive(v[0], "omega_b");
  RequirePositive(v[1], "A");
  RequirePositive(v[2], "M");
  omega_b_ = v[0];
  A_ = v[1];
  M_ = v[2];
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
