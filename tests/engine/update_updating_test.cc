// Model updating (thesis B §5.4): recovery of perturbed parameters from synthetic modes on a
// lumped chain, minimum-norm solution when underdetermined, noise, bounds and the total-mass
// constraint against independent QP solutions, and the Table 5.3 / 5.4 checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>

#include "update/convex_qp.h"
#include "update/model_updating.h"

namespace ew::update {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A chain of n masses, a spring between neighbours and one from mass 0 to the ground; parameters
// are all masses (kg) and springs (N/m), each with its own sub-matrix.
struct Chain {
  UpdatingProblem p;
  std::vector<UpdatingParameter> all;  // masses first, then springs
};

Chain MakeChain(int n) {
  Chain c;
  const long N = n;
  std::vector<UpdatingParameter> ps;
  for (int i = 0; i < n; ++i) {
    UpdatingParameter q;
    q.name = "m" + std::to_string(i + 1);
    q.unit = "kg";
    q.nominal = q.reference = 1.0 + 0.1 * i;
    q.dM = MatrixXd::Zero(N, N);
    q.dM(i, i) = 1.0;
    q.dmass = 1.0;
    ps.push_back(q);
  }
  for (int i = 0; i < n; ++i) {  // spring i joins mass i−1 and i (i = 0: the ground)
    UpdatingParameter q;
    q.name = "k" + std::to_string(i + 1);
    q.unit = "N/m";
    q.nominal = q.reference = 1e5 * (1.0 + 0.05 * ((i * 7) % 5));
    q.dK = MatrixXd::Zero(N, N);
    q.dK(i, i) += 1.0;
    if (i > 0) {
      q.dK(i - 1, i - 1) += 1.0;
      q.dK(i - 1, i) -= 1.0;
      q.dK(i, i - 1) -= 1.0;
    }
    ps.push_back(q);
  }
  c.all = ps;
  c.p.M0 = MatrixXd::Zero(N, N);
  c.p.K0 = MatrixXd::Zero(N, N);
  for (const auto& q : ps) {
    if (q.dM.size()) c.p.M0 += q.nominal * q.dM;
    if (q.dK.size()) c.p.K0 += q.nominal * q.dK;
  }
  c.p.total_mass.nominal = 0;
  for (int i = 0; i < n; ++i) c.p.total_mass.nominal += ps[i].nominal;
  return c;
}

// Selects parameters `which` of the chain as the updating parameters, with bounds ±`bound` around
// the nominal value.
void Select(Chain& c, const std::vector<int>& which, double bound) {
  c.p.parameters.clear();
  for (int k : which) {
    UpdatingParameter q = c.all[k];
    q.lower = q.nominal * (1 - bound);
    q.upper = q.nominal * (1 + bound);
    c.p.parameters.push_back(q);
  }
}

VectorXd Perturbation(int P, unsigned seed) {  // up to ±10 %
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  VectorXd chi(P);
  for (int j = 0; j < P; ++j) chi[j] = u(rng);
  return chi;
}

double MaxRelativeParameterError(const UpdatingProblem& p, const VectorXd& chi, const VectorXd& chi_true) {
  double e = 0;
  for (size_t j = 0; j < p.parameters.size(); ++j) {
    const double truth = p.parameters[j].nominal * (1 + chi_true[static_cast<long>(j)]);
    const double got = p.parameters[j].nominal + p.parameters[j].reference * chi[static_cast<long>(j)];
    e = std::max(e, std::abs(got - truth) / std::abs(truth));
  }
  return e;
}

TEST(UpdateFormulas, MacUsesSquaredNorms) {
  VectorXd a(3), b(3);
  a << 1, 2, 3;
  b << 1, -1, 0.5;
  EXPECT_DOUBLE_EQ(Mac(a, 3.0 * a), 1.0);                      // eq. (5.27) with ‖·‖²: scale-free
  EXPECT_NEAR(Mac(a, b), std::pow(a.dot(b), 2) / (14.0 * 2.25), 1e-15);
  EXPECT_NEAR(FrequencyErrorPercent(13.72, 13.39), 2.4645257654966, 1e-10);
}

// Square problem (7 parameters, 7 exact modes): the perturbed parameters are recovered.
TEST(UpdateChain, ExactModesRecoverSevenParameters) {
  Chain c = MakeChain(8);
  Select(c, {0, 2, 5, 8, 10, 12, 15}, 0.2);
  const VectorXd chi_true = Perturbation(7, 17);
  c.p.modes = SyntheticModes(c.p, chi_true, 7, 0.0, 0.0, 1);
  const UpdatingResult r = SolveUpdating(c.p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.rank, 7);
  EXPECT_LT(MaxRelativeParameterError(c.p, r.chi, chi_true), 1e-8);
  EXPECT_LT(r.after.mean_abs_error_percent, 1e-7);
  EXPECT_GT(r.after.mean_mac, 1 - 1e-12);
  EXPECT_GT(r.before.mean_abs_error_percent, 0.5);
  // Any normalization of the measured shapes gives the same solution (eq. (5.20) is homogeneous).
  UpdatingProblem scaled = c.p;
  for (size_t i = 0; i < scaled.modes.size(); ++i) scaled.modes[i].shape *= (i % 2 ? -3.7 : 0.01);
  const UpdatingResult s = SolveUpdating(scaled);
  EXPECT_LT(MaxRelativeParameterError(scaled, s.chi, chi_true), 1e-8);
}

// Overdetermined (5 parameters, 7 modes, exact): recovered as well.
TEST(UpdateChain, ExactModesRecoverFiveParameters) {
  Chain c = MakeChain(8);
  Select(c, {1, 3, 9, 11, 14}, 0.2);
  const VectorXd chi_true = Perturbation(5, 5);
  c.p.modes = SyntheticModes(c.p, chi_true, 7, 0.0, 0.0, 1);
  const UpdatingResult r = SolveUpdating(c.p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT(MaxRelativeParameterError(c.p, r.chi, chi_true), 1e-8);
}

// Underdetermined (10 parameters, 7 modes): (5.23)/(5.24) give the minimum-norm solution A†b.
TEST(UpdateChain, UnderdeterminedGivesMinimumNorm) {
  Chain c = MakeChain(8);
  Select(c, {0, 1, 2, 3, 4, 8, 9, 10, 11, 12}, 0.5);
  const VectorXd chi_true = Perturbation(10, 3);
  c.p.modes = SyntheticModes(c.p, chi_true, 7, 0.0, 0.0, 1);
  const UpdatingResult r = SolveUpdating(c.p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.rank, 7);
  // Independent minimum-norm solution: A†b through the SVD.
  const VectorXd mn = r.A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(r.b);
  EXPECT_LT((r.chi - mn).norm() / mn.norm(), 1e-9);
  EXPECT_LT((r.A * r.chi - r.b).norm() / r.b.norm(), 1e-10);  // the measured modes are met exactly
  EXPECT_LT(r.chi.norm(), chi_true.norm());                    // ... by the shortest correction
  EXPECT_GT((r.chi - chi_true).norm(), 1e-3);                  // which is not the truth
}

// 1 % noise on the shapes (of each mode's largest entry), 0.2 % on the frequencies, 5 parameters
// and 7 modes: over 5 noise seeds the updated model has a lower mean frequency error and a higher
// mean MAC than the nominal one; every seed's solution respects the bounds and the total mass.
// Per seed it need not: the scalar equation (5.20) errs by δᵀ(ω̂²M − K)δ (second order in the
// noise δ, but weighted by the stiffest modes), and with 7 parameters and 7 modes (square A) one
// seed in five lowers the MAC from 0.987 to 0.948 (docs/validation_notes/updating_chain.md).
TEST(UpdateChain, NoisyModesImproveTheModelWithinBoundsAndMass) {
  Chain c = MakeChain(8);
  Select(c, {1, 3, 9, 11, 14}, 0.12);
  const VectorXd chi_true = Perturbation(5, 17);
  c.p.total_mass = {true, c.p.total_mass.nominal, 0.98 * c.p.total_mass.nominal, 1.02 * c.p.total_mass.nominal};
  double err_before = 0, err_after = 0, mac_before = 0, mac_after = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    c.p.modes = SyntheticModes(c.p, chi_true, 7, 0.01, 0.002, seed);
    const UpdatingResult r = SolveUpdating(c.p);
    ASSERT_TRUE(r.ok) << r.message;
    err_before += r.before.mean_abs_error_percent / 5;
    err_after += r.after.mean_abs_error_percent / 5;
    mac_before += r.before.mean_mac / 5;
    mac_after += r.after.mean_mac / 5;
    for (size_t j = 0; j < c.p.parameters.size(); ++j) {
      EXPECT_GE(r.values[static_cast<long>(j)], c.p.parameters[j].lower * (1 - 1e-12));
      EXPECT_LE(r.values[static_cast<long>(j)], c.p.parameters[j].upper * (1 + 1e-12));
    }
    EXPECT_GE(r.mass_after, c.p.total_mass.lower * (1 - 1e-12));
    EXPECT_LE(r.mass_after, c.p.total_mass.upper * (1 + 1e-12));
    EXPECT_LT(MaxRelativeParameterError(c.p, r.chi, chi_true), 0.1) << "seed " << seed;
  }
  EXPECT_LT(err_after, 0.75 * err_before);
  EXPECT_GT(mac_after, mac_before + 1e-3);
  std::printf("mean over seeds: error %.4f %% -> %.4f %%, MAC %.5f -> %.5f\n", err_before, err_after, mac_before, mac_after);
}

// All KKT points of min ½xᵀHx − gᵀx s.t. E x ≤ f by enumerating the active sets (small m only):
// an independent QP solution.
VectorXd EnumerateQp(const MatrixXd& H, const VectorXd& g, const MatrixXd& E, const VectorXd& f) {
  const long n = H.rows(), m = E.rows();
  double best = 1e300;
  VectorXd xbest;
  for (long mask = 0; mask < (1L << m); ++mask) {
    std::vector<long> act;
    for (long i = 0; i < m; ++i)
      if (mask >> i & 1) act.push_back(i);
    const long k = static_cast<long>(act.size());
    if (k > n) continue;
    MatrixXd K = MatrixXd::Zero(n + k, n + k);
    VectorXd rhs(n + k);
    K.topLeftCorner(n, n) = H;
    rhs.head(n) = g;
    for (long a = 0; a < k; ++a) {
      K.block(n + a, 0, 1, n) = E.row(act[a]);
      K.block(0, n + a, n, 1) = E.row(act[a]).transpose();
      rhs[n + a] = f[act[a]];
    }
    Eigen::FullPivLU<MatrixXd> lu(K);
    if (lu.rank() < n + k) continue;
    const VectorXd s = lu.solve(rhs);
    const VectorXd x = s.head(n);
    if ((E * x - f).maxCoeff() > 1e-10) continue;
    if (k && s.tail(k).minCoeff() < -1e-10) continue;
    const double c = 0.5 * x.dot(H * x) - g.dot(x);
    if (c < best) best = c, xbest = x;
  }
  return xbest;
}

// Bounds that cut the exact solution: (5.24) returns the feasible point nearest the target, the
// same as an enumeration of the active sets and as Ipopt through engine/optim.
TEST(UpdateChain, BoundedSolutionEqualsIndependentQp) {
  Chain c = MakeChain(6);
  Select(c, {0, 2, 4, 7, 9}, 0.04);  // the truth is up to ±10 %: some bounds become active
  const VectorXd chi_true = Perturbation(5, 11);
  c.p.total_mass = {true, c.p.total_mass.nominal, 0.995 * c.p.total_mass.nominal, 1.005 * c.p.total_mass.nominal};
  c.p.modes = SyntheticModes(c.p, chi_true, 5, 0.01, 0.002, 3);
  c.p.lambda = 0.3;
    const UpdatingResult r = SolveUpdating(c.p);
  ASSERT_TRUE(r.ok) << r.message;
  int active = 0;
  for (int b : r.at_bound) active += b != 0;
  EXPECT_GE(active, 2);
  EXPECT_NEAR(r.mass_after, c.p.total_mass.lower, 1e-12);  // the mass constraint is active too
  // The QP of (5.24) rebuilt here: H = I + λ²Ω², g = t; rows: bounds, mass.
  const long P = 5;
  MatrixXd H = MatrixXd::Identity(P, P);
  H += c.p.lambda * c.p.lambda * MatrixXd::Identity(P, P);
  MatrixXd E = MatrixXd::Zero(2 * P + 2, P);
  VectorXd f(2 * P + 2);
  for (long j = 0; j < P; ++j) {
    E(2 * j, j) = 1, f[2 * j] = 0.04;
    E(2 * j + 1, j) = -1, f[2 * j + 1] = 0.04;
  }
  for (long j = 0; j < P; ++j) E(2 * P, j) = c.p.parameters[j].dmass * c.p.parameters[j].reference;
  E.row(2 * P + 1) = -E.row(2 * P);
  f[2 * P] = f[2 * P + 1] = 0.005 * c.p.total_mass.nominal;
  const VectorXd x_enum = EnumerateQp(H, r.target, E, f);
  ASSERT_EQ(x_enum.size(), P);
  EXPECT_LT((r.chi - x_enum).cwiseAbs().maxCoeff(), 1e-12);
#ifdef EIGENWORK_HAVE_IPOPT
  UpdatingOptions o;
  o.solver = "Ipopt";
  const UpdatingResult ri = SolveUpdating(c.p, o);
  ASSERT_TRUE(ri.ok) << ri.message;
  EXPECT_LT((ri.chi - r.chi).cwiseAbs().maxCoeff(), 1e-6);
#endif
}

TEST(UpdateQp, NnlsAndInfeasibility) {
  MatrixXd A(3, 2);
  A << 1, 0, 0, 1, 1, 1;
  VectorXd b(3);
  b << -1, 2, 1;
  const VectorXd u = SolveNnls(A, b);  // u0 wants to be negative: clamps at 0, u1 = (2 + 1)/2
  EXPECT_NEAR(u[0], 0.0, 1e-15);
  EXPECT_NEAR(u[1], 1.5, 1e-14);
  MatrixXd E(2, 1);
  E << 1, -1;
  VectorXd f(2);
  f << -1, -1;  // x ≤ −1 and x ≥ 1
  const QpResult q = SolveConvexQp(MatrixXd::Identity(1, 1), VectorXd::Zero(1), E, f);
  EXPECT_EQ(q.status, QpStatus::kInfeasible);
}

// Table 5.3: the input check reports the four nominal values outside their own bounds (E3, E4,
// M_E,4, M_E,5).
TEST(UpdateThesisB, Table53NominalValuesOutsideTheirBounds) {
  struct Row { const char* name; double nominal, lower, upper; };
  const Row rows[] = {
      {"rho", 2710, 2574.5, 2845.5},      {"E1", 69e9, 65.55e9, 72.45e9},   {"E2", 69e9, 65.55e9, 72.45e9},
      {"E3", 69e9, 71.07e9, 72.45e9},     {"E4", 69e9, 69.69e9, 72.45e9},   {"E5", 69e9, 65.55e9, 72.45e9},
      {"K_bs", 1520, 1216, 1824},         {"M_A1", 7.6440, 6.1152, 9.1728}, {"M_B1", 0.3920, 0.3136, 0.4704},
      {"M_A2", 9.5170, 7.6136, 11.4204},  {"M_H2", 0.4, 0.32, 0.48},        {"M_D2", 0.648, 0.5184, 0.7776},
      {"M_B3", 0.671, 0.5368, 0.8052},    {"M_C3", 0.383, 0.30644, 0.4596}, {"M_C4", 0.658, 0.5264, 0.7896},
      {"M_D4", 0.308, 0.2464, 0.3696},    {"M_E4", 1.537, 1.8444, 2.1518},  {"M_E5", 0.095, 0.114, 0.133},
      {"M_F5", 0.046, 0.0368, 0.0552},    {"J_A1", 0.013, 0.0104, 0.0156},  {"J_A2", 0.0229, 0.0183, 0.0275},
      {"J_E5", 0.0015, 0.0012, 0.0018},   {"J_B1", 0, 0, 4e-4},             {"J_B3", 0, 0, 4e-4},
      {"J_C3", 0, 0, 4e-4},               {"J_C4", 0, 0, 4e-4},             {"J_D4", 0, 0, 4e-4},
      {"J_D2", 0, 0, 4e-4},               {"J_E4", 0, 0, 4e-4}};
  UpdatingProblem p;
  p.M0 = p.K0 = MatrixXd::Identity(2, 2);
  for (const Row& r : rows) {
    UpdatingParameter q;
    q.name = r.name;
    q.nominal = r.nominal;
    q.reference = r.nominal != 0 ? r.nominal : r.upper;  // (5.16): the upper bound where p⁰ = 0
    q.lower = r.lower;
    q.upper = r.upper;
    p.parameters.push_back(q);
  }
  ASSERT_EQ(p.parameters.size(), 29u);
  const std::vector<std::string> w = p.InputWarnings();
  ASSERT_EQ(w.size(), 4u);
  EXPECT_NE(w[0].find("parameter 4 (E3)"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("parameter 5 (E4)"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("parameter 17 (M_E4)"), std::string::npos) << w[2];
  EXPECT_NE(w[3].find("parameter 18 (M_E5)"), std::string::npos) << w[3];
  EXPECT_NE(w[2].find("outside its own bounds [1.8444, 2.1518]"), std::string::npos) << w[2];
}

// Table 5.4 recomputed from its printed frequencies: the signed errors (5.26) (the table prints
// |ε|: three updated modes are below the measurement) and the averages of the text.
TEST(UpdateThesisB, Table54ErrorsAndAverages) {
  const double measured[] = {13.39, 43.57, 64.65, 112.99, 138.15, 154.73, 198.56};
  const double nominal[] = {13.72, 43.88, 66.96, 127.25, 147.23, 171.95, 204.93};
  const double updated[] = {13.29, 43.30, 64.78, 124.24, 142.54, 159.37, 197.43};
  const double eps_nominal[] = {2.46, 0.71, 3.58, 12.62, 6.57, 11.13, 3.21};
  const double eps_updated[] = {0.74, 0.62, 0.20, 9.95, 3.17, 3.00, 0.57};
  const double mac_nominal[] = {0.822, 0.976, 0.960, 0.820, 0.827, 0.928, 0.933};
  const double mac_updated[] = {0.865, 0.989, 0.968, 0.829, 0.830, 0.944, 0.939};
  double mean_n = 0, mean_u = 0, mac_n = 0, mac_u = 0, printed_n = 0, printed_u = 0;
  int below_1 = 0;
  for (int i = 0; i < 7; ++i) {
    const double en = FrequencyErrorPercent(nominal[i], measured[i]);
    const double eu = FrequencyErrorPercent(updated[i], measured[i]);
    // Printed to 2 decimals from frequencies printed to 2 decimals: agree to 0.01 %, except
    // mode 3 nominal (3.573 % recomputed, 3.58 printed).
    EXPECT_NEAR(std::abs(en), eps_nominal[i], i == 2 ? 0.011 : 0.006) << "mode " << i + 1;
    EXPECT_NEAR(std::abs(eu), eps_updated[i], 0.01) << "mode " << i + 1;
    mean_n += std::abs(en) / 7;
    mean_u += std::abs(eu) / 7;
    printed_n += eps_nominal[i] / 7;
    printed_u += eps_updated[i] / 7;
    mac_n += mac_nominal[i] / 7;
    mac_u += mac_updated[i] / 7;
    below_1 += std::abs(eu) < 1.0;
    if (i == 0 || i == 1 || i == 6) EXPECT_LT(eu, 0.0) << "mode " << i + 1 << ": the updated model is below";
  }
  EXPECT_NEAR(mean_n, 5.7542, 5e-4);  // text: 5.75 %
  EXPECT_NEAR(mean_u, 2.6100, 5e-4);  // text: 2.60 % (2.607 from the printed errors: truncated)
  EXPECT_NEAR(printed_u, 2.6071, 5e-4);
  EXPECT_NEAR(printed_n, 5.7543, 5e-4);
  EXPECT_EQ(below_1, 4);              // text: "smaller than 1 % in four modes"
  EXPECT_NEAR(mac_n, 0.89514, 1e-5);  // text: 0.896 (the printed MACs average to 0.895)
  EXPECT_NEAR(mac_u, 0.90914, 1e-5);  // text: 0.909
}

}  // namespace
}  // namespace ew::update
