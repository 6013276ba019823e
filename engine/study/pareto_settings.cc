// Settings of the pareto study (declared once, study/settings_schema.h) and the model key of its
// cached result.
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
#include "study/registry.h"
#include "study/common_settings.h"
#include "study/pareto_study.h"

namespace ew::pareto_study {

const char* OrderingName(pdss::ModeOrder o) { return NameOf(ModeOrderNames(), o).c_str(); }

std::string Tag(double v) { return optim::FormatNumber(v); }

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

static const char* kValuesType = "array of numbers, or {from, to, step}";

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
  if (!p.model.IsStructural() || (p.model.kind != ModelKind::kLumped && p.model.kind != ModelKind::kBlockWithHole))
    throw InputError(s.path(), "a project whose model is lumped or block_with_hole for a pareto study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  ParetoSettings w;
  ReadBlockMesh(p, s, &w.nx, &w.ny);
  const io::StructuralModel model = StudyModel(p, w);
  const bool block = p.model.kind == ModelKind::kBlockWithHole;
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

}  // namespace ew::pareto_study
