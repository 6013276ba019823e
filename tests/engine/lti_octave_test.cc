// Cross-checks against GNU Octave (octave-control, whose norm(sys, Inf) is SLICOT AB13DD and whose
// margin works on transfer-function polynomials) on the seeded random stable systems of
// lti_hinf_test.cc and on a set of loops. One Octave process computes everything
// (tests/support/octave_runner.h): the systems are written into its script, it writes one result
// line per system.
//
// Native only (the WASM build cannot start processes). Octave is a test dependency: the test
// fails, it does not skip, when Octave or its control package is missing (scripts/install-deps.sh
// installs both; `make test` runs it first).
#ifndef __EMSCRIPTEN__

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "lti/hinf_norm.h"
#include "lti/interconnect.h"
#include "lti/margins.h"
#include "lti/tunable.h"
#include "lti/two_mass_plant.h"
#include "lti_random_systems.h"
#include "../support/octave_runner.h"

namespace ew::lti {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The loops whose margins are compared: the thesis A Table 5-1 loop (ζ = 0.02 and the literal
// 0.005), K/(s(s+1)(s+2)) and the SISO random systems up to order 16 scaled to a peak gain of 2
// (so that |L| crosses 1).
struct MarginCase {
  std::string name;
  StateSpace L;
};

std::vector<MarginCase> MarginCases(const std::vector<test_systems::SeededCase>& systems) {
  std::vector<MarginCase> out;
  const LeadRollOffController C(42.0825, 9.0586);
  for (double zeta : {kTwoMassTableDamping, 0.005})
    out.push_back({"two_mass_zeta" + std::to_string(zeta), Series(C.ToStateSpace(), TwoMassPlant(0.8944, zeta))});
  for (double K : {2.0, 0.5, 9.0}) {
    StateSpace t{(Eigen::MatrixXd(3, 3) << 0, 1, 0, 0, 0, 1, 0, -2, -3).finished(),
                 (Eigen::MatrixXd(3, 1) << 0, 0, 1).finished(),
                 (Eigen::MatrixXd(1, 3) << K, 0, 0).finished(), Eigen::MatrixXd::Zero(1, 1)};
    out.push_back({"third_order_K" + std::to_string(K), t});
  }
  for (const auto& c : systems) {
    if (c.variant == 3 || c.n > 16) continue;
    const double peak = HinfNorm(c.sys).norm;
    out.push_back({"random_n" + std::to_string(c.n) + "_v" + std::to_string(c.variant), Scale(c.sys, 2.0 / peak)});
  }
  return out;
}

// Octave's margin convention (control-3.4.0 margin.m) applied to our crossover lists: PM = the
// smallest 180° + arg L over all gain crossovers (180° and NaN without one); GM = the smallest
// 1/|L| ≥ 1 over the phase crossovers with −1 ≤ Re L < 0, else the largest over Re L < −1
// (Inf and NaN without one).
struct OctaveStyleMargins {
  double gm = std::numeric_limits<double>::infinity(), w_gm = kNaN;
  double pm = 180.0, w_pm = kNaN;
};

OctaveStyleMargins ToOctaveConvention(const MarginsResult& m) {
  OctaveStyleMargins o;
  for (const auto& c : m.gain_crossovers)
    if (std::isnan(o.w_pm) || c.phase_margin_360_deg < o.pm) o.pm = c.phase_margin_360_deg, o.w_pm = c.omega;
  bool inside = false;
  for (const auto& c : m.phase_crossovers) inside = inside || c.gain_margin >= 1.0;
  for (const auto& c : m.phase_crossovers) {
    if ((c.gain_margin >= 1.0) != inside) continue;
    const bool better = inside ? c.gain_margin < o.gm : (std::isnan(o.w_gm) || c.gain_margin > o.gm);
    if (std::isnan(o.w_gm) || better) o.gm = c.gain_margin, o.w_gm = c.omega;
  }
  return o;
}

// One Octave run for the whole suite: the H∞ norm of every seeded system (rows tagged 1) and the
// margins of every loop (rows tagged 2).
class OctaveCrossCheck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    systems_ = new std::vector<test_systems::SeededCase>(test_systems::SeededRandomSystems());
    margins_ = new std::vector<MarginCase>(MarginCases(*systems_));
    std::ostringstream m;
    m << "systems = {\n";
    for (const auto& c : *systems_) m << "  " << octave::StateSpaceLiteral(c.sys) << "\n";
    m << "};\nloops = {\n";
    for (const auto& c : *margins_) m << "  " << octave::StateSpaceLiteral(c.L) << "\n";
    m << "};\n"
         "fid = fopen('out.txt', 'w');\n"
         // AB13DD tolerance 1e-12: norm's default, 0.01, is a 1 % relative tolerance. The norm at
         // the default is written too, for the record.
         "for i = 1:numel(systems)\n"
         "  [g, w] = norm(systems{i}, Inf, 1e-12);\n"
         "  g0 = norm(systems{i}, Inf);\n"
         "  fprintf(fid, '1 %.17g %.17g %.17g\\n', g, w, g0);\n"
         "end\n"
         "for i = 1:numel(loops)\n"
         "  [gm, pm, wgm, wpm] = margin(loops{i});\n"
         "  fprintf(fid, '2 %.17g %.17g %.17g %.17g\\n', gm, pm, wgm, wpm);\n"
         "end\n"
         "fclose(fid);\n";
    run_ = new octave::OctaveRun(octave::RunOctave(m.str()));
    hinf_ = new std::vector<std::vector<double>>();
    margin_rows_ = new std::vector<std::vector<double>>();
    for (auto row : run_->rows) {
      if (row.empty()) continue;
      const double tag = row[0];
      row.erase(row.begin());
      (tag == 1 ? hinf_ : margin_rows_)->push_back(std::move(row));
    }
  }
  static void TearDownTestSuite() {
    delete systems_; delete margins_; delete run_; delete hinf_; delete margin_rows_;
  }

  static void RequireOctave() {
    ASSERT_TRUE(run_->ok && hinf_->size() == systems_->size() && margin_rows_->size() == margins_->size())
        << "GNU Octave with its control package did not run the cross-check (install them: "
           "apt-get install octave octave-control, which scripts/install-deps.sh does). Octave: "
        << run_->log;
  }

  static std::vector<test_systems::SeededCase>* systems_;
  static std::vector<MarginCase>* margins_;
  static octave::OctaveRun* run_;
  static std::vector<std::vector<double>>* hinf_;
  static std::vector<std::vector<double>>* margin_rows_;
};

std::vector<test_systems::SeededCase>* OctaveCrossCheck::systems_ = nullptr;
std::vector<MarginCase>* OctaveCrossCheck::margins_ = nullptr;
octave::OctaveRun* OctaveCrossCheck::run_ = nullptr;
std::vector<std::vector<double>>* OctaveCrossCheck::hinf_ = nullptr;
std::vector<std::vector<double>>* OctaveCrossCheck::margin_rows_ = nullptr;

TEST_F(OctaveCrossCheck, HinfNormAgreesWithOctaveNormInf) {
  RequireOctave();
  double worst = 0, worst_default = 0, worst_at_peak = 0;
  for (size_t i = 0; i < systems_->size(); ++i) {
    const auto& c = (*systems_)[i];
    const auto& o = (*hinf_)[i];
    ASSERT_EQ(o.size(), 3u);
    const HinfResult h = HinfNorm(c.sys);
    ASSERT_EQ(h.status, HinfStatus::kOk);
    const double rel = std::fabs(h.norm / o[0] - 1.0);
    EXPECT_LE(rel, 1e-6) << "n=" << c.n << " variant=" << c.variant;
    // Octave's peak frequency attains our norm (the peak is flat, so the frequencies themselves
    // agree only to about the square root of the norm's accuracy).
    const double at_octave_peak = std::isinf(o[1]) ? Eigen::JacobiSVD<Eigen::MatrixXd>(c.sys.D).singularValues()(0)
                                                   : SigmaMax(c.sys, o[1]);
    EXPECT_NEAR(at_octave_peak / h.norm, 1.0, 1e-9) << "n=" << c.n << " variant=" << c.variant;
    worst = std::max(worst, rel);
    worst_at_peak = std::max(worst_at_peak, std::fabs(at_octave_peak / h.norm - 1.0));
    worst_default = std::max(worst_default, std::fabs(o[2] / h.norm - 1.0));
  }
  std::printf("%zu systems: worst |ours/octave - 1| = %.2e (AB13DD tol 1e-12), sigma_max at octave's "
              "peak frequency vs ours %.2e; octave at its default tol 0.01: %.2e\n",
              systems_->size(), worst, worst_at_peak, worst_default);
}

// |L(jω)| by a dense complex LU solve (independent of FrequencyResponseEvaluator and of Octave's
// transfer-function polynomials), to tell which of two crossover frequencies is the better one.
double DenseGain(const StateSpace& L, double w) {
  const long n = L.states();
  Eigen::MatrixXcd M = std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(n, n) - L.A.cast<std::complex<double>>();
  return std::abs((L.C.cast<std::complex<double>>() * M.partialPivLu().solve(L.B.cast<std::complex<double>>()))(0, 0) +
                  L.D(0, 0));
}

TEST_F(OctaveCrossCheck, MarginsAgreeWithOctaveMargin) {
  RequireOctave();
  // Octave's margin finds the crossovers as real roots of polynomials of the transfer function
  // (tfdata): for these orders (≤ 18 states) that is accurate to about 1e-10, so the comparison
  // tolerances are 1e-6° on the PM and 1e-8 relative on GM and both frequencies.
  double worst_pm = 0, worst_gm = 0, worst_w = 0, res_ours = 0, res_octave = 0;
  int pm_compared = 0, gm_compared = 0;
  for (size_t i = 0; i < margins_->size(); ++i) {
    const auto& c = (*margins_)[i];
    const auto& o = (*margin_rows_)[i];  // gm (linear), pm (deg), w_gm, w_pm
    ASSERT_EQ(o.size(), 4u);
    MarginsOptions opt;  // a range wide enough for every crossover of these loops
    opt.w_min = 1e-4;
    opt.w_max = 1e5;
    const MarginsResult m = AllMargins(c.L, opt);
    const OctaveStyleMargins ours = ToOctaveConvention(m);
    SCOPED_TRACE(c.name);
    if (std::isnan(ours.w_pm)) {
      EXPECT_TRUE(std::isnan(o[3]));
      EXPECT_EQ(o[1], 180.0);
    } else {
      ++pm_compared;
      EXPECT_NEAR(ours.pm, o[1], 1e-6);
      EXPECT_NEAR(ours.w_pm / o[3], 1.0, 1e-8);
      worst_pm = std::max(worst_pm, std::fabs(ours.pm - o[1]));
      worst_w = std::max(worst_w, std::fabs(ours.w_pm / o[3] - 1.0));
      res_ours = std::max(res_ours, std::fabs(DenseGain(c.L, ours.w_pm) - 1.0));
      res_octave = std::max(res_octave, std::fabs(DenseGain(c.L, o[3]) - 1.0));
    }
    if (std::isnan(ours.w_gm)) {
      EXPECT_TRUE(std::isinf(o[0]) && std::isnan(o[2]));
    } else {
      ++gm_compared;
      EXPECT_NEAR(ours.gm / o[0], 1.0, 1e-8);
      EXPECT_NEAR(ours.w_gm / o[2], 1.0, 1e-8);
      worst_gm = std::max(worst_gm, std::fabs(ours.gm / o[0] - 1.0));
      worst_w = std::max(worst_w, std::fabs(ours.w_gm / o[2] - 1.0));
    }
    // Our crossover is a crossover: |L| = 1 to rounding at the reported frequency.
    if (!std::isnan(ours.w_pm)) EXPECT_NEAR(DenseGain(c.L, ours.w_pm), 1.0, 1e-10);
  }
  // Thesis A Table 5-1 loop (ζ = 0.02): Octave's PM (smallest over the three crossovers) is the
  // first crossover's, which is the headline PM of AllMargins and of the table (42.9°).
  {
    const MarginsResult m = AllMargins((*margins_)[0].L);
    EXPECT_NEAR(m.pm_deg, (*margin_rows_)[0][1], 1e-6);
    EXPECT_NEAR(m.wc_gain / (*margin_rows_)[0][3], 1.0, 1e-8);
    EXPECT_NEAR(m.gm_db, 20 * std::log10((*margin_rows_)[0][0]), 1e-7);
    EXPECT_EQ(m.gain_crossovers.size(), 3u);
  }
  EXPECT_GE(pm_compared, 30);
  EXPECT_GE(gm_compared, 20);
  std::printf("%zu loops (%d PM, %d GM compared): worst |PM diff| %.1e deg, |GM ratio - 1| %.1e, "
              "|w ratio - 1| %.1e; max ||L(jw_pm)| - 1|: ours %.1e, octave %.1e\n",
              margins_->size(), pm_compared, gm_compared, worst_pm, worst_gm, worst_w, res_ours, res_octave);
}

}  // namespace
}  // namespace ew::lti

#endif  // __EMSCRIPTEN__
