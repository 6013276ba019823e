// Settings of the pdss study (declared once, study/settings_schema.h) and the model key of its
// cached result.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "pdss/pdss_model.h"
#include "pdss/sampling.h"
#include "pdss/validation.h"
#include "study/common_settings.h"
#include "study/pdss_study.h"

namespace ew::pdss_study {

using pdss::ModeOrder;
using pdss::ModeScaling;

io::StructuralModel StudyModel(const io::Project& p, const PdssSettings& w) {
  return StructuralModelOnMesh(p, w.nx, w.ny);
}

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    const pdss::LocalModelOptions local;
    const pdss::PdssOptions fit;
    const pdss::ValidationOptions validation;
    SettingsSchema s;
    s.Add("parameters", SettingKind::kCustom).Required()
        .Type("array of {name, values} or {name, from, to, samples}")
        .Doc("1 … 4 plain parameters of the model and their sample values; the samples are the tensor "
             "grid of the per-parameter values unless `points` lists them");
    s.Add("points", SettingKind::kCustom).Type("array of [p1, p2, …]").DefaultText("the tensor grid")
        .Doc("explicit sample points, at least 2");
    s.Add("orders", SettingKind::kCustom).Type("array of integers 0 … 8").Default(io::Json::array({1, 2, 3, 4, 5}))
        .Doc("polynomial orders mo to fit, each once");
    s.Add("ordering", SettingKind::kChoice).Choices(NamesOf(ModeOrderNames()))
        .Default(NameOf(ModeOrderNames(), local.order)).Doc("mode ordering of the local models").Ref("thesis A §3-3");
    s.Add("modes", SettingKind::kCustom).Type("integer 1 … the modes the model computes").DefaultText("all computed")
        .Doc("modes per local model");
    s.Add("scaling", SettingKind::kChoice).Choices(NamesOf(ModeScalingNames()))
        .Default(NameOf(ModeScalingNames(), local.scaling)).Doc("mass: φᵀMφ = 1; first_entry: eq. (3-14)/(3-15)")
        .Ref("thesis A §3-2");
    s.Add("underdetermined", SettingKind::kChoice).Choices(NamesOf(UnderdeterminedNames()))
        .Default(NameOf(UnderdeterminedNames(), fit.underdetermined))
        .Doc("fit of an element with fewer samples than coefficients (N < j_max)").Ref("thesis A eq. (4-13)");
    s.Add("classification", SettingKind::kObject).Type("an object {sigma_tolerance, zero_tolerance, relative}")
        .Doc("element classification").Ref("thesis A §4-2, eq. (4-20), (4-21)");
    s.Add("classification.sigma_tolerance", SettingKind::kNonNegative).Default(fit.classification.sigma_tolerance)
        .Doc("an element whose spread is below it is constant");
    s.Add("classification.zero_tolerance", SettingKind::kNonNegative).Default(fit.classification.zero_tolerance)
        .Doc("an element below it is zero");
    s.Add("classification.relative", SettingKind::kBoolean).Default(fit.classification.relative)
        .Doc("tolerances relative to the element's largest value");
    s.Add("validation", SettingKind::kObject).Type("an object {points, w_min, w_max, frequencies}")
        .Doc("validation models between the samples").Ref("thesis A §4-4");
    s.Add("validation.points", SettingKind::kInteger).Range(2, 5000).Default(101)
        .Doc("per parameter over the sample range, at most 20000 models in all");
    s.Add("validation.w_min", SettingKind::kPositive).Unit("rad/s").DefaultText("from the poles")
        .Doc("frequency range of the gap indicators; w_min and w_max both or neither");
    s.Add("validation.w_max", SettingKind::kPositive).Unit("rad/s").DefaultText("from the poles");
    s.Add("validation.frequencies", SettingKind::kInteger).Range(2, 20000).Default(validation.frequencies)
        .Doc("frequencies of the ν-gap evaluation");
    s.Add("figure_order", SettingKind::kInteger).Range(0, 8).Default(3)
        .Doc("the mo of the element, error and eigenfrequency figures (the highest fitted if 3 is not)");
    s.Add("error_curves", SettingKind::kInteger).Range(0, 1000).Default(25)
        .Doc("validation models figure 4-4 (left) draws");
    AddBlockMeshSetting(s);
    s.Add("threads", SettingKind::kInteger).Range(1, 64).Default(2)
        .Doc("worker threads for the samples and the validation models");
    return s;
  }();
  return schema;
}

PdssSettings ReadSettings(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural() || (p.model.kind != ModelKind::kLumped && p.model.kind != ModelKind::kBlockWithHole))
    throw InputError(s.path(),
                     "a project whose model is lumped or block_with_hole for a pdss study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  PdssSettings w;
  ReadBlockMesh(p, s, &w.nx, &w.ny);
  const io::StructuralModel model = StudyModel(p, w);

  // Parameters and their sample values.
  io::JsonReader params = s.Required("parameters");
  const size_t np = params.ArraySize();
  if (np == 0) params.Fail("at least one parameter");
  if (np > 4) params.Fail("at most 4 parameters");
  std::vector<std::vector<double>> values(np);
  for (size_t i = 0; i < np; ++i) {
    io::JsonReader e = params.At(i);
    e.RejectUnknownKeys({"name", "values", "from", "to", "samples"});
    io::JsonReader name = e.Required("name");
    const std::string n = name.String();
    if (std::string why = pdss::CheckParameterName(model, n); !why.empty())
      name.FailMessage("expected " + why);
    if (std::find(w.names.begin(), w.names.end(), n) != w.names.end())
      name.Fail("a parameter not listed before");
    w.names.push_back(n);
    if (auto v = e.Optional("values")) {
      if (e.Has("from") || e.Has("to") || e.Has("samples"))
        v->FailMessage("give either values or from/to/samples");
      Eigen::VectorXd x = v->Vector();
      if (x.size() < 2) v->Fail("at least 2 sample values");
      for (long k = 1; k < x.size(); ++k)
        if (!(x[k] > x[k - 1]))
          v->At(k).Fail("a value larger than the previous one (increasing samples)");
      values[i].assign(x.data(), x.data() + x.size());
    } else {
      const double lo = e.Required("from").Number(), hi = e.Required("to").Number();
      if (!(hi > lo)) e.Required("to").Fail("a value larger than from");
      const int n_s = (int)e.Required("samples").IntegerInRange(2, 1000);
      for (int k = 0; k < n_s; ++k) values[i].push_back(lo + (hi - lo) * k / (n_s - 1.0));
    }
  }
  if (auto pts = s.Optional("points")) {
    const Eigen::MatrixXd x = pts->Matrix(-1, (long)np);
    if (x.rows() < 2) pts->Fail("at least 2 sample points");
    w.points = x;
  } else {
    w.points = pdss::TensorGrid(values);
    if (w.points.rows() > 10000) params.Fail("a sample grid of at most 10000 points");
  }
  for (long k = 0; k < w.points.rows(); ++k) {
    const std::string path = s.Has("points") ? s.path() + ".points[" + std::to_string(k) + "]"
                                             : s.path() + ".parameters";
    pdss::CheckParameterPoint(model, w.names, w.points.row(k).transpose(), path);
  }

  const io::Json& default_orders = Schema().Find("orders")->default_value;
  const io::JsonReader orders = in.Has("orders") ? in.Reader("orders") : io::JsonReader(default_orders, "orders");
  for (size_t k = 0; k < orders.ArraySize(); ++k) {
    const int mo = (int)orders.At(k).IntegerInRange(0, 8);
    if (std::find(w.orders.begin(), w.orders.end(), mo) != w.orders.end())
      orders.At(k).Fail("an order not listed before");
    w.orders.push_back(mo);
  }
  if (w.orders.empty()) orders.Fail("at least one order");
  w.local.order = ValueOf(ModeOrderNames(), in.String("ordering"));
  if (in.Has("modes")) w.local.modes = (int)in.Reader("modes").IntegerInRange(1, model.modal.solver.num_modes);
  w.local.scaling = ValueOf(ModeScalingNames(), in.String("scaling"));
  w.fit.underdetermined = ValueOf(UnderdeterminedNames(), in.String("underdetermined"));
  w.fit.classification.sigma_tolerance = in.Number("classification.sigma_tolerance");
  w.fit.classification.zero_tolerance = in.Number("classification.zero_tolerance");
  w.fit.classification.relative = in.Boolean("classification.relative");
  w.validation_points = (int)in.Integer("validation.points");
  if (in.Has("validation")) ReadFrequencyRange(in.Reader("validation"), &w.validation.w_min, &w.validation.w_max);
  w.validation.frequencies = (int)in.Integer("validation.frequencies");
  long nv = 1;
  for (size_t i = 0; i < np; ++i) nv *= w.validation_points;
  if (nv > 20000) {
    if (s.Has("validation") && s.Required("validation").Has("points"))
      s.Required("validation")
          .Required("points")
          .Fail("at most 20000 validation models in all (points per parameter)");
    s.FailMessage(
        "the default 101 validation points per parameter give more than 20000 models; set "
        "validation.points");
  }
  w.figure_order = (int)in.Integer("figure_order");
  if (std::find(w.orders.begin(), w.orders.end(), w.figure_order) == w.orders.end()) {
    if (in.Has("figure_order")) in.Reader("figure_order").Fail("one of the fitted orders");
    w.figure_order = w.orders.back();
  }
  w.error_curves = (int)in.Integer("error_curves");
  w.threads = (int)in.Integer("threads");
  w.validation.threads = w.threads;
  return w;
}

// What identifies the sampled structure: the model's JSON without what the samples do not depend
// on (descriptions, channel names, the values of the swept parameters), plus the study's mesh.
std::string ModelKey(const io::Project& p, const PdssSettings& w) {
  if (!p.document.contains("model")) return {};
  io::Json m = p.document["model"];
  for (const char* k : {"description", "input_names", "output_names"}) m.erase(k);
  if (m.contains("network") && m["network"].contains("parameters"))
    for (auto& q : m["network"]["parameters"])
      if (q.contains("name") &&
          std::find(w.names.begin(), w.names.end(), q["name"]) != w.names.end())
        q.erase("value");
  if (m.contains("network") && m["network"].contains("masses"))
    for (auto& q : m["network"]["masses"]) q.erase("name");
  if (m.contains("block"))
    for (const auto& n : w.names) m["block"].erase(n);
  return m.dump() + "|mesh=" + std::to_string(w.nx) + "x" + std::to_string(w.ny);
}

}  // namespace ew::pdss_study
