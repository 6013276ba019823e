// Series, parallel, feedback against hand-computed frequency responses; transmission zeros.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/input_error.h"
#include "lti/frequency_response.h"
#include "lti/interconnect.h"
#include "lti/loop.h"
#include "lti/tunable.h"
#include "lti/two_mass_plant.h"

namespace ew::lti {
namespace {
using cd = std::complex<double>;

// G1 = 2/(s + 3) with D = 0.5, i.e. (0.5 s + 3.5)/(s + 3).
StateSpace G1() {
  return StateSpace{Eigen::MatrixXd::Constant(1, 1, -3), Eigen::MatrixXd::Constant(1, 1, 1),
                    Eigen::MatrixXd::Constant(1, 1, 2), Eigen::MatrixXd::Constant(1, 1, 0.5)};
}
cd G1f(cd s) { return 2.0 / (s + 3.0) + 0.5; }
// G2 = (s + 1)/(s² + 0.4 s + 4)
StateSpace G2() {
  return StateSpace{(Eigen::MatrixXd(2, 2) << 0, 1, -4, -0.4).finished(),
                    (Eigen::MatrixXd(2, 1) << 0, 1).finished(),
                    (Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::MatrixXd::Zero(1, 1)};
}
cd G2f(cd s) { return (s + 1.0) / (s * s + 0.4 * s + 4.0); }

cd Eval(const StateSpace& s, double w) { return FrequencyResponseEvaluator(s).Evaluate(w)(0, 0); }

TEST(Interconnect, SeriesParallelFeedbackMatchHandComputedResponses) {
  for (double w : {0.0, 0.3, 1.9, 2.0, 7.0, 300.0}) {
    const cd s(0, w);
    const cd g1 = G1f(s), g2 = G2f(s);
    auto near = [&](cd got, cd want, const char* what) {
      EXPECT_NEAR(std::abs(got - want), 0.0, 1e-12 * std::max(1.0, std::abs(want))) << what << " w=" << w;
    };
    near(Eval(Series(G1(), G2()), w), g2 * g1, "series");
    near(Eval(Parallel(G1(), G2()), w), g1 + g2, "parallel");
    near(Eval(Feedback(G2(), G1()), w), g2 / (1.0 + g2 * g1), "feedback(G2, G1)");
    near(Eval(Feedback(G1(), G2()), w), g1 / (1.0 + g1 * g2), "feedback(G1, G2) with D");
    near(Eval(Feedback(G1()), w), g1 / (1.0 + g1), "unity feedback");
  }
}

TEST(Interconnect, MimoFeedbackMatchesMatrixFormula) {
  // G: 2 outputs, 2 inputs (random, with D); H: static 2x2 gain. (I + G H)⁻¹ G.
  std::srand(3);
  StateSpace g{Eigen::MatrixXd::Random(4, 4) - 3 * Eigen::MatrixXd::Identity(4, 4),
               Eigen::MatrixXd::Random(4, 2), Eigen::MatrixXd::Random(2, 4), Eigen::MatrixXd::Random(2, 2) * 0.3};
  Eigen::MatrixXd K = Eigen::MatrixXd::Random(2, 2);
  StateSpace cl = Feedback(g, StaticGain(K));
  FrequencyResponseEvaluator eg(g), ec(cl);
  for (double w : {0.0, 0.5, 4.0}) {
    Eigen::MatrixXcd G = eg.Evaluate(w);
    Eigen::MatrixXcd want = (Eigen::MatrixXcd::Identity(2, 2) + G * K.cast<cd>()).inverse() * G;
    EXPECT_LT((ec.Evaluate(w) - want).norm(), 1e-12 * want.norm()) << w;
  }
}

TEST(Interconnect, TransmissionZerosOfKnownModels) {
  // G2 has one finite zero at −1; G1 = (0.5 s + 3.5)/(s + 3) has a zero at −7.
  Eigen::VectorXcd z2 = TransmissionZeros(G2());
  ASSERT_EQ(z2.size(), 1);
  EXPECT_NEAR(std::abs(z2[0] - cd(-1, 0)), 0.0, 1e-12);
  Eigen::VectorXcd z1 = TransmissionZeros(G1());
  ASSERT_EQ(z1.size(), 1);
  EXPECT_NEAR(std::abs(z1[0] - cd(-7, 0)), 0.0, 1e-12);
  // 2-mass plant: eq. (2-11) has one zero at −k/c = −ω2/(2ζ).
  const double m = 0.8944, zeta = 0.02, w2 = std::sqrt(2 * TwoMassStiffness(m) / m);
  Eigen::VectorXcd zm = TransmissionZeros(TwoMassPlant(m, zeta));
  ASSERT_EQ(zm.size(), 1);
  EXPECT_NEAR(zm[0].real() / (-w2 / (2 * zeta)), 1.0, 1e-9);
  // Controller of eq. (2-1): zero at −ωc/3.
  Eigen::VectorXcd zc = TransmissionZeros(LeadRollOffController(2.0, 9.0).ToStateSpace());
  ASSERT_EQ(zc.size(), 1);
  EXPECT_NEAR(zc[0].real(), -3.0, 1e-12);
}

TEST(Interconnect, OneDofLoopOfFigure5_1) {
  StateSpace G = G2();
  LeadRollOffController C(1.5, 2.0);
  OneDofLoop lp = MakeOneDofLoop(G, C.ToStateSpace());
  for (double w : {0.0, 1.0, 2.0, 10.0}) {
    const cd g = G2f(cd(0, w)), c = C.Response(w), L = g * c;
    EXPECT_NEAR(std::abs(Eval(lp.L, w) - L), 0.0, 1e-12 * std::abs(L));
    EXPECT_NEAR(std::abs(Eval(lp.S, w) - 1.0 / (1.0 + L)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(Eval(lp.T, w) - L / (1.0 + L)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(Eval(lp.SG, w) - g / (1.0 + L)), 0.0, 1e-12);
  }
  EXPECT_EQ(lp.closed_loop_poles.size(), 4);
  // Stability from the closed-loop A. Pure P control of the non-collocated 2-mass plant (sensor
  // on the far mass) has no phase lead at the rigid-body crossover: not asymptotically stable.
  EXPECT_TRUE(lp.closed_loop_stable);
  OneDofLoop bad = MakeOneDofLoop(TwoMassPlant(0.8944), StaticGain(Eigen::MatrixXd::Constant(1, 1, 10.0)));
  EXPECT_FALSE(bad.closed_loop_stable);
}

// Sorted as Poles sorts: by modulus, then imaginary part.
void ExpectSamePoles(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  ASSERT_EQ(a.size(), b.size());
  for (long i = 0; i < a.size(); ++i)
    EXPECT_LE(std::abs(a[i] - b[i]), 1e-12 * std::max(1.0, std::abs(b[i]))) << "pole " << i;
}

TEST(Interconnect, ClosedLoopPolesAreTheRootsOfOnePlusL) {
  // The lead/roll-off controller on G2: every closed-loop pole λ solves 1 + G(λ) C(λ) = 0.
  const StateSpace G = G2();
  const LeadRollOffController C(1.5, 2.0);
  const Eigen::VectorXcd p = ClosedLoopPoles(G, C.ToStateSpace());
  ASSERT_EQ(p.size(), 4);
  const double a = 3.0 / 2.0, b = 1.0 / 6.0, c = 1.0 / 10.0;
  for (long i = 0; i < p.size(); ++i) {
    const cd s = p[i];
    const cd L = G2f(s) * 1.5 * (a * s + 1.0) / ((b * s + 1.0) * (c * s + 1.0));
    EXPECT_LE(std::abs(1.0 + L), 1e-10 * std::max(1.0, std::abs(L))) << "pole " << s;
  }
  // The same poles as the closed loop built from the interconnections, also with feedthrough in
  // both blocks (G1 as the controller: D = 0.5).
  ExpectSamePoles(p, Poles(Feedback(Series(C.ToStateSpace(), G))));
  ExpectSamePoles(ClosedLoopPoles(G1(), G1()), Poles(Feedback(Series(G1(), G1()))));
  ExpectSamePoles(ClosedLoopPoles(G, G1()), Poles(Feedback(Series(G1(), G))));
  ExpectSamePoles(ClosedLoopPoles(G, G1()), MakeOneDofLoop(G, G1()).closed_loop_poles);
  // Only SISO blocks, named in the error.
  StateSpace mimo = G2();
  mimo.C = Eigen::MatrixXd::Ones(2, 2);
  mimo.D = Eigen::MatrixXd::Zero(2, 1);
  try {
    ClosedLoopPoles(mimo, G1());
    FAIL() << "a 2x1 plant was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("G"), std::string::npos) << e.what();
  }
}

TEST(Interconnect, MinimalRealizationRemovesHiddenModes) {
  // G + G has 2·2 states but McMillan degree 2; G2 in series with (s + 3)/(s + 3) (an
  // unobservable state) has degree 2; the 2-mass plant is minimal (degree 4).
  StateSpace cancel{Eigen::MatrixXd::Constant(1, 1, -3), Eigen::MatrixXd::Ones(1, 1),
                    Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 1)};
  for (const auto& [s, degree] : {std::pair{Parallel(G2(), G2()), 2L}, std::pair{Series(cancel, G2()), 2L},
                                  std::pair{Series(G2(), cancel), 2L}, std::pair{TwoMassPlant(0.8944), 4L},
                                  std::pair{Series(G1(), G2()), 3L}}) {
    StateSpace m = MinimalRealization(s);
    EXPECT_EQ(m.states(), degree);
    for (double w : {0.1, 2.0, 30.0}) {
      const cd a = Eval(s, w), b = Eval(m, w);
      EXPECT_NEAR(std::abs(a - b), 0.0, 1e-10 * std::abs(a)) << w;
    }
  }
}

TEST(Interconnect, SingularValuesOfAParallelDiagonalModel) {
  // diag(G1, G2) as a 2x2 model: singular values are |G1|, |G2| sorted.
  StateSpace g1 = G1(), g2 = G2();
  StateSpace d{Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 2), Eigen::MatrixXd::Zero(2, 3),
               Eigen::MatrixXd::Zero(2, 2)};
  d.A(0, 0) = g1.A(0, 0);
  d.A.bottomRightCorner(2, 2) = g2.A;
  d.B(0, 0) = 1;
  d.B.block(1, 1, 2, 1) = g2.B;
  d.C(0, 0) = g1.C(0, 0);
  d.C.block(1, 1, 1, 2) = g2.C;
  d.D(0, 0) = g1.D(0, 0);
  const std::vector<double> w = {0.0, 1.0, 2.0, 50.0};
  auto sv = SingularValueResponse(d, w);
  ASSERT_EQ(sv.size(), w.size());
  for (size_t i = 0; i < w.size(); ++i) {
    const double a = std::abs(G1f(cd(0, w[i]))), b = std::abs(G2f(cd(0, w[i])));
    EXPECT_NEAR(sv[i][0], std::max(a, b), 1e-12);
    EXPECT_NEAR(sv[i][1], std::min(a, b), 1e-12);
  }
}

TEST(Interconnect, BadInputNamesTheArgument) {
  StateSpace mimo{Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 2), Eigen::MatrixXd::Ones(1, 1),
                  Eigen::MatrixXd::Zero(1, 2)};
  try {
    Series(G1(), mimo);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "second: expected a model with 1 inputs (the outputs of first), got 2 inputs");
  }
  try {
    Parallel(G1(), mimo);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "g2");
  }
  StateSpace wrongB = G2();
  wrongB.B = Eigen::MatrixXd::Ones(3, 1);
  try {
    Feedback(wrongB);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "g.B");
  }
  // Ill-posed loop: D_G D_H = −1.
  StateSpace m1 = StaticGain(Eigen::MatrixXd::Constant(1, 1, -1.0));
  EXPECT_THROW(Feedback(m1), InputError);
  EXPECT_THROW(MakeOneDofLoop(mimo, G1()), InputError);
  StateSpace nan = G1();
  nan.C(0, 0) = std::nan("");
  try {
    Series(nan, G1());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "first.C[0][0]");
  }
}

}  // namespace
}  // namespace ew::lti
