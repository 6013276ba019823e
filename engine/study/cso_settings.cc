// Settings of the cso study (declared once, study/settings_schema.h; Table 5-2) and the model
// key of its cached result.
#include <algorithm>
#include <cmath>

#include "pdss/sampling.h"
#include "study/common_settings.h"
#include "study/cso_study.h"

namespace ew::cso_study {

const std::vector<std::string> kMethods = {"true",       "true_free",   "pdss",
                                           "integrated", "nested_half", "nested_golden"};

io::StructuralModel StudyModel(const io::Project& p, const CsoSettings& w) {
  return StructuralModelOnMesh(p, w.nx, w.ny);
}

namespace {

// Throws the engine's option error at the JSON path of the settings that hold it.
// In a per-method block (`true_model`, `nested`, ...) the start bandwidth is `omega_b0` and the
// start parameter value is the parameter's name.
void CheckOptions(const io::JsonReader& s, const cso::CsoOptions& o, const std::string& method,
                  bool block = false, const std::string& parameter = "") {
  if (auto bad = o.Validate()) {
    std::string field = bad->field;
    if (block && field == "start.omega_b") field = "omega_b0";
    if (block && field == "start.p") field = parameter;
    throw InputError(s.path() + "." + field, bad->message + " (method " + method + ")");
  }
}

// The options every method starts from: the study's backend is NLopt SLSQP, the browser's,
// natively too (the same optima as Ipopt, about 30 times faster on this small problem;
// docs/validation_notes).
cso::CsoOptions BaseOptions() {
  cso::CsoOptions o;
  o.solver = "NLopt SLSQP";
  return o;
}

// The PDSS model of the structure (thesis A chapter 4; the `pdss` study's fit).
cso::PdssFamilyOptions PdssDefaults() {
  cso::PdssFamilyOptions o;
  o.samples = {0.35, 0.7, 1.05, 1.4};
  o.local.scaling = pdss::ModeScaling::kFirstEntry;
  o.fit.underdetermined = pdss::Underdetermined::kBasic;
  o.threads = 1;
  return o;
}

// A per-method block of Table 5-2: `starts`, `omega_b0` (its start bandwidth; default
// start.omega_b), `max_iterations`, and for the nested method the line search's settings.
void AddMethodBlock(SettingsSchema& s, const std::string& key, const std::string& doc, int starts,
                    double omega_b0, int max_iterations, bool nested) {
  const cso::CsoOptions d = BaseOptions();
  s.Add(key, SettingKind::kObject).Doc(doc).Ref("thesis A Table 5-2");
  if (!nested) s.Add(key + ".starts", SettingKind::kInteger).Range(1, 10000).Default(starts).Doc("random starts");
  auto& w = s.Add(key + ".omega_b0", SettingKind::kPositive).Unit("rad/s").Doc("start bandwidth");
  if (omega_b0 > 0) w.Default(omega_b0);
  else w.DefaultText("start.omega_b");
  s.Add(key + ".max_iterations", SettingKind::kInteger).Range(1, 1000000).Default(max_iterations)
      .Doc("iterations per NLP solve");
  if (nested) {
    s.Add(key + ".step0", SettingKind::kPositive).Unit("rad/s").Default(d.step0).Doc("first step s(0) of ωb");
    s.Add(key + ".delta", SettingKind::kPositive).Unit("rad/s").Default(d.delta).Doc("stop when the step is below δ");
    s.Add(key + ".max_line_iterations", SettingKind::kInteger).Range(1, 100000).Default(d.max_line_iterations)
        .Doc("line-search steps");
  }
}
}  // namespace

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    const cso::CsoOptions d = BaseOptions();
    SettingsSchema s;
    s.Add("parameter", SettingKind::kString).Default("m").Doc("the structural parameter p (a plain parameter of the model)");
    s.Add("input", SettingKind::kChannel).Default(0).Doc("actuator of the plant channel");
    s.Add("output", SettingKind::kChannel).Output().Default(0).Doc("sensor of the plant channel");
    AddCsoCommonSettings(s, d);
    s.Add("start", SettingKind::kObject).Doc("start point; the controller's is the manual design of Table 5-1");
    s.Add("start.<parameter>", SettingKind::kNumber).Default(d.start.p).Doc("structural parameter");
    s.Add("start.Kp", SettingKind::kPositive).Default(d.start.kp).Doc("controller gain");
    s.Add("start.omega_c", SettingKind::kPositive).Unit("rad/s").Default(d.start.omega_c).Doc("lead frequency");
    s.Add("start.omega_b", SettingKind::kPositive).Unit("rad/s").Default(d.start.omega_b).Doc("bandwidth");
    s.Add("alpha", SettingKind::kNonNegative).Default(d.alpha).Doc("weight of the mass").Ref("thesis A eq. (2-4)");
    AddPdssFamilySettings(s, PdssDefaults(), true);
    AddMethodBlock(s, "true_model", "method true (p fixed at true_model.<parameter>)", 15, 4.1, 1000, false);
    s.Add("true_model.<parameter>", SettingKind::kNumber).Default(0.8944).Doc("the fixed structural parameter");
    AddMethodBlock(s, "pdss_model", "method pdss (all variables on the PDSS model, multi-start)", 15, 4.2, 1000, false);
    AddMethodBlock(s, "integrated", "methods true_free and integrated", 1, 0, 100, false);
    AddMethodBlock(s, "nested", "methods nested_half and nested_golden", 1, 0, 100, true);
    s.Add("methods", SettingKind::kCustom).Type("array of method names")
        .Default(io::Json(kMethods)).Doc("the columns of Table 5-1 to compute, each once: " +
                                           io::Json(kMethods).dump());
    AddBlockMeshSetting(s);
    return s;
  }();
  return schema;
}

CsoSettings ReadSettings(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural() || (p.model.kind != ModelKind::kLumped && p.model.kind != ModelKind::kBlockWithHole))
    throw InputError(s.path(), "a project whose model is lumped or block_with_hole for a cso study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  CsoSettings w;
  ReadBlockMesh(p, s, &w.nx, &w.ny);
  const io::StructuralModel model = StudyModel(p, w);
  w.parameter = in.String("parameter");
  if (std::string why = pdss::CheckParameterName(model, w.parameter); !why.empty()) {
    if (!in.Has("parameter")) s.Required("parameter");  // the default "m" does not fit: ask for it
    in.Reader("parameter").FailMessage("expected " + why);
  }
  w.input = in.Channel("input");
  w.output = in.Channel("output");

  cso::CsoOptions base = BaseOptions();
  ReadCsoCommon(in, base);
  base.start.p = in.Number("start.<parameter>");
  base.start.kp = in.Number("start.Kp");
  base.start.omega_c = in.Number("start.omega_c");
  base.start.omega_b = in.Number("start.omega_b");
  base.alpha = in.Number("alpha");
  CheckOptions(s, base, "all");

  w.pdss = PdssDefaults();
  ReadPdssFamily(in, model, w.parameter, true, w.pdss);

  std::vector<std::string> selected = kMethods;
  if (in.Has("methods")) {
    const io::JsonReader v = in.Reader("methods");
    selected.clear();
    for (size_t k = 0; k < v.ArraySize(); ++k) {
      const std::string m = v.At(k).OneOf({"true", "true_free", "pdss", "integrated", "nested_half",
                                           "nested_golden"});
      if (std::find(selected.begin(), selected.end(), m) != selected.end())
        v.At(k).Fail("a method not listed before");
      selected.push_back(m);
    }
    if (selected.empty()) v.Fail("at least one method");
  }
  // Per-method blocks (Table 5-2).
  auto block = [&](const std::string& key, bool with_p, bool nested) {
    cso::CsoOptions o = base;
    if (!nested) o.starts = (int)in.Integer(key + ".starts");
    if (in.Has(key + ".omega_b0") || !Schema().Find(key + ".omega_b0")->default_value.is_null())
      o.start.omega_b = in.Number(key + ".omega_b0");
    o.max_iterations = (int)in.Integer(key + ".max_iterations");
    if (with_p) o.start.p = in.Number(key + ".<parameter>");
    if (nested) {
      o.step0 = in.Number(key + ".step0");
      o.delta = in.Number(key + ".delta");
      o.max_line_iterations = (int)in.Integer(key + ".max_line_iterations");
    }
    if (in.Has(key)) CheckOptions(in.Reader(key), o, key, true, w.parameter);
    return o;
  };
  const cso::CsoOptions true_o = block("true_model", true, false);
  const cso::CsoOptions pdss_o = block("pdss_model", false, false);
  const cso::CsoOptions int_o = block("integrated", false, false);
  const cso::CsoOptions nest_o = block("nested", false, true);
  for (const auto& m : selected) {
    Method x;
    x.name = m;
    if (m == "true") {
      x.options = true_o;
      x.options.optimize_p = false;
    } else if (m == "true_free") {  // the integrated method (§5-2) on the true model
      x.options = int_o;
    } else if (m == "pdss") {
      x.pdss = true;
      x.options = pdss_o;
    } else if (m == "integrated") {
      x.pdss = true;
      x.options = int_o;
    } else {
      x.pdss = true;
      x.nested = true;
      x.options = nest_o;
      x.options.lambda = m == "nested_half" ? 0.5 : cso::kGoldenLambda;
    }
    CheckOptions(s, x.options, m);
    w.methods.push_back(std::move(x));
  }
  return w;
}
std::string ModelKey(const io::Project& p, const StudySpec& spec) {
  if (!p.document.contains("model")) return {};
  const CsoSettings w = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  io::Json m = p.document["model"];
  for (const char* k : {"description", "input_names", "output_names"}) m.erase(k);
  if (m.contains("network") && m["network"].contains("parameters"))
    for (auto& q : m["network"]["parameters"])
      if (q.contains("name") && q["name"] == w.parameter) q.erase("value");
  if (m.contains("block")) m["block"].erase(w.parameter);
  return m.dump();
}
}  // namespace ew::cso_study
