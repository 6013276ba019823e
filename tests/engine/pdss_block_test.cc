// PDSS model of the block with a hole (thesis A §6-4): N = 4 samples at Hy = 5, 32, 59, 85 %,
// 4 modes, both orderings, validated against 8-mode true models on 81 points, ω in [5e3, 5e4]
// rad/s, M = 500 (Tables 6-2, 6-3). The full 201 × 401 mesh takes minutes (example study,
// docs/validation.md); here a 21 × 201 mesh (Hy still in 1 % steps, 85 samples in about 10 s)
// checks the claims that do not depend on the mesh:
//  * the mask (6-7);
//  * the ν-gap indicators are set at very low frequency by the interpolation of the rigid-body
//    residue 1/mass (FINDINGS.md; the mass 756 (1 − Hy/200) kg is exact on every mesh), so they
//    are the same for both orderings and on every mesh: mo = 1, 2 reproduce Table 6-2/6-3 (within
//    1 % and 10 %), mo = 3 is best;
//  * E_tot is lower with the shape ordering than with the frequency ordering.
#include <gtest/gtest.h>

#include <map>

#include "io/project.h"
#include "pdss/pdss_model.h"
#include "pdss/sampling.h"
#include "pdss/validation.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew::pdss {
namespace {

struct Indicators {
  double r2, e_tot, gap_inf, gap_2;
};

// The 4 local models are cheap (4 eigen-solves); the 81 true models and the 20 fits and
// validations are computed once, by the first test that needs them (each test runs in its own
// process under ctest, so the expensive checks share one test).
class PdssBlock : public ::testing::Test {
 protected:
  static io::StructuralModel Model() {
    io::Project project =
        ew::LoadProjectFile(ew_test::SourcePath("/assets/examples/block_with_hole.json"));
    io::StructuralModel model = *project.model.structure;  // 8 modes, ζ = 0.005
    auto& spec = std::get<structure::BlockWithHoleSpec>(model.spec);
    spec.nx = 21;
    spec.ny = 201;
    return model;
  }
  static void SetUpTestSuite() {
    points_ = Eigen::MatrixXd(4, 1);
    points_ << 5, 32, 59, 85;
    set_ = new SampleSet(SampleStructure(Model(), {"Hy_percent"}, points_));
    ASSERT_TRUE(set_->ok) << set_->message;
    masks_ = new std::map<int, std::string>();
    for (ModeOrder order : {ModeOrder::kFrequency, ModeOrder::kShape}) {
      LocalModelOptions lo;
      lo.modes = 4;
      lo.order = order;
      PdssOptions po;
      po.max_order = 3;
      (*masks_)[int(order)] = FitPdss(points_, LocalModels(*set_, lo), po).elements.MaskText();
    }
  }
  static void Validate() {
    if (results_) return;
    vpoints_ = TensorGrid(Eigen::VectorXd::Constant(1, 5), Eigen::VectorXd::Constant(1, 85), {81});
    SampleSet vset = SampleStructure(Model(), {"Hy_percent"}, vpoints_);
    ASSERT_TRUE(vset.ok) << vset.message;
    std::vector<lti::StateSpace> truth;
    for (size_t j = 0; j < vset.samples.size(); ++j) truth.push_back(TrueModel(vset, j));
    results_ = new std::map<std::tuple<int, int, int>, Indicators>();
    for (ModeOrder order : {ModeOrder::kFrequency, ModeOrder::kShape}) {
      LocalModelOptions lo;
      lo.modes = 4;
      lo.order = order;
      const auto local = LocalModels(*set_, lo);
      for (Underdetermined u : {Underdetermined::kMinimumNorm, Underdetermined::kMinimumNormScaled})
        for (int mo = 1; mo <= 5; ++mo) {
          if (u != Underdetermined::kMinimumNorm && mo <= 3) continue;  // full rank: the same fit
          PdssOptions po;
          po.max_order = mo;
          po.underdetermined = u;
          const PdssModel m = FitPdss(points_, local, po);
          ValidationOptions vo;
          vo.w_min = 5e3;
          vo.w_max = 5e4;
          const ValidationResult v = ValidatePdss(m, vpoints_, truth, vo);
          (*results_)[{int(order), int(u), mo}] = {m.residual_norm, v.e_tot, v.gap_inf, v.gap_2};
        }
    }
  }
  static void TearDownTestSuite() {
    delete set_;
    delete results_;
    delete masks_;
    results_ = nullptr;
  }
  static const Indicators& At(ModeOrder o, int mo,
                              Underdetermined u = Underdetermined::kMinimumNorm) {
    if (mo <= 3) u = Underdetermined::kMinimumNorm;
    return results_->at({int(o), int(u), mo});
  }
  static Eigen::MatrixXd points_, vpoints_;
  static SampleSet* set_;
  static std::map<std::tuple<int, int, int>, Indicators>* results_;
  static std::map<int, std::string>* masks_;
};
Eigen::MatrixXd PdssBlock::points_, PdssBlock::vpoints_;
SampleSet* PdssBlock::set_ = nullptr;
std::map<std::tuple<int, int, int>, Indicators>* PdssBlock::results_ = nullptr;
std::map<int, std::string>* PdssBlock::masks_ = nullptr;

TEST_F(PdssBlock, MaskOfEq67ForBothOrderings) {
  const std::string want =
      "0 0 0 0 1 0 0 0 | 0\n"
      "0 0 0 0 0 1 0 0 | 0\n"
      "0 0 0 0 0 0 1 0 | 0\n"
      "0 0 0 0 0 0 0 1 | 0\n"
      "0 0 0 0 0 0 0 0 | *\n"
      "0 * 0 0 0 * 0 0 | *\n"
      "0 0 * 0 0 0 * 0 | *\n"
      "0 0 0 * 0 0 0 * | *\n"
      "----------------+--\n"
      "* * * * 0 0 0 0 | 0\n";
  EXPECT_EQ(masks_->at(int(ModeOrder::kFrequency)), want);
  EXPECT_EQ(masks_->at(int(ModeOrder::kShape)), want);
}

TEST_F(PdssBlock, ShapeOrderingSwapsModes2And3Between36And70Percent) {
  // FINDINGS.md / §6-3: modes 2 and 3 exchange at 35 -> 36 % and back at 70 -> 71 %, so the
  // sample at 59 % holds the reference's mode 2 at frequency position 3.
  LocalModelOptions lo;
  lo.modes = 4;
  lo.order = ModeOrder::kShape;
  const auto sel = SelectModes(*set_, lo);
  EXPECT_EQ(sel[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(sel[1], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(sel[2], (std::vector<int>{0, 2, 1, 3}));
  EXPECT_EQ(sel[3], (std::vector<int>{0, 1, 2, 3}));
}

TEST_F(PdssBlock, Tables62And63) {
  Validate();
  ASSERT_NE(results_, nullptr);
  // --- Gap indicators ---
  // Table 6-2 and 6-3 agree on the gap indicators to the printed digits (mo = 3: 4.32e-4 and
  // 4.34e-4); they come from the rigid-body residue, which both orderings share.
  const double gap_inf[2] = {1.46e-2, 2.08e-3}, gap_2[2] = {8.70e-3, 1.21e-3};
  for (ModeOrder o : {ModeOrder::kFrequency, ModeOrder::kShape}) {
    for (int mo = 1; mo <= 2; ++mo) {
      const double tol = mo == 1 ? 0.01 : 0.10;
      EXPECT_NEAR(At(o, mo).gap_inf, gap_inf[mo - 1], tol * gap_inf[mo - 1]) << mo;
      EXPECT_NEAR(At(o, mo).gap_2, gap_2[mo - 1], tol * gap_2[mo - 1]) << mo;
    }
    for (int mo = 1; mo <= 5; ++mo) {
      EXPECT_NEAR(At(o, mo).gap_inf, At(ModeOrder::kFrequency, mo).gap_inf,
                  1e-3 * At(o, mo).gap_inf)
          << mo;
      EXPECT_NEAR(At(o, mo).gap_2, At(ModeOrder::kFrequency, mo).gap_2, 1e-3 * At(o, mo).gap_2)
          << mo;
    }
    // mo = 3 is best on both gap indicators, with either solution of the underdetermined fits,
    // and a significant improvement on mo = 2.
    for (Underdetermined u : {Underdetermined::kMinimumNorm, Underdetermined::kMinimumNormScaled})
      for (int mo : {1, 2, 4, 5}) {
        EXPECT_LT(At(o, 3).gap_inf, At(o, mo, u).gap_inf) << mo;
        EXPECT_LT(At(o, 3).gap_2, At(o, mo, u).gap_2) << mo;
      }
    EXPECT_LT(At(o, 3).gap_inf, 0.2 * At(o, 2).gap_inf);
  }

  // --- E_tot: the shape ordering beats the frequency ordering ---
  for (int mo = 1; mo <= 5; ++mo)
    EXPECT_LT(At(ModeOrder::kShape, mo, Underdetermined::kMinimumNormScaled).e_tot,
              At(ModeOrder::kFrequency, mo, Underdetermined::kMinimumNormScaled).e_tot)
        << mo;
  // The trend of both tables: E_tot falls from mo = 1 to 3.
  for (ModeOrder o : {ModeOrder::kFrequency, ModeOrder::kShape}) {
    EXPECT_GT(At(o, 1).e_tot, At(o, 2).e_tot);
    EXPECT_GT(At(o, 2).e_tot, At(o, 3).e_tot);
  }

  // --- Residuals of the least squares ---
  // r2 of mo = 1, 2 is dominated by the misfit of the −ω² entries (ω2 ≈ 1.5e4 rad/s), which on
  // 21 × 201 are several % off the full mesh (20 elements across Lx): within 20 % of the
  // full-mesh tables here (the example study compares the full mesh). From mo = 3 on the 4
  // samples are interpolated: round-off, below 1e-13 of the largest entry |−ω²| ≈ 2e9 (the
  // thesis: 3.9e-6 … 2.3e-5, i.e. 1e-14; the minimum norm in Hy [%] weighs 85⁵ ≈ 4e9).
  const double r2[2][2] = {{1.17e8, 4.74e7}, {1.25e8, 4.56e7}};
  for (ModeOrder o : {ModeOrder::kFrequency, ModeOrder::kShape}) {
    for (int mo = 1; mo <= 2; ++mo)
      EXPECT_NEAR(At(o, mo).r2, r2[int(o)][mo - 1], 0.20 * r2[int(o)][mo - 1]) << mo;
    for (Underdetermined u : {Underdetermined::kMinimumNorm, Underdetermined::kMinimumNormScaled})
      for (int mo = 3; mo <= 5; ++mo) EXPECT_LT(At(o, mo, u).r2, 2e9 * 1e-13) << mo;
  }
}

}  // namespace
}  // namespace ew::pdss
