// Study "pareto": the Pareto front of bandwidth against mass of a parametric structure (thesis A
// §6-5, §6-6, §6-7; the block with a hole over the hole height Hy), with what is read off it.
//
//   * the front ωb*(Hy) by nested optimization of x_c = {Kp, ωc} at each value (figures 6-6,
//     6-10, 6-14) on the PDSS model, for one or both mode orderings of its local models, with
//     the mode switches of the shape-ordered model as vertical lines;
//   * true-model points at chosen values (the structure re-solved; "confirmed on the true
//     model", Table 6-4);
//   * the optimal mass against the weight α of eq. (2-4) (figures 6-7, 6-11) and at listed α
//     (Table 6-6's columns read off the front);
//   * the contours of eq. (6-10), (6-11) at one α touching the front at its local minima
//     (figure 6-12);
//   * one fixed controller on a few structures (§6-7, figure 6-15).
//
// Quantities (the first ordering's front; other orderings prefixed with the ordering's name):
// Hy_opt_percent (<parameter>_opt for other parameters), m_opt, wb_opt, wc_opt, Kp_opt, pm_deg,
// gm_db (first phase crossover), gm_min_db (smallest |GM|, MATLAB's margin), points_feasible,
// iterations, evaluations, mode_switches; true_wb_<p>, true_wc_<p>, true_Kp_<p> per true-model
// value and true_front_error_<ordering> (mean |ωb*_PDSS − ωb*_true| / ωb*_true over them);
// step_rise_time_s, step_overshoot_percent, step_settling_time_s at the optimum;
// m_opt_alpha_<α>, Hy_opt_percent_alpha_<α>, wb_opt_alpha_<α> per listed α; contour_minima, contour_obj_<k>, contour_m_<k>; fixed_hinf_<p> per fixed-controller value.
// Tables: front (one row per value), optimum (Table 6-4 layout), alpha.
//
// Settings (docs/schema.md): parameter, values ({from, to, step} or a list), bounds {parameter,
// Kp, omega_c, omega_b}, start {Kp, omega_c, omega_b}, weight {A, M}, method ("nested",
// "integrated"), nested {lambda, step0, delta, starts, max_iterations, max_line_iterations},
// integrated {starts, max_iterations}, pdss {samples, order, modes, scaling, underdetermined},
// orderings (["shape"], ["shape", "frequency"]), true_model {values}, alpha {values, grid
// {from, to, count}}, contour_alpha, fixed_controller {at | Kp, omega_c, omega_b; values}, exchange
// {w_min, w_max, initial_frequencies, max_exchange_rounds, hinf_tolerance}, solver, seed,
// threads, mesh [nx, ny].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cso/pareto.h"
#include "cso/plant_family.h"
#include "lti/frequency_response.h"
#include "lti/loop.h"
#include "lti/time_response.h"
#include "lti/tunable.h"
#include "pdss/sampling.h"
#include "study/presentation.h"
#include "study/registry.h"
#include "study/common_settings.h"
#include "study/structural_settings.h"

namespace ew {

namespace {

struct FixedController {
  bool enabled = false;
  double at = std::nan("");  // a value of the front whose optimum gives Kp, ωc, ωb
  double kp = 0.0, omega_c = 0.0, omega_b = 0.0;
  std::vector<double> values;
};

struct ParetoSettings {
  std::string parameter = "Hy_percent";
  cso::ParetoOptions front;
  cso::PdssFamilyOptions pdss;
  std::vector<pdss::ModeOrder> orderings;
  std::vector<double> true_values;
  std::vector<double> alphas;      // listed α: quantities and table
  std::vector<double> alpha_grid;  // the α sweep figure
  double contour_alpha = 0;
  FixedController fixed;
  int nx = 0, ny = 0;  // 0: the model's mesh
};

const char* OrderingName(pdss::ModeOrder o) { return NameOf(ModeOrderNames(), o).c_str(); }

// A value as a quantity-name suffix: 36 -> "36", 35.5 -> "35.5", 0.4 -> "0.4".
std::string Tag(double v) { return optim::FormatNumber(v); }

// The quantity of the optimal parameter value: Hy_opt_percent for the hole height (issue 6's
// name), <parameter>_opt otherwise.
std::string OptName(const std::string& parameter) {
  return parameter == "Hy_percent" ? "Hy_opt_percent" : parameter + "_opt";
}

// A list of values or {from, to, step}.
std::vector<double> ReadValues(const io::JsonReader& r, size_t max_count) {
  std::vector<double> out;
  if (r.Has("from") || r.Has("to") || r.Has("step")) {
    r.RejectUnknownKeys({"from", "to", "step"});
    const double from = r.Required("from").Number(), to = r.Required("to").Number();
    const double step = r.Required("step").PositiveNumber();
    if (to < from) r.Required("to").Fail("a value >= from");
    if ((to - from) / step + 1 > double(max_count))
      r.Required("step").Fail("a step giving at most " + std::to_string(max_count) + " values");
    for (int k = 0;; ++k) {
      const double v = from + k * step;
      if (v > to + 1e-9 * std::max(1.0, std::abs(to))) break;
      out.push_back(std::round(v * 1e9) / 1e9);
    }
    return out;
  }
  const Eigen::VectorXd v = r.Vector();
  if (v.size() == 0) r.Fail("at least one value");
  if ((size_t)v.size() > max_count) r.Fail("at most " + std::to_string(max_count) + " values");
  out.assign(v.data(), v.data() + v.size());
  return out;
}

io::StructuralModel StudyModel(const io::Project& p, const ParetoSettings& w) {
  return StructuralModelOnMesh(p, w.nx, w.ny);
}

// Eq. (6-2) and §6-5's settings are the defaults (the block of thesis A chapter 6); the backend
// is the cso study's, NLopt SLSQP, the browser's backend natively too.
cso::CsoOptions FrontDefaults() {
  cso::CsoOptions o;
  o.solver = "NLopt SLSQP";
  o.p = {5, 85};
  o.kp = {1e8, 1e10};
  o.omega_c = {2e3, 5e3};
  o.omega_b = {5e2, 5e3};
  o.start = {5, 1e9, 3e3, 600};
  o.lambda = 0.5;
  o.step0 = 200;
  o.delta = 1;
  o.max_iterations = 100;
  o.w_min = 10;
  o.w_max = 1e6;
  return o;
}

// The PDSS model of the block (thesis A §6-4: 4 samples, 4 modes, mo = 3); a lumped model's
// samples are 4 equally spaced in the bounds, with all its modes.
cso::PdssFamilyOptions PdssDefaults(bool block, const cso::Interval& p) {
  cso::PdssFamilyOptions o;
  o.samples = {5, 32, 59, 85};
  o.order = 3;
  o.local.modes = 4;
  o.local.scaling = pdss::ModeScaling::kMass;
  o.fit.underdetermined = pdss::Underdetermined::kMinimumNormScaled;
  if (!block) {
    o.samples = {p.lower, p.lower + (p.upper - p.lower) / 3, p.lower + 2 * (p.upper - p.lower) / 3, p.upper};
    o.local.modes = 0;
  }
  return o;
}

const char* kValuesType = "array of numbers, or {from, to, step}";

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    const cso::CsoOptions d = FrontDefaults();
    const cso::ParetoOptions f;
    SettingsSchema s;
    s.Add("parameter", SettingKind::kString).DefaultText("Hy_percent (block_with_hole), m (lumped)")
        .Doc("the structural parameter of the front");
    s.Add("values", SettingKind::kCustom).Type(kValuesType).DefaultText("every integer in the bounds")
        .Doc("parameter values of the front, in the bounds, at most 2000");
    AddCsoCommonSettings(s, d);
    s.Add("start", SettingKind::kObject).Doc("start of the controller and bandwidth at each value");
    s.Add("start.Kp", SettingKind::kPositive).Default(d.start.kp).Doc("controller gain");
    s.Add("start.omega_c", SettingKind::kPositive).Unit("rad/s").Default(d.start.omega_c).Doc("lead frequency");
    s.Add("start.omega_b", SettingKind::kPositive).Unit("rad/s").Default(d.start.omega_b).Doc("bandwidth");
    s.Add("method", SettingKind::kChoice).Choices({"nested", "integrated"}).Default("nested")
        .Doc("optimization at each value").Ref("thesis A §5-2, §5-3");
    s.Add("nested", SettingKind::kObject).Doc("the nested method").Ref("thesis A §5-3");
    s.Add("nested.lambda", SettingKind::kNumber).Range(0, 1).Default(d.lambda)
        .Doc("step reduction in (0, 1): 0.5 dichotomous, 0.618 golden").Ref("thesis A eq. (5-4)");
    s.Add("nested.step0", SettingKind::kPositive).Unit("rad/s").Default(d.step0).Doc("first step s(0) of ωb");
    s.Add("nested.delta", SettingKind::kPositive).Unit("rad/s").Default(d.delta).Doc("stop when the step is below δ");
    s.Add("nested.starts", SettingKind::kInteger).Range(1, 10000).Default(d.starts).Doc("random starts");
    s.Add("nested.max_iterations", SettingKind::kInteger).Range(1, 1000000).Default(d.max_iterations)
        .Doc("iterations per NLP solve");
    s.Add("nested.max_line_iterations", SettingKind::kInteger).Range(1, 100000).Default(d.max_line_iterations)
        .Doc("line-search steps");
    s.Add("integrated", SettingKind::kObject).Doc("the integrated method").Ref("thesis A §5-2");
    s.Add("integrated.starts", SettingKind::kInteger).Range(1, 10000).Default(d.starts).Doc("random starts");
    s.Add("integrated.max_iterations", SettingKind::kInteger).Range(1, 1000000).Default(d.max_iterations)
        .Doc("iterations per NLP solve");
    AddPdssFamilySettings(s, PdssDefaults(true, d.p), false, "5, 32, 59, 85 (block), 4 equally spaced in the bounds (lumped)",
                          "4 (block), all computed (lumped)");
    s.Add("orderings", SettingKind::kCustom).Type("array of \"shape\", \"frequency\"").Default(io::Json::array({"shape"}))
        .Doc("mode orderings of the PDSS model, one front each").Ref("thesis A §3-3");
    s.Add("true_model", SettingKind::kObject).Doc("points confirmed on the true model").Ref("thesis A Table 6-4");
    s.Add("true_model.values", SettingKind::kCustom).Type(kValuesType).DefaultText("none")
        .Doc("values where the structure is re-solved");
    s.Add("alpha", SettingKind::kObject).Doc("the optimum against the mass weight α").Ref("thesis A eq. (2-4)");
    s.Add("alpha.values", SettingKind::kNumbers).DefaultText("none").Doc("α of the quantities and table, each >= 0");
    s.Add("alpha.grid", SettingKind::kObject).DefaultText("0 … 10 by 0.025").Doc("α of the sweep figure");
    s.Add("alpha.grid.from", SettingKind::kNonNegative).Required();
    s.Add("alpha.grid.to", SettingKind::kNonNegative).Required().Doc("> from");
    s.Add("alpha.grid.count", SettingKind::kInteger).Range(2, 100000).Required();
    s.Add("contour_alpha", SettingKind::kNonNegative).Default(0.4).Doc("α of the contour figure").Ref("thesis A figure 6-12");
    s.Add("fixed_controller", SettingKind::kObject).Doc("one controller on several structures").Ref("thesis A §6-7");
    s.Add("fixed_controller.at", SettingKind::kNumber).Doc("a value of the front whose optimum gives Kp, omega_c, omega_b");
    s.Add("fixed_controller.Kp", SettingKind::kPositive).Doc("or the controller itself (with omega_c, omega_b)");
    s.Add("fixed_controller.omega_c", SettingKind::kPositive).Unit("rad/s");
    s.Add("fixed_controller.omega_b", SettingKind::kPositive).Unit("rad/s");
    s.Add("fixed_controller.values", SettingKind::kCustom).Type(kValuesType).Required()
        .Doc("structures to evaluate it on, at most 50");
    s.Add("threads", SettingKind::kInteger).Range(1, 64).Default(f.threads).Doc("points solved in parallel");
    AddBlockMeshSetting(s);
    return s;
  }();
  return schema;
}

ParetoSettings ReadSettings(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural() || (p.model.type != "lumped" && p.model.type != "block_with_hole"))
    throw InputError(s.path(), "a project whose model is lumped or block_with_hole for a pareto study",
                     "model type \"" + p.model.type + "\"");
  const StudySettings in(Schema(), s, &p.model);
  ParetoSettings w;
  ReadBlockMesh(p, s, &w.nx, &w.ny);
  const io::StructuralModel model = StudyModel(p, w);
  const bool block = p.model.type == "block_with_hole";
  w.parameter = in.Has("parameter") ? in.String("parameter") : block ? "Hy_percent" : "m";
  if (std::string why = pdss::CheckParameterName(model, w.parameter); !why.empty())
    (s.Has("parameter") ? s.Required("parameter") : s).FailMessage("expected " + why);

  cso::CsoOptions& o = w.front.cso;
  o = FrontDefaults();
  ReadCsoCommon(in, o);
  o.start.kp = in.Number("start.Kp");
  o.start.omega_c = in.Number("start.omega_c");
  o.start.omega_b = in.Number("start.omega_b");
  w.front.nested = in.String("method") == "nested";
  o.lambda = in.Number("nested.lambda");
  if (!(o.lambda > 0 && o.lambda < 1)) in.Reader("nested.lambda").Fail("a step reduction in (0, 1)");
  o.step0 = in.Number("nested.step0");
  o.delta = in.Number("nested.delta");
  const std::string method = w.front.nested ? "nested" : "integrated";
  o.starts = (int)in.Integer(method + ".starts");
  o.max_iterations = (int)in.Integer(method + ".max_iterations");
  o.max_line_iterations = (int)in.Integer("nested.max_line_iterations");
  w.front.threads = (int)in.Integer("threads");

  // The values of the front: every admissible value on the mesh in the bounds by default.
  auto check_point = [&](double v, const std::string& path) {
    pdss::CheckParameterPoint(model, {w.parameter}, Eigen::VectorXd::Constant(1, v), path);
  };
  auto read_points = [&](const io::JsonReader& r, size_t max_count) {
    std::vector<double> v = ReadValues(r, max_count);
    for (size_t k = 0; k < v.size(); ++k) {
      const std::string path = r.path() + (r.Has("from") ? "" : "[" + std::to_string(k) + "]");
      if (v[k] < o.p.lower || v[k] > o.p.upper)
        (r.Has("from") ? r : r.At(k)).Fail("a value in the bounds [" + Tag(o.p.lower) + ", " +
                                           Tag(o.p.upper) + "] of " + w.parameter);
      check_point(v[k], path);
    }
    return v;
  };
  if (in.Has("values")) {
    w.front.values = read_points(in.Reader("values"), 2000);
  } else {
    for (double x = o.p.lower; x <= o.p.upper + 1e-9; x += 1.0) w.front.values.push_back(x);
    for (size_t k = 0; k < w.front.values.size(); ++k) check_point(w.front.values[k], s.path() + ".values");
  }
  o.start.p = w.front.values[0];
  if (auto bad = w.front.Validate()) throw InputError(s.path() + "." + bad->field, bad->message);

  w.pdss = PdssDefaults(block, o.p);
  w.pdss.threads = w.front.threads;
  ReadPdssFamily(in, model, w.parameter, false, w.pdss);
  const io::Json& default_orderings = Schema().Find("orderings")->default_value;
  const io::JsonReader ord = in.Has("orderings") ? in.Reader("orderings")
                                                 : io::JsonReader(default_orderings, s.path() + ".orderings");
  for (size_t k = 0; k < ord.ArraySize(); ++k) {
    const pdss::ModeOrder m = ValueOf(ModeOrderNames(), ord.At(k).OneOf({"shape", "frequency"}));
    if (std::find(w.orderings.begin(), w.orderings.end(), m) != w.orderings.end())
      ord.At(k).Fail("an ordering not listed before");
    w.orderings.push_back(m);
  }
  if (w.orderings.empty()) ord.Fail("at least one ordering");
  if (in.Has("true_model.values")) w.true_values = read_points(in.Reader("true_model.values"), 2000);
  if (in.Has("alpha.values")) {
    const std::vector<double> x = in.Numbers("alpha.values");
    for (size_t k = 0; k < x.size(); ++k)
      if (!(x[k] >= 0)) in.Reader("alpha.values").At(k).Fail("a non-negative weight");
    w.alphas = x;
  }
  w.alpha_grid.clear();
  if (in.Has("alpha.grid")) {
    const double from = in.Number("alpha.grid.from"), to = in.Number("alpha.grid.to");
    const long n = in.Integer("alpha.grid.count");
    if (!(to > from)) in.Reader("alpha.grid.to").Fail("a value > from");
    for (long k = 0; k < n; ++k) w.alpha_grid.push_back(from + (to - from) * k / double(n - 1));
  } else {
    for (int k = 0; k <= 400; ++k) w.alpha_grid.push_back(k * 0.025);  // α = 0 … 10
  }
  w.contour_alpha = in.Number("contour_alpha");
  if (in.Has("fixed_controller")) {
    const io::JsonReader f = in.Reader("fixed_controller");
    w.fixed.enabled = true;
    if (in.Has("fixed_controller.at")) {
      // The optimum of the front at this value (§6-7: "based on the controlled-structure with
      // m ≈ 605 kg"): Kp, ωc and the ωb of Wp.
      const io::JsonReader at = in.Reader("fixed_controller.at");
      if (f.Has("Kp") || f.Has("omega_c") || f.Has("omega_b"))
        at.Fail("either `at` (a value of the front) or Kp, omega_c, omega_b, not both");
      w.fixed.at = at.Number();
      if (std::none_of(w.front.values.begin(), w.front.values.end(),
                       [&](double v) { return std::abs(v - w.fixed.at) < 1e-9; }))
        at.Fail("one of the front's values");
    } else {
      w.fixed.kp = f.Required("Kp").PositiveNumber();
      w.fixed.omega_c = f.Required("omega_c").PositiveNumber();
      w.fixed.omega_b = f.Required("omega_b").PositiveNumber();
    }
    w.fixed.values = read_points(in.Reader("fixed_controller.values"), 50);
  }
  return w;
}

// What identifies the model for the result (RunStudy's cache adds the settings): the model's JSON
// without descriptions, channel names and the value of the swept parameter.
std::string ModelKey(const io::Project& p, const StudySpec& spec) {
  if (!p.document.contains("model")) return {};
  const ParetoSettings w = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  io::Json m = p.document["model"];
  for (const char* k : {"description", "input_names", "output_names"}) m.erase(k);
  if (m.contains("block")) m["block"].erase(w.parameter);
  if (m.contains("network") && m["network"].contains("parameters"))
    for (auto& q : m["network"]["parameters"])
      if (q.contains("name") && q["name"] == w.parameter) q.erase("value");
  return m.dump();
}

// |S| and 1/|Wp| of one loop on an adaptive grid of L (figure 6-15).
LoopCurves SensitivityOf(const lti::StateSpace& g, const lti::LeadRollOffController& c,
                         const lti::PerformanceWeight& wp, double w_min, double w_max) {
  const lti::OneDofLoop lp = lti::MakeOneDofLoop(g, c.ToStateSpace());
  return LoopCurvesOnGrid(g, c, wp, lti::AdaptiveFrequencyGrid(lp.L, w_min, w_max, 600));
}

void InspectOptimum(const cso::PlantFamily& family, const cso::ParetoPoint& pt, const cso::CsoOptions& o,
                    const std::string& parameter, StudyResult& r) {
  const cso::DesignPoint& d = pt.result.x;
  const lti::LeadRollOffController C(d.kp, d.omega_c);
  const lti::PerformanceWeight Wp(d.omega_b, o.A, o.M);
  const lti::StateSpace g = family.plant(pt.p);
  const lti::LoopAnalysis a = lti::AnalyzeLoop(g, C, Wp);
  const std::string at = " at the optimum (" + parameter + " = " + Tag(pt.p) + ", omega_b = " +
                         optim::FormatNumber(std::round(d.omega_b * 100) / 100) + " rad/s)";
  const std::vector<double> w = lti::AdaptiveFrequencyGrid(a.loop.L, 1e2, 1e6, 800);
  const lti::BodeData bl = lti::Bode(a.loop.L, 0, 0, w);

  Figure bode;
  bode.name = "optimum_loop";
  bode.title = "Loop transfer L = CG" + at;
  BodePanels bp = MakeBodePanels({"|L| [dB]", "arg L [deg]", "frequency [rad/s]"});
  bp.Add("|L|", "arg L", w, bl.magnitude_db, bl.phase_deg);
  for (const auto& c : a.margins.gain_crossovers)
    bp.Mark({c.omega, "", 2, "PM " + optim::FormatNumber(std::round(c.phase_margin_deg * 10) / 10)}, true, false);
  for (const auto& c : a.margins.phase_crossovers)
    bp.Mark({c.omega, "", 3, "GM " + optim::FormatNumber(std::round(c.gain_margin_db * 10) / 10)}, false, true);
  bode.panels = std::move(bp).Take();
  r.figures.push_back(std::move(bode));

  Figure sens;
  sens.name = "optimum_sensitivity";
  sens.title = "Sensitivity" + at + ": ||Wp S||inf = " + optim::FormatNumber(a.wps.norm);
  sens.panels.push_back(SensitivityPanel(LoopCurvesOnGrid(g, C, Wp, w), "frequency [rad/s]", "magnitude"));
  r.figures.push_back(std::move(sens));

  // About 40 closed-loop time constants 1/ωb.
  const double tf = 40.0 / d.omega_b;
  const lti::TimeResponse step = lti::StepResponse(a.loop.T, tf, 4000);
  const lti::TimeResponse dist = lti::StepResponse(a.loop.SG, tf, 4000);
  const lti::StepInfo si = lti::ComputeStepInfo(step, std::nan(""));
  r.Set("step_rise_time_s", si.rise_time);
  r.Set("step_overshoot_percent", si.overshoot_percent);
  r.Set("step_settling_time_s", si.settling_time);
  Figure tr;
  tr.name = "optimum_step";
  tr.title = "Step responses" + at + ": overshoot " +
             optim::FormatNumber(std::round(si.overshoot_percent * 10) / 10) + " %";
  tr.link_x = true;
  Panel p1;
  p1.y_label = "y (reference step)";
  p1.legend = false;
  p1.series.push_back({"r -> y", step.t, step.y});
  Panel p2;
  p2.y_label = "y (input force step) [m/N]";
  p2.x_label = "time [s]";
  p2.legend = false;
  p2.series.push_back({"d -> y", dist.t, dist.y});
  tr.panels = {std::move(p1), std::move(p2)};
  r.figures.push_back(std::move(tr));
}

struct Front {
  std::string name;  // "shape", "frequency"
  cso::PlantFamily family;
  cso::ParetoFront result;
  std::vector<cso::ModeSwitch> switches;
};

StudyResult Compute(const io::Project& p, const ParetoSettings& w, const RunControl& control) {
  const io::StructuralModel model = StudyModel(p, w);
  StudyResult r;
  const cso::CsoOptions& o = w.front.cso;
  const double wb_bar = o.omega_b.upper;
  const auto mass_of = cso::MassFunction(model, w.parameter);
  const auto mass = [&mass_of](double v) { return mass_of ? mass_of(v) : v; };
  const double m_bar = std::max(mass(o.p.lower), mass(o.p.upper));
  const size_t jobs = w.orderings.size() + (w.true_values.empty() ? 0 : 1);
  size_t job = 0;
  auto progress_for = [&](const std::string& what) {
    const double from = 0.05 + 0.9 * double(job) / double(jobs), span = 0.9 / double(jobs);
    // The solver panel: one entry per finished point, cost ω̄b/ωb*(p) (eq. (2-4) at α = 0),
    // infeasibility 1 for a point without a feasible design.
    return [&control, from, span, what, wb_bar, job](size_t done, size_t total, const cso::ParetoPoint& pt) {
      control.Report(from + span * double(done) / double(total),
                     what + ": " + std::to_string(done) + "/" + std::to_string(total) + " points");
      control.ReportIteration(int(job * total + done), pt.ok() ? wb_bar / pt.result.x.omega_b : 0.0,
                              pt.ok() ? 0.0 : 1.0);
      return !control.Cancelled();
    };
  };
  auto cancelled = [&r](const std::string& where) {
    r.status = StudyStatus::kCancelled;
    r.message = "cancelled in " + where;
    return r;
  };

  std::vector<Front> fronts;
  for (pdss::ModeOrder ordering : w.orderings) {
    Front f;
    f.name = OrderingName(ordering);
    control.Report(0.05 + 0.9 * double(job) / double(jobs),
                   "PDSS model (" + f.name + " ordering) from " + std::to_string(w.pdss.samples.size()) + " samples");
    cso::PdssFamilyOptions po = w.pdss;
    po.local.order = ordering;
    try {
      std::shared_ptr<const pdss::PdssModel> fitted;
      f.family = cso::PdssModelFamily(model, w.parameter, po, 0, 0, &fitted);
      r.log.push_back(f.family.name + ", " + f.name + " ordering, from " +
                      std::to_string(w.pdss.samples.size()) + " samples: r2 = " +
                      optim::FormatNumber(fitted->residual_norm) +
                      (fitted->warning.empty() ? "" : "; " + fitted->warning));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      r.status = StudyStatus::kError;
      r.message = "PDSS model (" + f.name + " ordering): " + e.what();
      return r;
    }
    if (control.Cancelled()) return cancelled("the PDSS model");
    cso::ParetoOptions po2 = w.front;
    po2.progress = progress_for("front (" + f.name + " ordering)");
    f.result = cso::ComputeParetoFront(f.family, po2);
    ++job;
    if (f.result.status == cso::CsoStatus::kCancelled) return cancelled("the front (" + f.name + " ordering)");
    if (f.result.status == cso::CsoStatus::kInvalidInput) throw InputError("settings", f.result.message);
    if (ordering == pdss::ModeOrder::kShape) f.switches = cso::ModeSwitches(f.family, w.front.values);
    r.log.push_back("front (" + f.name + " ordering): " + f.result.message + ", " +
                    std::to_string(f.result.iterations) + " NLP iterations, " +
                    std::to_string(f.result.evaluations) + " evaluations in " +
                    optim::FormatNumber(f.result.wall_seconds) + " s");
    for (const auto& pt : f.result.points)
      if (!pt.ok())
        r.log.push_back("  " + w.parameter + " = " + Tag(pt.p) + ": " + cso::ToString(pt.result.status) +
                        " (" + pt.result.message + ")");
    fronts.push_back(std::move(f));
  }

  cso::ParetoFront truth;
  if (!w.true_values.empty()) {
    const cso::PlantFamily tf = cso::TrueModelFamily(model, w.parameter);
    cso::ParetoOptions to = w.front;
    to.values = w.true_values;
    to.progress = progress_for("true model");
    truth = cso::ComputeParetoFront(tf, to);
    ++job;
    if (truth.status == cso::CsoStatus::kCancelled) return cancelled("the true-model points");
    r.log.push_back("true model: " + truth.message + " in " + optim::FormatNumber(truth.wall_seconds) + " s");
    for (const auto& pt : truth.points) {
      if (!pt.ok()) {
        r.log.push_back("  true model at " + w.parameter + " = " + Tag(pt.p) + ": " +
                        cso::ToString(pt.result.status) + " (" + pt.result.message + ")");
        continue;
      }
      r.Set("true_wb_" + Tag(pt.p), pt.result.x.omega_b);
      r.Set("true_wc_" + Tag(pt.p), pt.result.x.omega_c);
      r.Set("true_Kp_" + Tag(pt.p), pt.result.x.kp);
    }
  }

  // How well each PDSS front follows the true model (figure 6-6's comparison): the mean
  // relative deviation of ωb* over the true-model values that are on the front's grid.
  for (const Front& f : fronts) {
    double sum = 0.0;
    int n = 0;
    for (const auto& q : truth.points)
      for (const auto& pt : f.result.points)
        if (q.ok() && pt.ok() && std::abs(q.p - pt.p) < 1e-9) {
          sum += std::abs(pt.result.x.omega_b - q.result.x.omega_b) / q.result.x.omega_b;
          ++n;
        }
    if (n > 0) r.Set("true_front_error_" + f.name, sum / n);
  }

  // Headline quantities and tables.
  Table opt;
  opt.columns = {"quantity"};
  for (const Front& f : fronts) opt.columns.push_back("PDSS, " + f.name + " ordering");
  constexpr int kRows = 10;
  std::vector<std::vector<io::Json>> orows(kRows);
  const char* olabels[kRows] = {"m* [kg]", "Hy* [%]", "omega_b* [rad/s]", "omega_c* [rad/s]", "Kp*",
                                "iterations (front)", "PM [deg]", "GM [dB] (first crossover)",
                                "GM [dB] (smallest)", "points feasible"};
  for (int i = 0; i < kRows; ++i) orows[i].push_back(std::string(olabels[i]));
  std::string failures;
  for (size_t i = 0; i < fronts.size(); ++i) {
    const Front& f = fronts[i];
    const std::string pre = i == 0 ? "" : f.name + "_";
    if (f.result.best < 0) {
      failures += (failures.empty() ? "" : "; ") + f.name + " ordering: " + f.result.message;
      for (auto& row : orows) row.push_back("-");
      continue;
    }
    const cso::ParetoPoint& b = f.result.points[f.result.best];
    r.Set(pre + OptName(w.parameter), b.p);
    r.Set(pre + "m_opt", b.mass);
    r.Set(pre + "wb_opt", b.result.x.omega_b);
    r.Set(pre + "wc_opt", b.result.x.omega_c);
    r.Set(pre + "Kp_opt", b.result.x.kp);
    r.Set(pre + "pm_deg", b.result.check.pm_deg);
    r.Set(pre + "gm_db", b.result.check.gm_db);
    r.Set(pre + "gm_min_db", b.result.check.gm_min_db);
    r.Set(pre + "points_feasible", double(f.result.points.size() - f.result.failed));
    r.Set(pre + "iterations", f.result.iterations);
    r.Set(pre + "evaluations", f.result.evaluations);
    const io::Json cells[] = {b.mass, b.p, b.result.x.omega_b, b.result.x.omega_c, b.result.x.kp,
                              f.result.iterations, b.result.check.pm_deg, b.result.check.gm_db,
                              b.result.check.gm_min_db, (double)(f.result.points.size() - f.result.failed)};
    for (int k = 0; k < kRows; ++k) orows[k].push_back(cells[k]);
  }
  opt.rows = std::move(orows);
  if (!failures.empty()) {
    r.status = StudyStatus::kError;
    r.message = failures;
  }

  Table ft;
  ft.columns = {w.parameter, "m [kg]"};
  for (const Front& f : fronts)
    for (const char* c : {"omega_b*", "omega_c*", "Kp*", "status"}) ft.columns.push_back(f.name + " " + c);
  if (!w.true_values.empty())
    for (const char* c : {"true omega_b*", "true omega_c*", "true Kp*"}) ft.columns.push_back(c);
  for (size_t k = 0; k < w.front.values.size(); ++k) {
    std::vector<io::Json> row = {w.front.values[k], mass(w.front.values[k])};
    for (const Front& f : fronts) {
      const cso::ParetoPoint& pt = f.result.points[k];
      if (pt.ok()) {
        row.insert(row.end(), {pt.result.x.omega_b, pt.result.x.omega_c, pt.result.x.kp,
                               std::string(cso::ToString(pt.result.status))});
      } else {
        row.insert(row.end(), {"-", "-", "-", std::string(cso::ToString(pt.result.status))});
      }
    }
    if (!w.true_values.empty()) {
      const cso::ParetoPoint* tp = nullptr;
      for (const auto& q : truth.points)
        if (std::abs(q.p - w.front.values[k]) < 1e-9 && q.ok()) tp = &q;
      if (tp) row.insert(row.end(), {tp->result.x.omega_b, tp->result.x.omega_c, tp->result.x.kp});
      else row.insert(row.end(), {"-", "-", "-"});
    }
    ft.rows.push_back(std::move(row));
  }
  // True-model values off the front's grid get rows of their own.
  for (const auto& q : truth.points) {
    if (std::any_of(w.front.values.begin(), w.front.values.end(),
                    [&q](double v) { return std::abs(v - q.p) < 1e-9; }) || !q.ok())
      continue;
    std::vector<io::Json> row = {q.p, q.mass};
    for (size_t i = 0; i < fronts.size(); ++i) row.insert(row.end(), {"-", "-", "-", "-"});
    row.insert(row.end(), {q.result.x.omega_b, q.result.x.omega_c, q.result.x.kp});
    ft.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("front", std::move(ft));
  r.tables.emplace_back("optimum", std::move(opt));

  // Figure 6-6 / 6-10 / 6-14: ωb* against m with the mode switches.
  Figure pf;
  pf.name = "pareto";
  pf.title = "Pareto front: maximal bandwidth omega_b* against mass (vertical lines: mode switches)";
  Panel pp;
  pp.x_label = "mass m [kg]";
  pp.y_label = "omega_b* [rad/s]";
  for (const Front& f : fronts) {
    Series s{"PDSS model, " + f.name + " ordering", {}, {}, SeriesKind::kLineMarkers};
    for (const auto& pt : f.result.points)
      if (pt.ok()) {
        s.x.push_back(pt.mass);
        s.y.push_back(pt.result.x.omega_b);
      }
    pp.series.push_back(std::move(s));
  }
  if (!w.true_values.empty()) {
    Series s{"true model", {}, {}, SeriesKind::kMarkers};
    s.marker = MarkerShape::kSquare;
    for (const auto& pt : truth.points)
      if (pt.ok()) {
        s.x.push_back(pt.mass);
        s.y.push_back(pt.result.x.omega_b);
      }
    pp.series.push_back(std::move(s));
  }
  for (const Front& f : fronts)
    for (size_t k = 0; k < f.switches.size(); ++k) {
      const cso::ModeSwitch& sw = f.switches[k];
      MarkerLine ml;
      ml.x = mass(0.5 * (sw.p_before + sw.p_after));
      ml.label = k == 0 ? "mode switch (PDSS, shape ordering)" : "";
      ml.color = 2;
      ml.note = std::to_string(sw.slot_a + 1) + "<->" + std::to_string(sw.slot_b + 1);
      pp.marker_lines.push_back(std::move(ml));
    }
  for (size_t i = 0; i < fronts.size(); ++i) {
    const std::string pre = i == 0 ? "" : fronts[i].name + "_";
    r.Set(pre + "mode_switches", double(fronts[i].switches.size()));
  }
  pf.panels.push_back(std::move(pp));
  r.figures.push_back(std::move(pf));

  if (!fronts.empty() && fronts[0].result.best >= 0) {
    const cso::ParetoFront& main = fronts[0].result;
    // Figures 6-7 / 6-11: m*(α), read off the front.
    Figure af;
    af.name = "alpha_sweep";
    af.title = "Optimal mass m* against the weight alpha of eq. (2-4), read off the front";
    Panel ap;
    ap.x_label = "alpha";
    ap.y_label = "m* [kg]";
    ap.legend = false;
    Series as{"m*", {}, {}, SeriesKind::kLineMarkers};
    for (const auto& c : cso::AlphaSweep(main, w.alpha_grid, wb_bar, m_bar)) {
      if (c.index < 0) continue;
      as.x.push_back(c.alpha);
      as.y.push_back(main.points[c.index].mass);
    }
    ap.series.push_back(std::move(as));
    af.panels.push_back(std::move(ap));
    r.figures.push_back(std::move(af));
    Table at;
    at.columns = {"alpha", "m* [kg]", w.parameter + "*", "omega_b* [rad/s]", "omega_c* [rad/s]", "Kp*", "objective"};
    for (const auto& c : cso::AlphaSweep(main, w.alphas, wb_bar, m_bar)) {
      if (c.index < 0) continue;
      const cso::ParetoPoint& pt = main.points[c.index];
      r.Set("m_opt_alpha_" + Tag(c.alpha), pt.mass);
      r.Set(OptName(w.parameter) + "_alpha_" + Tag(c.alpha), pt.p);
      r.Set("wb_opt_alpha_" + Tag(c.alpha), pt.result.x.omega_b);
      at.rows.push_back({c.alpha, pt.mass, pt.p, pt.result.x.omega_b, pt.result.x.omega_c, pt.result.x.kp,
                         c.objective});
    }
    if (!at.rows.empty()) r.tables.emplace_back("alpha", std::move(at));

    // Figure 6-12: the translated front ω̄b/ωb*(m) and the contours of eq. (6-11) through its
    // local minima of the objective at contour_alpha.
    const double a = w.contour_alpha;
    const std::vector<cso::ContourLevel> minima = cso::ObjectiveLocalMinima(main, a, wb_bar, m_bar);
    Figure cf;
    cf.name = "contour";
    cf.title = "Translated front and objective contours obj = omega_b_bar/omega_b + alpha m/m_bar, alpha = " + Tag(a);
    Panel cp;
    cp.x_label = "mass m [kg]";
    cp.y_label = "omega_b_bar / omega_b";
    Series ts{"translated front", {}, {}, SeriesKind::kLineMarkers};
    double m_lo = 1e300, m_hi = -1e300;
    for (const auto& pt : main.points)
      if (pt.ok()) {
        ts.x.push_back(pt.mass);
        ts.y.push_back(wb_bar / pt.result.x.omega_b);
        m_lo = std::min(m_lo, pt.mass);
        m_hi = std::max(m_hi, pt.mass);
      }
    cp.series.push_back(std::move(ts));
    r.Set("contour_minima", double(minima.size()));
    for (size_t k = 0; k < minima.size() && k < 3; ++k) {
      const cso::ParetoPoint& pt = main.points[minima[k].index];
      r.Set("contour_obj_" + std::to_string(k + 1), minima[k].objective);
      r.Set("contour_m_" + std::to_string(k + 1), pt.mass);
      Series c{"obj = " + optim::FormatNumber(std::round(minima[k].objective * 1e4) / 1e4) + " (m = " +
                   optim::FormatNumber(std::round(pt.mass * 10) / 10) + " kg)",
               {m_lo, m_hi},
               {minima[k].objective - a * m_lo / m_bar, minima[k].objective - a * m_hi / m_bar}};
      c.style = k == 0 ? LineStyle::kSolid : LineStyle::kDashed;
      cp.series.push_back(std::move(c));
    }
    cf.panels.push_back(std::move(cp));
    r.figures.push_back(std::move(cf));
  }

  // The optimum of the first front inspected (the CSO panel's Bode, sensitivity and step
  // buttons): L = CG with its crossovers, |S| against 1/|Wp| and |Wp S|, step and input
  // disturbance responses.
  if (!fronts.empty() && fronts[0].result.best >= 0)
    InspectOptimum(fronts[0].family, fronts[0].result.points[fronts[0].result.best], o, w.parameter, r);

  // §6-7, figure 6-15: one controller on several structures.
  FixedController fixed = w.fixed;
  if (fixed.enabled && !std::isnan(fixed.at) && !fronts.empty()) {
    fixed.enabled = false;
    for (const auto& pt : fronts[0].result.points)
      if (std::abs(pt.p - fixed.at) < 1e-9 && pt.ok()) {
        fixed.kp = pt.result.x.kp;
        fixed.omega_c = pt.result.x.omega_c;
        fixed.omega_b = pt.result.x.omega_b;
        fixed.enabled = true;
      }
    if (!fixed.enabled)
      r.log.push_back("fixed controller: the front has no feasible design at " + w.parameter + " = " + Tag(fixed.at));
  }
  if (fixed.enabled && !fronts.empty()) {
    const FixedController& w_fixed = fixed;
    const lti::LeadRollOffController C(w_fixed.kp, w_fixed.omega_c);
    const lti::PerformanceWeight Wp(w_fixed.omega_b, o.A, o.M);
    Figure sf;
    sf.name = "fixed_controller";
    char head[200];
    std::snprintf(head, sizeof head, "One controller (Kp = %.4g, omega_c = %.4g rad/s) on several structures: "
                  "|S| and the bound 1/|Wp| (omega_b = %.5g rad/s)", w_fixed.kp, w_fixed.omega_c, w_fixed.omega_b);
    sf.title = head;
    Panel sp = LogFrequencyPanel("|S|", AxisUnit::kPlain, AxisScale::kLog10);
    sp.x_label = "frequency [rad/s]";
    std::vector<double> bw, bv;
    for (double v : w_fixed.values) {
      const cso::DesignPoint d{v, w_fixed.kp, w_fixed.omega_c, w_fixed.omega_b};
      const cso::CsoCheck c = cso::CheckDesign(fronts[0].family, d, o.A, o.M);
      if (c.evaluated) r.Set("fixed_hinf_" + Tag(v), c.hinf_norm);
      const LoopCurves sc = SensitivityOf(fronts[0].family.plant(v), C, Wp, 1e2, 1e6);
      sp.series.push_back({"m = " + optim::FormatNumber(std::round(mass(v) * 10) / 10) + " kg (" +
                               w.parameter + " = " + Tag(v) + "), ||Wp S|| = " +
                               (c.evaluated ? optim::FormatNumber(std::round(c.hinf_norm * 1e4) / 1e4) : "-"),
                           sc.w, sc.s});
      if (bw.empty()) {
        bw = sc.w;
        bv = sc.inv_wp;
      }
    }
    Series b{"1/|Wp|", bw, bv};
    b.style = LineStyle::kDashed;
    sp.series.push_back(std::move(b));
    sf.panels.push_back(std::move(sp));
    r.figures.push_back(std::move(sf));
  }
  return r;
}

StudyResult Run(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  const ParetoSettings w = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  return Compute(p, w, control);
}

}  // namespace

StudyType ParetoStudyType() {
  StudyType t;
  t.type = "pareto";
  t.description = "Pareto front of bandwidth against mass (thesis A §6-5 to §6-7): nested optimization "
                  "of the controller at each parameter value on the PDSS model, true-model points, "
                  "optimal mass against alpha, objective contours, a fixed controller";
  t.figures = {"pareto", "alpha_sweep", "contour", "optimum_loop", "optimum_sensitivity",
               "optimum_step", "fixed_controller"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSettings(p, s); };
  t.run = Run;
  t.cache_model_key = ModelKey;
  return t;
}
EW_REGISTER_STUDY_TYPE(ParetoStudyType);

}  // namespace ew
