// Controller-structure optimization (engine/cso) on the 2-mass showcase of thesis A §2-6:
// Table 5-1 with the settings of Table 5-2, the tolerances of issue 6, and the exact re-check
// (‖Wp S‖∞ ≤ 1, closed loop stable) of every result.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cso/cso_problem.h"
#include "cso/plant_family.h"
#include "io/project.h"
#include "lti/loop.h"
#include "lti/tunable.h"
#include "lti/two_mass_plant.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kTwoMass = ew_test::SourcePath("/assets/examples/two_mass.json");

const io::StructuralModel& Model() {
  static const io::Project p = ew::LoadProjectFile(kTwoMass);
  return *p.model.structure;
}

const cso::PlantFamily& TrueFamily() {
  static const cso::PlantFamily f = cso::TrueModelFamily(Model(), "m");
  return f;
}

// The `pdss` study's fit of two_mass.json: mo = 3 on m ∈ {0.35, 0.70, 1.05, 1.40}, modes scaled
// as eq. (3-14)/(3-15) (first entry 1).
const cso::PlantFamily& PdssFamily() {
  static const cso::PlantFamily f = [] {
    cso::PdssFamilyOptions o;
    o.samples = {0.35, 0.70, 1.05, 1.40};
    o.order = 3;
    o.local.scaling = pdss::ModeScaling::kFirstEntry;
    o.fit.underdetermined = pdss::Underdetermined::kBasic;
    o.threads = 1;
    return cso::PdssModelFamily(Model(), "m", o);
  }();
  return f;
}

// Issue 6's tolerances for Table 5-1: ωb ±1 %, ωc ±2 %, Kp ±3 %, PM ±0.5°, GM ±0.3 dB.
struct Column {
  double m, omega_b, omega_c, kp, pm_deg, gm_db;
};
constexpr Column kTrueColumn{0.8944, 4.1530, 9.0586, 42.0825, 42.9, 10.8};
constexpr Column kPdssColumn{0.8808, 4.2110, 9.1877, 43.6134, 42.8, 10.3};
// m* of the PDSS model is poorly determined: ωb*(m) is flat to 1e-5 over about 0.87–0.89
// (/work/shared/FINDINGS.md, thesis A Table 5-1 itself spreads 0.8786–0.8894 over its methods),
// so m is compared within ±0.012 of the published 0.881, the spread of the thesis's own columns.
constexpr double kPdssMassTolerance = 0.012;

void ExpectDesign(const cso::CsoResult& r, const Column& c) {
  EXPECT_NEAR(r.x.omega_b, c.omega_b, 0.01 * c.omega_b);
  EXPECT_NEAR(r.x.omega_c, c.omega_c, 0.02 * c.omega_c);
  EXPECT_NEAR(r.x.kp, c.kp, 0.03 * c.kp);
}

void ExpectMargins(const cso::CsoCheck& k, const Column& c) {
  EXPECT_NEAR(k.pm_deg, c.pm_deg, 0.5);
  EXPECT_NEAR(k.gm_db, c.gm_db, 0.3);
}

// The re-check asserted on every result: independently of the optimizer's own check, the exact
// ‖Wp S‖∞ (Bruinsma–Steinbuch) of the reported design is ≤ 1 (+1e-9 for the norm's own
// accuracy) and every closed-loop pole lies in the open left half plane.
void ExpectRechecked(const cso::PlantFamily& f, const cso::CsoResult& r) {
  ASSERT_TRUE(r.check.evaluated) << r.BriefReport();
  const lti::LeadRollOffController C(r.x.kp, r.x.omega_c);
  const lti::PerformanceWeight W(r.x.omega_b, 0.001, 2.0);
  const lti::LoopAnalysis a = lti::AnalyzeLoop(f.plant(r.x.p), C, W);
  EXPECT_TRUE(a.loop.closed_loop_stable) << r.BriefReport();
  EXPECT_TRUE(r.check.stable);
  EXPECT_LT(r.check.spectral_abscissa, 0.0);
  ASSERT_EQ(a.wps.status, lti::HinfStatus::kOk);
  EXPECT_LE(a.wps.norm, 1.0 + 1e-9) << r.BriefReport();
  EXPECT_NEAR(a.wps.norm, r.check.hinf_norm, 1e-9);
  EXPECT_NEAR(r.check.margin, 1.0 - a.wps.norm, 1e-9);
  EXPECT_GE(r.check.margin, -1e-9);
  EXPECT_TRUE(std::isfinite(r.check.pm_deg) && std::isfinite(r.check.gm_db));
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.evaluations, 0);
  EXPECT_GT(r.exchange_rounds, 0);
}

// Table 5-1's PM and GM of the PDSS-based columns are those of the controller on the true
// structure at m*: the thesis's own designs give GM 10.31–10.33 dB there (10.73–10.75 dB on the
// PDSS model, which is where they sit on ‖Wp S‖∞ = 1; on the true model ‖Wp S‖∞ ≈ 1.048, the
// "very small violation" of §5-4). So PM and GM of a PDSS optimum are checked on the true model.
cso::CsoCheck OnTrueModel(const cso::CsoResult& r) { return cso::CheckDesign(TrueFamily(), r.x); }

// The backends of this build that the CSO problem runs on: Ipopt natively, NLopt SLSQP in both.
std::vector<std::string> Backends() {
#ifdef EIGENWORK_HAVE_IPOPT
  return {"Ipopt", "NLopt SLSQP"};
#else
  return {"NLopt SLSQP"};
#endif
}

std::string Name(const ::testing::TestParamInfo<std::string>& i) {
  return i.param == "Ipopt" ? "Ipopt" : "NloptSlsqp";
}

// Table 5-2 "True model": 15 random starts, ωb(0) = 4.1, m fixed at the a-priori optimum.
cso::CsoOptions TrueModelOptions(const std::string& solver) {
  cso::CsoOptions o;
  o.solver = solver;
  o.optimize_p = false;
  o.start.p = 0.8944;
  o.start.omega_b = 4.1;
  o.starts = 15;
  o.max_iterations = 1000;
  return o;
}

cso::CsoOptions IntegratedOptions(const std::string& solver) {  // Table 5-2 "Integrated"
  cso::CsoOptions o;
  o.solver = solver;
  o.starts = 1;
  o.max_iterations = 100;
  o.start.omega_b = 1.0;
  return o;
}

cso::CsoOptions NestedOptions(const std::string& solver, double lambda) {  // "λ = 0.5", "≈ 0.618"
  cso::CsoOptions o;
  o.solver = solver;
  o.lambda = lambda;
  o.step0 = 5.0;
  o.delta = 0.1;
  o.start.omega_b = 1.0;
  o.max_iterations = 100;
  return o;
}

class Cso : public ::testing::TestWithParam<std::string> {};

TEST_P(Cso, TrueModelAtOptimumMassReproducesTable51) {
  const cso::CsoResult r = cso::OptimizeIntegrated(TrueFamily(), TrueModelOptions(GetParam()));
  ASSERT_EQ(r.status, cso::CsoStatus::kOk) << r.BriefReport();
  EXPECT_EQ(r.solver, GetParam());
  EXPECT_DOUBLE_EQ(r.x.p, 0.8944);
  ExpectDesign(r, kTrueColumn);
  ExpectMargins(r.check, kTrueColumn);
  ExpectRechecked(TrueFamily(), r);
  EXPECT_EQ(r.starts, 15);
  std::printf("true model: %s\n", r.BriefReport().c_str());
}

TEST_P(Cso, TrueModelWithFreeMassFindsTheAPrioriOptimum) {
  // Eq. (2-15): the flexible mode sqrt(2k/m) of eq. (2-12) peaks at m_opt = 0.894 (exactly
  // 1 − (1 − √0.8) = 0.894427 for eq. (2-14)); ωb* is highest there.
  cso::CsoOptions o = TrueModelOptions(GetParam());
  o.optimize_p = true;
  o.start.p = 0.875;
  const cso::CsoResult r = cso::OptimizeIntegrated(TrueFamily(), o);
  ASSERT_EQ(r.status, cso::CsoStatus::kOk) << r.BriefReport();
  EXPECT_NEAR(r.x.p, 0.8944, 0.005);  // half a unit of the printed third decimal of m_opt = 0.894
  ExpectDesign(r, kTrueColumn);
  EXPECT_GE(r.x.omega_b, 4.1530 * (1 - 1e-4));  // a relaxation of the fixed-mass problem
  ExpectRechecked(TrueFamily(), r);
}

TEST_P(Cso, PdssModelReproducesTable51) {
  cso::CsoOptions o;
  o.solver = GetParam();
  o.starts = 15;
  o.start.omega_b = 4.2;
  o.max_iterations = 1000;
  const cso::CsoResult r = cso::OptimizeIntegrated(PdssFamily(), o);
  ASSERT_EQ(r.status, cso::CsoStatus::kOk) << r.BriefReport();
  EXPECT_NEAR(r.x.p, 0.881, kPdssMassTolerance);
  ExpectDesign(r, kPdssColumn);
  ExpectMargins(OnTrueModel(r), kPdssColumn);
  ExpectRechecked(PdssFamily(), r);
}

TEST_P(Cso, IntegratedAgreesWithPdssColumn) {
  const cso::CsoResult r = cso::OptimizeIntegrated(PdssFamily(), IntegratedOptions(GetParam()));
  ASSERT_EQ(r.status, cso::CsoStatus::kOk) << r.BriefReport();
  EXPECT_NEAR(r.x.p, 0.881, kPdssMassTolerance);
  ExpectDesign(r, kPdssColumn);
  ExpectMargins(OnTrueModel(r), kPdssColumn);
  ExpectRechecked(PdssFamily(), r);
  EXPECT_EQ(r.starts, 1);
  std::printf("integrated: %s\n", r.BriefReport().c_str());
}

TEST_P(Cso, NestedBothLambdasAgreeWithPdssColumn) {
  for (double lambda : {0.5, cso::kGoldenLambda}) {
    SCOPED_TRACE(lambda);
    const cso::CsoResult r = cso::OptimizeNested(PdssFamily(), NestedOptions(GetParam(), lambda));
    ASSERT_EQ(r.status, cso::CsoStatus::kOk) << r.BriefReport();
    EXPECT_NEAR(r.x.p, 0.881, kPdssMassTolerance);
    ExpectDesign(r, kPdssColumn);
    ExpectMargins(OnTrueModel(r), kPdssColumn);
    ExpectRechecked(PdssFamily(), r);
    EXPECT_EQ(r.history.size(), (size_t)r.line_iterations);
    // Figure 5-4: the result is the last feasible bandwidth of the history, and every
    // infeasible bandwidth examined lies above it.
    double last_feasible = 0.0;
    for (const auto& h : r.history)
      if (h.feasible) last_feasible = std::max(last_feasible, h.omega_b);
    EXPECT_DOUBLE_EQ(r.x.omega_b, last_feasible);
    for (const auto& h : r.history)
      if (!h.feasible) EXPECT_GT(h.omega_b, r.x.omega_b);
    if (lambda == 0.5) {
      // s(0) = 5 from ωb(0) = 1 visits 1, 6, 3.5, (6), 4.75, 4.125, (4.75), 4.4375, 4.28125 and
      // ends at 4.203125 after the step 0.078 < δ: Table 5-1's λ = 0.5 column, 4.2031.
      EXPECT_DOUBLE_EQ(r.x.omega_b, 4.203125);
      EXPECT_EQ(r.line_iterations, 10);
    }
    std::printf("nested lambda %.3f: %s\n", lambda, r.BriefReport().c_str());
  }
}

TEST_P(Cso, ProgressAndCancel) {
  int calls = 0;
  cso::CsoOptions o = IntegratedOptions(GetParam());
  o.progress = [&calls](const optim::Progress&) { return ++calls < 3; };
  const cso::CsoResult r = cso::OptimizeIntegrated(PdssFamily(), o);
  EXPECT_EQ(r.status, cso::CsoStatus::kCancelled) << r.BriefReport();
  EXPECT_EQ(calls, 3);
  calls = 0;
  cso::CsoOptions n = NestedOptions(GetParam(), 0.5);
  n.progress = [&calls](const optim::Progress&) { return ++calls < 5; };
  EXPECT_EQ(cso::OptimizeNested(PdssFamily(), n).status, cso::CsoStatus::kCancelled);
  EXPECT_EQ(calls, 5);
}

TEST_P(Cso, InfeasibleSpecificationIsAStatus) {
  // A bandwidth floor far above what the lead/roll-off controller reaches on this plant
  // (ωb* ≈ 4.2): no feasible design; a status and a message naming the bound, no exception.
  cso::CsoOptions o = IntegratedOptions(GetParam());
  o.omega_b = {40.0, 100.0};
  o.start.omega_b = 50.0;
  const cso::CsoResult r = cso::OptimizeIntegrated(PdssFamily(), o);
  EXPECT_EQ(r.status, cso::CsoStatus::kInfeasible) << r.BriefReport();
  EXPECT_NE(r.message.find("bounds.omega_b"), std::string::npos) << r.message;
  EXPECT_FALSE(r.check.evaluated);
  cso::CsoOptions n = NestedOptions(GetParam(), 0.5);
  n.start.omega_b = 50.0;
  const cso::CsoResult q = cso::OptimizeNested(PdssFamily(), n);
  EXPECT_EQ(q.status, cso::CsoStatus::kInfeasible) << q.BriefReport();
  EXPECT_NE(q.message.find("start.omega_b"), std::string::npos) << q.message;
}

INSTANTIATE_TEST_SUITE_P(Backends, Cso, ::testing::ValuesIn(Backends()), Name);

TEST(CsoFamily, NetworkTrueModelEqualsClosedFormPlant) {
  // The network family (k(m) of eq. (2-14), re-solved at each m) and eq. (3-15) are one plant.
  const lti::StateSpace a = TrueFamily().plant(0.8944), b = lti::TwoMassPlant(0.8944);
  for (double w : {1.0, 10.0, 42.7, 100.0}) {
    const lti::LeadRollOffController C(1.0, 1.0);
    const auto la = lti::MakeOneDofLoop(a, C.ToStateSpace()), lb = lti::MakeOneDofLoop(b, C.ToStateSpace());
    EXPECT_NEAR(lti::SigmaMax(la.L, w), lti::SigmaMax(lb.L, w), 1e-9 * lti::SigmaMax(lb.L, w));
  }
}

// ---- Bad input: a status naming the field, never an exception or a NaN. ----

TEST(CsoInput, InvertedBounds) {
  cso::CsoOptions o;
  o.omega_c = {10.0, 1.0};
  const cso::CsoResult r = cso::OptimizeIntegrated(TrueFamily(), o);
  EXPECT_EQ(r.status, cso::CsoStatus::kInvalidInput);
  EXPECT_EQ(r.message, "bounds.omega_c: expected lower < upper, got [10, 1]");
  o = cso::CsoOptions();
  o.p = {1.4, 0.35};
  EXPECT_EQ(cso::OptimizeNested(TrueFamily(), o).message,
            "bounds.p: expected lower < upper, got [1.4, 0.35]");
}

TEST(CsoInput, NonFiniteSettings) {
  cso::CsoOptions o;
  o.start.omega_b = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(cso::OptimizeIntegrated(TrueFamily(), o).message,
            "start.omega_b: expected a finite number, got nan");
  o = cso::CsoOptions();
  o.kp.upper = std::numeric_limits<double>::infinity();
  EXPECT_EQ(cso::OptimizeIntegrated(TrueFamily(), o).message,
            "bounds.Kp: expected finite bounds, got [0.01, inf]");
  o = cso::CsoOptions();
  o.alpha = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(cso::OptimizeIntegrated(TrueFamily(), o).message,
            "alpha: expected a finite number >= 0, got nan");
  o = cso::CsoOptions();
  o.lambda = 1.0;
  EXPECT_EQ(cso::OptimizeNested(TrueFamily(), o).message, "lambda: expected a number in (0, 1), got 1");
  o = cso::CsoOptions();
  o.start.p = 2.0;
  EXPECT_EQ(cso::OptimizeNested(TrueFamily(), o).message,
            "start.p: expected a value in bounds.p [0.35, 1.4], got 2");
}

TEST(CsoInput, UnknownParameterNamesTheField) {
  try {
    cso::TrueModelFamily(Model(), "mass");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "parameter");
  }
}

TEST(CsoInput, StudySettingsNameTheJsonPath) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kTwoMass));
  for (auto& s : doc["studies"])
    if (s["type"] == "cso") s["settings"]["bounds"]["omega_b"] = {5, 1};
  try {
    ew::ParseProject(doc.dump(), "two_mass.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("settings.bounds.omega_b"), std::string::npos) << e.what();
  }
  doc = io::Json::parse(io::ReadTextFile(kTwoMass));
  for (auto& s : doc["studies"])
    if (s["type"] == "cso") s["settings"]["nested"]["delta"] = 10;  // above step0 = 5
  try {
    ew::ParseProject(doc.dump(), "two_mass.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("settings.nested.delta: expected a positive number below "
                                         "step0 = 5, got 10"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ew
