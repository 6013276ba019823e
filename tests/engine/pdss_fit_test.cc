// The PDSS building blocks on synthetic data with known answers: the basis of eq. (4-3)–(4-6),
// the internal parameter scaling, the element classification of §4-2 and the least squares of
// eq. (4-11)–(4-13) (exact recovery, minimum-norm interpolants), the validation indicators of a
// model that is exact (the parallel loop they run on: core_parallel_test.cc).
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "pdss/element_classification.h"
#include "pdss/pdss_model.h"
#include "pdss/polynomial_basis.h"
#include "pdss/sampling.h"
#include "pdss/validation.h"

namespace ew::pdss {
namespace {

TEST(PdssBasis, NumberingOfEq46) {
  Eigen::MatrixXd pts(2, 2);
  pts << 1, 2, 3, 4;
  PolynomialBasis b(2, pts);
  ASSERT_EQ(b.size(), 9);  // j_max = (mo + 1)^np, eq. (4-4)
  const std::vector<std::string> want = {"1",     "w",   "w^2",   "h",      "w h",
                                         "w^2 h", "h^2", "w h^2", "w^2 h^2"};
  for (long j = 0; j < 9; ++j) EXPECT_EQ(b.Name(j, {"w", "h"}), want[j]);
  EXPECT_EQ(PolynomialBasis(3, pts).size(), 16);
  Eigen::MatrixXd one(4, 1);
  one << 0.35, 0.7, 1.05, 1.4;
  EXPECT_EQ(PolynomialBasis(5, one).size(), 6);
}

TEST(PdssBasis, ScaledCoefficientsConvertToTheRawMonomialsOfEq42) {
  Eigen::MatrixXd pts(3, 2);
  pts << 5, 0.1, 85, 0.9, 40, 0.5;  // Hy-like and fraction-like parameters
  PolynomialBasis b(3, pts);
  EXPECT_NEAR(b.center()(0), 45.0, 1e-12);
  EXPECT_NEAR(b.half_range()(0), 40.0, 1e-12);
  const Eigen::VectorXd beta = Eigen::VectorXd::LinSpaced(b.size(), -1.0, 2.0);
  const Eigen::VectorXd raw = b.ToRawCoefficients(beta);
  for (double x : {5.0, 17.0, 63.5, 85.0})
    for (double y : {0.1, 0.33, 0.9}) {
      Eigen::Vector2d p(x, y);
      const double scaled = b.Row(p).dot(beta);
      const double direct = b.RawMatrix(p.transpose()).row(0).dot(raw);
      EXPECT_NEAR(direct, scaled, 1e-9 * (1.0 + std::fabs(scaled))) << x << " " << y;
    }
}

lti::StateSpace Model(double a, double b, double c) {
  lti::StateSpace s;
  s.A = Eigen::MatrixXd::Zero(2, 2);
  s.A(0, 1) = 1.0;       // fixed 1
  s.A(1, 0) = a;         // varying
  s.A(1, 1) = 1e-9 * a;  // |mean| < 1e-4: zero
  s.B = Eigen::MatrixXd::Zero(2, 1);
  s.B(1, 0) = b;
  s.C = Eigen::MatrixXd::Zero(1, 2);
  s.C(0, 0) = c;
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

TEST(PdssClassification, FixedZeroAndVaryingWithColumnWiseNumbers) {
  std::vector<lti::StateSpace> s = {Model(-1, 0.5, 2.0), Model(-2, 0.5 + 5e-5, 2.0),
                                    Model(-3, 0.5, 2.0)};
  ElementClassification e = ClassifyElements(s);
  EXPECT_EQ(e.VaryingA(), (std::vector<long>{2}));  // A(2,1): column-major number 2
  EXPECT_TRUE(e.VaryingB().empty());                // σ = 2.9e-5 < 1e-4: fixed
  EXPECT_TRUE(e.VaryingC().empty());
  EXPECT_EQ(e.Kind(0, 1), ElementKind::kFixed);
  EXPECT_DOUBLE_EQ(e.fixed_value(0, 1), 1.0);
  EXPECT_EQ(e.Kind(1, 1), ElementKind::kZero);
  EXPECT_NEAR(e.fixed_value(1, 2), 0.5 + 5e-5 / 3, 1e-15);  // fixed at the mean
  EXPECT_NEAR(e.stddev(1, 0), 1.0, 1e-15);                  // 1/(N−1) normalization
  EXPECT_EQ(e.MaskText(), "0 1 |        0\n* 0 | 0.500017\n----+---------\n2 0 |        0\n");
  // Relative tolerances: B varies by 1e-4 of its size (not fixed at 1e-5), A(2,2) is 1e-9 of A.
  ClassificationOptions rel;
  rel.relative = true;
  rel.sigma_tolerance = 1e-5;
  rel.zero_tolerance = 1e-6;
  ElementClassification r = ClassifyElements(s, rel);
  EXPECT_EQ(r.VaryingB(), (std::vector<long>{2}));
  EXPECT_EQ(r.Kind(1, 1), ElementKind::kZero);
  EXPECT_EQ(r.Kind(2, 0), ElementKind::kFixed);
}

TEST(PdssClassification, RejectsTooFewOrMismatchedSamples) {
  EXPECT_THROW(ClassifyElements({Model(1, 1, 1)}), InputError);
  lti::StateSpace other = Model(1, 1, 1);
  other.C = Eigen::MatrixXd::Zero(2, 2);
  other.D = Eigen::MatrixXd::Zero(2, 1);
  try {
    ClassifyElements({Model(1, 1, 1), other});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("samples[1]: expected a model of the shape of sample 0"),
              std::string::npos)
        << e.what();
  }
  ClassificationOptions bad;
  bad.sigma_tolerance = -1;
  EXPECT_EQ(bad.Validate(), "sigma_tolerance: expected a finite number >= 0");
}

// Local models whose varying entries are polynomials of degree ≤ 3 in each of two parameters.
std::vector<lti::StateSpace> PolynomialModels(const Eigen::MatrixXd& pts) {
  std::vector<lti::StateSpace> out;
  for (long k = 0; k < pts.rows(); ++k) {
    const double w = pts(k, 0), h = pts(k, 1);
    out.push_back(Model(-(3 + w * w * w * h - 2 * h * h * h), 1 + w * h * h, 2.0));
  }
  return out;
}

TEST(PdssFit, TwoParameterTensorGridRecoversPolynomialEntriesExactly) {
  const Eigen::MatrixXd pts = TensorGrid({{0.5, 1.0, 1.5, 2.0}, {1, 2, 3, 4}});  // N = 16 = j_max
  PdssOptions o;
  o.max_order = 3;
  PdssModel m = FitPdss(pts, PolynomialModels(pts), o);
  EXPECT_EQ(m.status, PdssStatus::kOk) << m.warning;
  EXPECT_EQ(m.rank, 16);
  EXPECT_EQ(m.elements.VaryingA(), (std::vector<long>{2}));
  EXPECT_EQ(m.elements.VaryingB(), (std::vector<long>{2}));
  EXPECT_LT(m.residual_norm, 1e-9);
  const Eigen::MatrixXd off = TensorGrid({{0.7, 1.9}, {1.2, 3.7}});
  const auto want = PolynomialModels(off);
  for (long k = 0; k < off.rows(); ++k) {
    const lti::StateSpace s = m.Evaluate(off.row(k).transpose());
    EXPECT_NEAR(s.A(1, 0), want[k].A(1, 0), 1e-8 * std::fabs(want[k].A(1, 0)));
    EXPECT_NEAR(s.B(1, 0), want[k].B(1, 0), 1e-9 * std::fabs(want[k].B(1, 0)));
    EXPECT_EQ(s.A(0, 1), 1.0);
    EXPECT_EQ(s.C(0, 0), 2.0);
  }
  // The raw coefficients are those of the polynomial: A(2,1) = −3 − w³h + 2h³.
  const Eigen::VectorXd raw = m.RawCoefficients(0);
  PolynomialBasis b = m.basis;
  for (long j = 0; j < b.size(); ++j) {
    const std::string name = b.Name(j, {"w", "h"});
    const double want_c = name == "1" ? -3 : name == "w^3 h" ? -1 : name == "h^3" ? 2 : 0;
    EXPECT_NEAR(raw(j), want_c, 1e-7) << name;
  }
}

TEST(PdssFit, FullRankLeastSquaresDoesNotDependOnTheScaling) {
  Eigen::MatrixXd pts(7, 1);
  pts << 5, 15, 25, 40, 55, 70, 85;
  std::vector<lti::StateSpace> s;
  for (long k = 0; k < pts.rows(); ++k)
    s.push_back(Model(-std::exp(pts(k) / 30.0), 1.0 / pts(k), 1));
  PdssOptions scaled, raw;
  scaled.max_order = raw.max_order = 3;
  raw.scale_parameters = false;
  PdssModel a = FitPdss(pts, s, scaled), b = FitPdss(pts, s, raw);
  EXPECT_GT(a.residual_norm, 1e-3);  // a genuine least-squares fit, not an interpolant
  EXPECT_NEAR(a.residual_norm, b.residual_norm, 1e-9 * a.residual_norm);
  for (double p : {5.0, 33.3, 85.0})
    EXPECT_NEAR(a.Augmented(Eigen::VectorXd::Constant(1, p))(1, 0),
                b.Augmented(Eigen::VectorXd::Constant(1, p))(1, 0), 1e-9 * std::exp(p / 30.0));
}

TEST(PdssFit, UnderdeterminedGivesTheMinimumNormInterpolantOfEq413) {
  Eigen::MatrixXd pts(4, 1);
  pts << 0.35, 0.70, 1.05, 1.40;
  std::vector<lti::StateSpace> s;
  for (long k = 0; k < 4; ++k) s.push_back(Model(-1.0 / pts(k), 1.0 / (2 * pts(k)), 1));
  for (auto norm : {Underdetermined::kMinimumNorm, Underdetermined::kMinimumNormScaled})
    for (int mo : {4, 5}) {
      PdssOptions o;
      o.max_order = mo;
      o.underdetermined = norm;
      PdssModel m = FitPdss(pts, s, o);
      EXPECT_EQ(m.status, PdssStatus::kUnderdetermined);
      EXPECT_NE(m.warning.find("eq. (4-13)"), std::string::npos) << m.warning;
      EXPECT_EQ(m.rank, 4);
      EXPECT_LT(m.residual_norm, 1e-12);  // interpolates the samples
      // Against the minimum-norm solution of the (here well-conditioned) reference system.
      const Eigen::MatrixXd X =
          norm == Underdetermined::kMinimumNorm ? m.basis.RawMatrix(pts) : m.basis.Matrix(pts);
      Eigen::VectorXd y(4);
      for (long k = 0; k < 4; ++k) y(k) = -1.0 / pts(k);
      const Eigen::VectorXd want =
          Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(X).solve(y);
      const Eigen::VectorXd got =
          norm == Underdetermined::kMinimumNorm ? m.RawCoefficients(0) : m.entries[0].beta;
      EXPECT_LT((got - want).norm(), 1e-9 * want.norm()) << "mo " << mo << " norm " << int(norm);
    }
}

TEST(PdssFit, RejectsBadInput) {
  Eigen::MatrixXd pts(2, 1);
  pts << 1, 2;
  std::vector<lti::StateSpace> s = {Model(1, 1, 1), Model(2, 1, 1)};
  EXPECT_THROW(FitPdss(pts.topRows(1), s), InputError);
  PdssOptions o;
  o.max_order = -1;
  try {
    FitPdss(pts, s, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "pdss: max_order: expected an order in [0, 12]");
  }
}

TEST(PdssValidation, AnExactModelHasZeroIndicators) {
  // Local models that are polynomial in p: the mo = 2 fit is exact, so the PDSS model equals the
  // true model everywhere.
  auto sys = [](double p) {
    lti::StateSpace s;
    s.A = Eigen::MatrixXd::Zero(2, 2);
    s.A(0, 1) = 1;
    s.A(1, 0) = -(100 + 50 * p * p);
    s.A(1, 1) = -0.2 - 0.1 * p;
    s.B = Eigen::MatrixXd::Zero(2, 1);
    s.B(1, 0) = 1 + p;
    s.C = Eigen::MatrixXd::Zero(1, 2);
    s.C(0, 0) = 1;
    s.D = Eigen::MatrixXd::Zero(1, 1);
    return s;
  };
  Eigen::MatrixXd pts(3, 1);
  pts << 0, 1, 2;
  PdssOptions o;
  o.max_order = 2;
  PdssModel m = FitPdss(pts, {sys(0), sys(1), sys(2)}, o);
  const Eigen::MatrixXd v =
      TensorGrid(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 2.0), {21});
  std::vector<lti::StateSpace> truth;
  for (long j = 0; j < v.rows(); ++j) truth.push_back(sys(v(j, 0)));
  ValidationOptions vo;
  vo.w_min = 1;
  vo.w_max = 100;
  vo.frequencies = 200;
  ValidationResult r = ValidatePdss(m, v, truth, vo);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.e_tot, 1e-10);
  EXPECT_LT(r.gap_inf, 1e-9);
  EXPECT_EQ(r.winding_failures, 0);
  EXPECT_EQ(r.omega.size(), 200u);
  EXPECT_DOUBLE_EQ(r.omega.front(), 1.0);
  EXPECT_DOUBLE_EQ(r.omega.back(), 100.0);
  for (const auto& c : r.models) {
    EXPECT_NEAR(c.omega1_pdss, c.omega1_true, 1e-9 * c.omega1_true);
    EXPECT_NEAR(c.peak_pdss, c.peak_true, 1e-8 * c.peak_true);
  }
  // Resonance peak of a single mode: |G| = b / (2ζ ωn² √(1 − ζ²)) at ωn √(1 − 2ζ²).
  const lti::StateSpace s1 = sys(1.0);
  const double wn = std::sqrt(150.0), zeta = 0.3 / (2 * wn);
  EXPECT_NEAR(r.models[10].peak_true, 2.0 / (2 * zeta * wn * wn * std::sqrt(1 - zeta * zeta)),
              1e-6);
  EXPECT_NEAR(FirstEigenfrequency(s1).first, wn, 1e-9);
}

}  // namespace
}  // namespace ew::pdss
