// Study "optimization": one reference problem of the optimization layer (engine/optim/
// reference_problems.h) solved by a chosen backend, with live progress and cancel; the
// workbench's check that every backend of the build reaches the published optimum.
#include <algorithm>
#include <cmath>

#include "optim/reference_problems.h"
#include "study/registry.h"

namespace ew {

namespace {

struct OptSettings {
  std::string problem, solver;
  int max_iterations = 0;
};

std::vector<std::string> ProblemNames() {
  std::vector<std::string> n;
  for (const auto& r : optim::fixtures::All()) n.push_back(r.name);
  return n;
}

std::vector<std::string> SolverNames() {
  std::vector<std::string> n = {"auto"};
  for (const auto& b : optim::AllSolvers()) n.push_back(b->name());
  return n;
}

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("problem", SettingKind::kChoice).Choices(ProblemNames()).Default("HS071")
        .Doc("reference problem with a known optimum (engine/optim/reference_problems.h)");
    s.Add("solver", SettingKind::kChoice).Choices(SolverNames()).Default("auto")
        .Doc("backend; auto: the first compiled-in backend that supports the problem");
    s.Add("max_iterations", SettingKind::kInteger).Range(1, 1000000).Default(3000).Doc("iteration limit");
    return s;
  }();
  return schema;
}

OptSettings ReadSettings(const io::JsonReader& s) {
  const StudySettings in(Schema(), s, nullptr);
  OptSettings o;
  o.problem = in.String("problem");
  o.solver = in.String("solver");
  o.max_iterations = (int)in.Integer("max_iterations");
  return o;
}

StudyResult Run(const io::Project&, const StudySpec& spec, const RunControl& control) {
  OptSettings o = ReadSettings(io::JsonReader(spec.settings, spec.path + ".settings"));
  optim::fixtures::Reference ref;
  for (auto& r : optim::fixtures::All())
    if (r.name == o.problem) ref = std::move(r);
  std::unique_ptr<optim::Solver> solver;
  StudyResult r;
  if (o.solver == "auto") {
    std::string why;
    solver = optim::ChooseSolver(ref.problem, &why);
    if (!solver) {
      r.status = StudyStatus::kError;
      r.message = "no backend of this build supports " + ref.name + ": " + why;
      return r;
    }
  } else {
    for (auto& b : optim::AllSolvers())
      if (b->name() == o.solver) solver = std::move(b);
    if (!solver->available()) {
      r.status = StudyStatus::kError;
      r.message = "backend " + o.solver + " is not available in this build";
      return r;
    }
    if (auto sup = solver->Supports(ref.problem); !sup) {
      r.status = StudyStatus::kError;
      r.message = o.solver + " does not support " + ref.name + ": " + sup.explanation;
      return r;
    }
  }
  std::vector<double> its, costs, infeas;
  optim::SolveOptions opts;
  opts.max_iterations = o.max_iterations;
  opts.progress = [&](const optim::Progress& pr) {
    its.push_back(pr.iteration);
    costs.push_back(pr.cost);
    infeas.push_back(pr.infeasibility);
    control.ReportIteration(pr.iteration, pr.cost, pr.infeasibility);
    return !control.Cancelled();
  };
  optim::Result res = solver->Solve(ref.problem, ref.x0, opts);
  r.log.push_back(res.BriefReport());
  r.Set("solved", res.ok() ? 1.0 : 0.0);
  r.Set("iterations", res.iterations);
  r.Set("function_evaluations", res.function_evaluations);
  r.Set("backend_code", res.backend_code);
  if (res.status == optim::SolveStatus::kCancelled) {
    r.status = StudyStatus::kCancelled;
    r.message = "cancelled";
  } else if (ref.expected == optim::SolveStatus::kSolved) {
    if (!res.ok()) {
      r.status = StudyStatus::kError;
      r.message = solver->name() + ": " + optim::ToString(res.status) + " (" + res.backend_message + ")";
    } else {
      r.Set("cost", res.cost);
      r.Set("f_star", ref.f_star);
      r.Set("cost_error", std::fabs(res.cost - ref.f_star));
      r.Set("constraint_violation", res.constraint_violation);
    }
  } else {
    // A problem whose expected outcome is a status (e.g. infeasible): report whether it matched.
    r.Set("expected_status_reported", res.status == ref.expected ? 1.0 : 0.0);
    r.log.push_back(std::string("expected status: ") + optim::ToString(ref.expected) + ", got " + optim::ToString(res.status));
  }
  Table t;
  t.columns = {"variable", "x", "x_star"};
  for (long i = 0; i < res.x.size(); ++i)
    t.rows.push_back({ref.problem.variables()[i].name, res.x[i],
                      i < ref.x_star.size() ? io::Json(ref.x_star[i]) : io::Json("-")});
  r.tables.emplace_back("solution", std::move(t));
  Figure fig;
  fig.name = "convergence";
  fig.title = ref.name + " with " + solver->name() + ": " + optim::ToString(res.status);
  Panel cost;
  cost.y_label = "cost";
  cost.x_unit = AxisUnit::kInteger;
  cost.legend = false;
  cost.series.push_back({"cost", its, costs, SeriesKind::kLineMarkers});
  Panel inf = cost;
  inf.series = {{"infeasibility", its, infeas, SeriesKind::kLineMarkers}};
  for (auto& v : inf.series[0].y) v = std::max(v, 1e-16);
  inf.y_label = "infeasibility";
  inf.y_scale = AxisScale::kLog10;
  inf.x_label = "iteration";
  fig.panels = {std::move(cost), std::move(inf)};
  r.figures.push_back(std::move(fig));
  return r;
}

}  // namespace

StudyType OptimizationStudyType() {
  StudyType t;
  t.type = "optimization";
  t.description = "A reference problem of the optimization layer solved by a chosen backend";
  t.figures = {"convergence"};
  t.settings = Schema();
  t.validate = [](const io::Project&, const io::JsonReader& s) { ReadSettings(s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(OptimizationStudyType);

}  // namespace ew
