// Model updating on the flexible four-bar (thesis B ch. 5 on the linkage of Table 6.1,
// assets/examples/updating_fourbar.json): the ERLS sub-matrices of the updating parameters
// against re-linearizations, the gravity-balancing spring, synthetic data observed by sensors in
// the links' frames (§5.3.2, §5.5.2): exact data recover the parameters (square) or the
// minimum-norm correction (underdetermined), noisy data improve the model within the bounds and
// the total-mass constraint, and the bounded solution equals independent QP solutions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "io/project.h"
#include "mechanism/measured_frame.h"
#include "mechanism/mechanism_parameters.h"
#include "study/study.h"
#include "support/paths.h"
#include "update/measurements.h"
#include "update/model_updating.h"

namespace ew::update {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

double MaxAbs(const MatrixXd& A) { return A.cwiseAbs().maxCoeff(); }

struct FourBar {
  io::Project project;
  const model::StructuralModel* model = nullptr;
  const model::StructuralAnalysis* analysis = nullptr;
  const mechanism::MechanismSpec* spec = nullptr;
  MatrixXd observe;  // the example's 36 sensors: model coordinates → readings
  MatrixXd fit;      // readings → model coordinates (§5.3.2, §5.5.2)
  MatrixXd fit_inextensible;  // the same with links that do not stretch
};

FourBar Load() {
  FourBar f;
  f.project = LoadProjectFile(kExamples + "updating_fourbar.json");
  f.model = f.project.model.structure.get();
  f.analysis = &f.project.model.Analysis();
  f.spec = &std::get<mechanism::MechanismSpec>(f.model->spec);
  std::vector<mechanism::Channel> ch;
  for (const auto& n : f.project.studies[0].settings["synthetic"]["channels"])
    ch.push_back(mechanism::ParseChannel(*f.spec, *f.analysis->mechanism, n.get<std::string>(), "channels"));
  const mechanism::ChannelFit cf = mechanism::FitChannels(*f.analysis->mechanism, ch, "channels");
  f.observe = cf.observe;
  f.fit = cf.fit;
  f.fit_inextensible = mechanism::FitChannels(*f.analysis->mechanism, ch, "channels", true).fit;
  return f;
}

// The model parameter(s) each updating parameter of the example scales.
std::string Of(const std::string& name) {
  static const std::map<std::string, std::string> kOf = {
      {"rhoA", "links[*].rhoA"},     {"E_crank", "links[crank].E"}, {"E_coupler", "links[coupler].E"},
      {"E_follower", "links[follower].E"}, {"m_B", "joints[B].mass"}, {"m_C", "joints[C].mass"},
      {"J_A", "joints[A].inertia"},  {"J_D", "joints[D].inertia"},  {"k_bs", "springs[0].k"}};
  return kOf.at(name);
}

// The example's parameters, bounds ±`bound` around the nominal values.
UpdatingProblem Problem(const FourBar& f, const std::vector<std::string>& names, double bound) {
  UpdatingProblem p;
  p.M0 = MatrixXd(f.analysis->matrices.M);
  p.K0 = MatrixXd(f.analysis->matrices.K);
  p.total_mass.nominal = f.analysis->mass_kg;
  for (const auto& n : names) {
    UpdatingParameter q = ParameterFromBasis(*f.model, *f.analysis, n, {Of(n)}, n == "rhoA" ? 0.272 : 0.0, "test");
    q.lower = q.nominal * (1 - bound);
    q.upper = q.nominal * (1 + bound);
    p.parameters.push_back(q);
  }
  return p;
}

// The perturbation of the example (relative changes), as corrections χ.
VectorXd Truth(const std::vector<std::string>& names) {
  static const std::map<std::string, double> kPert = {{"rhoA", 0.04},   {"E_crank", -0.07}, {"E_coupler", 0.09},
                                                      {"E_follower", -0.05}, {"m_B", 0.1}, {"m_C", -0.08},
                                                      {"J_A", 0.06},    {"J_D", -0.1},      {"k_bs", 0.05}};
  VectorXd chi(static_cast<long>(names.size()));
  for (size_t j = 0; j < names.size(); ++j) chi[static_cast<long>(j)] = kPert.at(names[j]);
  return chi;
}

// Synthetic modes read by the sensors (noise there) and brought into the model coordinates.
std::vector<MeasuredMode> Sensed(const FourBar& f, const UpdatingProblem& p, const VectorXd& chi, double sn, double fn,
                                 unsigned long long seed) {
  std::vector<MeasuredMode> m = SyntheticModes(p, chi, 7, sn, fn, seed, f.observe);
  for (auto& mm : m) mm.shape = f.fit * mm.shape;
  return m;
}

double MaxRelativeError(const UpdatingProblem& p, const VectorXd& chi, const VectorXd& truth) {
  double e = 0;
  for (size_t j = 0; j < p.parameters.size(); ++j) {
    const long k = static_cast<long>(j);
    e = std::max(e, std::abs(chi[k] - truth[k]) / std::abs(1 + truth[k]));  // reference = nominal
  }
  return e;
}

const std::vector<std::string> kSquare = {"rhoA", "E_crank", "E_coupler", "E_follower", "m_B", "m_C", "k_bs"};
const std::vector<std::string> kAllNames = {"rhoA", "E_crank", "E_coupler", "E_follower", "m_B",
                                            "m_C",  "J_A",     "J_D",       "k_bs"};

// M, C, K of eq. (5.10) are linear in every parameter: Σ p ∂M/∂p gives the matrices back, and a
// new linearization with one parameter changed equals the first-order update (eq. (5.14)).
TEST(UpdateFourBar, SubMatricesAreExactAgainstRelinearization) {
  const FourBar f = Load();
  const mechanism::LinearizedMechanism& lin = *f.analysis->mechanism;
  const auto d = mechanism::ParameterDerivatives(*f.spec);
  ASSERT_EQ(d.size(), 3u * 2 + 2 + 4 + 1);  // links ρA, E; masses of B, C; four inertias; one spring
  MatrixXd M = MatrixXd::Zero(16, 16), C = M, K = M;
  double mass = 0;
  for (const auto& p : d) M += p.value * p.dM, C += p.value * p.dC, K += p.value * p.dK, mass += p.value * p.dmass;
  EXPECT_LT(MaxAbs(M - lin.M), 1e-14 * MaxAbs(lin.M));
  EXPECT_LT(MaxAbs(C - lin.C), 1e-13 * MaxAbs(lin.C));
  EXPECT_LT(MaxAbs(K - lin.K), 1e-13 * MaxAbs(lin.K));
  EXPECT_NEAR(mass, lin.total_mass, 1e-15);
  for (const auto& p : d) {
    const double v = p.value != 0 ? 1.1 * p.value : 1e-3;
    const mechanism::LinearizedMechanism l2 = mechanism::Linearize(mechanism::WithParameter(*f.spec, p.name, v));
    EXPECT_LT(MaxAbs(l2.M - (lin.M + (v - p.value) * p.dM)), 1e-14 * MaxAbs(lin.M)) << p.name;
    EXPECT_LT(MaxAbs(l2.K - (lin.K + (v - p.value) * p.dK)), 1e-13 * MaxAbs(lin.K)) << p.name;
  }
  // The gravity stiffness makes K depend on the masses; the spring enters K only.
  for (const auto& p : d)
    if (p.name == "joints[C].mass") EXPECT_GT(MaxAbs(p.dK), 0.0);  // (B's is 0 here: B moves vertically only)
    else if (p.name == "springs[0].k") EXPECT_EQ(MaxAbs(p.dM), 0.0);
}

// §5.2.3: the modal test needs a stable equilibrium; the spring balances gravity exactly.
TEST(UpdateFourBar, BalancingSpringMakesTheEquilibriumStable) {
  const FourBar f = Load();
  const mechanism::LinearizedMechanism& lin = *f.analysis->mechanism;
  EXPECT_LT(std::abs(lin.static_torque[0]), 1e-4);  // N·m; the free length is given to 1 µm
  EXPECT_LT(lin.generalized_gravity[0], -1.5);      // what the spring holds: −1.58 N·m
  const DenseModes m = SolveModes(lin.M, lin.K);
  const Eigen::VectorXd ek = Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd>(lin.K, lin.M).eigenvalues();
  EXPECT_GT(ek[0], 0.0);  // no rigid-body mode left
  EXPECT_GT(m.hz[0], 1.0);
  std::printf("four-bar balanced: static torque %.3g N m, first frequencies %.3f %.3f %.3f Hz\n", lin.static_torque[0],
              m.hz[0], m.hz[1], m.hz[2]);
}

TEST(UpdateFourBar, ExactSquareRecoversTheParameters) {
  const FourBar f = Load();
  UpdatingProblem p = Problem(f, kSquare, 0.15);
  const VectorXd truth = Truth(kSquare);
  p.modes = Sensed(f, p, truth, 0, 0, 1);
  const UpdatingResult r = SolveUpdating(p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.rank, 7);
  EXPECT_LT(MaxRelativeError(p, r.chi, truth), 1e-8);
  EXPECT_LT(r.after.mean_abs_error_percent, 1e-8);
  EXPECT_GT(r.after.mean_mac, 1 - 1e-12);
  EXPECT_GT(r.before.mean_abs_error_percent, 0.5);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<MatrixXd>(r.A).singularValues();
  std::printf("square four-bar: cond(A) = %.3g, parameter error %.3g\n", sv[0] / sv[sv.size() - 1],
              MaxRelativeError(p, r.chi, truth));
  // Any normalization and sign of the measured shapes (§5.4.3): the same correction.
  for (auto& m : p.modes) m.shape *= -0.01;
  EXPECT_LT(MaxRelativeError(p, SolveUpdating(p).chi, truth), 1e-8);
  // The truth against a new linearization of the perturbed linkage (not the linear update).
  mechanism::MechanismSpec s = *f.spec;
  for (size_t j = 0; j < kSquare.size(); ++j)
    if (kSquare[j] == "rhoA")
      for (auto& l : s.links) l.section.rhoA *= 1 + truth[static_cast<long>(j)];
  for (const std::string n : {"E_crank", "E_coupler", "E_follower"}) {
    const long j = std::find(kSquare.begin(), kSquare.end(), n) - kSquare.begin();
    s.links[s.FindLink(n.substr(2))].section.E *= 1 + truth[j];
  }
  s.joints[1].mass *= 1 + truth[4];
  s.joints[2].mass *= 1 + truth[5];
  s.springs[0].k *= 1 + truth[6];
  const mechanism::LinearizedMechanism lt = mechanism::Linearize(s);
  EXPECT_LT(MaxAbs(r.M - lt.M), 1e-8 * MaxAbs(lt.M));  // as the parameters: 1e-8 relative
  EXPECT_LT(MaxAbs(r.K - lt.K), 1e-8 * MaxAbs(lt.K));
}

// Nine parameters, seven modes: χ is the minimum-norm solution of A χ = b, A built here from
// re-linearizations (central differences of the ERLS matrices, independent of the sub-matrices).
TEST(UpdateFourBar, UnderdeterminedGivesTheMinimumNormCorrection) {
  const FourBar f = Load();
  UpdatingProblem p = Problem(f, kAllNames, 0.15);
  const VectorXd truth = Truth(kAllNames);
  p.modes = Sensed(f, p, truth, 0, 0, 1);
  const UpdatingResult r = SolveUpdating(p);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.rank, 7);
  const auto d = mechanism::ParameterDerivatives(*f.spec);
  MatrixXd A(7, 9);
  VectorXd b(7);
  for (long i = 0; i < 7; ++i) {
    const VectorXd& e = p.modes[i].shape;
    const double w2 = std::pow(2 * M_PI * p.modes[i].frequency_hz, 2);
    b[i] = -e.dot((w2 * p.M0 - p.K0) * e);
  }
  for (long j = 0; j < 9; ++j) {
    const std::string of = Of(kAllNames[j]);  // "links[*].rhoA" or one model parameter
    MatrixXd dM = MatrixXd::Zero(16, 16), dK = dM;
    for (const auto& q : d) {
      const bool member = of == "links[*].rhoA" ? q.name.find(".rhoA") != std::string::npos : q.name == of;
      if (!member) continue;
      const double h = 1e-3 * q.value;
      const auto lp = mechanism::Linearize(mechanism::WithParameter(*f.spec, q.name, q.value + h));
      const auto lm = mechanism::Linearize(mechanism::WithParameter(*f.spec, q.name, q.value - h));
      dM += q.value * (lp.M - lm.M) / (2 * h);  // p^ref ∂M/∂p with p^ref the nominal (group: each member's share)
      dK += q.value * (lp.K - lm.K) / (2 * h);
    }
    for (long i = 0; i < 7; ++i) {
      const VectorXd& e = p.modes[i].shape;
      const double w2 = std::pow(2 * M_PI * p.modes[i].frequency_hz, 2);
      A(i, j) = w2 * e.dot(dM * e) - e.dot(dK * e);
    }
  }
  const VectorXd chi_mn = A.completeOrthogonalDecomposition().solve(b);
  EXPECT_LT((r.chi - chi_mn).cwiseAbs().maxCoeff(), 1e-6 * chi_mn.cwiseAbs().maxCoeff());
  EXPECT_LT((A * r.chi - b).norm(), 1e-6 * b.norm());
  EXPECT_LT(r.chi.norm(), truth.norm());  // the truth solves A χ = b too, with a larger norm
  EXPECT_GT(MaxRelativeError(p, r.chi, truth), 1e-3);
}

// 1 % noise on the sensor readings, 0.2 % on the frequencies, the sensors fitted with links that
// do not stretch (with the free fit, the noise enters the axial stiffness and the updating makes
// the model worse: 2.39 % -> 6.45 % mean error; docs/validation_notes/updating_fourbar.md).
TEST(UpdateFourBar, NoisyModesLowerTheFrequencyErrorWithinBoundsAndMass) {
  const FourBar f = Load();
  const std::vector<std::string> names = {"rhoA", "E_coupler", "E_follower", "m_B", "k_bs"};
  UpdatingProblem p = Problem(f, names, 0.15);
  const VectorXd truth = Truth(names);
  p.total_mass = {true, p.total_mass.nominal, 0.95 * p.total_mass.nominal, 1.05 * p.total_mass.nominal};
  double eb = 0, ea = 0, mb = 0, ma = 0, eb_free = 0, ea_free = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    p.modes = SyntheticModes(p, truth, 7, 0.01, 0.002, seed, f.observe);
    std::vector<MeasuredMode> readings = p.modes;
    for (auto& m : p.modes) m.shape = f.fit_inextensible * m.shape;
    const UpdatingResult r = SolveUpdating(p);
    ASSERT_TRUE(r.ok) << r.message;
    eb += r.before.mean_abs_error_percent / 5, ea += r.after.mean_abs_error_percent / 5;
    mb += r.before.mean_mac / 5, ma += r.after.mean_mac / 5;
    for (size_t j = 0; j < names.size(); ++j) {
      EXPECT_GE(r.values[static_cast<long>(j)], p.parameters[j].lower * (1 - 1e-12));
      EXPECT_LE(r.values[static_cast<long>(j)], p.parameters[j].upper * (1 + 1e-12));
    }
    EXPECT_GE(r.mass_after, p.total_mass.lower * (1 - 1e-12));
    EXPECT_LE(r.mass_after, p.total_mass.upper * (1 + 1e-12));
    // The free fit of the same readings: the QP still solves (targets of order 1e3 against
    // bounds of 0.15), but the model gets worse.
    for (size_t k = 0; k < readings.size(); ++k) p.modes[k].shape = f.fit * readings[k].shape;
    const UpdatingResult rf = SolveUpdating(p);
    ASSERT_TRUE(rf.ok) << rf.message;
    eb_free += rf.before.mean_abs_error_percent / 5, ea_free += rf.after.mean_abs_error_percent / 5;
  }
  EXPECT_LT(ea, 0.8 * eb);      // 2.39 % -> 1.68 %
  EXPECT_NEAR(ma, mb, 1e-3);    // 0.97123 -> 0.97099: the "raises the mean MAC" is not reproduced
  EXPECT_GT(ea_free, eb_free);  // 2.39 % -> 6.45 %
  std::printf("four-bar, 5 seeds: inextensible fit: error %.4f %% -> %.4f %%, MAC %.6f -> %.6f; free fit: %.4f %% -> %.4f %%\n",
              eb, ea, mb, ma, eb_free, ea_free);
}

// All KKT points of min ½xᵀHx − gᵀx s.t. E x ≤ f by enumerating the active sets: an independent QP.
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

// Bounds of ±4 % against a truth of up to ±10 %, the total mass within ±0.5 %, λ = 0.2.
TEST(UpdateFourBar, BoundedSolutionEqualsIndependentQp) {
  const FourBar f = Load();
  const std::vector<std::string> names = {"rhoA", "E_coupler", "E_follower", "m_B", "m_C", "k_bs"};
  UpdatingProblem p = Problem(f, names, 0.04);
  const VectorXd truth = Truth(names);
  p.total_mass = {true, p.total_mass.nominal, 0.995 * p.total_mass.nominal, 1.005 * p.total_mass.nominal};
  p.modes = Sensed(f, p, truth, 0.01, 0.002, 3);
  p.lambda = 0.2;
  const UpdatingResult r = SolveUpdating(p);
  ASSERT_TRUE(r.ok) << r.message;
  int active = 0;
  for (int b : r.at_bound) active += b != 0;
  EXPECT_GE(active, 2);
  const long P = static_cast<long>(names.size());
  const MatrixXd H = (1 + p.lambda * p.lambda) * MatrixXd::Identity(P, P);
  MatrixXd E = MatrixXd::Zero(2 * P + 2, P);
  VectorXd fv(2 * P + 2);
  for (long j = 0; j < P; ++j) {
    E(2 * j, j) = 1, fv[2 * j] = 0.04;
    E(2 * j + 1, j) = -1, fv[2 * j + 1] = 0.04;
    E(2 * P, j) = p.parameters[j].dmass * p.parameters[j].reference;
  }
  E.row(2 * P + 1) = -E.row(2 * P);
  fv[2 * P] = fv[2 * P + 1] = 0.005 * p.total_mass.nominal;
  const VectorXd x = EnumerateQp(H, r.target, E, fv);
  ASSERT_EQ(x.size(), P);
  EXPECT_LT((r.chi - x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GE(r.mass_after, p.total_mass.lower * (1 - 1e-12));
  EXPECT_LE(r.mass_after, p.total_mass.upper * (1 + 1e-12));
#ifdef EIGENWORK_HAVE_IPOPT
  UpdatingOptions o;
  o.solver = "Ipopt";
  const UpdatingResult ri = SolveUpdating(p, o);
  ASSERT_TRUE(ri.ok) << ri.message;
  EXPECT_LT((ri.chi - r.chi).cwiseAbs().maxCoeff(), 1e-6);
#endif
}

TEST(UpdateFourBar, ExampleReferencesAndMeasuredFiles) {
  io::Project p = LoadProjectFile(kExamples + "updating_fourbar.json");
  for (const auto& s : p.studies) {
    const StudyResult r = RunStudy(p, s, {});
    ASSERT_EQ(r.status, StudyStatus::kOk) << s.name << ": " << r.message;
    for (const auto& c : r.checks)
      EXPECT_TRUE(c.pass) << s.name << " / " << c.reference.quantity << ": " << c.value << " vs " << c.reference.value;
    std::printf("%s: error %.5f %% -> %.3g %%, MAC %.6f -> %.6f, parameter error %.3g %%\n", s.name.c_str(),
                *r.Find("freq_error_mean_before"), *r.Find("freq_error_mean_after"), *r.Find("mac_mean_before"),
                *r.Find("mac_mean_after"), *r.Find("param_error_max"));
  }
  // A measured CSV in the physical frame: sensors by link and position, read as the study does.
  const FourBar f = Load();
  UpdatingProblem up = Problem(f, kSquare, 0.15);
  const std::vector<MeasuredMode> modes = SyntheticModes(up, Truth(kSquare), 2, 0, 0, 1, f.observe);
  std::string csv = "# two modes of the perturbed four-bar\nfrequency_hz";
  const auto& ch = p.studies[0].settings["synthetic"]["channels"];
  for (const auto& n : ch) csv += "," + n.get<std::string>();
  for (const auto& m : modes) {
    csv += "\n" + std::to_string(m.frequency_hz);
    for (long i = 0; i < m.shape.size(); ++i) {
      char b[40];
      std::snprintf(b, sizeof b, ",%.17g", m.shape[i]);
      csv += b;
    }
  }
  const std::vector<MeasuredMode> mapped = MapToModel(ParseMeasurementsCsv(csv, "fourbar.csv"), *f.model, *f.analysis);
  ASSERT_EQ(mapped.size(), 2u);
  for (size_t k = 0; k < 2; ++k) EXPECT_GT(Mac(mapped[k].shape, f.fit * modes[k].shape), 1 - 1e-14);
  // Too few sensors for the 16 coordinates: refused with the file and the reason.
  try {
    MapToModel(ParseMeasurementsCsv("frequency_hz,crank:0.1:Y,coupler:0.2:Y\n10,1,2\n", "few.csv"), *f.model, *f.analysis);
    ADD_FAILURE() << "accepted two sensors";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("few.csv: dofs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 channels determining 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ew::update
