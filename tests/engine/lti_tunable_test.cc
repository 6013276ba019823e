// Tunable blocks of thesis A eq. (2-1) and (2-8): realization vs closed form, analytic gradients
// vs central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/tunable.h"

namespace ew::lti {
namespace {

void CheckBlock(TunableBlock& b) {
  const std::vector<double> p0 = b.Parameters();
  FrequencyResponseEvaluator ev(b.ToStateSpace());
  for (double w : {0.0, 0.01, 1.0, 4.153, 9.0586, 42.7, 1e3}) {
    const std::complex<double> r = b.Response(w);
    EXPECT_NEAR(std::abs(ev.Evaluate(w)(0, 0) - r), 0.0, 1e-12 * std::max(1.0, std::abs(r))) << w;
    const auto grad = b.ResponseGradient(w);
    ASSERT_EQ(grad.size(), p0.size());
    for (size_t i = 0; i < p0.size(); ++i) {
      // Central difference with relative step 1e-5: truncation error O(h²) ≈ 1e-10 relative.
      const double h = 1e-5 * p0[i];
      std::vector<double> pp = p0, pm = p0;
      pp[i] += h;
      pm[i] -= h;
      b.SetParameters(pp);
      const std::complex<double> rp = b.Response(w);
      b.SetParameters(pm);
      const std::complex<double> rm = b.Response(w);
      b.SetParameters(p0);
      const std::complex<double> fd = (rp - rm) / (2 * h);
      EXPECT_NEAR(std::abs(grad[i] - fd), 0.0, 1e-7 * std::max(std::abs(fd), std::abs(r) / p0[i]))
          << b.ParameterNames()[i] << " w=" << w;
    }
  }
}

TEST(Tunable, LeadRollOffControllerMatchesEquation2_1) {
  LeadRollOffController c(42.0825, 9.0586);
  CheckBlock(c);
  // Maximal lead phase at ωc: the lead alone gives atan(3) − atan(1/3) = 53.13°, the roll-off
  // subtracts atan(1/5) at ωc.
  const double ph = std::arg(c.Response(9.0586)) * 180 / M_PI;
  EXPECT_NEAR(ph, (std::atan(3.0) - std::atan(1.0 / 3) - std::atan(0.2)) * 180 / M_PI, 1e-10);
  EXPECT_NEAR(std::abs(c.Response(0.0)), 42.0825, 1e-12);
  EXPECT_EQ(c.ToStateSpace().states(), 2);
}

TEST(Tunable, PerformanceWeightMatchesEquation2_8) {
  PerformanceWeight wp(4.1530, 0.001, 2.0);
  CheckBlock(wp);
  // 1/|Wp| → A at ω = 0 and → M at ω → ∞ (eq. (5-3)).
  EXPECT_NEAR(1.0 / std::abs(wp.Response(0.0)), 0.001, 1e-15);
  EXPECT_NEAR(1.0 / std::abs(wp.Response(1e9)), 2.0, 1e-6);
}

TEST(Tunable, InvalidParametersNameTheParameter) {
  try {
    LeadRollOffController(1.0, -2.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "omega_c: expected a finite positive number, got -2.000000");
  }
  PerformanceWeight wp(1.0);
  try {
    wp.SetParameters({1.0, std::nan(""), 2.0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "A");
  }
  EXPECT_THROW(wp.SetParameters({1.0}), InputError);
}

}  // namespace
}  // namespace ew::lti
