// PDSS model of the 2-mass system (thesis A §3-4, §4-5) from assets/examples/two_mass.json:
// N = 4 samples m ∈ {0.35, 0.70, 1.05, 1.40}, modes scaled as in eq. (3-14)/(3-15), element
// classification (4-20)/(4-21) and Table 4-1 (mo = 1 … 5, N_v = 500, ω in [10, 100] rad/s,
// M = 500).
//
// Tolerances (FINDINGS.md, docs/validation_notes/two_mass.md):
//  * r2 of mo = 1, 2: half a unit of the printed third digit; mo ≥ 3: round-off (< 1e-9, the
//    thesis prints 1.7e-10 … 7.8e-10; any value at that level is the same exact interpolant).
//  * E_νg∞, E_νg2 of mo = 1 … 4: half a unit of the printed second decimal (mo = 4 with the
//    thesis's solver, MATLAB's mldivide, i.e. the basic solution). mo = 5 is not reproduced by
//    any interpolant we tried and is not asserted.
//  * E_tot: grid-sensitive (it grows with N_v: 1.53 / 1.94 / 2.11 / 2.19 for N_v = 100 / 250 /
//    500 / 1000 at mo = 3); within 25 % for mo = 1 … 4, and the trend mo = 1 > 2 > 3 < 4.
#include <gtest/gtest.h>

#include <cmath>

#include "io/project.h"
#include "pdss/pdss_model.h"
#include "pdss/sampling.h"
#include "pdss/validation.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew::pdss {
namespace {

class PdssTwoMass : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    project_ = new io::Project(ew::LoadProjectFile(ew_test::SourcePath("/assets/examples/two_mass.json")));
    points_ = Eigen::MatrixXd(4, 1);
    points_ << 0.35, 0.70, 1.05, 1.40;
    SampleSet set = SampleStructure(*project_->model.structure, {"m"}, points_);
    ASSERT_TRUE(set.ok) << set.message;
    LocalModelOptions lo;
    lo.scaling = ModeScaling::kFirstEntry;
    local_ = new std::vector<lti::StateSpace>(LocalModels(set, lo));
    vpoints_ =
        TensorGrid(Eigen::VectorXd::Constant(1, 0.35), Eigen::VectorXd::Constant(1, 1.4), {500});
    SampleSet vset = SampleStructure(*project_->model.structure, {"m"}, vpoints_);
    ASSERT_TRUE(vset.ok) << vset.message;
    truth_ = new std::vector<lti::StateSpace>();
    for (size_t j = 0; j < vset.samples.size(); ++j) truth_->push_back(TrueModel(vset, j));
  }
  static void TearDownTestSuite() {
    delete project_;
    delete local_;
    delete truth_;
  }
  static PdssModel Fit(int mo, Underdetermined u = Underdetermined::kBasic) {
    PdssOptions o;
    o.max_order = mo;
    o.underdetermined = u;
    return FitPdss(points_, *local_, o);
  }
  static ValidationResult Validate(const PdssModel& m) {
    ValidationOptions v;  // ω1 = 10, ωM = 100, M = 500
    return ValidatePdss(m, vpoints_, *truth_, v);
  }
  static io::Project* project_;
  static Eigen::MatrixXd points_, vpoints_;
  static std::vector<lti::StateSpace>* local_;
  static std::vector<lti::StateSpace>* truth_;
};
io::Project* PdssTwoMass::project_ = nullptr;
Eigen::MatrixXd PdssTwoMass::points_, PdssTwoMass::vpoints_;
std::vector<lti::StateSpace>* PdssTwoMass::local_ = nullptr;
std::vector<lti::StateSpace>* PdssTwoMass::truth_ = nullptr;

TEST_F(PdssTwoMass, VaryingElementsOfEq420AndMaskOfEq421) {
  const PdssModel m = Fit(3);
  EXPECT_EQ(m.elements.VaryingA(), (std::vector<long>{8, 16}));
  EXPECT_EQ(m.elements.VaryingB(), (std::vector<long>{3, 4}));
  EXPECT_TRUE(m.elements.VaryingC().empty());
  EXPECT_EQ(m.elements.MaskText(),
            "0  0 1 0 | 0\n"
            "0  0 0 1 | 0\n"
            "0  0 0 0 | *\n"
            "0  * 0 * | *\n"
            "---------+--\n"
            "1 -1 0 0 | 0\n");
  // The samples themselves: −ω² = −2k/m with k(m) of eq. (2-14), −2ζω with ζ = 0.02 (FINDINGS.md),
  // B = 1/(2m) (modal mass 2m of the modes [1, 1], [1, −1] of eq. (3-14)).
  for (long k = 0; k < 4; ++k) {
    const double mass = points_(k), x = mass - 1.0, kk = 900 + 700 * x - 1000 * x * x;
    EXPECT_NEAR((*local_)[k].A(3, 1), -2 * kk / mass, 1e-9 * kk / mass);
    EXPECT_NEAR((*local_)[k].A(3, 3), -2 * 0.02 * std::sqrt(2 * kk / mass), 1e-12);
    EXPECT_NEAR((*local_)[k].B(2, 0), 1 / (2 * mass), 1e-14);
    EXPECT_NEAR((*local_)[k].B(3, 0), 1 / (2 * mass), 1e-14);
  }
}

TEST_F(PdssTwoMass, Table41ResidualsAndNuGapIndicators) {
  // Table 4-1 (columns mo = 1 … 5).
  const double r2[2] = {9.86e2, 2.56e2};
  const double gap_inf[4] = {0.27, 0.27, 0.22, 0.22};
  const double gap_2[4] = {0.09, 0.05, 0.02, 0.02};
  const double etot[4] = {8.04, 3.18, 1.71, 2.06};
  double e[6] = {};
  for (int mo = 1; mo <= 5; ++mo) {
    const PdssModel m = Fit(mo);
    EXPECT_EQ(m.status == PdssStatus::kUnderdetermined, mo > 3)
        << mo;  // eq. (4-13): N = 4 < mo + 1
    if (mo <= 2)
      EXPECT_NEAR(m.residual_norm, r2[mo - 1], 0.005 * r2[mo - 1]) << mo;
    else
      EXPECT_LT(m.residual_norm, 1e-9) << mo;
    const ValidationResult v = Validate(m);
    ASSERT_TRUE(v.ok);
    EXPECT_EQ(v.winding_failures, 0) << mo;
    e[mo] = v.e_tot;
    if (mo <= 4) {
      EXPECT_NEAR(v.gap_inf, gap_inf[mo - 1], 0.005) << mo;
      EXPECT_NEAR(v.gap_2, gap_2[mo - 1], 0.005) << mo;
      EXPECT_NEAR(v.e_tot, etot[mo - 1], 0.25 * etot[mo - 1]) << mo;
    }
  }
  EXPECT_GT(e[1], e[2]);
  EXPECT_GT(e[2], e[3]);
  EXPECT_LT(e[3], e[4]);  // "a higher order than three is not better on all indicators"
}

TEST_F(PdssTwoMass, MinimumNormInterpolantsForMoAbove3) {
  // The default minimum-norm solutions also interpolate the 4 samples exactly; with the
  // coefficients of eq. (4-2) minimal they stay close to mo = 3 (E_νg∞ within 0.02).
  const ValidationResult v3 = Validate(Fit(3));
  for (int mo : {4, 5}) {
    const PdssModel m = Fit(mo, Underdetermined::kMinimumNorm);
    EXPECT_EQ(m.status, PdssStatus::kUnderdetermined);
    EXPECT_NE(m.warning.find("N = 4 samples < j_max = " + std::to_string(mo + 1)),
              std::string::npos)
        << m.warning;
    EXPECT_LT(m.residual_norm, 1e-9);
    const ValidationResult v = Validate(m);
    EXPECT_NEAR(v.gap_inf, v3.gap_inf, 0.02) << mo;
  }
}

TEST_F(PdssTwoMass, Figure46FirstEigenfrequencyAndPeak) {
  // "the maximum eigenfrequency for the PDSS model is almost the same as for the local LTI
  // models", both at the optimum of eq. (2-15): ω1 ≈ 42.7 rad/s near m ≈ 0.894 kg.
  const ValidationResult v = Validate(Fit(3));
  double wt = 0, wp = 0, mt = 0;
  for (size_t j = 0; j < v.models.size(); ++j) {
    if (v.models[j].omega1_true > wt) {
      wt = v.models[j].omega1_true;
      mt = vpoints_(j);
    }
    wp = std::max(wp, v.models[j].omega1_pdss);
  }
  EXPECT_NEAR(wt, 42.69, 0.01);
  EXPECT_NEAR(mt, 0.894, 0.002);
  EXPECT_NEAR(wp, wt, 0.015 * wt);  // 43.18 vs 42.69 rad/s
  // Exact at the samples m = 0.35 and 1.4 (grid ends), within 10 % everywhere (largest for
  // m < 0.5 kg, where figure 4-4 right shows the largest gap), within 2.5 % and the resonance
  // peak within 12 % from m = 0.6 kg on.
  for (size_t j : {size_t(0), v.models.size() - 1}) {
    EXPECT_NEAR(v.models[j].omega1_pdss, v.models[j].omega1_true, 1e-9 * v.models[j].omega1_true);
    EXPECT_NEAR(v.models[j].peak_pdss, v.models[j].peak_true, 1e-6 * v.models[j].peak_true);
  }
  for (size_t j = 0; j < v.models.size(); ++j) {
    const auto& c = v.models[j];
    EXPECT_NEAR(c.omega1_pdss, c.omega1_true, 0.10 * c.omega1_true) << vpoints_(j);
    if (vpoints_(j) < 0.6) continue;
    EXPECT_NEAR(c.omega1_pdss, c.omega1_true, 0.025 * c.omega1_true) << vpoints_(j);
    EXPECT_NEAR(c.peak_pdss, c.peak_true, 0.12 * c.peak_true) << vpoints_(j);
  }
}

}  // namespace
}  // namespace ew::pdss
