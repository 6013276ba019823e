// Study "assign_passive": eigenstructure assignment by structural modification (thesis B ch. 2–3)
// on the project's structural model: partial eigenvectors by homotopy optimization, auxiliary
// subsystems, the complete assignment for comparison. The specification's format is in
// engine/assign/assign_json.h; the results follow Tables 2.2/2.3 and 3.2/3.3 and figure 2.2.
#include <algorithm>
#include <cmath>

#include "assign/assign_json.h"
#include "assign/assignment_problem.h"
#include "assign/assignment_report.h"
#include "assign/homotopy_assign.h"
#include "study/assign_figures.h"
#include "study/common_settings.h"
#include "study/readout.h"
#include "study/registry.h"

namespace ew {

namespace {

using assign::AssignmentSpec;

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    const char* fmt = " (engine/assign/assign_json.h)";
    s.Add("components", SettingKind::kCustom).Type("array of {type: beam|lumped, beam|network, name}")
        .DefaultText("none").Doc(std::string("structures appended block-diagonally after the model's free dofs") + fmt);
    s.Add("auxiliary_dofs", SettingKind::kCustom).Type("array of names").DefaultText("none")
        .Doc("new dofs of auxiliary subsystems, numbered after the components'").Ref("thesis B eq. (3.2)");
    s.Add("elements", SettingKind::kCustom).Type("array of {name, mass: dof | spring: [dof, dof|\"ground\"], value, bounds, original}")
        .DefaultText("none").Doc("point masses (kg) and springs (N/m); value goes into the base system, bounds make the modification a parameter")
        .Ref("thesis B §2.4, §3.4");
    s.Add("parameters", SettingKind::kCustom).Type("array of {name, dM, dK, bounds, unit}").DefaultText("none")
        .Doc("modifiable parameters with explicit symmetric N x N topology matrices (per unit of the parameter)");
    s.Add("targets", SettingKind::kCustom).Required().Type("array of {name, frequency_hz, weight, entries}")
        .Doc("desired eigenpairs; an entry is a number (prescribed) or {bounds, desired, complete, shared} (unknown); "
             "weight alpha_h is dimensionless, the residual is in N^2")
        .Ref("thesis B eq. (2.2), (2.3)");
    s.Add("constraints", SettingKind::kCustom).Type("array of {name, coefficients: {parameter: c}, lower, upper}")
        .DefaultText("none").Doc("linear inequalities on the modifications (SI)").Ref("thesis B eq. (2.1)");
    s.Add("regularization", SettingKind::kCustom).Type("{gamma, parameters: [names]}").DefaultText("none")
        .Doc("penalty gamma * sum (x_r / x_r^U)^2 added to the cost").Ref("thesis B §3.4.1");
    s.Add("mode", SettingKind::kChoice).Choices({"partial", "complete"}).Default("partial")
        .Doc("complete: every unknown entry prescribed to its \"complete\" value (linear least squares)")
        .Ref("thesis B Table 2.3, [9]");
    s.Add("method", SettingKind::kChoice).Choices({"homotopy", "local"}).Default("homotopy")
        .Doc("homotopy of Table 2.1 (with the final polish) or a plain local solve of (2.3)").Ref("thesis B Table 2.1");
    s.Add("homotopy_steps", SettingKind::kInteger).Range(2, 1000).Default(11).Doc("N_lambda").Ref("thesis B §2.3.5");
    s.Add("homotopy_tolerance", SettingKind::kNumber).Range(0, 0.1).Default(0)
        .Doc("optimality tolerance of the homotopy steps lambda < 1 (0: the solver's tolerance; 1e-6 speeds up exactly "
             "assignable problems such as the feeder, the final step and polish keep the solver's tolerance)")
        .Ref("thesis B Table 2.1");
    s.Add("starts", SettingKind::kInteger).Range(1, 1000).Default(1)
        .Doc("the default start (no modification, unknowns mid-interval) and random starts in the bounds");
    s.Add("seed", SettingKind::kInteger).Range(0, double(1LL << 53)).Default(1).Doc("seed of the random starts");
    s.Add("solver", SettingKind::kChoice).Choices(SolverChoices()).Default("NLopt SLSQP")
        .Doc("NLP backend (SLSQP is in every build; Ipopt converges slowly on these problems)");
    s.Add("success_residual", SettingKind::kNonNegative).Unit("N^2").DefaultText("(1 + 1e-3) x the best start's")
        .Doc("with starts > 1: a start succeeds when its final residual + penalty is at most this (success_rate)");
    s.Add("match_band", SettingKind::kNumber).Range(1e-6, 10).Default(0.1)
        .Doc("targets are matched by best cosine among the modes within +-band * f of the target");
    s.Add("frf_input", SettingKind::kInteger).Range(0, 1e9).DefaultText("the last dof of the model")
        .Doc("dof of the unit force of the frequency responses").Ref("thesis B figure 2.2");
    s.Add("frf_damping", SettingKind::kNonNegative).Default(0.01).Doc("structural damping eta of the FRFs (for clarity)");
    s.Add("frf_points", SettingKind::kInteger).Range(16, 20000).Default(600).Doc("frequencies of the FRFs");
    return s;
  }();
  return schema;
}

std::vector<std::string> DofNames(const io::Project& p, const model::StructuralAnalysis& a) {
  std::vector<std::string> names;
  const auto* net = std::get_if<structure::LumpedNetwork>(&p.model.structure->spec);
  for (long f : a.free_to_full) {
    if (net && !net->masses[f].name.empty()) names.push_back(net->masses[f].name);
    else if (p.model.kind == ModelKind::kBeam) names.push_back((f % 2 ? "th" : "w") + std::to_string(f / 2));
    else names.push_back("q" + std::to_string(f));
  }
  return names;
}

AssignmentSpec ReadSpec(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural())
    throw InputError(s.path(), "a project whose model is structural (lumped, beam) for an assign_passive study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  const model::StructuralAnalysis& a = p.model.Analysis();
  AssignmentSpec spec = assign::ReadAssignmentSpec(s, Eigen::MatrixXd(a.matrices.M), Eigen::MatrixXd(a.matrices.K),
                                                   DofNames(p, a));
  if (in.Has("frf_input") && in.Integer("frf_input") >= spec.dofs())
    in.Reader("frf_input").Fail("a dof below " + std::to_string(spec.dofs()));
  return spec;
}

StudyResult Run(const io::Project& p, const StudySpec& study, const RunControl& control) {
  StudyResult r;
  const io::JsonReader s(study.settings, study.path + ".settings");
  const StudySettings in(Schema(), s, &p.model);
  control.Report(0.02, "assembly");
  const AssignmentSpec partial = ReadSpec(p, s);
  const bool complete = in.String("mode") == "complete";
  const AssignmentSpec spec = complete ? partial.Completed(s.path()) : partial;
  assign::AssignOptions o;
  o.method = in.String("method") == "local" ? assign::AssignMethod::kLocal : assign::AssignMethod::kHomotopy;
  o.homotopy_steps = static_cast<int>(in.Integer("homotopy_steps"));
  o.homotopy_tolerance = in.Number("homotopy_tolerance");
  o.starts = static_cast<int>(in.Integer("starts"));
  o.seed = static_cast<std::uint64_t>(in.Integer("seed"));
  o.solver = in.String("solver");
  // Live progress over λ (thesis B Table 2.1): every homotopy step of every start is a point of
  // the run's history (iteration = steps so far over all starts, cost = the scaled cost (2.3) /
  // ρ²) and a stage "start k of n: lambda = ..."; a start begins where λ falls back to 0. A run
  // without bilinear terms or with method "local" solves once per start and reports λ = 1.
  int start = 0, steps = 0;
  double last_lambda = optim::kInf;
  o.on_step = [&](double lambda, double cost) {
    if (lambda <= last_lambda) ++start;
    last_lambda = lambda;
    const double done = (start - 1 + lambda) / o.starts;
    const bool path = !complete && o.method == assign::AssignMethod::kHomotopy;
    control.Report(0.05 + 0.85 * done, "start " + std::to_string(start) + " of " + std::to_string(o.starts) +
                                           (path ? ": homotopy lambda = " + FormatFixed(lambda, 3) : std::string(": solved")) +
                                           ", cost " + FormatSignificant(cost, 4));
    control.ReportIteration(++steps, cost, 0.0);
    return !control.Cancelled();
  };
  // A cancel also ends a backend solve promptly (a feeder step takes hundreds of iterations).
  o.solve.progress = [&](const optim::Progress&) { return !control.Cancelled(); };
  control.Report(0.05, complete ? "linear least squares (complete assignment)"
                      : o.method == assign::AssignMethod::kLocal ? "local solve" : "homotopy");
  const assign::AssignOutcome out = assign::SolveAssignment(spec, o);
  r.log.push_back(out.message);
  // A cancel during a later start leaves the first start's result as the best: still cancelled.
  if (out.status == optim::SolveStatus::kCancelled || control.Cancelled()) {
    r.status = StudyStatus::kCancelled;
    r.message = "cancelled";
    return r;
  }
  if (!out.ok()) {
    r.status = StudyStatus::kError;
    r.message = "assignment did not converge: " + out.message;
    return r;
  }
  const assign::AssignmentProblem prob(spec);
  // Matching and cosines always on the partial specification's desired entries.
  const assign::AssignmentReport rep =
      assign::MakeReport(partial, out.x, prob.BoundsViolation(out.z), in.Number("match_band"));
  for (size_t h = 0; h < rep.after.size(); ++h) {
    r.Set("freq_error_hz_" + std::to_string(h + 1), rep.after[h].error_hz);
    r.Set("frequency_hz_" + std::to_string(h + 1), rep.after[h].frequency_hz);
    r.Set("cos_" + std::to_string(h + 1), rep.after[h].cosine);
    r.Set("original_frequency_hz_" + std::to_string(h + 1), rep.before[h].frequency_hz);
    r.Set("original_cos_" + std::to_string(h + 1), rep.before[h].cosine);
  }
  r.Set("residual", out.residual);
  r.Set("penalty", out.penalty);
  r.Set("homotopy_steps", out.homotopy_steps);
  r.Set("bounds_violation_max", rep.bounds_violation);
  r.Set("removed_dofs", static_cast<double>(rep.modified.removed.size()));
  r.Set("solve_seconds", out.seconds);
  if (out.start_costs.size() > 1) {
    // Success rate over the starts (the thesis's central claim, measured: docs/validation_notes).
    const double rho2 = prob.residual_scale() * prob.residual_scale();
    std::vector<double> f;
    for (double c : out.start_costs) f.push_back(c * rho2);
    const double best = *std::min_element(f.begin(), f.end());
    const double limit = in.Has("success_residual") ? in.Number("success_residual") : best * (1 + 1e-3) + 1e-12 * rho2;
    int ok = 0;
    for (double v : f) ok += v <= limit;
    std::vector<double> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    r.Set("starts", static_cast<double>(f.size()));
    r.Set("success_rate", static_cast<double>(ok) / f.size());
    r.Set("best_start_residual", best);
    r.Set("median_start_residual", std::isfinite(sorted[sorted.size() / 2]) ? sorted[sorted.size() / 2] : -1.0);
    r.log.push_back("starts: " + std::to_string(ok) + " of " + std::to_string(f.size()) +
                    " reach a residual <= " + optim::FormatNumber(limit) + " N^2");
  }

  Table params;
  params.columns = {"name", "unit", "original", "modification", "lower", "upper"};
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& q = spec.parameters[k];
    params.rows.push_back({q.name, q.unit, std::isnan(q.original) ? io::Json("-") : io::Json(q.original), out.x[k],
                           q.lower, q.upper});
  }
  r.tables.emplace_back("parameters", std::move(params));
  Table pairs;
  pairs.columns = {"target", "target_hz", "frequency_hz", "error_hz", "cosine", "original_hz", "original_cosine"};
  for (size_t h = 0; h < rep.after.size(); ++h)
    pairs.rows.push_back({rep.after[h].target, rep.after[h].target_hz, rep.after[h].frequency_hz, rep.after[h].error_hz,
                          rep.after[h].cosine, rep.before[h].frequency_hz, rep.before[h].cosine});
  r.tables.emplace_back("eigenpairs", std::move(pairs));
  Table vectors;  // one row per dof: desired (or bounds) and obtained entries of each target
  vectors.columns = {"dof"};
  for (const auto& m : rep.after) {
    vectors.columns.push_back(m.target + " desired");
    vectors.columns.push_back(m.target + " obtained");
  }
  const std::vector<Eigen::VectorXd> u = prob.Vectors(out.z);
  for (int j = 0; j < spec.dofs(); ++j) {
    std::vector<io::Json> row = {spec.DofName(j)};
    for (size_t h = 0; h < rep.after.size(); ++h) {
      const auto& e = partial.targets[h].entries[j];
      if (e.prescribed) row.push_back(e.value);
      else row.push_back("[" + optim::FormatNumber(e.lower) + ", " + optim::FormatNumber(e.upper) + "]");
      row.push_back(rep.after[h].vector.size() ? io::Json(rep.after[h].vector[j]) : io::Json("-"));
    }
    vectors.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("eigenvectors", std::move(vectors));
  r.tables.emplace_back("M", MatrixTable(rep.M));
  r.tables.emplace_back("K", MatrixTable(rep.K));
  const int input = in.Has("frf_input") ? static_cast<int>(in.Integer("frf_input"))
                                        : static_cast<int>(p.model.Analysis().free_dofs) - 1;
  r.figures.push_back(AssignFrfFigure(partial, rep, input, in.Number("frf_damping"), static_cast<int>(in.Integer("frf_points"))));
  r.figures.push_back(AssignModeComparisonFigure(partial, rep));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType AssignPassiveStudyType() {
  StudyType t;
  t.type = "assign_passive";
  t.description =
      "Eigenstructure assignment by structural modification: partial eigenvectors by homotopy optimization, "
      "auxiliary subsystems (thesis B ch. 2-3)";
  t.figures = {"frf", "mode_comparison"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSpec(p, s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(AssignPassiveStudyType);

}  // namespace ew
