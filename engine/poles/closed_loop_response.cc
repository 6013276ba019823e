#include "poles/closed_loop_response.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/time_response.h"

namespace ew::poles {

using Complex = std::complex<double>;
using Eigen::MatrixXd;
using Eigen::VectorXd;

lti::StateSpace FeedbackStateSpace(const SecondOrderSystem& sys, const VectorXd& f, const VectorXd& g,
                                   long output_dof) {
  const long n = sys.dofs();
  Eigen::PartialPivLU<MatrixXd> lu(sys.M);
  lti::StateSpace ss;
  ss.A = MatrixXd::Zero(2 * n, 2 * n);
  ss.A.topLeftCorner(n, n) = -lu.solve(sys.C + sys.b * f.transpose());
  ss.A.topRightCorner(n, n) = -lu.solve(sys.K + sys.b * g.transpose());
  ss.A.bottomLeftCorner(n, n).setIdentity();
  ss.B = MatrixXd::Zero(2 * n, 1);
  ss.B.topRows(n) = lu.solve(sys.b);
  ss.C = MatrixXd::Zero(1, 2 * n);
  ss.C(0, n + output_dof) = 1.0;
  ss.D = MatrixXd::Zero(1, 1);
  return ss;
}

Complex ClosedLoopReceptance(const SecondOrderSystem& sys, const VectorXd& f, const VectorXd& g,
                             long output_dof, Complex s) {
  const CVec t = ReceptanceTimesB(sys, s);  // H(s) b
  const Complex den = 1.0 + s * (f.cast<Complex>().transpose() * t)(0) + (g.cast<Complex>().transpose() * t)(0);
  return t(output_dof) / den;
}

FeedbackResponses ComputeFeedbackResponses(const SecondOrderSystem& sys, const VectorXd& f, const VectorXd& g,
                                           const CVec& closed_loop_poles, const ResponseOptions& options,
                                           const std::string& prefix) {
  const long n = sys.dofs();
  const long j = options.output_dof;
  if (j < 0 || j >= n)
    throw InputError(prefix + ".output_dof", "a free dof in [0, " + std::to_string(n - 1) + "]",
                     std::to_string(j));
  if (f.size() != n || g.size() != n)
    throw InputError(prefix, "gains f, g of " + std::to_string(n) + " entries",
                     std::to_string(f.size()) + " and " + std::to_string(g.size()));
  FeedbackResponses out;
  out.output_dof = j;
  const VectorXd zero = VectorXd::Zero(n);
  const lti::StateSpace open = lti::Balanced(FeedbackStateSpace(sys, zero, zero, j));
  const lti::StateSpace closed = lti::Balanced(FeedbackStateSpace(sys, f, g, j));
  const CVec open_poles = OpenLoopPoles(sys);
  double open_growth = 0.0;
  for (long i = 0; i < open_poles.size(); ++i) open_growth = std::max(open_growth, open_poles(i).real());
  if (open_growth > 0.0)
    out.message = "the open loop is unstable (a pole with Re = " + std::to_string(open_growth) +
                  " 1/s): its frequency response is H(jw)b, not a steady state, and its impulse response grows; ";

  // Frequency grid over every nonzero pole magnitude of both loops (a decade margin each side
  // would mostly show the static and mass lines; a factor 5 keeps the resonances readable).
  double wmax = 0.0;
  for (const CVec* z : {&open_poles, &closed_loop_poles})
    for (long i = 0; i < z->size(); ++i) wmax = std::max(wmax, std::abs((*z)(i)));
  double wmin = std::numeric_limits<double>::infinity();
  for (const CVec* z : {&open_poles, &closed_loop_poles})
    for (long i = 0; i < z->size(); ++i)
      if (std::abs((*z)(i)) > 1e-9 * wmax) wmin = std::min(wmin, std::abs((*z)(i)));
  if (!(wmax > 0.0) || !std::isfinite(wmin)) wmin = wmax = 1.0;
  const double w0 = 0.2 * wmin, w1 = 5.0 * wmax;
  out.omega = lti::AdaptiveFrequencyGrid(open, w0, w1, options.frequency_points);
  for (double w : lti::AdaptiveFrequencyGrid(closed, w0, w1, options.frequency_points / 4)) out.omega.push_back(w);
  std::sort(out.omega.begin(), out.omega.end());
  out.omega.erase(std::unique(out.omega.begin(), out.omega.end(),
                              [](double a, double b) { return std::fabs(a - b) <= 1e-12 * b; }),
                  out.omega.end());
  // Plotted: the receptance formula (from M, C, K directly; on the four-bar's closed loop, with
  // gains of 4e8 N/m, the state-space route loses most digits near the lightly damped assigned
  // poles, see frf_check). The state-space route is the check.
  {
    const lti::FrequencyResponseEvaluator eo(open), ec(closed);
    double prev_o = 0.0, prev_c = 0.0;
    for (size_t i = 0; i < out.omega.size(); ++i) {
      const double w = out.omega[i];
      const Complex s(0.0, w);
      const Complex ro = ClosedLoopReceptance(sys, zero, zero, j, s), rc = ClosedLoopReceptance(sys, f, g, j, s);
      const Complex so = eo.EvaluateEntry(w, 0, 0), sc = ec.EvaluateEntry(w, 0, 0);
      if (std::abs(ro) > 0) out.frf_check = std::max(out.frf_check, std::abs(so - ro) / std::abs(ro));
      if (std::abs(rc) > 0) out.frf_check = std::max(out.frf_check, std::abs(sc - rc) / std::abs(rc));
      if (std::isfinite(std::abs(ro))) out.open_peak = std::max(out.open_peak, std::abs(ro));
      if (std::isfinite(std::abs(rc))) out.closed_peak = std::max(out.closed_peak, std::abs(rc));
      out.open_db.push_back(20.0 * std::log10(std::abs(ro)));
      out.closed_db.push_back(20.0 * std::log10(std::abs(rc)));
      // Phase unwrapped along the grid (AdaptiveFrequencyGrid resolves the resonances).
      double po = std::arg(ro) * 180.0 / M_PI, pc = std::arg(rc) * 180.0 / M_PI;
      if (i > 0) {
        po -= 360.0 * std::round((po - prev_o) / 360.0);
        pc -= 360.0 * std::round((pc - prev_c) / 360.0);
      }
      out.open_phase.push_back(prev_o = po);
      out.closed_phase.push_back(prev_c = pc);
    }
  }

  // Impulse response: r = δ(t) puts x(0⁺) = B; then x[k+1] = Φ x[k] exactly (Φ = e^{Ah}).
  out.slowest_decay_rate = std::numeric_limits<double>::infinity();
  for (long i = 0; i < closed_loop_poles.size(); ++i)
    out.slowest_decay_rate = std::min(out.slowest_decay_rate, -closed_loop_poles(i).real());
  if (closed_loop_poles.size() == 0) out.slowest_decay_rate = 0.0;
  double t_final = options.t_final;
  if (!(t_final > 0.0)) {
    if (out.slowest_decay_rate > 0.0) {
      t_final = std::min(8.0 / out.slowest_decay_rate, 1e4);
    } else {
      t_final = 20.0 * 2.0 * M_PI / wmin;  // ten periods of the slowest mode, twice
      out.message += "the closed loop is not asymptotically stable (slowest decay rate " +
                    std::to_string(out.slowest_decay_rate) + " 1/s): time span from the slowest mode";
    }
  }
  const int samples = std::max(10, options.time_samples);
  const double h = t_final / samples;
  for (int loop = 0; loop < 2; ++loop) {
    const lti::StateSpace& ss = loop == 0 ? open : closed;
    const lti::DiscreteStateSpace d = lti::DiscretizeZoh(ss, h);
    std::vector<double>& y = loop == 0 ? out.open_impulse : out.closed_impulse;
    y.reserve(samples + 1);
    VectorXd x = ss.B.col(0);
    for (int k = 0; k <= samples; ++k) {
      y.push_back(ss.C.row(0).dot(x));
      x = d.Phi * x;
    }
  }
  out.t.reserve(samples + 1);
  for (int k = 0; k <= samples; ++k) out.t.push_back(k * h);
  if (out.message.size() >= 2 && out.message.compare(out.message.size() - 2, 2, "; ") == 0)
    out.message.resize(out.message.size() - 2);
  return out;
}

}  // namespace ew::poles
