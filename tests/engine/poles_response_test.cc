// Closed-loop responses of a receptance pole placement (engine/poles/closed_loop_response.h):
// M q̈ + (C + b fᵀ) q̇ + (K + b gᵀ) q = b r. The state-space route (engine/lti) equals the
// receptance formula H(s)b / (1 + (s f + g)ᵀ H(s) b) and a direct solve of the closed-loop
// pencil; the impulse response decays at the rate of the slowest closed-loop pole.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "poles/closed_loop_response.h"
#include "poles_systems.h"

namespace ew::poles {
namespace {

using Complex = std::complex<double>;

// The example pole_placement_5dof.json: three pairs assigned, four free poles in
// sector(ζ ≥ 0.05) ∩ Re < −10.
PlacementResult FiveDofPlacement(const SecondOrderSystem& s) {
  CVec t(6);
  t << Complex(-15, 150), Complex(-15, -150), Complex(-30, 230), Complex(-30, -230), Complex(-40, 300),
      Complex(-40, -300);
  return PlacePoles(s, t, RegionSpec{{LmiRegion::Sector(0.05), LmiRegion::HalfPlane(10.0)}});
}

TEST(PolesResponse, ClosedLoopFrfEqualsTheReceptanceFormulaAndTheDirectSolve) {
  const SecondOrderSystem s = test::FiveDof();
  const PlacementResult r = FiveDofPlacement(s);
  ASSERT_TRUE(r.ok) << r.message;
  const long n = s.dofs();
  for (long j : {0L, 2L, 4L}) {
    const lti::FrequencyResponseEvaluator closed(lti::Balanced(FeedbackStateSpace(s, r.f, r.g, j)));
    const lti::FrequencyResponseEvaluator open(
        lti::Balanced(FeedbackStateSpace(s, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), j)));
    for (double w : {3.0, 150.0, 231.0, 420.0, 5000.0}) {
      SCOPED_TRACE(testing::Message() << "dof " << j << ", omega " << w);
      const Complex sj(0.0, w);
      const Complex formula = ClosedLoopReceptance(s, r.f, r.g, j, sj);
      // Direct: (s²M + s(C + bfᵀ) + K + bgᵀ) q = b.
      const Eigen::MatrixXcd P = (sj * sj) * s.M.cast<Complex>() +
                                 sj * (s.C + s.b * r.f.transpose()).cast<Complex>() +
                                 (s.K + s.b * r.g.transpose()).cast<Complex>();
      const Complex direct = P.partialPivLu().solve(s.b.cast<Complex>())(j);
      EXPECT_LE(std::abs(formula - direct), 1e-10 * std::abs(direct));
      EXPECT_LE(std::abs(closed.EvaluateEntry(w, 0, 0) - formula), 1e-8 * std::abs(formula));
      const Complex h = ReceptanceTimesB(s, sj)(j);  // open loop: H(s)b
      EXPECT_LE(std::abs(open.EvaluateEntry(w, 0, 0) - h), 1e-8 * std::abs(h));
    }
  }
  // What the study reports: the two routes agree over the whole plotted grid.
  ResponseOptions o;
  o.output_dof = 0;
  const FeedbackResponses fr = ComputeFeedbackResponses(s, r.f, r.g, r.closed_loop, o);
  EXPECT_LE(fr.frf_check, 1e-8);
  ASSERT_EQ(fr.omega.size(), fr.closed_db.size());
  EXPECT_GT(fr.omega.size(), 400u);
  // The assigned poles are better damped than the open loop's: the largest gain drops.
  EXPECT_LT(fr.closed_peak, 0.2 * fr.open_peak) << fr.closed_peak << " vs " << fr.open_peak;
}

// Largest |y| over the samples with t in [t0, t0 + width).
double WindowPeak(const FeedbackResponses& fr, double t0, double width) {
  double m = 0.0;
  for (size_t k = 0; k < fr.t.size(); ++k)
    if (fr.t[k] >= t0 && fr.t[k] < t0 + width) m = std::max(m, std::abs(fr.closed_impulse[k]));
  return m;
}

TEST(PolesResponse, ImpulseResponseDecaysAtTheRateOfTheSlowestClosedLoopPole) {
  for (int which = 0; which < 2; ++which) {
    SCOPED_TRACE(which == 0 ? "5-dof" : "cantilever");
    const SecondOrderSystem s = which == 0 ? test::FiveDof() : test::Beam();
    PlacementResult r;
    if (which == 0) {
      r = FiveDofPlacement(s);
    } else {
      CVec t(4);
      t << Complex(-0.6, 1.5), Complex(-0.6, -1.5), Complex(-1.5, 9.0), Complex(-1.5, -9.0);
      r = PlacePoles(s, t, RegionSpec{{LmiRegion::Sector(0.05), LmiRegion::HalfPlane(0.5)}});
    }
    ASSERT_TRUE(r.ok) << r.message;
    double sigma = 1e300, omega_slow = 0.0;
    for (long i = 0; i < r.closed_loop.size(); ++i)
      if (-r.closed_loop(i).real() < sigma) sigma = -r.closed_loop(i).real(), omega_slow = std::abs(r.closed_loop(i).imag());
    ResponseOptions o;
    o.output_dof = 0;
    const FeedbackResponses fr8 = ComputeFeedbackResponses(s, r.f, r.g, r.closed_loop, o);
    EXPECT_NEAR(fr8.slowest_decay_rate, sigma, 1e-12 * sigma);
    ASSERT_EQ(fr8.t.size(), 4001u);
    EXPECT_NEAR(fr8.t.back(), 8.0 / sigma, 1e-9 * fr8.t.back());  // the default span: 8 time constants
    EXPECT_EQ(fr8.closed_impulse.front(), 0.0);  // a force impulse sets velocities, not displacements
    // Envelope over windows of two periods of the slowest pole (or 1/σ), late in a response of
    // 20 time constants, where the slowest pole dominates (the next ones, 5 1/s faster on the
    // 5-dof, are down by e^-3 more at t = 10/σ): log-ratio / Δt is the decay rate.
    o.t_final = 20.0 / sigma;
    const FeedbackResponses fr = ComputeFeedbackResponses(s, r.f, r.g, r.closed_loop, o);
    const double width = omega_slow > 0 ? 2.0 * 2.0 * M_PI / omega_slow : 1.0 / sigma;
    const double ta = 10.0 / sigma, tb = 20.0 / sigma - width;
    const double rate = std::log(WindowPeak(fr, ta, width) / WindowPeak(fr, tb, width)) / (tb - ta);
    std::cout << (which == 0 ? "5-dof" : "cantilever") << ": slowest closed-loop pole decay " << sigma
              << " 1/s, impulse envelope " << rate << " 1/s\n";
    EXPECT_NEAR(rate, sigma, 0.03 * sigma);
    EXPECT_LE(fr.frf_check, 1e-8);
  }
}

TEST(PolesResponse, OutputDofOutOfRangeNamesTheField) {
  const SecondOrderSystem s = test::FiveDof();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(5);
  ResponseOptions o;
  o.output_dof = 5;
  try {
    ComputeFeedbackResponses(s, z, z, OpenLoopPoles(s), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "pole_placement.output_dof: expected a free dof in [0, 4], got 5");
  }
}

}  // namespace
}  // namespace ew::poles
