// Studies "hybrid" and "hybrid_sweep": hybrid (passive + active) eigenstructure assignment of
// thesis B ch. 7 on the project's structural model. The specification reuses the passive
// assignment's format (engine/assign/assign_json.h: elements, parameters, targets) with every
// target entry prescribed, plus the actuated dofs. The methods are in engine/hybrid/.
//   hybrid:        every pipeline of Table 7.5 (or given modifications, e.g. Table 7.4's),
//                  quantities <prefix>freq_error_hz_h, <prefix>cos_h, <prefix>norm_dM,
//                  <prefix>norm_dK, <prefix>norm_G; the modifications; per pipeline the modified
//                  M, K, the input matrix B and the gain G as full matrices (SI).
//   hybrid_sweep:  the first N_B dofs actuated for each N_B, the cosine onto Ψ̂ and the time of
//                  Algorithm 1 (initial guess 2) and Algorithm 2 (§7.4.2, figure 7.2).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "assign/assign_json.h"
#include "hybrid/hybrid_pipelines.h"
#include "study/common_settings.h"
#include "study/registry.h"

namespace ew {

namespace {

using hybrid::HybridSpec;
using hybrid::Pipeline;
using hybrid::PipelineReport;

void AddSpecSettings(SettingsSchema& s) {
  const char* fmt = " (engine/assign/assign_json.h)";
  s.Add("elements", SettingKind::kCustom)
      .Type("array of {name, mass: dof | spring: [dof, dof|\"ground\"], value, bounds, original}")
      .DefaultText("none")
      .Doc(std::string("the modifiable masses (kg) and springs (N/m): bounds are the structural constraint set Gamma") + fmt)
      .Ref("thesis B eq. (7.15), Table 7.1");
  s.Add("parameters", SettingKind::kCustom).Type("array of {name, dM, dK, bounds, unit}").DefaultText("none")
      .Doc("modifiable parameters with explicit symmetric N x N topology matrices (per unit of the parameter)");
  s.Add("targets", SettingKind::kCustom).Required().Type("array of {name, frequency_hz, entries: [numbers]}")
      .Doc("desired eigenpairs (omega_i, u_i) with complete vectors (one number per dof)")
      .Ref("thesis B Table 7.3");
  s.Add("clamped", SettingKind::kCustom).Type("array of dofs").DefaultText("none")
      .Doc("dofs fixed to the ground for this study (removed; a target must be 0 there, an actuator is refused)");
  s.Add("solver", SettingKind::kChoice).Choices(SolverChoices()).Default("NLopt SLSQP")
      .Doc("NLP backend of Algorithm 1 (7.17) (equality R R^T = I: SLSQP or Ipopt)").Ref("thesis B eq. (7.17)");
  s.Add("sdp_solver", SettingKind::kChoice).Choices(SolverChoices()).Default("CSDP")
      .Doc("SDP backend of Algorithm 2 (7.21)").Ref("thesis B eq. (7.21)");
  s.Add("max_iterations", SettingKind::kInteger).Range(1, 1e6).Default(2000).Doc("iteration limit of each design solve");
  s.Add("passive_starts", SettingKind::kInteger).Range(1, 1000).Default(1)
      .Doc("starts of the passive assignment (DSM and Algorithm 1's initial guess 2)").Ref("thesis B §7.3.2");
}

const SettingsSchema& HybridSchema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    AddSpecSettings(s);
    s.Add("actuators", SettingKind::kCustom).Required().Type("array of dofs")
        .Doc("dofs with a unit control force: the columns of B").Ref("thesis B eq. (7.1)");
    s.Add("given_modifications", SettingKind::kCustom)
        .Type("{dsm, alg1_ig1, alg1_ig2, alg2: [x per parameter, SI]}").DefaultText("none (computed)")
        .Doc("evaluate these pipelines at the given modifications instead of designing them (e.g. thesis B Table 7.4)")
        .Ref("thesis B Tables 7.4-7.5");
    return s;
  }();
  return schema;
}

const SettingsSchema& SweepSchema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    AddSpecSettings(s);
    s.Add("nb_values", SettingKind::kNumbers).DefaultText("1 .. N")
        .Doc("numbers of actuators N_B: the first N_B dofs are actuated").Ref("thesis B §7.4.2, figure 7.2");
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

std::vector<int> Dofs(const io::JsonReader& r, int n) {
  std::vector<int> out;
  for (size_t i = 0; i < r.ArraySize(); ++i) out.push_back(static_cast<int>(r.At(i).IntegerInRange(0, n - 1)));
  return out;
}

HybridSpec ReadSpec(const io::Project& p, const io::JsonReader& s, const SettingsSchema& schema,
                    bool with_actuators) {
  if (!p.model.IsStructural())
    throw InputError(s.path(), "a project whose model is structural (lumped, beam) for a hybrid study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(schema, s, &p.model);
  const model::StructuralAnalysis& a = p.model.Analysis();
  const assign::AssignmentSpec as = assign::ReadAssignmentSpec(
      s, Eigen::MatrixXd(a.matrices.M), Eigen::MatrixXd(a.matrices.K), DofNames(p, a));
  HybridSpec h;
  h.M = as.M;
  h.K = as.K;
  h.dof_names = as.dof_names;
  h.parameters = as.parameters;
  for (size_t t = 0; t < as.targets.size(); ++t) {
    hybrid::HybridTarget ht;
    ht.name = as.targets[t].name;
    ht.frequency_hz = as.targets[t].frequency_hz;
    ht.u.resize(as.targets[t].entries.size());
    for (size_t j = 0; j < as.targets[t].entries.size(); ++j) {
      if (!as.targets[t].entries[j].prescribed)
        throw InputError(s.path() + ".targets[" + std::to_string(t) + "].entries[" + std::to_string(j) + "]",
                         "a number (hybrid assignment needs the complete desired vector)", "an unknown entry");
      ht.u(j) = as.targets[t].entries[j].value;
    }
    h.targets.push_back(std::move(ht));
  }
  if (in.Has("clamped")) h.clamped = Dofs(in.Reader("clamped"), h.dofs());
  if (with_actuators) h.actuators = Dofs(in.Reader("actuators"), h.dofs());
  else h.actuators = {h.clamped.empty() || h.clamped[0] != 0 ? 0 : 1};  // checked per N_B
  h.Validate(s.path(), "entries");
  return h;
}

hybrid::RankMinOptions Options(const StudySettings& in) {
  hybrid::RankMinOptions o;
  o.solver = in.String("solver");
  o.sdp_solver = in.String("sdp_solver");
  o.max_iterations = static_cast<int>(in.Integer("max_iterations"));
  o.passive_starts = static_cast<int>(in.Integer("passive_starts"));
  return o;
}

std::string Key(Pipeline p) {
  std::string k = hybrid::PipelinePrefix(p);
  return k.substr(0, k.size() - 1);
}

// Given modifications by pipeline key (dsm, alg1_ig1, alg1_ig2, alg2).
std::vector<std::pair<Pipeline, Eigen::VectorXd>> Given(const StudySettings& in, int nx) {
  std::vector<std::pair<Pipeline, Eigen::VectorXd>> out;
  if (!in.Has("given_modifications")) return out;
  const io::JsonReader g = in.Reader("given_modifications");
  g.RejectUnknownKeys({"dsm", "alg1_ig1", "alg1_ig2", "alg2"});
  for (Pipeline p : {Pipeline::kDsm, Pipeline::kAlg1Guess1, Pipeline::kAlg1Guess2, Pipeline::kAlg2})
    if (g.Has(Key(p))) out.emplace_back(p, g.Required(Key(p)).Vector(nx));
  return out;
}

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Bars are 0.8 x-units wide: bar h of group k at k (N_e + 1) + h + 1, a gap between groups.
double BarX(int k, int h, int ne) { return k * (ne + 1) + h + 1.0; }
double GroupX(int k, int ne) { return k * (ne + 1) + 0.5 * (ne + 1); }

std::string ShortTitle(Pipeline p) {
  switch (p) {
    case Pipeline::kActive: return "active";
    case Pipeline::kDsm: return "DSM";
    case Pipeline::kDsmActive: return "DSM+active";
    case Pipeline::kAlg1Guess1: return "Alg. 1 (g. 1)";
    case Pipeline::kAlg1Guess2: return "Alg. 1 (g. 2)";
    case Pipeline::kAlg2: return "Alg. 2";
  }
  return "";
}

Figure PipelinesFigure(const HybridSpec& s, const std::vector<PipelineReport>& reps) {
  Figure f;
  f.name = "pipelines";
  f.title = "Cosines and frequency errors per pipeline (thesis B Table 7.5)";
  f.link_x = true;
  Panel cos, err;
  cos.y_label = "cos(u_des, u_obt)";
  err.y_label = "|f_des - f_obt| [Hz]";
  const int ne = static_cast<int>(s.targets.size());
  for (int h = 0; h < ne; ++h) {
    Series c, e;
    c.label = e.label = s.targets[h].name + Fmt(" (%.2f Hz)", s.targets[h].frequency_hz);
    c.kind = e.kind = SeriesKind::kBars;
    c.color = e.color = h;
    for (size_t k = 0; k < reps.size(); ++k) {
      const double x = BarX(static_cast<int>(k), h, ne);
      c.x.push_back(x);
      e.x.push_back(x);
      c.y.push_back(reps[k].ok ? reps[k].cosine(h) : 0.0);
      e.y.push_back(reps[k].ok ? reps[k].freq_error_hz(h) : 0.0);
    }
    cos.series.push_back(std::move(c));
    err.series.push_back(std::move(e));
  }
  for (size_t k = 0; k < reps.size(); ++k) {
    cos.x_ticks.push_back({GroupX(static_cast<int>(k), ne), ShortTitle(reps[k].pipeline)});
    err.x_ticks.push_back({GroupX(static_cast<int>(k), ne), ShortTitle(reps[k].pipeline)});
  }
  cos.y_limits = std::make_pair(0.0, 1.05);
  f.panels = {std::move(cos), std::move(err)};
  return f;
}

Figure CosinesFigure(const HybridSpec& s, const std::vector<PipelineReport>& reps) {
  Figure f;
  f.name = "cosines";
  f.title = "Cosine of each target with its projection onto the allowable subspace, before and after the modification";
  Panel p;
  p.y_label = "cos(u, u_p) (7.22)";
  p.y_limits = std::make_pair(0.0, 1.05);
  const int ne = static_cast<int>(s.targets.size());
  const int groups = static_cast<int>(reps.size()) + 1;  // before, then each pipeline's after
  for (int h = 0; h < ne; ++h) {
    Series c;
    c.label = s.targets[h].name + Fmt(" (%.2f Hz)", s.targets[h].frequency_hz);
    c.kind = SeriesKind::kBars;
    c.color = h;
    for (int g = 0; g < groups; ++g) {
      c.x.push_back(BarX(g, h, ne));
      c.y.push_back(g == 0 ? reps.front().cos_before(h) : reps[g - 1].cos_after(h));
    }
    p.series.push_back(std::move(c));
  }
  p.x_ticks.push_back({GroupX(0, ne), "original"});
  for (size_t k = 0; k < reps.size(); ++k)
    p.x_ticks.push_back({GroupX(static_cast<int>(k) + 1, ne), ShortTitle(reps[k].pipeline)});
  f.panels.push_back(std::move(p));
  return f;
}

// u scaled to its largest entry = 1 (sign of the desired vector's largest entry).
Eigen::VectorXd Normalized(const Eigen::VectorXd& v, const Eigen::VectorXd& ref) {
  Eigen::Index i;
  ref.cwiseAbs().maxCoeff(&i);
  const double a = v.dot(ref) < 0 ? -1.0 : 1.0;
  const double m = v.cwiseAbs().maxCoeff();
  return m > 0 ? Eigen::VectorXd(a * v / m) : v;
}

Figure ModeShapesFigure(const HybridSpec& s, const std::vector<PipelineReport>& reps) {
  Figure f;
  f.name = "mode_shapes";
  f.title = "Desired and obtained eigenvectors (largest entry 1)";
  f.columns = static_cast<int>(s.targets.size());
  for (size_t h = 0; h < s.targets.size(); ++h) {
    Panel p;
    p.title = s.targets[h].name + Fmt(" (%.2f Hz)", s.targets[h].frequency_hz);
    p.x_label = "dof";
    p.x_unit = AxisUnit::kInteger;
    Series d;
    d.label = "desired";
    d.kind = SeriesKind::kLineMarkers;
    d.color = 7;
    d.width = 3.0f;
    const Eigen::VectorXd ud = Normalized(s.targets[h].u, s.targets[h].u);
    for (int j = 0; j < ud.size(); ++j) d.x.push_back(j + 1), d.y.push_back(ud(j));
    p.series.push_back(std::move(d));
    for (size_t k = 0; k < reps.size(); ++k) {
      const auto& r = reps[k];
      if (!r.ok || !hybrid::PipelineIsActive(r.pipeline)) continue;
      Series o;
      o.label = hybrid::PipelineTitle(r.pipeline);
      o.kind = SeriesKind::kLineMarkers;
      o.style = LineStyle::kDashed;
      o.color = static_cast<int>(k);
      const Eigen::VectorXd uo = Normalized(r.active.projected.col(h), s.targets[h].u);
      for (int j = 0; j < uo.size(); ++j) o.x.push_back(j + 1), o.y.push_back(uo(j));
      p.series.push_back(std::move(o));
    }
    f.panels.push_back(std::move(p));
  }
  f.link_x = false;
  return f;
}

StudyResult RunHybrid(const io::Project& p, const StudySpec& study, const RunControl& control) {
  StudyResult r;
  const io::JsonReader s(study.settings, study.path + ".settings");
  const StudySettings in(HybridSchema(), s, &p.model);
  const HybridSpec spec = ReadSpec(p, s, HybridSchema(), true);
  const HybridSpec red = spec.Reduced();
  const auto given = Given(in, static_cast<int>(red.parameters.size()));
  const hybrid::RankMinOptions options = Options(in);
  control.Report(0.05, "pipelines of Table 7.5");
  std::vector<PipelineReport> reps;
  if (given.empty()) {
    reps = hybrid::RunPipelines(spec, options);
  } else {
    reps.push_back(hybrid::EvaluateDesign(spec, Pipeline::kActive, Eigen::VectorXd::Zero(red.parameters.size())));
    for (const auto& [pl, x] : given) {
      reps.push_back(hybrid::EvaluateDesign(spec, pl, x, s.path() + ".given_modifications." + Key(pl)));
      if (pl == Pipeline::kDsm)
        reps.push_back(hybrid::EvaluateDesign(spec, Pipeline::kDsmActive, x));
    }
    r.log.push_back("modifications given (given_modifications): no design step");
  }
  control.Report(0.9, "report");
  const int ne = static_cast<int>(red.targets.size());
  for (int h = 0; h < ne; ++h) r.Set("cos_open_" + std::to_string(h + 1), reps.front().cos_before(h));
  bool any_ok = false;
  for (const auto& rep : reps) {
    const std::string pre = hybrid::PipelinePrefix(rep.pipeline);
    if (!rep.design.status.empty())
      r.log.push_back(hybrid::PipelineTitle(rep.pipeline) + ": " + rep.design.solver + " " + rep.design.status +
                      Fmt(", %.3g s", rep.design.seconds) + Fmt(", rank residual %.3g", rep.design.rank_residual));
    if (!rep.ok) {
      r.log.push_back(hybrid::PipelineTitle(rep.pipeline) + " failed: " + rep.message);
      continue;
    }
    any_ok = true;
    for (int h = 0; h < ne; ++h) {
      r.Set(pre + "freq_error_hz_" + std::to_string(h + 1), rep.freq_error_hz(h));
      r.Set(pre + "cos_" + std::to_string(h + 1), rep.cosine(h));
    }
    r.Set(pre + "norm_dM", rep.norm_dM);
    r.Set(pre + "norm_dK", rep.norm_dK);
    r.Set(pre + "norm_G", rep.norm_G);
    if (hybrid::PipelineIsActive(rep.pipeline)) {
      r.Set(pre + "assignment_residual", rep.active.assignment_residual);
      r.Set(pre + "spillover_hz", rep.active.spillover_hz);
    }
  }
  if (!any_ok) {
    r.status = StudyStatus::kError;
    r.message = "no pipeline succeeded: " + reps.front().message;
    return r;
  }
  // Table 7.5's layout: one row per quantity, one column per pipeline.
  Table t75;
  t75.columns = {"quantity"};
  for (const auto& rep : reps) t75.columns.push_back(Key(rep.pipeline));
  auto row = [&](const std::string& name, auto get) {
    std::vector<io::Json> cells = {name};
    for (const auto& rep : reps) cells.push_back(rep.ok ? io::Json(get(rep)) : io::Json("failed"));
    t75.rows.push_back(std::move(cells));
  };
  for (int h = 0; h < ne; ++h) {
    row("freq_error_hz_" + std::to_string(h + 1), [h](const PipelineReport& x) { return x.freq_error_hz(h); });
    row("cos_" + std::to_string(h + 1), [h](const PipelineReport& x) { return x.cosine(h); });
  }
  row("norm_dM", [](const PipelineReport& x) { return x.norm_dM; });
  row("norm_dK", [](const PipelineReport& x) { return x.norm_dK; });
  row("norm_G", [](const PipelineReport& x) { return x.norm_G; });
  for (int h = 0; h < ne; ++h)
    row("cos_subspace_" + std::to_string(h + 1), [h](const PipelineReport& x) { return x.cos_after(h); });
  r.tables.emplace_back("pipelines", std::move(t75));

  Table mods;
  mods.columns = {"parameter", "unit", "original"};
  std::vector<const PipelineReport*> designed;
  for (const auto& rep : reps)
    if (rep.pipeline != Pipeline::kActive && rep.pipeline != Pipeline::kDsmActive) designed.push_back(&rep);
  for (const auto* rep : designed) mods.columns.push_back(Key(rep->pipeline));
  for (size_t q = 0; q < red.parameters.size(); ++q) {
    const auto& par = red.parameters[q];
    std::vector<io::Json> cells = {par.name, par.unit, std::isfinite(par.original) ? io::Json(par.original) : io::Json("-")};
    for (const auto* rep : designed) cells.push_back(rep->x(q));
    mods.rows.push_back(std::move(cells));
  }
  r.tables.emplace_back("modifications", std::move(mods));
  for (const auto& rep : reps) {
    if (!rep.ok) continue;
    const std::string pre = hybrid::PipelinePrefix(rep.pipeline);
    r.tables.emplace_back(pre + "M", MatrixTable(rep.M));
    r.tables.emplace_back(pre + "K", MatrixTable(rep.K));
    r.tables.emplace_back(pre + "B", MatrixTable(rep.B));
    if (rep.G.size()) r.tables.emplace_back(pre + "G", MatrixTable(rep.G));
  }
  std::vector<PipelineReport> shown;
  for (const auto& rep : reps)
    if (rep.ok) shown.push_back(rep);
  r.figures.push_back(PipelinesFigure(red, shown));
  r.figures.push_back(CosinesFigure(red, shown));
  r.figures.push_back(ModeShapesFigure(red, shown));
  control.Report(1.0, "done");
  return r;
}

std::vector<int> NbValues(const StudySettings& in, const HybridSpec& spec) {
  std::vector<int> nb;
  const int free = spec.dofs() - static_cast<int>(spec.clamped.size());
  if (in.Has("nb_values")) {
    const auto v = in.Numbers("nb_values");
    for (size_t i = 0; i < v.size(); ++i) {
      if (v[i] != std::floor(v[i]) || v[i] < 1 || v[i] > free)
        throw InputError(in.Reader("nb_values").path() + "[" + std::to_string(i) + "]",
                         "an integer in 1.." + std::to_string(free), Fmt("%g", v[i]));
      nb.push_back(static_cast<int>(v[i]));
    }
  } else {
    for (int k = 1; k <= free; ++k) nb.push_back(k);
  }
  for (size_t i = 0; i < nb.size(); ++i)
    for (int c : spec.clamped)
      if (c < nb[i])
        throw InputError(in.Reader("clamped").path(),
                         "no clamped dof among the first N_B = " + std::to_string(nb[i]) + " (actuated) dofs",
                         "dof " + std::to_string(c));
  return nb;
}

Figure SweepFigure(const hybrid::SweepResult& sw) {
  Figure f;
  f.name = "nb_sweep";
  f.title = "Cosine onto the modified allowable subspace and time against N_B (thesis B figure 7.2)";
  Panel c, t;
  c.y_label = "cos(u, u_p)";
  c.y_limits = std::make_pair(0.0, 1.05);
  t.x_label = "N_B";
  t.y_label = "time [s]";
  t.y_scale = AxisScale::kLog10;
  c.x_unit = t.x_unit = AxisUnit::kInteger;
  Series c0, c1, c2, t1, t2;
  c0.label = "original";
  c0.style = LineStyle::kDotted;
  c0.color = 7;
  c1.label = t1.label = "Algorithm 1 (initial guess 2)";
  c2.label = t2.label = "Algorithm 2";
  c1.color = t1.color = 0;
  c2.color = t2.color = 1;
  for (Series* s : {&c0, &c1, &c2, &t1, &t2}) s->kind = SeriesKind::kLineMarkers;
  for (const auto& row : sw.rows) {
    c0.x.push_back(row.nb), c0.y.push_back(row.cos_open);
    c1.x.push_back(row.nb), c1.y.push_back(row.cos_alg1);
    c2.x.push_back(row.nb), c2.y.push_back(row.cos_alg2);
    t1.x.push_back(row.nb), t1.y.push_back(std::max(row.seconds_alg1, 1e-6));
    t2.x.push_back(row.nb), t2.y.push_back(std::max(row.seconds_alg2, 1e-6));
  }
  c.series = {c0, c1, c2};
  t.series = {t1, t2};
  f.panels = {std::move(c), std::move(t)};
  return f;
}

StudyResult RunSweep(const io::Project& p, const StudySpec& study, const RunControl& control) {
  StudyResult r;
  const io::JsonReader s(study.settings, study.path + ".settings");
  const StudySettings in(SweepSchema(), s, &p.model);
  const HybridSpec spec = ReadSpec(p, s, SweepSchema(), false);
  const std::vector<int> nb = NbValues(in, spec);
  control.Report(0.02, "N_B sweep");
  const hybrid::SweepResult sw = hybrid::SweepActuators(spec, nb, Options(in));
  r.log.push_back("passive design (initial guess 2): " + sw.passive_status + Fmt(", %.3g s", sw.passive_seconds));
  Table t;
  t.columns = {"nb", "cos_open", "cos_alg1", "cos_alg2", "seconds_alg1", "seconds_alg2", "status_alg1", "status_alg2"};
  double total1 = 0, total2 = 0, min1 = 1, min2 = 1;
  for (const auto& row : sw.rows) {
    t.rows.push_back({static_cast<double>(row.nb), row.cos_open, row.cos_alg1, row.cos_alg2, row.seconds_alg1,
                      row.seconds_alg2, row.status_alg1, row.status_alg2});
    total1 += row.seconds_alg1;
    total2 += row.seconds_alg2;
    min1 = std::min(min1, row.cos_alg1);
    min2 = std::min(min2, row.cos_alg2);
    const std::string n = std::to_string(row.nb);
    r.Set("cos_open_nb" + n, row.cos_open);
    r.Set("cos_alg1_nb" + n, row.cos_alg1);
    r.Set("cos_alg2_nb" + n, row.cos_alg2);
  }
  r.Set("seconds_alg1_total", total1);
  r.Set("seconds_alg2_total", total2);
  r.Set("seconds_passive", sw.passive_seconds);
  r.Set("cos_alg1_min", min1);
  r.Set("cos_alg2_min", min2);
  r.tables.emplace_back("sweep", std::move(t));
  r.figures.push_back(SweepFigure(sw));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType HybridStudyType() {
  StudyType t;
  t.type = "hybrid";
  t.description = "Hybrid eigenstructure assignment: rank minimization (Algorithms 1, 2) then active partial "
                  "assignment, against DSM and active control alone (thesis B ch. 7, Table 7.5)";
  t.figures = {"pipelines", "cosines", "mode_shapes"};
  t.settings = HybridSchema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) {
    const HybridSpec h = ReadSpec(p, s, HybridSchema(), true);
    const StudySettings in(HybridSchema(), s, &p.model);
    Given(in, static_cast<int>(h.Reduced().parameters.size()));
  };
  t.run = RunHybrid;
  return t;
}
EW_REGISTER_STUDY_TYPE(HybridStudyType);

StudyType HybridSweepStudyType() {
  StudyType t;
  t.type = "hybrid_sweep";
  t.description = "Hybrid eigenstructure assignment for N_B = 1 .. N actuators: cosine and time of both "
                  "rank-minimization algorithms (thesis B §7.4.2, figure 7.2)";
  t.figures = {"nb_sweep"};
  t.settings = SweepSchema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) {
    const HybridSpec h = ReadSpec(p, s, SweepSchema(), false);
    NbValues(StudySettings(SweepSchema(), s, &p.model), h);
  };
  t.run = RunSweep;
  return t;
}
EW_REGISTER_STUDY_TYPE(HybridSweepStudyType);

}  // namespace ew
