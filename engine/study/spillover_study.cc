// Study "frequency_assignment": natural-frequency assignment without spill-over (thesis B ch. 4):
// direct updating (§4.2.1) to (M_s, K_s) with exactly the wanted spectrum, then the isospectral
// descent flow (§4.2.2–4.2.4) towards the feasible space of the modifiable parameters, and the
// final projection (4.20). Results follow Tables 4.1–4.6: eigenvalues of (M0, K0), (M_s, K_s),
// (M, K) with relative errors, the modifications with their active bounds, F(P(t)) and the
// eigenvalues along the flow.
#include <algorithm>
#include <cmath>

#include "assign/direct_update.h"
#include "assign/isospectral_flow.h"
#include "study/common_settings.h"
#include "study/spillover_study.h"

namespace ew::spillover_study {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Relative error in percent against the wanted spectrum (targets μ, the others λ0), as Tables 4.2/4.4/4.6.
VectorXd RelErrorPercent(const VectorXd& lambda, const VectorXd& wanted) {
  if (lambda.size() != wanted.size()) return VectorXd();
  return 100.0 * ((lambda - wanted).cwiseAbs().array() / wanted.array()).matrix();
}

}  // namespace

StudyResult RunFrequencyAssignment(const io::Project& p, const StudySpec& study, const RunControl& control,
                                   const std::function<void(const assign::FlowSample&)>& on_sample) {
  StudyResult r;
  const io::JsonReader s(study.settings, study.path + ".settings");
  const StudySettings in(Schema(), s, &p.model);
  control.Report(0.02, "assembly");
  const Spec spec = ReadSpec(p, s);
  const int n = static_cast<int>(spec.M0.rows());
  // Step 1: direct updating (always computed: it validates the targets and gives λ0, the wanted).
  assign::DirectUpdateOptions dopt;
  const std::string choice = in.String("direct_solution");
  dopt.solution = choice == "basic" ? assign::DirectSolution::kBasic : assign::DirectSolution::kMinimumNorm;
  assign::DirectUpdateResult d = assign::DirectUpdate(spec.M0, spec.K0, spec.modes, spec.mu, dopt, s.path());
  if (choice == "given") {
    d.Ms = s.Required("Ms").Matrix(n, n);
    d.Ks = s.Required("Ks").Matrix(n, n);
    d.solution_name = "given";
    if (Eigen::LLT<MatrixXd>(d.Ms).info() != Eigen::Success)
      throw InputError(s.path() + ".Ms", "a symmetric positive definite M_s", "one that is not");
    d.lambda_s = assign::PencilEigenvalues(d.Ms, d.Ks);
    d.rel_error_max = ((d.lambda_s - d.lambda_wanted).cwiseAbs().array() / d.lambda_wanted.array()).maxCoeff();
  } else if (!d.ms_positive_definite) {
    r.status = StudyStatus::kError;
    r.message = "direct updating gave an M_s that is not positive definite (thesis B §4.2.1 suggests an SDP then)";
    return r;
  }
  r.log.push_back("direct updating (" + d.solution_name + " solution of (4.6)): rank " + std::to_string(d.rank) + " of " +
                  std::to_string(d.unknowns) + " unknowns, residual " + optim::FormatNumber(d.residual) +
                  ", max relative eigenvalue error " + optim::FormatNumber(d.rel_error_max));
  control.Report(0.1, "isospectral flow");
  // Step 2: the flow.
  assign::FlowOptions fo;
  fo.t_final = in.Number("t_final");
  fo.mass_scale = in.Number("mass_scale");
  fo.stiffness_scale = in.Number("stiffness_scale");
  fo.gradient_tolerance = in.Number("gradient_tolerance");
  fo.rel_tol = in.Number("rel_tol");
  fo.abs_tol = in.Number("abs_tol");
  int it = 0;
  fo.on_step = [&](const assign::FlowSample& h) {
    control.Report(0.1 + 0.85 * h.t / fo.t_final, "isospectral flow, t = " + optim::FormatNumber(h.t));
    control.ReportIteration(++it, h.F, 0.0);
    if (on_sample) on_sample(h);
    return !control.Cancelled();
  };
  const assign::FlowResult f = assign::IsospectralFlow(d.Ms, d.Ks, spec.mass, spec.stiffness, fo, s.path() + ".parameters");
  r.log.push_back("isospectral flow: " + f.message);
  if (f.stop == assign::FlowStop::kCancelled) {
    r.status = StudyStatus::kCancelled;
    r.message = "cancelled";
    return r;
  }
  if (!f.ok()) {
    r.status = StudyStatus::kError;
    r.message = "isospectral flow failed: " + f.message;
    return r;
  }
  const VectorXd lambda = assign::PencilEigenvalues(f.M, f.K);
  const VectorXd e0 = RelErrorPercent(d.lambda0, d.lambda_wanted), es = RelErrorPercent(d.lambda_s, d.lambda_wanted),
                 ef = RelErrorPercent(lambda, d.lambda_wanted);
  std::vector<bool> assigned(n, false);
  for (int m : spec.modes) assigned[m] = true;
  double ea = 0, eo = 0;
  for (int i = 0; i < n; ++i) (assigned[i] ? ea : eo) = std::max(assigned[i] ? ea : eo, ef[i]);
  r.Set("rel_error_assigned_max", ea);
  r.Set("rel_error_others_max", eo);
  r.Set("direct_rel_error_max", 100.0 * d.rel_error_max);
  r.Set("direct_rank", d.rank);
  r.Set("direct_unknowns", d.unknowns);
  r.Set("flow_time", f.t_end);
  r.Set("flow_stopped_by_gradient", f.stop == assign::FlowStop::kGradientTolerance ? 1.0 : 0.0);
  r.Set("distance_initial", f.history.front().F);
  r.Set("distance_final", f.history.back().F);
  r.Set("gradient_final_relative", f.history.front().gradient_norm > 0
                                       ? f.history.back().gradient_norm / f.history.front().gradient_norm : 0.0);
  double iso = 0, rise = 0;
  for (size_t k = 0; k < f.history.size(); ++k) {
    iso = std::max(iso, f.history[k].isospectral_error);
    if (k) rise = std::max(rise, (f.history[k].F - f.history[k - 1].F) / std::max(f.history[0].F, 1e-300));
  }
  r.Set("isospectral_error_max", iso);
  r.Set("distance_rise_max", rise);
  r.Set("steps", static_cast<double>(f.steps));
  r.Set("rhs_evaluations", static_cast<double>(f.rhs_evaluations));
  r.Set("projection_seconds", f.projection_seconds);
  r.Set("flow_seconds", f.seconds);
  for (int i = 0; i < n; ++i) {
    r.Set("lambda_original_" + std::to_string(i + 1), d.lambda0[i]);
    r.Set("lambda_direct_" + std::to_string(i + 1), d.lambda_s[i]);
    r.Set("lambda_final_" + std::to_string(i + 1), lambda[i]);
  }
  Table ev;
  ev.columns = {"mode", "wanted", "original", "direct", "final", "error_original_%", "error_direct_%", "error_final_%"};
  for (int i = 0; i < n; ++i)
    ev.rows.push_back({std::to_string(i + 1) + (assigned[i] ? " (assigned)" : ""), d.lambda_wanted[i], d.lambda0[i],
                       d.lambda_s[i], lambda[i], e0[i], es[i], ef[i]});
  r.tables.emplace_back("eigenvalues", std::move(ev));
  Table pt;
  pt.columns = {"name", "unit", "original", "modification", "lower", "upper", "active"};
  auto bound = [](double v) { return std::isfinite(v) ? io::Json(v) : io::Json(v > 0 ? "+inf" : "-inf"); };
  for (size_t k = 0; k < spec.params.size(); ++k) {
    const auto& q = spec.params[k];
    const auto [m, j] = spec.Side(k);
    const double v = m ? f.x[j] : f.y[j];
    const bool act = m ? f.x_active[j] : f.y_active[j];
    r.Set("modification_" + q.name, v);
    pt.rows.push_back({q.name, q.unit, std::isnan(q.original) ? io::Json("-") : io::Json(q.original), v, bound(q.lower),
                       bound(q.upper), act ? "yes" : "no"});
  }
  r.tables.emplace_back("parameters", std::move(pt));
  // The flow history (at most ~200 rows: every k-th accepted step and the last).
  Table ht;
  ht.columns = {"t", "F", "grad_norm"};
  for (const auto& q : spec.params) ht.columns.push_back(q.name);
  const size_t stride = std::max<size_t>(1, f.history.size() / 200);
  for (size_t k = 0; k < f.history.size(); ++k) {
    if (k % stride && k + 1 != f.history.size()) continue;
    const auto& h = f.history[k];
    std::vector<io::Json> row = {h.t, h.F, h.gradient_norm};
    for (size_t q = 0; q < spec.params.size(); ++q) row.push_back(spec.Coefficient(q, h.x, h.y));
    ht.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("flow", std::move(ht));
  r.tables.emplace_back("Ms", MatrixTable(d.Ms));
  r.tables.emplace_back("Ks", MatrixTable(d.Ks));
  r.tables.emplace_back("M", MatrixTable(f.M));
  r.tables.emplace_back("K", MatrixTable(f.K));

  // Figures: F(P(t)); the projected system's eigenvalue errors along the flow; the comparison.
  r.figures.push_back(FlowDistanceFigure(f.history, stride));
  r.figures.push_back(FlowEigenvaluesFigure(f.history, d.lambda_wanted, assigned, stride));
  r.figures.push_back(EigenvalueComparisonFigure(e0, es, ef));
  control.Report(1.0, "done");
  return r;
}

}  // namespace ew::spillover_study

namespace ew {

StudyType FrequencyAssignmentStudyType() {
  StudyType t;
  t.type = "frequency_assignment";
  t.description =
      "Natural-frequency assignment without spill-over: direct updating, then the isospectral flow to the feasible "
      "modifications (thesis B ch. 4)";
  t.figures = {"flow_distance", "flow_eigenvalues", "eigenvalue_comparison"};
  t.settings = spillover_study::Schema();
  t.validate = spillover_study::Validate;
  t.run = [](const io::Project& p, const StudySpec& study, const RunControl& control) {
    return spillover_study::RunFrequencyAssignment(p, study, control);
  };
  return t;
}
EW_REGISTER_STUDY_TYPE(FrequencyAssignmentStudyType);

}  // namespace ew
