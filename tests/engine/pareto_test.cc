// Pareto fronts of bandwidth against mass (engine/cso/pareto.h) on the block with a hole of thesis
// A chapter 6: the PDSS model (mo = 3, 4 modes ordered by shape, samples Hy = 5, 32, 59, 85 % of
// the full 201 × 401 mesh) and nested optimization at each Hy with §6-5's settings and the bounds
// of eq. (6-2). Tolerances are issue 6's: Hy* in 35–36 %, m* 620–624 kg, ωb* 1905–1928 rad/s
// within 3 % (Table 6-4); bottom sensor m* ≈ 737 kg (Hy 5 %), ωb ≈ 1632 rad/s within 3 %
// (Table 6-6). The fronts use a 5 % grid plus 1 % steps where the optimum and the switches are
// (the example studies run every 1 %). Also: α sweeps and contour minima on hand-made fronts,
// mode switches of a synthetic modal family, bad input, failures and cancel.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cso/pareto.h"
#include "cso/plant_family.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

cso::PlantFamily BlockPdss(const std::string& file) {
  const io::Project project = ew::LoadProjectFile(kExamples + file);
  cso::PdssFamilyOptions po;
  po.samples = {5, 32, 59, 85};
  po.order = 3;
  po.local.modes = 4;
  po.local.order = pdss::ModeOrder::kShape;
  po.local.scaling = pdss::ModeScaling::kMass;
  po.fit.underdetermined = pdss::Underdetermined::kMinimumNormScaled;
  po.threads = 2;
  return cso::PdssModelFamily(*project.model.structure, "Hy_percent", po);
}

// §6-5: λ = 0.5, δ = 1 rad/s, ωb(0) = 600 rad/s, s(0) = 200 rad/s; eq. (6-2).
cso::ParetoOptions BlockOptions(std::vector<double> values) {
  cso::ParetoOptions o;
  o.values = std::move(values);
  o.cso.p = {5, 85};
  o.cso.kp = {1e8, 1e10};
  o.cso.omega_c = {2e3, 5e3};
  o.cso.omega_b = {5e2, 5e3};
  o.cso.start = {5, 1e9, 3e3, 600};
  o.cso.step0 = 200;
  o.cso.delta = 1;
  o.cso.lambda = 0.5;
  o.cso.starts = 10;
  o.cso.w_min = 10;
  o.cso.w_max = 1e6;
  o.cso.solver = "NLopt SLSQP";
  o.cso.max_iterations = 100;
  o.threads = 2;
  return o;
}

std::vector<double> Grid(std::set<double> extra) {
  for (double v = 5; v <= 85; v += 5) extra.insert(v);
  return {extra.begin(), extra.end()};
}

const cso::ParetoPoint* At(const cso::ParetoFront& f, double p) {
  for (const auto& pt : f.points)
    if (pt.p == p) return &pt;
  return nullptr;
}

constexpr double kWbBar = 5e3, kMBar = 756.0 * (1 - 0.5 * 0.05);  // eq. (2-4): ω̄b, m̄ = m(5 %)

TEST(ParetoBlock, TopRightSensorReproducesTable64AndFigure66) {
  const cso::PlantFamily pdss = BlockPdss("block_with_hole.json");
  const cso::ParetoFront f = cso::ComputeParetoFront(pdss, BlockOptions(Grid({33, 34, 35, 36, 37, 38, 69, 70, 71})));
  ASSERT_TRUE(f.ok()) << f.message;
  EXPECT_EQ(f.failed, 0);
  for (const auto& pt : f.points) {
    ASSERT_TRUE(pt.ok()) << pt.p << ": " << pt.result.message;
    // Every point re-checked with the exact norm and the closed-loop poles.
    EXPECT_TRUE(pt.result.check.stable);
    EXPECT_LE(pt.result.check.hinf_norm, 1.0 + 1e-12);
    EXPECT_NEAR(pt.mass, 756.0 * (1 - 0.5 * pt.p / 100), 1e-9);
  }
  ASSERT_GE(f.best, 0);
  const cso::ParetoPoint& b = f.points[f.best];
  EXPECT_GE(b.p, 35.0);
  EXPECT_LE(b.p, 36.0);
  EXPECT_GE(b.mass, 620.0 - 0.5);
  EXPECT_LE(b.mass, 624.0 + 0.5);
  EXPECT_GE(b.result.x.omega_b, 1905 * 0.97);
  EXPECT_LE(b.result.x.omega_b, 1928 * 1.03);
  EXPECT_NEAR(b.result.check.pm_deg, 43.0, 0.5);
  // The optimum is a sharp peak at the mode switch (figure 6-6): below 60 % of it one step
  // before the switch, below 80 % five steps after.
  EXPECT_LT(At(f, 34)->result.x.omega_b, 0.6 * b.result.x.omega_b);
  EXPECT_LT(At(f, 40)->result.x.omega_b, 0.8 * b.result.x.omega_b);

  // The 2 <-> 3 switches of the shape-ordered model between the 1 % steps of §6-3's switches.
  std::vector<double> all;
  for (double v = 5; v <= 85; v += 1) all.push_back(v);
  const std::vector<cso::ModeSwitch> sw = cso::ModeSwitches(pdss, all);
  ASSERT_EQ(sw.size(), 2u);
  for (const auto& s : sw) {
    EXPECT_EQ(s.slot_a, 1);
    EXPECT_EQ(s.slot_b, 2);
    EXPECT_EQ(s.p_after - s.p_before, 1.0);
  }
  EXPECT_GE(sw[0].p_before, 34.0);
  EXPECT_LE(sw[0].p_after, 36.0);
  EXPECT_GE(sw[1].p_before, 69.0);
  EXPECT_LE(sw[1].p_after, 71.0);

  // Figure 6-7: two optima, 623 kg (Hy 35 %) and 435 kg (Hy 85 %).
  const auto a = cso::AlphaSweep(f, {0.0, 0.4, 100.0}, kWbBar, kMBar);
  EXPECT_NEAR(f.points[a[1].index].mass, 623.0, 2.0);
  EXPECT_NEAR(f.points[a[2].index].mass, 435.0, 1.0);

  // §6-7, figure 6-15: the optimum of Hy = 40 % (the thesis: Kp = 1.83e9, ωc = 3570 rad/s) on
  // Hy = 30 %: the constraint is violated.
  const cso::DesignPoint c40 = At(f, 40)->result.x;
  EXPECT_NEAR(c40.kp, 1.83e9, 0.1 * 1.83e9);
  EXPECT_NEAR(c40.omega_c, 3570, 0.03 * 3570);
  cso::DesignPoint c30 = c40;
  c30.p = 30;
  EXPECT_LE(cso::CheckDesign(pdss, c40).hinf_norm, 1.0 + 1e-12);
  EXPECT_GT(cso::CheckDesign(pdss, c30).hinf_norm, 1.0);
}

TEST(ParetoBlock, TopRightOptimumIsConfirmedOnTheTrueModelAt36Percent) {
  // FINDINGS.md: at exactly 35 % modes 2 and 3 are nearly degenerate on the true model; 36 % is
  // the value to confirm on (Table 6-4's nested columns: 1905 rad/s).
  const io::Project project = ew::LoadProjectFile(kExamples + "block_with_hole.json");
  const cso::PlantFamily truth = cso::TrueModelFamily(*project.model.structure, "Hy_percent");
  const cso::ParetoFront f = cso::ComputeParetoFront(truth, BlockOptions({36}));
  ASSERT_TRUE(f.ok()) << f.message;
  EXPECT_NEAR(f.points[0].result.x.omega_b, 1905, 0.03 * 1905);
  EXPECT_NEAR(f.points[0].result.x.omega_c, 4230, 0.03 * 4230);
}

TEST(ParetoBlock, BottomSensorReproducesTable66AndFigure612) {
  const cso::PlantFamily pdss = BlockPdss("block_with_hole_bottom_sensor.json");
  const cso::ParetoFront f = cso::ComputeParetoFront(pdss, BlockOptions(Grid({6, 68, 69, 70, 71})));
  ASSERT_TRUE(f.ok()) << f.message;
  EXPECT_EQ(f.failed, 0);
  const cso::ParetoPoint& b = f.points[f.best];
  EXPECT_EQ(b.p, 5.0);  // α = 0: the full block
  EXPECT_NEAR(b.mass, 737.0, 1.0);
  EXPECT_NEAR(b.result.x.omega_b, 1632, 0.03 * 1632);
  // Table 6-6, α = 4: m* = 491 kg (Hy 70 %), ωb* = 1328 rad/s.
  const auto a = cso::AlphaSweep(f, {4.0, 0.4}, kWbBar, kMBar);
  EXPECT_EQ(f.points[a[0].index].p, 70.0);
  EXPECT_NEAR(f.points[a[0].index].result.x.omega_b, 1328, 0.03 * 1328);
  // §6-6: figure 6-11 gives 623 kg at α = 0.4 ...
  EXPECT_NEAR(f.points[a[1].index].mass, 623.0, 2.0);
  // ... and figure 6-12: the full block's contour is within 1 % of the optimum's, which is why
  // the integrated run of Table 6-6 stopped elsewhere.
  const auto minima = cso::ObjectiveLocalMinima(f, 0.4, kWbBar, kMBar);
  ASSERT_GE(minima.size(), 2u);
  EXPECT_NEAR(f.points[minima[0].index].mass, 623.7, 0.5);
  EXPECT_NEAR(f.points[minima[1].index].mass, 737.1, 0.5);
  EXPECT_LT(minima[1].objective - minima[0].objective, 0.01 * minima[0].objective);
}

// A front by hand: ωb* and m at four values.
cso::ParetoFront HandFront() {
  cso::ParetoFront f;
  const double m[] = {700, 600, 500, 400}, wb[] = {1000, 1500, 1000, 900};
  for (int k = 0; k < 4; ++k) {
    cso::ParetoPoint pt;
    pt.p = k;
    pt.mass = m[k];
    pt.result.status = cso::CsoStatus::kOk;
    pt.result.x.omega_b = wb[k];
    pt.result.check.evaluated = pt.result.check.stable = true;
    pt.result.check.hinf_norm = 1.0;
    f.points.push_back(pt);
  }
  f.status = cso::CsoStatus::kOk;
  f.best = 1;
  return f;
}

TEST(ParetoReadOff, AlphaSweepMinimizesEquation24OverTheFront) {
  const cso::ParetoFront f = HandFront();
  // obj(α) = 1000/ωb + α m/1000: the points give 1 + 0.7α, 0.667 + 0.6α, 1 + 0.5α, 1.111 + 0.4α;
  // point 1 wins until α = 2.22 (where point 3 takes over), point 2 never wins.
  const auto a = cso::AlphaSweep(f, {0.0, 1.0, 2.0, 3.0}, 1000, 1000);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0].index, 1);
  EXPECT_NEAR(a[0].objective, 1000.0 / 1500, 1e-15);
  EXPECT_EQ(a[1].index, 1);
  EXPECT_EQ(a[2].index, 1);
  EXPECT_EQ(a[3].index, 3);
  EXPECT_NEAR(a[3].objective, 1000.0 / 900 + 1.2, 1e-14);
  // A failed point is never chosen.
  cso::ParetoFront g = f;
  g.points[1].result.status = cso::CsoStatus::kInfeasible;
  EXPECT_EQ(cso::AlphaSweep(g, {0.0}, 1000, 1000)[0].index, 0);
}

TEST(ParetoReadOff, ContourMinimaAreTheLocalMinimaOfTheObjective) {
  cso::ParetoFront f = HandFront();
  // α = 0: obj = 1, 0.667, 1, 1.111 -> one minimum (point 1).
  auto m = cso::ObjectiveLocalMinima(f, 0.0, 1000, 1000);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].index, 1);
  // α = 2: obj = 2.4, 1.867, 2.0, 1.911 -> minima at points 1 and 3, point 1 first.
  m = cso::ObjectiveLocalMinima(f, 2.0, 1000, 1000);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].index, 1);
  EXPECT_EQ(m[1].index, 3);
  EXPECT_NEAR(m[1].objective, 1000.0 / 900 + 0.8, 1e-14);
}

// A modal plant (eq. (3-4)) whose slot frequencies are ω1 = 10 + p and ω2 = 20 − p: they cross at
// p = 5.
cso::PlantFamily CrossingFamily() {
  cso::PlantFamily f;
  f.name = "crossing";
  f.parameter = "p";
  f.plant = [](double p) {
    lti::StateSpace g;
    const double w1 = 10 + p, w2 = 20 - p;
    g.A = Eigen::MatrixXd::Zero(4, 4);
    g.A.topRightCorner(2, 2).setIdentity();
    g.A(2, 0) = -w1 * w1;
    g.A(3, 1) = -w2 * w2;
    g.A(2, 2) = -0.01 * w1;
    g.A(3, 3) = -0.01 * w2;
    g.B = Eigen::MatrixXd::Zero(4, 1);
    g.B(2, 0) = g.B(3, 0) = 1;
    g.C = Eigen::MatrixXd::Zero(1, 4);
    g.C(0, 0) = g.C(0, 1) = 1;
    g.D = Eigen::MatrixXd::Zero(1, 1);
    return g;
  };
  return f;
}

TEST(ParetoReadOff, ModeSwitchesAreWhereTwoSlotFrequenciesCross) {
  const auto sw = cso::ModeSwitches(CrossingFamily(), {0, 2, 4, 6, 8});
  ASSERT_EQ(sw.size(), 1u);
  EXPECT_EQ(sw[0].p_before, 4);
  EXPECT_EQ(sw[0].p_after, 6);
  EXPECT_EQ(sw[0].slot_a, 0);
  EXPECT_EQ(sw[0].slot_b, 1);
  EXPECT_TRUE(cso::ModeSwitches(CrossingFamily(), {0, 1, 2}).empty());
}

TEST(ParetoInput, BadOptionsAreAnInvalidInputStatusNamingTheField) {
  const cso::PlantFamily f = CrossingFamily();
  cso::ParetoOptions o;
  o.cso.p = {0, 10};
  cso::ParetoFront r = cso::ComputeParetoFront(f, o);
  EXPECT_EQ(r.status, cso::CsoStatus::kInvalidInput);
  EXPECT_NE(r.message.find("values"), std::string::npos) << r.message;
  o.values = {1, 20};
  r = cso::ComputeParetoFront(f, o);
  EXPECT_EQ(r.status, cso::CsoStatus::kInvalidInput);
  EXPECT_NE(r.message.find("values[1]"), std::string::npos) << r.message;
  o.values = {1, std::nan("")};
  EXPECT_NE(cso::ComputeParetoFront(f, o).message.find("finite"), std::string::npos);
  o.values = {1};
  o.threads = 0;
  EXPECT_NE(cso::ComputeParetoFront(f, o).message.find("threads"), std::string::npos);
  o.threads = 1;
  o.cso.kp = {5, 1};
  EXPECT_NE(cso::ComputeParetoFront(f, o).message.find("bounds.Kp"), std::string::npos);
}

TEST(ParetoInput, APlantThatThrowsFailsItsPointOnlyAndCancelStops) {
  // The 2-mass true model at m = 0.8944 (Table 5-1), and a value where the family throws.
  const io::Project project = ew::LoadProjectFile(kExamples + "two_mass.json");
  const cso::PlantFamily truth = cso::TrueModelFamily(*project.model.structure, "m");
  cso::PlantFamily f = truth;
  f.plant = [truth](double m) {
    if (m > 1.0) throw std::runtime_error("no model here");
    return truth.plant(m);
  };
  cso::ParetoOptions o;
  o.values = {0.8944, 1.2};
  o.cso.start = {0.8944, 4.3146, 3.0, 4.1};
  o.cso.step0 = 0.2;
  o.cso.delta = 0.01;
  o.cso.solver = "NLopt SLSQP";
  o.threads = 2;
  const cso::ParetoFront r = cso::ComputeParetoFront(f, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(r.best, 0);
  EXPECT_NEAR(r.points[0].result.x.omega_b, 4.1530, 0.01 * 4.1530);
  EXPECT_EQ(r.points[1].result.status, cso::CsoStatus::kSolverError);
  EXPECT_NE(r.points[1].result.message.find("no model here"), std::string::npos);

  cso::ParetoOptions c = o;
  c.values = {0.6, 0.7, 0.8, 0.9};
  c.threads = 1;
  c.progress = [](size_t done, size_t, const cso::ParetoPoint&) { return done < 1; };
  const cso::ParetoFront rc = cso::ComputeParetoFront(truth, c);
  EXPECT_EQ(rc.status, cso::CsoStatus::kCancelled) << rc.message;
}

std::string SettingsError(const std::string& settings) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kExamples + "block_with_hole.json"));
  doc["studies"] = io::Json::array({{{"name", "p"}, {"type", "pareto"}, {"settings", io::Json::parse(settings)}}});
  try {
    ew::ParseProject(doc.dump(), "block");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParetoStudy, SettingsErrorsNameTheField) {
  EXPECT_NE(SettingsError(R"({"values": [5, 90]})").find("values[1]"), std::string::npos);
  EXPECT_NE(SettingsError(R"({"values": [5, 35.3]})").find("values"), std::string::npos);  // off the mesh
  EXPECT_NE(SettingsError(R"({"values": {"from": 5, "to": 85, "step": 0}})").find("step"), std::string::npos);
  EXPECT_NE(SettingsError(R"({"orderings": ["shape", "shape"]})").find("orderings[1]"), std::string::npos);
  EXPECT_NE(SettingsError(R"({"fixed_controller": {"omega_c": 3570, "omega_b": 1400, "values": [40]}})")
                .find("fixed_controller.Kp"), std::string::npos);
  EXPECT_NE(SettingsError(R"({"bounds": {"Kp": [1e10, 1e8]}})").find("bounds.Kp"), std::string::npos);
  EXPECT_NE(SettingsError(R"({"alpha": {"values": [-1]}})").find("alpha.values[0]"), std::string::npos);
  EXPECT_NE(SettingsError(R"({"method": "random"})").find("method"), std::string::npos);
  EXPECT_NE(SettingsError(R"({"speed": 1})").find("speed"), std::string::npos);
  EXPECT_EQ(SettingsError(R"({"values": [5, 35.5], "mesh": [201, 401]})"), "");
}

}  // namespace
}  // namespace ew
