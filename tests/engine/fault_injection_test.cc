// Fault injection into the numerics (core/fault_injection.h; docs/reliability.md): every example
// study of thesis A (modal, bode, pdss, cso, loop analysis, optimization, modal sweep, pareto; the
// block with a hole on a 21 × 41 mesh so that each run takes well under a second) runs once
// without a fault, counting the calls of each hook, and then once per fault whose hook it reaches,
// armed from the first call on, and (but for the block) once more with the fault at the middle
// call only. Each run from the first call on must end with status `error` and a message naming the
// failure, or status ok with every number finite and the failure said in its log (a documented
// partial result: a multi-start that lost some starts, an H-infinity value kept as a lower bound);
// never a crash, a NaN in a quantity or a table, or a hang (ctest's timeout). The test prints one
// line per run: the table of docs/reliability.md.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "core/fault_injection.h"
#include "io/project.h"
#include "study/backend_needs.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

using fault::Kind;
using fault::Site;

struct Fault {
  Site site;
  Kind kind;
};
const std::vector<Fault> kFaults = {
    {Site::kOptimSolve, Kind::kIterationLimit}, {Site::kOptimSolve, Kind::kNoConvergence},
    {Site::kOptimEval, Kind::kNaN},             {Site::kEigen, Kind::kSingular},
    {Site::kEigen, Kind::kNoConvergence},       {Site::kHinf, Kind::kIterationLimit},
    {Site::kHinf, Kind::kNoConvergence},
};

io::Json Example(const std::string& stem) {
  return io::Json::parse(io::ReadTextFile(ew_test::SourcePath("/assets/examples/" + stem + ".json")));
}

// The examples, made small where they are slow (the faults do not depend on the size).
io::Json SmallTwoMass() {
  io::Json d = Example("two_mass");
  for (auto& s : d["studies"]) {
    io::Json& st = s["settings"];
    if (s["name"] == "pdss") {
      st["orders"] = {1, 2, 3};
      st["validation"]["points"] = 11;
      st["validation"]["frequencies"] = 50;
    }
    if (s["name"] == "cso") {
      st["true_model"]["starts"] = 2;
      st["pdss_model"]["starts"] = 2;
    }
  }
  return d;
}

io::Json SmallBlock() {
  io::Json d = Example("block_with_hole");
  d["model"]["block"]["nx"] = 21;  // 20 × 40 elements: Hy in steps of 5 %
  d["model"]["block"]["ny"] = 41;
  const io::Json samples = {5, 30, 60, 85};
  io::Json keep = io::Json::array();
  for (auto s : d["studies"]) {
    io::Json& st = s["settings"];
    if (st.is_object() && st.contains("mesh")) st["mesh"] = {21, 41};
    const std::string name = s["name"];
    if (name == "modal_sweep") st["hy_step"] = 10;
    if (name == "pareto") {
      st["values"] = {{"from", 5}, {"to", 85}, {"step", 20}};
      st["nested"]["starts"] = 2;
      st["pdss"]["samples"] = samples;
      st["orderings"] = {"shape"};
      st["true_model"]["values"] = {45};
      st["alpha"]["values"] = {0, 0.4};
      st["fixed_controller"] = {{"at", 45}, {"values", {45, 25}}};
    }
    if (name == "cso") {
      st["pdss"]["samples"] = samples;
      st["integrated"]["starts"] = 2;
      st["methods"] = {"integrated", "nested_half"};
    }
    if (name == "pdss_frequency") {
      st["parameters"][0]["values"] = samples;
      st["orders"] = {1, 2, 3};
      st["validation"]["points"] = 9;
      st["validation"]["frequencies"] = 50;
    }
    if (name == "pdss_shape" || name == "pareto_zoom") continue;  // same paths as pdss_frequency, pareto
    s.erase("validation");  // the published references are for the full mesh
    keep.push_back(s);
  }
  d["studies"] = keep;
  return d;
}

struct Outcome {
  StudyStatus status;
  std::string message;
  std::string problem;  // empty: acceptable
  std::string noted;    // the log line that mentions the fault, for an ok result
};

bool Finite(const io::Json& j) {
  if (j.is_number()) return std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object())
    for (const auto& e : j)
      if (!Finite(e)) return false;
  return true;
}

Outcome Check(const StudyResult& r, bool faulted) {
  Outcome o{r.status, r.message, "", ""};
  for (const auto& [k, v] : r.quantities)
    if (!std::isfinite(v)) o.problem = "quantity " + k + " is not finite";
  for (const auto& [name, t] : r.tables)
    for (size_t i = 0; i < t.rows.size(); ++i)
      for (size_t c = 0; c < t.rows[i].size(); ++c)
        if (!Finite(t.rows[i][c]) && o.problem.empty())
          o.problem = "table " + name + " row " + std::to_string(i) + " column " +
                      (c < t.columns.size() ? t.columns[c] : std::to_string(c)) + " is not finite";
  if (r.status == StudyStatus::kError && r.message.empty()) o.problem = "an error without a message";
  if (faulted && r.status == StudyStatus::kOk) {
    // The failure must be said where the user reads the result: the log or a table's cell.
    const std::vector<std::string> words = {"injected fault", "not converged", "iteration limit",
                                            "solver error", "did not converge", "failed"};
    auto says = [&](const std::string& text, const std::string& where) {
      for (const auto& w : words)
        if (o.noted.empty() && text.find(w) != std::string::npos) o.noted = where + text;
    };
    for (const auto& line : r.log) says(line, "log: ");
    for (const auto& [name, t] : r.tables)
      for (const auto& row : t.rows)
        for (const auto& cell : row)
          if (cell.is_string()) says(cell.get<std::string>(), "table " + name + ": ");
    if (o.noted.empty()) o.problem = "ok without a word of the fault in its log or tables";
  }
  if (r.status == StudyStatus::kCancelled) o.problem = "cancelled although nobody cancelled";
  return o;
}

std::string OneLine(std::string s, size_t max = 150) {
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s.size() > max ? s.substr(0, max) + "…" : s;
}

void RunAll(const std::string& example, const io::Json& doc, bool once_in_the_middle = true) {
  const io::Project parsed = ew::ParseProject(doc.dump(), example + ".json");
  for (const auto& study : parsed.studies) {
    // A study that names a backend this build lacks (Ipopt in the WASM build) cannot reach its
    // solver; the engine says so before it runs (study/backend_needs.h, BackendNeeds.*).
    if (const auto missing = FindMissingBackend(study)) {
      std::cout << "| " << example << " / " << study.name << " | (" << missing->backend
                << ": " << missing->reason << ") | skipped |\n";
      continue;
    }
    // A fresh project per run: a structural model's modes are computed once per project.
    const io::Project p = ew::ParseProject(doc.dump(), example + ".json");
    // Baseline: count the hooks this study reaches (armed with no fault).
    fault::Arm(Site::kCount, Kind::kNone);
    const StudyResult base = RunStudy(p, study, {});
    long calls[static_cast<int>(Site::kCount)];
    for (int s = 0; s < static_cast<int>(Site::kCount); ++s) calls[s] = fault::Calls(Site(s));
    fault::Disarm();
    const Outcome b = Check(base, false);
    EXPECT_EQ(base.status, StudyStatus::kOk) << example << "/" << study.name << ": " << base.message;
    EXPECT_EQ(b.problem, "") << example << "/" << study.name;
    for (const Fault& f : kFaults) {
      const long reached = calls[static_cast<int>(f.site)];
      std::string row = "| " + example + " / " + study.name + " (" + study.type + ") | " +
                        fault::ToString(f.site) + ": " + fault::ToString(f.kind) + " | ";
      if (reached == 0) {
        std::cout << row << "not reached | |\n";
        continue;
      }
      const io::Project fresh = ew::ParseProject(doc.dump(), example + ".json");
      fault::Arm(f.site, f.kind, 0);
      const StudyResult r = RunStudy(fresh, study, {});
      const long injected = fault::Injected();
      fault::Disarm();
      const Outcome o = Check(r, true);
      std::cout << row << ToString(r.status) << " (" << injected << " of " << reached
                << " calls faulted) | "
                << OneLine(r.status == StudyStatus::kOk ? o.noted : r.message) << " |\n";
      EXPECT_EQ(o.problem, "") << example << "/" << study.name << " with "
                               << fault::ToString(f.site) << ": " << fault::ToString(f.kind)
                               << " -> " << ToString(r.status) << ": " << r.message;
      if (!once_in_the_middle || reached < 2) continue;
      // The same fault once, at the middle call: the study may recover (a multi-start loses
      // one start) and then need not say so, but it must still end with finite numbers, or in
      // error with a message.
      const io::Project again = ew::ParseProject(doc.dump(), example + ".json");
      fault::Arm(f.site, f.kind, reached / 2, 1);
      const StudyResult m = RunStudy(again, study, {});
      fault::Disarm();
      Outcome om = Check(m, false);
      std::cout << "| " << example << " / " << study.name << " (" << study.type << ") | "
                << fault::ToString(f.site) << ": " << fault::ToString(f.kind) << ", once at call "
                << reached / 2 << " | " << ToString(m.status) << " | "
                << OneLine(m.status == StudyStatus::kOk ? "" : m.message) << " |\n";
      EXPECT_EQ(om.problem, "") << example << "/" << study.name << " with one "
                                << fault::ToString(f.kind) << " at call " << reached / 2;
      EXPECT_NE(m.status, StudyStatus::kCancelled);
    }
  }
}

TEST(FaultInjection, HooksAreInertUntilArmed) {
  fault::Disarm();
  EXPECT_EQ(fault::At(Site::kOptimSolve), Kind::kNone);
  fault::Arm(Site::kEigen, Kind::kSingular, 2, 1);  // the third call only
  EXPECT_EQ(fault::At(Site::kOptimSolve), Kind::kNone);
  EXPECT_EQ(fault::At(Site::kEigen), Kind::kNone);
  EXPECT_EQ(fault::At(Site::kEigen), Kind::kNone);
  EXPECT_EQ(fault::At(Site::kEigen), Kind::kSingular);
  EXPECT_EQ(fault::At(Site::kEigen), Kind::kNone);
  EXPECT_EQ(fault::Calls(Site::kEigen), 4);
  EXPECT_EQ(fault::Injected(), 1);
  fault::Disarm();
  EXPECT_EQ(fault::At(Site::kEigen), Kind::kNone);
}

TEST(FaultInjection, StatespaceBode) { RunAll("statespace_bode", Example("statespace_bode")); }
TEST(FaultInjection, TwoMassLoop) { RunAll("two_mass_loop", Example("two_mass_loop")); }
TEST(FaultInjection, OptimizationReference) {
  RunAll("optimization_reference", Example("optimization_reference"));
}
TEST(FaultInjection, TwoMass) { RunAll("two_mass", SmallTwoMass()); }
// The block only from the first call on (each of its runs takes a second or more).
TEST(FaultInjection, BlockWithHole) { RunAll("block_with_hole", SmallBlock(), false); }

}  // namespace
}  // namespace ew
