// Natural-frequency assignment without spill-over (thesis B ch. 4): direct updating (§4.2.1),
// the bounded projection (4.13)/(4.21), the isospectral flow (§4.2.2–4.2.4) on the cantilever of
// §4.3.1 and the feeder of §4.3.3, and the printed designs of Tables 4.1 and 4.5 rebuilt.
// The systems are rebuilt here from their definitions (independently of the example projects).
#include <gtest/gtest.h>

#include "assign/direct_update.h"
#include "assign/isospectral_flow.h"
#include "core/input_error.h"

namespace ew::assign {
namespace {

using Eigen::Matrix4d;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Matrix4d ElementMass(double l) {  // per unit ρA
  Matrix4d m;
  m << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156, -22 * l, -13 * l, -3 * l * l,
      -22 * l, 4 * l * l;
  return m * l / 420;
}
Matrix4d ElementStiffness(double l) {  // per unit EJ
  Matrix4d m;
  m << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l, 2 * l * l, -6 * l,
      4 * l * l;
  return m / (l * l * l);
}

struct System {
  MatrixXd M0, K0;
  AffineFamily mass, stiffness;
};

AffineFamily Family(const MatrixXd& base, std::vector<MatrixXd> T) {
  AffineFamily f;
  f.base = base;
  f.topology = std::move(T);
  f.lower = VectorXd::Zero(f.size());
  f.upper = VectorXd::Constant(f.size(), kInf);  // Table 4.1/4.5: modifications in [0, +inf)
  f.A.resize(0, f.size());
  return f;
}

// §4.3.1: 3 elements, l = 3 m (FINDINGS.md: reproduces the printed M0, K0 of (4.27)), dofs
// (w, θ) from the free end, element 3 clamped; ρA = 1.4, EJ = 27.
System Cantilever() {
  std::vector<MatrixXd> Mi, Ki;
  for (int e = 0; e < 3; ++e) {
    MatrixXd A = MatrixXd::Zero(8, 8), B = A;
    A.block(2 * e, 2 * e, 4, 4) = ElementMass(3.0);
    B.block(2 * e, 2 * e, 4, 4) = ElementStiffness(3.0);
    Mi.push_back(A.topLeftCorner(6, 6));
    Ki.push_back(B.topLeftCorner(6, 6));
  }
  System s;
  s.M0 = 1.4 * (Mi[0] + Mi[1] + Mi[2]);
  s.K0 = 27 * (Ki[0] + Ki[1] + Ki[2]);
  s.mass = Family(s.M0, Mi);
  s.stiffness = Family(s.K0, Ki);
  return s;
}

MatrixXd Spring(int n, int i, int j) {
  MatrixXd K = MatrixXd::Zero(n, n);
  K(i, i) += 1;
  if (j >= 0) {
    K(j, j) += 1;
    K(i, j) -= 1;
    K(j, i) -= 1;
  }
  return K;
}

// §4.3.3 (issue 16's reconstruction): 4 × 0.5 m elements, free-free, ρA = 15.8, EJ = 4.5e5;
// k1, k2 = 1e3 to ground at x = 0, 2 m; m1..m3 = 25 kg (dofs 10..12) on k3..k5 = 8.7e5 at
// x = 0.5, 1, 1.5 m. Parameters: x = (m1, m2, m3, ρA), y = (k1, ..., k5, EJ).
System Feeder() {
  const int n = 13;
  MatrixXd Mr = MatrixXd::Zero(n, n), Kr = Mr;
  for (int e = 0; e < 4; ++e) {
    Mr.block(2 * e, 2 * e, 4, 4) += ElementMass(0.5);
    Kr.block(2 * e, 2 * e, 4, 4) += ElementStiffness(0.5);
  }
  std::vector<MatrixXd> Mi, Ki;
  for (int a = 0; a < 3; ++a) {
    MatrixXd M = MatrixXd::Zero(n, n);
    M(10 + a, 10 + a) = 1;
    Mi.push_back(M);
  }
  Mi.push_back(Mr);
  Ki = {Spring(n, 0, -1), Spring(n, 8, -1), Spring(n, 2, 10), Spring(n, 4, 11), Spring(n, 6, 12), Kr};
  const double m0[] = {25, 25, 25, 15.8}, k0[] = {1e3, 1e3, 8.7e5, 8.7e5, 8.7e5, 4.5e5};
  System s;
  s.M0 = MatrixXd::Zero(n, n);
  s.K0 = MatrixXd::Zero(n, n);
  for (int i = 0; i < 4; ++i) s.M0 += m0[i] * Mi[i];
  for (int i = 0; i < 6; ++i) s.K0 += k0[i] * Ki[i];
  s.mass = Family(s.M0, Mi);
  s.stiffness = Family(s.K0, Ki);
  return s;
}

VectorXd Vec(std::initializer_list<double> v) {
  VectorXd x(static_cast<long>(v.size()));
  long i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

// Relative comparison of eigenvalue lists printed to 5 significant digits.
void ExpectRelNear(const VectorXd& a, const VectorXd& b, double tol, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (long i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i] / b[i], 1.0, tol) << what << " eigenvalue " << i + 1;
}

void ExpectDirectUpdateExact(const System& s, const std::vector<int>& modes, const VectorXd& mu) {
  const DirectUpdateResult d = DirectUpdate(s.M0, s.K0, modes, mu);
  ASSERT_TRUE(d.ms_positive_definite);
  // 1e-10 relative, plus the conditioning of the eigenvalue itself: the pencil solver's error on
  // λ_i is about eps · λ_max / λ_i (the feeder's λ1 = 18.7 next to λ13 = 1.8e9: two formulations
  // of the *original* pencil already differ by 1.2e-9 there).
  const double lmax = d.lambda_wanted.maxCoeff();
  for (long i = 0; i < d.lambda0.size(); ++i)
    EXPECT_NEAR(d.lambda_s[i] / d.lambda_wanted[i], 1.0, 1e-10 + 1e-16 * lmax / d.lambda_wanted[i])
        << "eigenvalue " << i + 1;
  for (int m : modes) EXPECT_NEAR(d.lambda_s[m] / d.lambda_wanted[m], 1.0, 1e-10) << "assigned " << m + 1;
  EXPECT_LT(d.residual, 1e-10);
}

TEST(SpilloverDirectUpdate, CantileverHasExactlyTheTargetsRank36Of42) {
  const System s = Cantilever();
  // Table 4.2 first column (the original system).
  ExpectRelNear(PencilEigenvalues(s.M0, s.K0), Vec({3.6346e-2, 1.4365, 11.470, 58.167, 206.02, 818.84}), 5e-5,
                "Table 4.2 (M0, K0)");
  ExpectDirectUpdateExact(s, {0, 1, 2}, Vec({0.05, 1.5, 11.0}));
  const DirectUpdateResult d = DirectUpdate(s.M0, s.K0, {0, 1, 2}, Vec({0.05, 1.5, 11.0}));
  EXPECT_EQ(d.unknowns, 42);
  EXPECT_EQ(d.rank, 36);  // the solution is not unique: the choice is exposed
  EXPECT_EQ(d.solution_name, "minimum-norm");
  DirectUpdateOptions basic;
  basic.solution = DirectSolution::kBasic;
  const DirectUpdateResult b = DirectUpdate(s.M0, s.K0, {0, 1, 2}, Vec({0.05, 1.5, 11.0}), basic);
  EXPECT_LT(b.rel_error_max, 1e-10);
  EXPECT_GT((b.Ms - d.Ms).norm(), 1e-3);  // a different member of the family
}

TEST(SpilloverDirectUpdate, FeederHasExactlyTheTargets) {
  const System s = Feeder();
  // Table 4.6 first column to its 5 digits (issue 16: the reconstruction matches to 4e-5).
  ExpectRelNear(PencilEigenvalues(s.M0, s.K0),
                Vec({1.8747e1, 8.6704e1, 3.3855e4, 7.5322e4, 1.1401e5, 9.4036e5, 6.9338e6, 2.6582e7, 8.8765e7, 2.1765e8,
                     5.2345e8, 1.4514e9, 1.7691e9}),
                6e-5, "Table 4.6 (M0, K0)");
  ExpectDirectUpdateExact(s, {2, 3}, Vec({35530.58, 79943.80}));
}

TEST(SpilloverDirectUpdate, PrintedMsKsOfEq428HaveTable42sSecondColumn) {
  MatrixXd Ms(6, 6), Ks(6, 6);
  Ms << 1.5442, 0.6523, 0.5324, -0.3788, 0.0352, -0.0004, 0.6523, 0.3567, 0.3891, -0.2662, 0.0079, -0.0007, 0.5324,
      0.3891, 3.1192, -0.0119, 0.4651, -0.3905, -0.3788, -0.2662, -0.0119, 0.7145, 0.3798, -0.2664, 0.0352, 0.0079,
      0.4651, 0.3798, 3.1274, 0.0183, -0.0004, -0.0007, -0.3905, -0.2664, 0.0183, 0.7200;
  Ks << 12.0203, 18.0091, -11.9892, 17.9917, -0.0121, 0.0004, 18.0091, 36.0039, -17.9947, 17.9971, -0.0029, -0.0001,
      -11.9892, -17.9947, 24.0277, 0.0037, -11.9658, 17.9955, 17.9917, 17.9971, 0.0037, 72.0027, -17.9915, 17.9994,
      -0.0121, -0.0029, -11.9658, -17.9915, 24.0202, -0.0084, 0.0004, -0.0001, 17.9955, 17.9994, -0.0084, 71.9992;
  // Printed to 4 decimals: the small first eigenvalue moves by up to ~1e-3 relative.
  ExpectRelNear(PencilEigenvalues(Ms, Ks), Vec({5.0e-2, 1.5, 11.0, 58.167, 206.02, 818.84}), 2e-3, "Table 4.2 (Ms, Ks)");
}

TEST(SpilloverDirectUpdate, RefusesTargetsThatReorderTheSpectrum) {
  const System s = Cantilever();
  try {
    DirectUpdate(s.M0, s.K0, {0}, Vec({2.0}), {}, "studies[0].settings");  // λ2 = 1.4365 < 2
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "studies[0].settings.assigned[0].target");
    EXPECT_NE(std::string(e.what()).find("reordered"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DirectUpdate(s.M0, s.K0, {6}, Vec({1.0})), InputError);
  EXPECT_THROW(DirectUpdate(s.M0, s.K0, {0}, Vec({-1.0})), InputError);
}

TEST(SpilloverProjection, BoundedLeastSquaresMeetsKkt) {
  // min ½‖c1 T1 + c2 T2 − D‖² with c1 ≥ 0 active and c1 + c2 ≤ 1: checked against the hand solution.
  MatrixXd T1 = MatrixXd::Zero(2, 2), T2 = T1, D(2, 2);
  T1(0, 0) = 1;
  T2(1, 1) = 2;
  D << -3, 0, 0, 4;  // unconstrained: c1 = −3, c2 = 2
  MatrixXd A(1, 2);
  A << 1, 1;
  BoundedProjection p({T1, T2}, Vec({0, -kInf}), Vec({kInf, kInf}), A, Vec({-kInf}), Vec({1.0}), Vec({0, 0}));
  const VectorXd c = p.Solve(D);
  EXPECT_NEAR(c[0], 0.0, 1e-14);
  EXPECT_NEAR(c[1], 1.0, 1e-14);  // c2 = 2 is cut by c1 + c2 <= 1
  const VectorXd c2 = p.Solve(-D);  // warm start: c1 = 3 is cut to 1 - c2, c2 = -2 free
  // min (c1 − 3)² + 4(c2 + 2)² s.t. c1 + c2 ≤ 1: c1 = 3 − 4λ/... → solve by hand: λ from
  // 2(c1−3) + λ = 0, 8(c2+2) + λ = 0, c1 + c2 = 1 → c1 = 3 − λ/2, c2 = −2 − λ/8, λ = 0 (1 − 1 = 0).
  EXPECT_NEAR(c2[0], 3.0, 1e-12);
  EXPECT_NEAR(c2[1], -2.0, 1e-12);
}

void ExpectFlowInvariants(const FlowResult& f, const AffineFamily& mass, const AffineFamily& stiffness) {
  ASSERT_TRUE(f.ok()) << f.message;
  for (size_t k = 1; k < f.history.size(); ++k)
    EXPECT_LE(f.history[k].F, f.history[k - 1].F * (1 + 1e-9) + 1e-15) << "F rises at t = " << f.history[k].t;
  double iso = 0;
  for (const auto& h : f.history) iso = std::max(iso, h.isospectral_error);
  EXPECT_LT(iso, 1e-8);  // P(t) stays isospectral
  for (long i = 0; i < f.x.size(); ++i) EXPECT_GE(f.x[i], mass.lower[i] - 1e-9);
  for (long i = 0; i < f.y.size(); ++i) EXPECT_GE(f.y[i], stiffness.lower[i] - 1e-9 * stiffness.base.norm());
}

TEST(SpilloverFlow, CantileverFromTheMinimumNormStartReachesTable41sActiveSet) {
  const System s = Cantilever();
  const VectorXd mu = Vec({0.05, 1.5, 11.0});
  const DirectUpdateResult d = DirectUpdate(s.M0, s.K0, {0, 1, 2}, mu);
  FlowOptions o;
  o.t_final = 100;  // as §4.3.1
  const FlowResult f = IsospectralFlow(d.Ms, d.Ks, s.mass, s.stiffness, o);
  ExpectFlowInvariants(f, s.mass, s.stiffness);
  EXPECT_EQ(f.stop, FlowStop::kFinalTime);  // not converged at T_f = 100 (docs/validation_notes)
  // Table 4.1's active set: ρA1 = ρA2 = 0, the others positive.
  EXPECT_TRUE(f.x_active[0]);
  EXPECT_TRUE(f.x_active[1]);
  EXPECT_FALSE(f.x_active[2]);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(f.y_active[i]);
  EXPECT_LT(f.history.back().F, 0.01 * f.history.front().F);
  // Reported against Table 4.2 (M, K): 7.77 % on λ1, about 2 % on the others; this flow gets
  // 4.3 % on λ1 and at most 4.4 % on the others (docs/validation_notes/spillover_cantilever.md).
  const VectorXd lam = PencilEigenvalues(f.M, f.K);
  const VectorXd err = (lam - d.lambda_wanted).cwiseAbs().cwiseQuotient(d.lambda_wanted);
  EXPECT_LT(err.head(3).maxCoeff(), 0.05);
  EXPECT_LT(err.tail(3).maxCoeff(), 0.05);
}

TEST(SpilloverFlow, PrintedTable41DesignGivesTable42ThirdColumn) {
  const System s = Cantilever();
  // Table 4.1 (its last "EJ_2" is EJ_3), Table 4.2 third column with 4.6117·10² read as 10⁻².
  const VectorXd x = Vec({0, 0, 0.8043}), y = Vec({0.8227, 0.6334, 9.3940});
  MatrixXd M = s.M0, K = s.K0;
  for (int i = 0; i < 3; ++i) {
    M += x[i] * s.mass.topology[i];
    K += y[i] * s.stiffness.topology[i];
  }
  ExpectRelNear(PencilEigenvalues(M, K), Vec({4.6117e-2, 1.5004, 11.021, 56.863, 201.51, 834.30}), 1e-4,
                "Table 4.2 (M, K)");
}

TEST(SpilloverFlow, FeederKeepsSpillOverBelowTwoPercent) {
  const System s = Feeder();
  const VectorXd mu = Vec({35530.58, 79943.80});
  const DirectUpdateResult d = DirectUpdate(s.M0, s.K0, {2, 3}, mu);
  FlowOptions o;
  o.stiffness_scale = 1e-7;  // "τ = 1e-7" of §4.3.3
  o.t_final = 10;            // the thesis's T_f = 100 is in the bench (the active set is reached by t = 10)
  const FlowResult f = IsospectralFlow(d.Ms, d.Ks, s.mass, s.stiffness, o);
  ExpectFlowInvariants(f, s.mass, s.stiffness);
  // Table 4.5's active set: m1 = m2 = m3 = 0, k1 = k2 = 0.
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(f.x_active[i]) << "m" << i + 1;
  EXPECT_FALSE(f.x_active[3]);
  EXPECT_TRUE(f.y_active[0]);
  EXPECT_TRUE(f.y_active[1]);
  const VectorXd lam = PencilEigenvalues(f.M, f.K);
  const VectorXd err = (lam - d.lambda_wanted).cwiseAbs().cwiseQuotient(d.lambda_wanted);
  for (int i = 0; i < 13; ++i)
    if (i != 2 && i != 3) EXPECT_LT(err[i], 0.02) << "spill-over on eigenvalue " << i + 1 << " (Table 4.6: < 2 %)";
  EXPECT_LT(err[2], 0.047);  // closer than the original 4.72 %
  EXPECT_LT(err[3], 0.058);  // closer than the original 5.78 %
}

TEST(SpilloverFlow, PrintedTable45DesignGivesTable46ThirdColumn) {
  const System s = Feeder();
  const VectorXd x = Vec({0, 0, 0, 0.0788}), y = Vec({0, 0, 1.7891e4, 2.6975e4, 1.7890e4, 2.1931e3});
  MatrixXd M = s.M0, K = s.K0;
  for (int i = 0; i < 4; ++i) M += x[i] * s.mass.topology[i];
  for (int i = 0; i < 6; ++i) K += y[i] * s.stiffness.topology[i];
  ExpectRelNear(PencilEigenvalues(M, K),
                Vec({1.8719e1, 8.6509e1, 3.4766e4, 7.6647e4, 1.1623e5, 9.4156e5, 6.9342e6, 2.6582e7, 8.8755e7, 2.1763e8,
                     5.2339e8, 1.4512e9, 1.7689e9}),
                1e-4, "Table 4.6 (M, K)");
}

TEST(SpilloverFlow, RefusesBoundsThatExcludeTheStartAndParametersWithoutTopology) {
  System s = Cantilever();
  const DirectUpdateResult d = DirectUpdate(s.M0, s.K0, {0}, Vec({0.03}));
  AffineFamily m = s.mass;
  m.lower[2] = 0.1;  // excludes the unmodified design
  m.paths = {"p.parameters[0]", "p.parameters[1]", "p.parameters[2]"};
  try {
    IsospectralFlow(d.Ms, d.Ks, m, s.stiffness);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "p.parameters[2].bounds");
  }
  m = s.mass;
  m.topology[1].setZero();
  try {
    IsospectralFlow(d.Ms, d.Ks, m, s.stiffness);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "assignment.mass[1]");
    EXPECT_NE(std::string(e.what()).find("topology"), std::string::npos);
  }
}

}  // namespace
}  // namespace ew::assign
