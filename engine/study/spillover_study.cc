// Study "frequency_assignment": natural-frequency assignment without spill-over (thesis B ch. 4):
// direct updating (§4.2.1) to (M_s, K_s) with exactly the wanted spectrum, then the isospectral
// descent flow (§4.2.2–4.2.4) towards the feasible space of the modifiable parameters, and the
// final projection (4.20). Results follow Tables 4.1–4.6: eigenvalues of (M0, K0), (M_s, K_s),
// (M, K) with relative errors, the modifications with their active bounds, F(P(t)) and the
// eigenvalues along the flow.
//
// Settings (studies[i].settings, every path named in errors):
//   "assigned": [{"mode": 1, "target": 0.05}]     mode numbers (1-based, ascending eigenvalues)
//                                                 and targets μ in rad²/s² (or "target_hz")
//   "auxiliary_dofs": ["m1", ...]                 dofs added after the model's free dofs
//   "elements": [{"name", "mass": dof | "spring": [dof, dof|"ground"], "value", "bounds"}]
//   "parameters": [{"name", "model": ["elements[2].rhoA", ...], "bounds": [lo, hi|null], "unit",
//                   "original"}]                  sums of the model's parameter bases
//   "constraints": [{"name", "coefficients": {"p": c}, "lower", "upper"}]  (4.21)
// An element or parameter with "bounds" is modifiable; null is an infinite bound.
#include <algorithm>
#include <cmath>
#include <map>

#include "assign/assignment_spec.h"
#include "assign/direct_update.h"
#include "assign/isospectral_flow.h"
#include "study/common_settings.h"
#include "study/registry.h"

namespace ew {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("assigned", SettingKind::kCustom).Required().Type("array of {mode, target | target_hz}")
        .Doc("eigenvalues to move: mode number (1-based, ascending) and target mu (rad^2/s^2) or its frequency in Hz")
        .Ref("thesis B eq. (4.1)");
    s.Add("auxiliary_dofs", SettingKind::kCustom).Type("array of names").DefaultText("none")
        .Doc("dofs added after the model's free dofs (the feeder's actuator masses)");
    s.Add("elements", SettingKind::kCustom)
        .Type("array of {name, mass: dof | spring: [dof, dof|\"ground\"], value, bounds: [lo, hi|null], unit}")
        .DefaultText("none").Doc("point masses (kg) and springs (N/m) added to the base system; bounds make them modifiable");
    s.Add("parameters", SettingKind::kCustom).Type("array of {name, model: [basis names], bounds: [lo, hi|null], unit, original}")
        .DefaultText("none").Doc("modifiable sums of the model's parameter bases (beam: elements[e].rhoA, elements[e].EJ)")
        .Ref("thesis B eq. (4.9)");
    s.Add("constraints", SettingKind::kCustom).Type("array of {name, coefficients: {parameter: c}, lower, upper}")
        .DefaultText("none").Doc("linear constraints on the modifications of one side (mass or stiffness)").Ref("thesis B eq. (4.21)");
    s.Add("direct_solution", SettingKind::kChoice).Choices({"minimum_norm", "basic", "given"}).Default("minimum_norm")
        .Doc("which solution of the non-unique problem (4.6): minimum-norm, a basic QR solution, or Ms/Ks as given")
        .Ref("thesis B §4.2.1");
    s.Add("Ms", SettingKind::kCustom).Type("N x N matrix").DefaultText("none").Doc("with direct_solution given: M_s");
    s.Add("Ks", SettingKind::kCustom).Type("N x N matrix").DefaultText("none").Doc("with direct_solution given: K_s");
    s.Add("t_final", SettingKind::kPositive).Default(100.0).Doc("T_f of the flow (4.17)").Ref("thesis B §4.3");
    s.Add("mass_scale", SettingKind::kPositive).Default(1.0).Doc("alpha of (4.24) (\"eta\" in §4.3)").Ref("thesis B eq. (4.24)");
    s.Add("stiffness_scale", SettingKind::kPositive).Default(1.0).Doc("beta of (4.24) (\"tau\" in §4.3)").Ref("thesis B eq. (4.24)");
    s.Add("gradient_tolerance", SettingKind::kNonNegative).Default(1e-10).Doc("stop when |grad F| <= this x |grad F(I)|");
    s.Add("rel_tol", SettingKind::kPositive).Default(1e-8).Doc("relative error tolerance of the Rosenbrock4 steps");
    s.Add("abs_tol", SettingKind::kPositive).Default(1e-10).Doc("absolute error tolerance of the Rosenbrock4 steps (P is dimensionless)");
    return s;
  }();
  return schema;
}

double Bound(const io::JsonReader& r, double infinite) { return r.value().is_null() ? infinite : r.Number(); }

struct Parameter {
  std::string name, unit, path;
  double original = assign::kNoValue;
  double lower = 0, upper = 0;
  MatrixXd dM, dK;
};

struct Spec {
  MatrixXd M0, K0;
  std::vector<std::string> dof_names;
  std::vector<Parameter> params;
  std::vector<int> modes;
  VectorXd mu;
  assign::AffineFamily mass, stiffness;
  std::vector<int> mass_index, stiffness_index;  // family coefficient → params index
};

std::pair<double, double> ReadBounds(const io::JsonReader& b) {
  if (b.ArraySize() != 2) b.Fail("[lower, upper] (null: infinite)");
  return {Bound(b.At(0), -assign::kInf), Bound(b.At(1), assign::kInf)};
}

int ReadDof(const io::JsonReader& r, int n, const std::map<std::string, int>& names, bool ground) {
  if (r.value().is_string()) {
    const std::string s = r.String();
    if (ground && s == "ground") return assign::SystemBuilder::kGround;
    auto it = names.find(s);
    if (it == names.end()) r.Fail(std::string("a dof index or an auxiliary dof's name") + (ground ? " or \"ground\"" : ""));
    return it->second;
  }
  return static_cast<int>(r.IntegerInRange(0, n - 1));
}

Spec ReadSpec(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural())
    throw InputError(s.path(), "a project whose model is structural (lumped, beam) for a frequency_assignment study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  const model::StructuralAnalysis& a = p.model.Analysis();
  assign::SystemBuilder b{MatrixXd(a.matrices.M), MatrixXd(a.matrices.K)};
  std::map<std::string, int> names;
  if (auto aux = s.Optional("auxiliary_dofs"))
    for (size_t k = 0; k < aux->ArraySize(); ++k) {
      const std::string name = aux->At(k).String();
      if (name.empty() || name == "ground" || names.count(name)) aux->At(k).Fail("a new, non-empty dof name other than \"ground\"");
      names[name] = b.AddDof(name);
    }
  std::vector<std::pair<std::string, std::string>> element_meta;  // (path, unit) of modifiable elements
  std::vector<std::pair<double, double>> element_bounds;
  if (auto list = s.Optional("elements"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const io::JsonReader e = list->At(k);
      e.RejectUnknownKeys({"name", "mass", "spring", "value", "bounds", "unit"});
      const std::string name = e.Required("name").String();
      const double value = e.Has("value") ? e.Required("value").Number() : 0.0;
      std::optional<std::pair<double, double>> bounds;
      if (auto bd = e.Optional("bounds")) bounds = ReadBounds(*bd);
      if (e.Has("mass") == e.Has("spring")) e.Fail("an element with either \"mass\": dof or \"spring\": [dof, dof]");
      int r;
      if (e.Has("mass")) {
        r = b.AddMass(name, ReadDof(e.Required("mass"), b.dofs(), names, false), value, bounds);
      } else {
        const io::JsonReader sp = e.Required("spring");
        if (sp.ArraySize() != 2) sp.Fail("[dof, dof] (a dof may be \"ground\")");
        const int i = ReadDof(sp.At(0), b.dofs(), names, true), j = ReadDof(sp.At(1), b.dofs(), names, true);
        if (i == j) sp.Fail("two different dofs");
        r = b.AddSpring(name, i, j, value, bounds);
      }
      if (r >= 0) {
        element_meta.push_back({e.path(), e.Has("unit") ? e.Required("unit").String() : (e.Has("mass") ? "kg" : "N/m")});
        element_bounds.push_back(*bounds);
      }
    }
  const assign::AssignmentSpec built = b.Build();
  Spec spec;
  spec.M0 = built.M;
  spec.K0 = built.K;
  const int n = built.dofs();
  for (size_t k = 0; k < built.parameters.size(); ++k) {
    const auto& q = built.parameters[k];
    Parameter pr{q.name, element_meta[k].second, element_meta[k].first, q.original, element_bounds[k].first,
                 element_bounds[k].second, q.dM, q.dK};
    spec.params.push_back(std::move(pr));
  }
  auto pad = [n](const structure::SparseMatrix& A) {
    MatrixXd D = MatrixXd::Zero(n, n);
    if (A.size()) D.topLeftCorner(A.rows(), A.cols()) = MatrixXd(A);
    return D;
  };
  if (auto list = s.Optional("parameters"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const io::JsonReader q = list->At(k);
      q.RejectUnknownKeys({"name", "model", "bounds", "unit", "original"});
      Parameter pr;
      pr.name = q.Required("name").String();
      pr.path = q.path();
      pr.dM = MatrixXd::Zero(n, n);
      pr.dK = MatrixXd::Zero(n, n);
      const io::JsonReader list_m = q.Required("model");
      if (list_m.ArraySize() == 0) list_m.Fail("the names of one or more of the model's parameter bases (a topology)");
      for (size_t j = 0; j < list_m.ArraySize(); ++j) {
        const long idx = a.FindParameter(list_m.At(j).String());
        if (idx < 0) list_m.At(j).Fail("the name of a parameter basis of the model (beam: elements[e].rhoA, elements[e].EJ)");
        pr.dM += pad(a.parameters[idx].dM);
        pr.dK += pad(a.parameters[idx].dK);
        if (j == 0) pr.original = a.parameters[idx].value;
      }
      std::tie(pr.lower, pr.upper) = ReadBounds(q.Required("bounds"));
      if (auto u = q.Optional("unit")) pr.unit = u->String();
      if (auto o = q.Optional("original")) pr.original = o->Number();
      spec.params.push_back(std::move(pr));
    }
  if (spec.params.empty()) s.FailMessage("at least one modifiable parameter (elements with bounds or parameters)");
  // Each parameter changes one side: M (x_i, M_i) or K (y_i, K_i) of (4.9).
  spec.mass.base = spec.M0;
  spec.stiffness.base = spec.K0;
  std::map<std::string, int> by_name;
  for (size_t k = 0; k < spec.params.size(); ++k) {
    const Parameter& q = spec.params[k];
    if (by_name.count(q.name)) throw InputError(q.path + ".name", "a parameter name used once", q.name);
    by_name[q.name] = static_cast<int>(k);
    const bool m = q.dM.size() && q.dM.cwiseAbs().maxCoeff() > 0, kk = q.dK.size() && q.dK.cwiseAbs().maxCoeff() > 0;
    if (m && kk) throw InputError(q.path, "a parameter that changes either M or K (thesis B eq. (4.9))", "one that changes both");
    if (!m && !kk) throw InputError(q.path, "a parameter with a topology (a nonzero dM or dK)", "zero matrices");
    assign::AffineFamily& f = m ? spec.mass : spec.stiffness;
    (m ? spec.mass_index : spec.stiffness_index).push_back(static_cast<int>(k));
    f.topology.push_back(m ? q.dM : q.dK);
    f.paths.push_back(q.path);
  }
  for (auto* f : {&spec.mass, &spec.stiffness}) {
    const auto& idx = f == &spec.mass ? spec.mass_index : spec.stiffness_index;
    f->lower.resize(idx.size());
    f->upper.resize(idx.size());
    for (size_t i = 0; i < idx.size(); ++i) {
      f->lower[i] = spec.params[idx[i]].lower;
      f->upper[i] = spec.params[idx[i]].upper;
    }
    f->A.resize(0, static_cast<long>(idx.size()));
  }
  if (auto list = s.Optional("constraints"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const io::JsonReader c = list->At(k);
      c.RejectUnknownKeys({"name", "coefficients", "lower", "upper"});
      const io::JsonReader coef = c.Required("coefficients");
      if (!coef.IsObject() || coef.value().empty()) coef.Fail("an object {parameter name: coefficient}");
      int side = -1;  // 0 mass, 1 stiffness
      std::vector<std::pair<int, double>> terms;
      for (const auto& [key, v] : coef.value().items()) {
        auto it = by_name.find(key);
        if (it == by_name.end()) coef.Required(key).Fail("the name of a modifiable parameter");
        const auto& mi = spec.mass_index;
        const int sd = std::find(mi.begin(), mi.end(), it->second) != mi.end() ? 0 : 1;
        if (side >= 0 && sd != side)
          coef.FailMessage("a constraint couples mass and stiffness parameters; (4.21) constrains x and y separately");
        side = sd;
        terms.push_back({it->second, coef.Required(key).Number()});
      }
      if (!c.Has("lower") && !c.Has("upper")) c.Fail("a constraint with \"lower\" or \"upper\"");
      assign::AffineFamily& f = side == 0 ? spec.mass : spec.stiffness;
      const auto& idx = side == 0 ? spec.mass_index : spec.stiffness_index;
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(f.size());
      for (auto [pi, v] : terms) row[std::find(idx.begin(), idx.end(), pi) - idx.begin()] = v;
      const long r = f.A.rows();
      f.A.conservativeResize(r + 1, f.size());
      f.A.row(r) = row;
      f.A_lower.conservativeResize(r + 1);
      f.A_upper.conservativeResize(r + 1);
      f.A_lower[r] = c.Has("lower") ? c.Required("lower").Number() : -assign::kInf;
      f.A_upper[r] = c.Has("upper") ? c.Required("upper").Number() : assign::kInf;
      f.row_paths.push_back(c.path());
    }
  const io::JsonReader as = s.Required("assigned");
  if (as.ArraySize() == 0) as.Fail("at least one {mode, target}");
  spec.mu.resize(static_cast<long>(as.ArraySize()));
  for (size_t k = 0; k < as.ArraySize(); ++k) {
    const io::JsonReader e = as.At(k);
    e.RejectUnknownKeys({"mode", "target", "target_hz"});
    spec.modes.push_back(static_cast<int>(e.Required("mode").IntegerInRange(1, n)) - 1);
    if (e.Has("target") == e.Has("target_hz")) e.Fail("either \"target\" (rad^2/s^2) or \"target_hz\"");
    if (e.Has("target")) spec.mu[k] = e.Required("target").PositiveNumber();
    else spec.mu[k] = std::pow(2 * M_PI * e.Required("target_hz").PositiveNumber(), 2);
  }
  if (in.String("direct_solution") == "given") {
    for (const char* key : {"Ms", "Ks"})
      if (!s.Has(key)) s.Fail(std::string("\"") + key + "\" with direct_solution \"given\"");
    s.Required("Ms").Matrix(n, n);
    s.Required("Ks").Matrix(n, n);
  }
  return spec;
}

// Relative error in percent against the wanted spectrum (targets μ, the others λ0), as Tables 4.2/4.4/4.6.
VectorXd RelErrorPercent(const VectorXd& lambda, const VectorXd& wanted) {
  if (lambda.size() != wanted.size()) return VectorXd();
  return 100.0 * ((lambda - wanted).cwiseAbs().array() / wanted.array()).matrix();
}

StudyResult Run(const io::Project& p, const StudySpec& study, const RunControl& control) {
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
  fo.on_step = [&](double t, double F) {
    control.Report(0.1 + 0.85 * t / fo.t_final, "isospectral flow, t = " + optim::FormatNumber(t));
    control.ReportIteration(++it, F, 0.0);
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
    const auto& mi = spec.mass_index;
    const auto itm = std::find(mi.begin(), mi.end(), static_cast<int>(k));
    double v;
    bool act;
    if (itm != mi.end()) {
      v = f.x[itm - mi.begin()];
      act = f.x_active[itm - mi.begin()];
    } else {
      const auto& si = spec.stiffness_index;
      const long j = std::find(si.begin(), si.end(), static_cast<int>(k)) - si.begin();
      v = f.y[j];
      act = f.y_active[j];
    }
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
    for (size_t q = 0; q < spec.params.size(); ++q) {
      const auto& mi = spec.mass_index;
      const auto itm = std::find(mi.begin(), mi.end(), static_cast<int>(q));
      if (itm != mi.end()) row.push_back(h.x[itm - mi.begin()]);
      else row.push_back(h.y[std::find(spec.stiffness_index.begin(), spec.stiffness_index.end(), static_cast<int>(q)) -
                             spec.stiffness_index.begin()]);
    }
    ht.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("flow", std::move(ht));
  r.tables.emplace_back("Ms", MatrixTable(d.Ms));
  r.tables.emplace_back("Ks", MatrixTable(d.Ks));
  r.tables.emplace_back("M", MatrixTable(f.M));
  r.tables.emplace_back("K", MatrixTable(f.K));

  // Figures: F(P(t)); the projected system's eigenvalue errors along the flow; the comparison.
  {
    Figure fig;
    fig.name = "flow_distance";
    fig.title = "Distance F(P(t)) to the feasible space along the isospectral flow (thesis B eq. (4.16))";
    Panel panel;
    panel.x_label = "t";
    panel.y_label = "F(P(t))";
    panel.y_scale = AxisScale::kLog10;
    Series sF;
    sF.label = "F";
    for (size_t k = 0; k < f.history.size(); k += stride) {
      sF.x.push_back(f.history[k].t);
      sF.y.push_back(std::max(f.history[k].F, 1e-300));
    }
    panel.series.push_back(std::move(sF));
    fig.panels.push_back(std::move(panel));
    r.figures.push_back(std::move(fig));
  }
  {
    Figure fig;
    fig.name = "flow_eigenvalues";
    fig.title = "Eigenvalues of the projected system (4.20) along the flow: error to the wanted spectrum";
    Panel panel;
    panel.x_label = "t";
    panel.y_label = "relative error [%]";
    panel.y_scale = AxisScale::kLog10;
    for (int i = 0; i < n; ++i) {
      Series se;
      se.label = "lambda_" + std::to_string(i + 1) + (assigned[i] ? " (assigned)" : "");
      se.style = assigned[i] ? LineStyle::kSolid : LineStyle::kDashed;
      for (size_t k = 0; k < f.history.size(); k += stride) {
        const VectorXd& l = f.history[k].lambda_projected;
        if (l.size() != n) continue;
        se.x.push_back(f.history[k].t);
        se.y.push_back(std::max(100.0 * std::abs(l[i] - d.lambda_wanted[i]) / d.lambda_wanted[i], 1e-8));
      }
      panel.series.push_back(std::move(se));
    }
    fig.panels.push_back(std::move(panel));
    r.figures.push_back(std::move(fig));
  }
  {
    Figure fig;
    fig.name = "eigenvalue_comparison";
    fig.title = "Relative eigenvalue errors of (M0, K0), (Ms, Ks) and (M, K) (thesis B Tables 4.2, 4.4, 4.6)";
    Panel panel;
    panel.x_label = "mode";
    panel.y_label = "relative error [%]";
    panel.x_unit = AxisUnit::kInteger;
    panel.y_scale = AxisScale::kLog10;
    const char* labels[] = {"(M0, K0)", "(Ms, Ks)", "(M, K)"};
    const VectorXd* errs[] = {&e0, &es, &ef};
    for (int c = 0; c < 3; ++c) {
      Series se;
      se.label = labels[c];
      se.kind = SeriesKind::kMarkers;
      se.marker = c == 0 ? MarkerShape::kCircle : c == 1 ? MarkerShape::kSquare : MarkerShape::kDiamond;
      for (int i = 0; i < n; ++i) {
        se.x.push_back(i + 1);
        se.y.push_back(std::max((*errs[c])[i], 1e-8));
      }
      panel.series.push_back(std::move(se));
    }
    fig.panels.push_back(std::move(panel));
    r.figures.push_back(std::move(fig));
  }
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType FrequencyAssignmentStudyType() {
  StudyType t;
  t.type = "frequency_assignment";
  t.description =
      "Natural-frequency assignment without spill-over: direct updating, then the isospectral flow to the feasible "
      "modifications (thesis B ch. 4)";
  t.figures = {"flow_distance", "flow_eigenvalues", "eigenvalue_comparison"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) {
    const Spec spec = ReadSpec(p, s);
    assign::DirectUpdate(spec.M0, spec.K0, spec.modes, spec.mu, {}, s.path());  // targets' order
    for (const assign::AffineFamily* f : {&spec.mass, &spec.stiffness}) (void)f;
  };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(FrequencyAssignmentStudyType);

}  // namespace ew
