// Pole–residue form of a dense A (lti/pole_residue.h): inverse iteration on the Hessenberg form
// against Eigen's EigenSolver and against the state-space frequency response, on the seeded
// random systems of the H∞ tests, a double mode, and the fallbacks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "lti/frequency_response.h"
#include "lti/hinf_norm.h"
#include "lti/pole_residue.h"
#include "lti_random_systems.h"

namespace ew::lti {
namespace {

using Cd = std::complex<double>;

// G̃(jω) = D + Σ c_i b_iᵀ/(jω − λ_i).
Eigen::MatrixXcd Evaluate(const PoleResidue& pr, double w) {
  Eigen::VectorXcd z(pr.lambda.size());
  for (long i = 0; i < z.size(); ++i) z[i] = 1.0 / (Cd(0.0, w) - pr.lambda[i]);
  return pr.D + pr.C * z.asDiagonal() * pr.B;
}

// Largest ‖G̃(jω) − G(jω)‖ / ‖G(jω)‖ over ω = 0, the modal frequencies and a log grid.
double WorstRelativeDeviation(const PoleResidue& pr, const StateSpace& s) {
  const FrequencyResponseEvaluator eval(s);
  std::vector<double> ws = {0.0};
  for (long i = 0; i < pr.lambda.size(); ++i) ws.push_back(std::abs(pr.lambda[i]));
  for (int k = 0; k <= 40; ++k) ws.push_back(std::pow(10.0, -3.0 + 0.15 * k));
  double worst = 0.0;
  for (double w : ws) {
    const Eigen::MatrixXcd g = eval.Evaluate(w);
    worst = std::max(worst, (Evaluate(pr, w) - g).norm() / g.norm());
  }
  return worst;
}

TEST(PoleResidue, InverseIterationMatchesEigenSolverOnSeededSystems) {
  int dense = 0, by_inverse_iteration = 0;
  double worst_ii = 0.0, worst_es = 0.0;
  for (const test_systems::SeededCase& c : test_systems::SeededRandomSystems()) {
    const StateSpace& s = c.sys;
    if (!DiagonalBlocks(s.A).empty()) continue;
    ++dense;
    const FrequencyResponseEvaluator eval(s);
    PoleResidue ii, es;
    ASSERT_TRUE(MakePoleResidue(s, nullptr, &es, PoleResidueMethod::kEigenSolver, 1e8))
        << "n=" << c.n << " variant=" << c.variant;
    if (!PoleResidueByInverseIteration(eval, s.D, &ii)) continue;
    ++by_inverse_iteration;
    ASSERT_EQ(ii.lambda.size(), es.lambda.size());
    // The same poles (each inverse-iteration pole has an EigenSolver pole within rounding).
    const double scale = std::max(1.0, s.A.norm());
    for (long i = 0; i < ii.lambda.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (long j = 0; j < es.lambda.size(); ++j) nearest = std::min(nearest, std::abs(ii.lambda[i] - es.lambda[j]));
      EXPECT_LE(nearest, 1e-11 * scale) << "n=" << c.n << " variant=" << c.variant << " pole " << i;
    }
    // Both forms reproduce the state-space response (residual check, not stored numbers).
    const double dev_ii = WorstRelativeDeviation(ii, s), dev_es = WorstRelativeDeviation(es, s);
    EXPECT_LE(dev_ii, 1e-9) << "n=" << c.n << " variant=" << c.variant;
    EXPECT_LE(dev_ii, std::max(1e-12, 100.0 * dev_es)) << "n=" << c.n << " variant=" << c.variant;
    // Condition estimates of the same basis agree to a modest factor (column scaling differs).
    EXPECT_LE(ii.condition, 100.0 * es.condition) << "n=" << c.n << " variant=" << c.variant;
    EXPECT_GE(ii.condition, es.condition / 100.0) << "n=" << c.n << " variant=" << c.variant;
    worst_ii = std::max(worst_ii, dev_ii);
    worst_es = std::max(worst_es, dev_es);
  }
  EXPECT_EQ(dense, 52);  // the other 3 of the 55 have a block-diagonal A
  EXPECT_EQ(by_inverse_iteration, dense);
  std::printf("%d dense systems, %d by inverse iteration: worst |G~ - G|/|G| %.2e (EigenSolver %.2e)\n",
              dense, by_inverse_iteration, worst_ii, worst_es);
}

// n×n real block-diagonal A with the given 2×2 blocks, random B and C, in a dense basis T A T⁻¹.
StateSpace DenseBasis(const std::vector<Eigen::Matrix2d>& blocks, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const long n = 2 * static_cast<long>(blocks.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < blocks.size(); ++k) A.block<2, 2>(2 * k, 2 * k) = blocks[k];
  Eigen::MatrixXd B(n, 1), C(1, n), T = Eigen::MatrixXd::Identity(n, n);
  for (long i = 0; i < n; ++i) B(i) = g(rng), C(i) = g(rng);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j) T(i, j) += 0.3 * g(rng);
  const Eigen::MatrixXd Ti = T.inverse();
  return {T * A * Ti, T * B, C * Ti, Eigen::MatrixXd::Zero(1, 1)};
}

Eigen::Matrix2d Mode(double wn, double z) {
  const double sr = -z * wn, si = wn * std::sqrt(1 - z * z);
  return (Eigen::Matrix2d() << sr, si, -si, sr).finished();
}

// Two modes with the same eigenvalue pair (a symmetric structure's double mode) in a dense
// basis. The computed eigenvalues differ by rounding, and inverse iteration with the two shifts
// gives two independent vectors of the double eigenspace, each with a residual below the bound,
// so the basis is well conditioned and the form is valid: it reproduces the response and the
// modal bound certifies the Hamiltonian test's norm.
TEST(PoleResidue, DoubleModeInADenseBasis) {
  const StateSpace s = DenseBasis({Mode(2.0, 0.02), Mode(2.0, 0.02), Mode(5.0, 0.02)}, 7);
  ASSERT_TRUE(DiagonalBlocks(s.A).empty());
  const FrequencyResponseEvaluator eval(s);
  PoleResidue pr;
  ASSERT_TRUE(MakePoleResidue(s, &eval, &pr, PoleResidueMethod::kInverseIteration, 1e8));
  EXPECT_LE(pr.condition, 1e8);
  EXPECT_LE(WorstRelativeDeviation(pr, s), 1e-12);
  const HinfResult h = HinfNorm(s);
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  EXPECT_EQ(h.certified_by, HinfMethod::kModalBound);
  HinfOptions hamiltonian;
  hamiltonian.method = HinfMethod::kHamiltonian;
  EXPECT_NEAR(h.norm / HinfNorm(s, hamiltonian).norm, 1.0, 1e-10);
  EXPECT_NEAR(h.norm / test_systems::ReferenceNorm(s), 1.0, 1e-6);  // a grid reference
}

// A condition estimate above max_condition sends the decomposition to EigenSolver: the result
// is then EigenSolver's.
TEST(PoleResidue, ConditionAboveTheLimitFallsBackToEigenSolver) {
  const StateSpace s = DenseBasis({Mode(1.0, 0.005), Mode(3.0, 0.005), Mode(9.0, 0.005)}, 11);
  const FrequencyResponseEvaluator eval(s);
  PoleResidue ii, fallback, es;
  ASSERT_TRUE(PoleResidueByInverseIteration(eval, s.D, &ii));
  ASSERT_GT(ii.condition, 1.0);
  ASSERT_TRUE(MakePoleResidue(s, &eval, &fallback, PoleResidueMethod::kInverseIteration, 1.0));
  ASSERT_TRUE(MakePoleResidue(s, nullptr, &es, PoleResidueMethod::kEigenSolver, 1.0));
  EXPECT_EQ(fallback.condition, es.condition);
  EXPECT_EQ((fallback.lambda - es.lambda).norm(), 0.0);
  EXPECT_LE(WorstRelativeDeviation(fallback, s), 1e-12);
}

// Nearly defective pair (eigenvectors almost parallel) in a dense basis: neither decomposition
// has an acceptable condition number, and the Hamiltonian test decides.
TEST(PoleResidue, NearlyDefectiveInADenseBasisFallsBackToTheHamiltonianTest) {
  const StateSpace s =
      DenseBasis({(Eigen::Matrix2d() << -1.0, 1e6, 0.0, -1.000001).finished(), Mode(3.0, 0.01)}, 5);
  ASSERT_TRUE(DiagonalBlocks(s.A).empty());
  HinfOptions o;
  o.method = HinfMethod::kModalBound;
  const HinfResult h = HinfNorm(s, o);
  ASSERT_EQ(h.status, HinfStatus::kOk) << h.message;
  EXPECT_EQ(h.certified_by, HinfMethod::kHamiltonian);
  EXPECT_NE(h.message.find("(Hamiltonian test: the eigenvector basis has condition number"), std::string::npos)
      << h.message;
  HinfOptions hamiltonian;
  hamiltonian.method = HinfMethod::kHamiltonian;
  EXPECT_NEAR(h.norm / HinfNorm(s, hamiltonian).norm, 1.0, 1e-12);
}

}  // namespace
}  // namespace ew::lti
