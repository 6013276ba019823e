// The frequency_assignment study (thesis B ch. 4) on its three example projects, run through the
// study runner (RunStudy): the quantities and tables, each table consistent with the
// others (the final eigenvalues are those of the M, K tables, the errors those of the columns,
// the modifications within their bounds), and the thesis's property per system. Bad input
// (targets that reorder the spectrum, a parameter without a topology, bounds that exclude the
// start) is refused when the project is read, naming the field and the reason.
// Each example runs its full T_f in about 1-2 s natively (bench/spillover_cross.cc times it).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "assign/direct_update.h"
#include "core/input_error.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string ExamplePath(const std::string& stem) { return ew_test::SourcePath("/assets/examples/" + stem + ".json"); }

io::Json Example(const std::string& stem) { return io::Json::parse(io::ReadTextFile(ExamplePath(stem))); }

const StudyResult& RunExample(const std::string& stem) {
  static std::map<std::string, StudyResult> cache;
  auto it = cache.find(stem);
  if (it == cache.end()) {
    const io::Project p = LoadProjectFile(ExamplePath(stem));
    const StudySpec* s = p.FindStudy("spillover");
    EXPECT_NE(s, nullptr);
    it = cache.emplace(stem, RunStudy(p, *s, {})).first;
  }
  return it->second;
}

double Q(const StudyResult& r, const std::string& name) {
  const double* v = r.Find(name);
  EXPECT_NE(v, nullptr) << name;
  return v ? *v : std::nan("");
}

MatrixXd FromTable(const Table& t) {
  MatrixXd A(static_cast<long>(t.rows.size()), static_cast<long>(t.rows.empty() ? 0 : t.rows[0].size()));
  for (long i = 0; i < A.rows(); ++i)
    for (long j = 0; j < A.cols(); ++j) A(i, j) = t.rows[i][j].get<double>();
  return A;
}

long Column(const Table& t, const std::string& name) {
  for (size_t j = 0; j < t.columns.size(); ++j)
    if (t.columns[j] == name) return static_cast<long>(j);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

double Bound(const io::Json& v) {
  if (v.is_number()) return v.get<double>();
  return v.get<std::string>() == "+inf" ? INFINITY : -INFINITY;
}

// The quantities and tables, and their consistency; returns the number of dofs.
long ExpectConsistentResult(const StudyResult& r, long dofs, size_t parameters) {
  EXPECT_EQ(r.status, StudyStatus::kOk) << r.message;
  for (const char* q : {"rel_error_assigned_max", "rel_error_others_max", "direct_rel_error_max", "flow_time",
                        "distance_final"})
    EXPECT_TRUE(std::isfinite(Q(r, q))) << q;
  const Table* ev = r.FindTable("eigenvalues");
  const Table* pt = r.FindTable("parameters");
  const Table* Mt = r.FindTable("M");
  const Table* Kt = r.FindTable("K");
  EXPECT_TRUE(ev && pt && Mt && Kt);
  if (!ev || !pt || !Mt || !Kt) return 0;
  // M, K: full symmetric matrices of the model's size; their eigenvalues are the "final" column.
  const MatrixXd M = FromTable(*Mt), K = FromTable(*Kt);
  EXPECT_EQ(M.rows(), dofs);
  EXPECT_EQ(M.cols(), dofs);
  EXPECT_EQ(K.rows(), dofs);
  EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  EXPECT_EQ(static_cast<long>(ev->rows.size()), dofs);
  const VectorXd lambda = assign::PencilEigenvalues(M, K);
  const long cw = Column(*ev, "wanted"), co = Column(*ev, "original"), cd = Column(*ev, "direct"),
             cf = Column(*ev, "final"), cef = Column(*ev, "error_final_%"), ced = Column(*ev, "error_direct_%");
  double ea = 0, eo = 0, ed = 0;
  for (long i = 0; i < dofs; ++i) {
    const auto& row = ev->rows[i];
    const double wanted = row[cw].get<double>(), fin = row[cf].get<double>();
    EXPECT_NEAR(fin / lambda[i], 1.0, 1e-12) << "mode " << i + 1;
    EXPECT_NEAR(row[cef].get<double>(), 100 * std::abs(fin - wanted) / wanted, 1e-9) << "mode " << i + 1;
    EXPECT_DOUBLE_EQ(row[co].get<double>(), Q(r, "lambda_original_" + std::to_string(i + 1)));
    EXPECT_DOUBLE_EQ(row[cd].get<double>(), Q(r, "lambda_direct_" + std::to_string(i + 1)));
    const bool assigned = row[0].get<std::string>().find("(assigned)") != std::string::npos;
    if (!assigned) EXPECT_DOUBLE_EQ(wanted, row[co].get<double>()) << "others keep their original value";
    (assigned ? ea : eo) = std::max(assigned ? ea : eo, row[cef].get<double>());
    ed = std::max(ed, row[ced].get<double>());
  }
  EXPECT_DOUBLE_EQ(ea, Q(r, "rel_error_assigned_max"));
  EXPECT_DOUBLE_EQ(eo, Q(r, "rel_error_others_max"));
  EXPECT_DOUBLE_EQ(ed, Q(r, "direct_rel_error_max"));
  // parameters: original, modification within [lower, upper], "active" where a bound is reached.
  EXPECT_EQ(pt->rows.size(), parameters);
  const long cm = Column(*pt, "modification"), cl = Column(*pt, "lower"), cu = Column(*pt, "upper"),
             ca = Column(*pt, "active");
  for (const auto& row : pt->rows) {
    const std::string name = row[0].get<std::string>();
    const double v = row[cm].get<double>(), lo = Bound(row[cl]), hi = Bound(row[cu]);
    const double scale = std::max({1.0, std::abs(lo), std::isfinite(hi) ? std::abs(hi) : 0.0});
    EXPECT_GE(v, lo - 1e-9 * scale) << name;
    EXPECT_LE(v, hi + 1e-9 * scale) << name;
    EXPECT_DOUBLE_EQ(v, Q(r, "modification_" + name));
    if (row[ca].get<std::string>() == "yes")
      EXPECT_TRUE(std::abs(v - lo) <= 1e-8 * scale || std::abs(v - hi) <= 1e-8 * scale) << name << " active at " << v;
  }
  EXPECT_LE(Q(r, "distance_final"), Q(r, "distance_initial"));
  EXPECT_LE(Q(r, "distance_rise_max"), 1e-9);  // F(P(t)) non-increasing
  EXPECT_LT(Q(r, "isospectral_error_max"), 1e-8);
  for (const char* f : {"flow_distance", "flow_eigenvalues", "eigenvalue_comparison"})
    EXPECT_NE(r.FindFigure(f), nullptr) << f;
  return dofs;
}

TEST(SpilloverStudy, CantileverThroughTheStudyRunner) {
  const StudyResult& r = RunExample("spillover_cantilever");
  ExpectConsistentResult(r, 6, 6);
  EXPECT_LT(Q(r, "direct_rel_error_max"), 1e-8);   // percent: (Ms, Ks) has exactly the targets
  EXPECT_DOUBLE_EQ(Q(r, "flow_time"), 100.0);      // T_f of §4.3.1, not converged before
  EXPECT_EQ(Q(r, "flow_stopped_by_gradient"), 0.0);
  EXPECT_LT(Q(r, "rel_error_assigned_max"), 5.0);  // 4.33 % (Table 4.2: 7.77 %, see the note)
  EXPECT_LT(Q(r, "rel_error_others_max"), 5.0);    // 4.35 % (Table 4.2: 2.24 %, see the note)
  EXPECT_NEAR(Q(r, "modification_rhoA_1"), 0.0, 1e-9);  // Table 4.1's active set
  EXPECT_NEAR(Q(r, "modification_rhoA_2"), 0.0, 1e-9);
}

TEST(SpilloverStudy, Lumped10AssignsTwoEigenvaluesWithoutSpillOver) {
  const StudyResult& r = RunExample("spillover_lumped10");
  ExpectConsistentResult(r, 10, 35);
  EXPECT_NEAR(Q(r, "lambda_direct_1") / 9012.0, 1.0, 1e-10);  // μ1, μ2 of §4.3.2
  EXPECT_NEAR(Q(r, "lambda_direct_2") / 12118.0, 1.0, 1e-10);
  EXPECT_LT(Q(r, "direct_rel_error_max"), 1e-8);
  // Table 4.4's (M, K) column: both assigned and no spill-over to its 4 printed decimals (percent).
  EXPECT_LT(Q(r, "rel_error_assigned_max"), 5e-5);
  EXPECT_LT(Q(r, "rel_error_others_max"), 5e-5);
  EXPECT_LT(Q(r, "distance_final"), 1e-10);  // the flow reaches the feasible space
  EXPECT_LE(Q(r, "flow_time"), 30.0);        // T_f of §4.3.2 (it stops by the gradient test)
  const Table* pt = r.FindTable("parameters");
  ASSERT_NE(pt, nullptr);
  for (const auto& row : pt->rows) EXPECT_EQ(row.back(), "no") << row[0];  // within the bounds, none active
}

TEST(SpilloverStudy, Feeder13KeepsSpillOverBelowTwoPercent) {
  const StudyResult& r = RunExample("spillover_feeder13");
  ExpectConsistentResult(r, 13, 10);  // m1..m3, k1..k5, rhoA, EJ
  EXPECT_LT(Q(r, "direct_rel_error_max"), 1e-6);  // percent; λ1's conditioning, see the note
  EXPECT_LT(Q(r, "rel_error_others_max"), 2.0);   // §4.3.3: "less than 2 %"
  EXPECT_LT(Q(r, "rel_error_assigned_max"), 5.78);  // closer than the original 4.72, 5.78 %
  for (const char* p : {"m1", "m2", "m3", "k1", "k2"})  // Table 4.5's active set
    EXPECT_NEAR(Q(r, std::string("modification_") + p), 0.0, 1e-6) << p;
}

std::string LoadError(const io::Json& doc) {
  try {
    ParseProject(doc.dump(), "spillover test");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SpilloverStudy, RefusesTargetsThatReorderTheSpectrum) {
  io::Json d = Example("spillover_lumped10");
  EXPECT_EQ(LoadError(d), "accepted");
  d["studies"][0]["settings"]["assigned"][1]["target"] = 20000.0;  // above λ3 = 14929
  EXPECT_EQ(LoadError(d),
            "studies[0].settings.assigned[1].target: expected a target that keeps mode 2 between its neighbours 9012 "
            "and 14928.9494387 (the spectrum may not be reordered: thesis B §4.2.1 keeps the other eigenpairs), got 20000");
  d = Example("spillover_lumped10");
  d["studies"][0]["settings"]["assigned"][0]["target"] = 13000.0;  // above the second target 12118
  EXPECT_NE(LoadError(d).find("studies[0].settings.assigned[0].target: expected a target that keeps mode 1 between"),
            std::string::npos)
      << LoadError(d);
}

TEST(SpilloverStudy, RefusesAParameterWithoutATopology) {
  io::Json d = Example("spillover_lumped10");
  d["studies"][0]["settings"]["parameters"][3]["model"] = io::Json::array();
  EXPECT_EQ(LoadError(d),
            "studies[0].settings.parameters[3].model: expected the names of one or more of the model's parameter "
            "bases (a topology), got an array of 0 elements");
  d = Example("spillover_lumped10");
  d["studies"][0]["settings"]["parameters"][3].erase("model");
  EXPECT_NE(LoadError(d).find("studies[0].settings.parameters[3]"), std::string::npos) << LoadError(d);
  EXPECT_NE(LoadError(d).find("model"), std::string::npos) << LoadError(d);
  // A model parameter that no mass or spring uses: zero dM and dK.
  d = Example("spillover_lumped10");
  d["model"]["network"]["parameters"].push_back({{"name", "unused"}, {"value", 1.0}});
  d["studies"][0]["settings"]["parameters"].push_back(
      {{"name", "u"}, {"model", {"unused"}}, {"bounds", {-1.0, 1.0}}});
  EXPECT_EQ(LoadError(d),
            "studies[0].settings.parameters[35]: expected a parameter with a topology (a nonzero dM or dK), got zero "
            "matrices");
}

TEST(SpilloverStudy, RefusesBoundsThatExcludeTheStart) {
  io::Json d = Example("spillover_lumped10");
  d["studies"][0]["settings"]["parameters"][12]["bounds"] = {1000.0, nullptr};  // k3 must grow by 1e3 N/m
  EXPECT_EQ(LoadError(d),
            "studies[0].settings.parameters[12].bounds: expected bounds that include the unmodified design "
            "(modification 0), got [1000, inf]");
  d = Example("spillover_cantilever");
  d["studies"][0]["settings"]["parameters"][0]["bounds"] = {-2.0, -1.0};
  EXPECT_EQ(LoadError(d),
            "studies[0].settings.parameters[0].bounds: expected bounds that include the unmodified design "
            "(modification 0), got [-2, -1]");
}

}  // namespace
}  // namespace ew
