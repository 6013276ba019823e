#include "lti/time_response.h"

#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.h"

namespace ew::lti {

DiscreteStateSpace DiscretizeZoh(const StateSpace& sys, double h) {
  sys.Validate("sys");
  if (!(h > 0) || !std::isfinite(h)) throw InputError("h", "a positive sample time [s]", std::to_string(h));
  const long n = sys.states(), m = sys.inputs();
  // exp([A B; 0 0] h) of the balanced model (x = T x̃, T diagonal in powers of 2: exact), mapped
  // back to the states of sys. Padé scaling and squaring on an unbalanced structural loop (ω² ~ 1e8
  // beside gains ~1e-10) lost a tenth of the step response of the block with a hole.
  const Eigen::VectorXd t = BalancingScaling(sys.A);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = t.cwiseInverse().asDiagonal() * sys.A * t.asDiagonal() * h;
  M.topRightCorner(n, m) = t.cwiseInverse().asDiagonal() * sys.B * h;
  const Eigen::MatrixXd E = M.exp();
  DiscreteStateSpace d;
  d.Phi = t.asDiagonal() * E.topLeftCorner(n, n) * t.cwiseInverse().asDiagonal();
  d.Gamma = t.asDiagonal() * E.topRightCorner(n, m);
  d.C = sys.C;
  d.D = sys.D;
  d.h = h;
  return d;
}

double DcGain(const StateSpace& sys, long out, long in) {
  sys.Validate("sys");
  if (sys.states() == 0) return sys.D(out, in);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(sys.A);
  if (!lu.isInvertible()) return std::numeric_limits<double>::infinity();
  return (sys.D - sys.C * lu.solve(sys.B))(out, in);
}

TimeResponse StepResponse(const StateSpace& sys, double t_final, int samples, long out, long in) {
  sys.Validate("sys");
  if (!(t_final > 0) || !std::isfinite(t_final))
    throw InputError("t_final", "a positive end time [s]", std::to_string(t_final));
  if (samples < 1) throw InputError("samples", "at least 1", std::to_string(samples));
  if (out < 0 || out >= sys.outputs()) throw InputError("out", "an output index", std::to_string(out));
  if (in < 0 || in >= sys.inputs()) throw InputError("in", "an input index", std::to_string(in));
  const double h = t_final / samples;
  const DiscreteStateSpace d = DiscretizeZoh(sys, h);
  TimeResponse r;
  r.t.reserve(samples + 1);
  r.y.reserve(samples + 1);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.states());
  const Eigen::VectorXd g = d.Gamma.col(in);
  const Eigen::RowVectorXd c = d.C.row(out);
  const double dd = d.D(out, in);
  for (int k = 0; k <= samples; ++k) {
    r.t.push_back(k * h);
    r.y.push_back(c.dot(x) + dd);
    x = d.Phi * x + g;
  }
  return r;
}

StepInfo ComputeStepInfo(const TimeResponse& r, double final_value) {
  StepInfo s;
  if (r.t.size() < 2 || r.t.size() != r.y.size())
    throw InputError("response", "at least two samples with matching t and y", std::to_string(r.t.size()));
  const double yf = std::isfinite(final_value) ? final_value : r.y.back();
  s.final_value = yf;
  if (yf == 0.0) {
    s.message = "final value 0: rise time, overshoot and settling time are undefined (set to 0)";
    return s;
  }
  const double sgn = yf > 0 ? 1.0 : -1.0;
  // Linear interpolation of the first time y/yf reaches `level`.
  auto first_crossing = [&](double level) {
    for (size_t k = 1; k < r.y.size(); ++k) {
      const double a = r.y[k - 1] / yf, b = r.y[k] / yf;
      if (a < level && b >= level) return r.t[k - 1] + (level - a) / (b - a) * (r.t[k] - r.t[k - 1]);
    }
    return r.y.front() / yf >= level ? r.t.front() : std::numeric_limits<double>::infinity();
  };
  s.rise_time = first_crossing(0.9) - first_crossing(0.1);
  size_t kp = 0;
  for (size_t k = 0; k < r.y.size(); ++k)
    if (sgn * r.y[k] > sgn * r.y[kp]) kp = k;
  s.peak = r.y[kp];
  s.peak_time = r.t[kp];
  s.overshoot_percent = std::max(0.0, (sgn * (s.peak - yf)) / std::fabs(yf) * 100.0);
  const double band = 0.02 * std::fabs(yf);
  s.settling_time = 0.0;
  s.settled = std::fabs(r.y.back() - yf) <= band;
  for (size_t k = r.y.size(); k-- > 1;) {
    const double e1 = std::fabs(r.y[k] - yf), e0 = std::fabs(r.y[k - 1] - yf);
    if (e0 > band) {
      // interpolate where the error leaves the band between samples k−1 and k
      s.settling_time = e1 >= band ? r.t[k] : r.t[k - 1] + (e0 - band) / (e0 - e1) * (r.t[k] - r.t[k - 1]);
      break;
    }
  }
  if (!s.settled) s.message = "not settled within the simulated time";
  return s;
}

}  // namespace ew::lti
