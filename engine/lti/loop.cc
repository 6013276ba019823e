#include "lti/loop.h"

#include <cmath>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/interconnect.h"

namespace ew::lti {

namespace {

void RequireSisoPair(const StateSpace& G, const StateSpace& C) {
  G.Validate("G");
  C.Validate("C");
  for (auto [s, name] : {std::pair{&G, "G"}, std::pair{&C, "C"}})
    if (s->inputs() != 1 || s->outputs() != 1)
      throw InputError(name, "a SISO model",
                       "a " + std::to_string(s->outputs()) + "x" + std::to_string(s->inputs()) +
                           " model");
}

// ClosedLoopPoles' closed-loop A, one per thread (reused while its size does not change).
thread_local Eigen::MatrixXd tls_closed_loop_a;

}  // namespace

Eigen::VectorXcd ClosedLoopPoles(const StateSpace& G, const StateSpace& C) {
  RequireSisoPair(G, C);
  // L = G C in series (lti::Series(C, G): states [x_C; x_G]) and unity feedback
  // (lti::Feedback(L)): A = A_L − B_L C_L / (1 + D_L).
  const long nc = C.states(), ng = G.states(), n = nc + ng;
  const double dc = C.D(0, 0), dg = G.D(0, 0);
  const double w = 1.0 + dg * dc;
  if (w == 0.0)
    throw InputError("C.D", "a feedthrough with 1 + G.D·C.D nonzero (a well-posed loop)", "1 + G.D·C.D = 0");
  Eigen::MatrixXd& A = tls_closed_loop_a;
  A.setZero(n, n);
  A.topLeftCorner(nc, nc) = C.A;
  A.bottomRightCorner(ng, ng) = G.A;
  A.block(nc, 0, ng, nc).noalias() = G.B * C.C;
  for (long j = 0; j < n; ++j) {
    const double cl = (j < nc ? dg * C.C(0, j) : G.C(0, j - nc)) / w;  // C_L / (1 + D_L)
    if (cl == 0.0) continue;
    for (long i = 0; i < nc; ++i) A(i, j) -= C.B(i, 0) * cl;
    for (long i = 0; i < ng; ++i) A(nc + i, j) -= G.B(i, 0) * dc * cl;
  }
  return Poles(A);
}

OneDofLoop MakeOneDofLoop(const StateSpace& G, const StateSpace& C) {
  RequireSisoPair(G, C);
  OneDofLoop lp;
  lp.L = Series(C, G);
  const StateSpace one = StaticGain(Eigen::MatrixXd::Identity(1, 1));
  lp.S = Feedback(one, lp.L);  // e = r − L e
  lp.T = Feedback(lp.L);
  lp.SG = Feedback(G, C);
  lp.closed_loop_poles = ClosedLoopPoles(G, C);
  lp.closed_loop_stable = true;
  for (long i = 0; i < lp.closed_loop_poles.size(); ++i)
    if (!(lp.closed_loop_poles[i].real() < -1e-12 * std::max(1.0, std::abs(lp.closed_loop_poles[i]))))
      lp.closed_loop_stable = false;
  return lp;
}

LoopAnalysis AnalyzeLoop(const StateSpace& G, const TunableBlock& C, const TunableBlock& Wp) {
  LoopAnalysis a;
  a.loop = MakeOneDofLoop(G, C.ToStateSpace());
  a.margins = AllMargins(a.loop.L);
  const StateSpace W = Wp.ToStateSpace();
  W.Validate("Wp");
  if (W.inputs() != 1 || W.outputs() != 1) throw InputError("Wp", "a SISO weight", "a MIMO model");
  a.wps = HinfNorm(Series(a.loop.S, W));
  if (!a.loop.closed_loop_stable || a.wps.status != HinfStatus::kOk) return a;
  for (const auto& n : C.ParameterNames()) a.gradient_names.push_back(n);
  for (const auto& n : Wp.ParameterNames()) a.gradient_names.push_back(n);
  using cd = std::complex<double>;
  const double w = a.wps.peak_frequency;
  cd g, s, wp;
  std::vector<cd> dc, dw;
  if (std::isinf(w)) {
    // Peak at ω → ∞: S → 1/(1 + D_L); use a large frequency for the derivatives.
    const double big = 1e12;
    g = FrequencyResponseEvaluator(G).Evaluate(big)(0, 0);
    s = 1.0 / (1.0 + g * C.Response(big));
    wp = Wp.Response(big);
    dc = C.ResponseGradient(big);
    dw = Wp.ResponseGradient(big);
  } else {
    g = FrequencyResponseEvaluator(G).Evaluate(w)(0, 0);
    s = 1.0 / (1.0 + g * C.Response(w));
    wp = Wp.Response(w);
    dc = C.ResponseGradient(w);
    dw = Wp.ResponseGradient(w);
  }
  const cd f = wp * s;
  const double af = std::abs(f);
  for (const cd& d : dc) a.gradient.push_back(std::real(std::conj(f) * (-wp * s * s * g * d)) / af);
  for (const cd& d : dw) a.gradient.push_back(std::real(std::conj(f) * (d * s)) / af);
  return a;
}

}  // namespace ew::lti
