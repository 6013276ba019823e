// Frequency response of lightly damped modal models (thesis A's regime, ζ = 0.005): order 8, 16
// and 64 on 1000 log-spaced frequencies in [1, 1000] rad/s, Hessenberg evaluation (issue 4).
// Built natively and to WASM; make bench prints both medians and their ratio.
#include <cmath>
#include <complex>
#include <cstdio>

#include "cross_timing.h"
#include "lti/frequency_response.h"
#include "modal_models.h"

int main() {
  for (int order : {8, 16, 64}) {
    const ew::lti::StateSpace s = ew::bench::LightlyDampedModalModel(order / 2);
    double sink = 0;
    ew::bench::Case("freqresp_modal_order" + std::to_string(order) + "_1000w", [&] {
      ew::lti::FrequencyResponseEvaluator eval(s);
      for (int i = 0; i < 1000; ++i) {
        const double w = std::pow(10.0, 3.0 * i / 999.0);
        sink += std::abs(eval.Evaluate(w)(0, 0));
      }
    }, 21);
    if (!std::isfinite(sink)) return 1;
  }
  return 0;
}
