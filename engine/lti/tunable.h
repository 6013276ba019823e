// Tunable fixed-structure blocks: a state-space realization for given parameter values and the
// analytic derivative of the frequency response with respect to every parameter, so that
// optimizers can differentiate ‖W S‖∞ and similar costs. New structures (PID with roll-off, ...)
// implement the same interface.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "lti/state_space.h"

namespace ew::lti {

class TunableBlock {
 public:
  virtual ~TunableBlock() = default;
  virtual std::vector<std::string> ParameterNames() const = 0;
  virtual std::vector<double> Parameters() const = 0;
  /// Throws ew::InputError (path = the parameter name) for values outside the admissible set.
  virtual void SetParameters(const std::vector<double>& values) = 0;
  virtual StateSpace ToStateSpace() const = 0;
  /// Frequency response at s = jω (closed form, equal to ToStateSpace()'s response).
  virtual std::complex<double> Response(double omega) const = 0;
  /// d Response(ω) / d parameter_i, in the order of ParameterNames().
  virtual std::vector<std::complex<double>> ResponseGradient(double omega) const = 0;
};

/// Lead filter with roll-off, thesis A eq. (2-1):
///   C(s) = Kp · ((3/ωc) s + 1) / ((1/(3ωc)) s + 1) · 1 / ((1/(5ωc)) s + 1).
/// The lead's maximal phase (53.1°) lies at the geometric mean of its corner frequencies ωc/3 and
/// 3ωc, i.e. at ωc. Parameters {Kp, ωc}, both strictly positive.
class LeadRollOffController final : public TunableBlock {
 public:
  LeadRollOffController(double kp, double omega_c);
  std::vector<std::string> ParameterNames() const override { return {"Kp", "omega_c"}; }
  std::vector<double> Parameters() const override { return {kp_, omega_c_}; }
  void SetParameters(const std::vector<double>& values) override;
  StateSpace ToStateSpace() const override;
  std::complex<double> Response(double omega) const override;
  std::vector<std::complex<double>> ResponseGradient(double omega) const override;
  /// ResponseGradient without allocating: {∂C/∂Kp, ∂C/∂ωc} (the CSO constraint rows).
  std::array<std::complex<double>, 2> Gradient(double omega) const;
  double kp() const { return kp_; }
  double omega_c() const { return omega_c_; }

 private:
  void Set(double kp, double omega_c);
  double kp_, omega_c_;
};

/// Performance weight of thesis A eq. (2-8): Wp(s) = (s/M + ωb) / (s + A ωb), so that 1/|Wp| is
/// the bound on |S| of eq. (5-3): A at low frequency, M at high frequency. The thesis uses
/// A = 0.001, M = 2 (§2-5, §5-1). Parameters {omega_b, A, M}: ωb > 0, A > 0, M > 0.
class PerformanceWeight final : public TunableBlock {
 public:
  explicit PerformanceWeight(double omega_b, double A = 0.001, double M = 2.0);
  std::vector<std::string> ParameterNames() const override { return {"omega_b", "A", "M"}; }
  std::vector<double> Parameters() const override { return {omega_b_, A_, M_}; }
  void SetParameters(const std::vector<double>& values) override;
  StateSpace ToStateSpace() const override;
  std::complex<double> Response(double omega) const override;
  std::vector<std::complex<double>> ResponseGradient(double omega) const override;
  /// ResponseGradient without allocating: {∂/∂ωb, ∂/∂A, ∂/∂M}.
  std::array<std::complex<double>, 3> Gradient(double omega) const;

 private:
  void Set(double omega_b, double A, double M);
  double omega_b_, A_, M_;
};

}  // namespace ew::lti
