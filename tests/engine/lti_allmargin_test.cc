// Every crossover's margins as MATLAB's allmargin reports them (PhaseMargin wrapped to
// (−180°, 180°], DelayMargin the smallest positive destabilizing delay), against references
// computed once with GNU Octave 8 / control 3.4 from the transfer functions, independently of
// our state-space code: the gain crossovers are the positive real roots of the polynomial
// |num(jω)|² − |den(jω)|², each PM is 180° + angle(L(jω)) wrapped, and Octave's `margin`
// gives the headline (docs/validation.md, "Margin conventions").
#include <gtest/gtest.h>

#include <cmath>

#include "lti/frequency_response.h"
#include "lti/interconnect.h"
#include "lti/margins.h"
#include "lti/tunable.h"
#include "lti/two_mass_plant.h"

namespace ew::lti {
namespace {

struct CrossoverRef {
  double omega, pm, pm360, dm;
};

// Crossover frequencies: the Octave roots are good to ~1e-12 relative; PM to 1e-8°.
constexpr double kOmegaTol = 1e-9, kPmTol = 1e-6, kDmTol = 1e-9;

void ExpectCrossovers(const MarginsResult& m, const std::vector<CrossoverRef>& ref) {
  ASSERT_EQ(m.gain_crossovers.size(), ref.size()) << m.message;
  for (size_t i = 0; i < ref.size(); ++i) {
    const GainCrossover& c = m.gain_crossovers[i];
    EXPECT_NEAR(c.omega / ref[i].omega, 1.0, kOmegaTol) << i;
    EXPECT_NEAR(c.phase_margin_deg, ref[i].pm, kPmTol) << i;
    EXPECT_NEAR(c.phase_margin_360_deg, ref[i].pm360, kPmTol) << i;
    EXPECT_NEAR(c.delay_margin, ref[i].dm, kDmTol) << i;
    EXPECT_GT(c.phase_margin_deg, -180.0);
    EXPECT_LE(c.phase_margin_deg, 180.0);
  }
}

TEST(AllMargins, TwoMassLoopOfTable51HasThreeCrossoversWrappedLikeAllmargin) {
  // Thesis A Table 5-1, true model: the rigid-body crossover and two around the resonance, where
  // L lags by 221° and 24°: allmargin reads −41.0° and −156.4°, not 319.0° and 203.6°.
  const LeadRollOffController C(42.0825, 9.0586);
  const MarginsResult m = AllMargins(Series(C.ToStateSpace(), TwoMassPlant(0.8944)));
  ExpectCrossovers(m, {{8.1318480018, 42.7752994145, 42.7752994145, 0.0918081367415},
                       {41.2388867933, -40.9733562623, 319.026643738, 0.135019777879},
                       {43.8187048364, -156.415039858, 203.584960142, 0.0810892945213}});
  // The headline keeps the thesis's convention (first crossover, equal to Octave's margin).
  EXPECT_NEAR(m.pm_deg, 42.7752994145, kPmTol);
  EXPECT_NEAR(m.wc_gain / 8.1318480018, 1.0, kOmegaTol);
  ASSERT_EQ(m.phase_crossovers.size(), 1u);
  EXPECT_NEAR(m.phase_crossovers[0].omega / 30.7032822445, 1.0, kOmegaTol);
  EXPECT_NEAR(m.gm_db, 10.7697462906, 1e-8);
}

TEST(AllMargins, DoubleIntegratorUnderLead) {
  // L = C/s² with C = (3s + 1)/((s/3 + 1)(s/5 + 1)) (the lead/roll-off of eq. (2-1), Kp = 1,
  // ωc = 1).
  const LeadRollOffController C(1.0, 1.0);
  const StateSpace integrators{(Eigen::MatrixXd(2, 2) << 0, 1, 0, 0).finished(),
                               (Eigen::MatrixXd(2, 1) << 0, 1).finished(),
                               (Eigen::MatrixXd(1, 2) << 1, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
  const MarginsResult m = AllMargins(Series(C.ToStateSpace(), integrators));
  ExpectCrossovers(m, {{2.22567266148, 20.9153847678, 20.9153847678, 0.164014383084}});
  ASSERT_EQ(m.phase_crossovers.size(), 1u);
  EXPECT_NEAR(m.phase_crossovers[0].omega / 3.51188458428, 1.0, kOmegaTol);
  EXPECT_NEAR(m.gm_db, 6.81915885128, 1e-8);
}

// ---- the Bode phase branch at the lowest frequency, as MATLAB draws it ----

StateSpace Integrators(int n, double k) {
  StateSpace s{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1), Eigen::MatrixXd::Zero(1, n),
               Eigen::MatrixXd::Zero(1, 1)};
  for (int i = 0; i + 1 < n; ++i) s.A(i, i + 1) = 1.0;
  s.B(n - 1, 0) = 1.0;
  s.C(0, 0) = k;
  return s;
}

TEST(BodePhase, IntegratorsStartAtMinus90TimesTheirCount) {
  const std::vector<double> w = {0.1, 1.0, 10.0};
  for (int n = 1; n <= 4; ++n) {
    const BodeData d = Bode(Integrators(n, 2.0), 0, 0, w);
    for (double p : d.phase_deg) EXPECT_NEAR(p, -90.0 * n, 1e-9) << "n = " << n;
    EXPECT_EQ(OriginPoleExcess(Integrators(n, 2.0), 0, 0, w.front()), n);
  }
  // A negative gain: −1/s reads +90° and −1/s² reads 0° (−1/(jω)² = 1/ω² is real positive).
  EXPECT_NEAR(Bode(Integrators(1, -2.0), 0, 0, w).phase_deg.front(), 90.0, 1e-9);
  EXPECT_NEAR(Bode(Integrators(2, -2.0), 0, 0, w).phase_deg.front(), 0.0, 1e-9);
}

TEST(BodePhase, TwoMassPlantStartsAtMinus180AndFallsBy180AtTheResonance) {
  // G = 1/(2m s²) − 1/(2m (s² + 2ζω s + ω²)): the rigid-body double integrator at low frequency,
  // and past the (non-collocated) resonance the phase has fallen by 180° more.
  const std::vector<double> w = AdaptiveFrequencyGrid(TwoMassPlant(0.8944), 1.0, 1000.0, 400);
  const BodeData d = Bode(TwoMassPlant(0.8944), 0, 0, w);
  EXPECT_NEAR(d.phase_deg.front(), -180.0, 0.1);
  size_t i100 = 0;
  while (w[i100] < 100.0) ++i100;
  EXPECT_LT(d.phase_deg[i100], -300.0);
  EXPECT_GT(d.phase_deg[i100], -360.0);
}

}  // namespace
}  // namespace ew::lti
