// Study "pdss": a polynomial parameter-dependent state-space model of a parametric structure
// and its validation (thesis A chapter 4, §6-4): sampling into coherent local modal models,
// element classification (eq. (4-20), (4-21), (6-7)), least-squares fits for every order mo,
// and the indicators r2, E_tot, E_νg∞, E_νg2 of Tables 4-1, 6-2, 6-3.
//
// Settings (docs/schema.md):
//   parameters      [{"name", "values": [...]} | {"name", "from", "to", "samples"}]; the samples
//                   are the tensor grid of the per-parameter values, unless `points` lists them
//   points          optional explicit sample list [[p1, p2, ...], ...] (several parameters)
//   orders          polynomial orders mo to fit, default [1, 2, 3, 4, 5]
//   ordering        "frequency" | "shape" (thesis A §3-3), default "frequency"
//   modes           modes per local model (default: all the model computes)
//   scaling         "mass" (φᵀMφ = 1, §3-2) | "first_entry" (eq. (3-14)/(3-15)), default "mass"
//   underdetermined "minimum_norm" | "minimum_norm_scaled" | "basic" (N < j_max, eq. (4-13))
//   classification  {"sigma_tolerance", "zero_tolerance", "relative"} (§4-2)
//   validation      {"points" (per parameter, over the sample range), "w_min", "w_max",
//                    "frequencies"} (§4-4)
//   figure_order    the mo of the element, error and eigenfrequency figures (default 3)
//   error_curves    how many validation models figure 4-4 (left) draws (default 25)
//   mesh            [nx, ny] for a block_with_hole (default: the model's mesh)
//   threads         worker threads for the samples and the validation models (default 2)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <list>
#include <map>
#include <mutex>
#include <optional>

#include "pdss/pdss_model.h"
#include "pdss/sampling.h"
#include "pdss/validation.h"
#include "study/registry.h"
#include "study/common_settings.h"

namespace ew {

namespace {

using pdss::ModeOrder;
using pdss::ModeScaling;

struct PdssSettings {
  std::vector<std::string> names;
  Eigen::MatrixXd points;  // N × np
  std::vector<int> orders;
  pdss::LocalModelOptions local;
  pdss::PdssOptions fit;
  pdss::ValidationOptions validation;
  int validation_points = 0;  // per parameter
  int figure_order = 0;
  int error_curves = 0;
  int nx = 0, ny = 0;
  int threads = 0;
};

// The structural model the study samples (the mesh setting applied).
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

// ---------------------------------------------------------------------------------------------
// Figures

// Curves against the first parameter: lines for one parameter; with several, the validation
// grid runs through the other parameters too, so its points are drawn as markers.
SeriesKind AlongFirstParameter(const PdssSettings& w) {
  return w.names.size() == 1 ? SeriesKind::kLine : SeriesKind::kMarkers;
}

std::string EntryName(const pdss::ElementClassification& e, long i, long j) {
  const long n = e.states;
  const char* m = i < n ? (j < n ? "A" : "B") : (j < n ? "C" : "D");
  const long r = i < n ? i : i - n, c = j < n ? j : j - n, rows = i < n ? n : e.outputs;
  return std::string(m) + "(" + std::to_string(r + 1) + "," + std::to_string(c + 1) +
         "), element " + std::to_string(1 + r + rows * c);
}

double Entry(const lti::StateSpace& s, long i, long j) {
  const long n = s.states();
  return i < n ? (j < n ? s.A(i, j) : s.B(i, j - n)) : (j < n ? s.C(i - n, j) : s.D(i - n, j - n));
}

// Element behaviour of one matrix (figures 3-2 to 3-4, 4-2, 4-3): every varying entry (or, for a
// matrix without varying entries, every fixed nonzero one) against the first parameter: the
// samples as markers, the local models on the validation grid, and the PDSS model.
Figure ElementFigure(char which, const pdss::PdssModel& pm, int mo, const PdssSettings& w,
                     const std::vector<lti::StateSpace>& local, const Eigen::MatrixXd& vpoints,
                     const std::vector<lti::StateSpace>& vlocal) {
  const auto& e = pm.elements;
  const long n = e.states;
  auto in_matrix = [&](long i, long j) {
    switch (which) {
      case 'A':
        return i < n && j < n;
      case 'B':
        return i < n && j >= n;
      default:
        return i >= n && j < n;
    }
  };
  std::vector<std::pair<long, long>> show;
  for (const auto& ij : e.Varying())
    if (in_matrix(ij.first, ij.second)) show.push_back(ij);
  const bool fixed_only = show.empty();
  if (fixed_only)
    for (long j = 0; j < e.states + e.inputs; ++j)
      for (long i = 0; i < e.states + e.outputs; ++i)
        if (in_matrix(i, j) && e.Kind(i, j) == pdss::ElementKind::kFixed) show.emplace_back(i, j);
  Figure fig;
  fig.name = std::string("elements_") + which;
  fig.title = std::string("Elements of ") + which + " against " + w.names[0] +
              ": samples, local models and PDSS (mo = " + std::to_string(mo) + ")" +
              (fixed_only ? "; no varying entries, fixed ones shown" : "");
  fig.link_x = true;
  for (const auto& [i, j] : show) {
    Panel panel;
    panel.title = EntryName(e, i, j) +
                  (e.Kind(i, j) == pdss::ElementKind::kVarying ? " (varying)" : " (fixed)");
    panel.x_label = w.names[0];
    Series truth{"local models (validation grid)", {}, {}, AlongFirstParameter(w)};
    truth.color = 0;
    truth.width = 1.5f;
    for (size_t k = 0; k < vlocal.size(); ++k) {
      truth.x.push_back(vpoints((long)k, 0));
      truth.y.push_back(Entry(vlocal[k], i, j));
    }
    Series fit{"PDSS", {}, {}, AlongFirstParameter(w), LineStyle::kDashed, 1};
    for (long k = 0; k < vpoints.rows(); ++k) {
      fit.x.push_back(vpoints(k, 0));
      fit.y.push_back(pm.Augmented(vpoints.row(k).transpose())(i, j));
    }
    Series samples{"samples", {}, {}, SeriesKind::kMarkers, LineStyle::kSolid, 3};
    samples.marker = MarkerShape::kSquare;
    for (size_t k = 0; k < local.size(); ++k) {
      samples.x.push_back(w.points((long)k, 0));
      samples.y.push_back(Entry(local[k], i, j));
    }
    panel.series = {std::move(truth), std::move(fit), std::move(samples)};
    panel.legend = fig.panels.empty();
    fig.panels.push_back(std::move(panel));
  }
  return fig;
}

// The mask of eq. (4-21)/(6-7) as a matrix picture: one marker per entry of Q, row 1 at the top.
Figure MaskFigure(const pdss::ElementClassification& e) {
  Figure fig;
  fig.name = "mask";
  fig.title = "Fixed and varying entries of Q = [A B; C 0] (thesis A eq. (4-21), (6-7))";
  fig.link_x = false;
  Panel panel;
  panel.x_label = "column of Q";
  panel.y_label = "-(row of Q)";
  Series vary{"varying (*)",     {}, {},   SeriesKind::kMarkers,
              LineStyle::kSolid, 3,  2.0f, MarkerShape::kSquare};
  Series fixed{"fixed, nonzero",  {}, {},   SeriesKind::kMarkers,
               LineStyle::kSolid, 0,  2.0f, MarkerShape::kDiamond};
  Series zero{"fixed at 0",      {}, {},   SeriesKind::kMarkers,
              LineStyle::kSolid, 7,  1.0f, MarkerShape::kCircle};
  const long rows = e.states + e.outputs, cols = e.states + e.inputs;
  for (long j = 0; j < cols; ++j)
    for (long i = 0; i < rows; ++i) {
      Series& s = e.Kind(i, j) == pdss::ElementKind::kVarying ? vary
                  : e.Kind(i, j) == pdss::ElementKind::kFixed ? fixed
                                                              : zero;
      s.x.push_back(j + 1.0);
      s.y.push_back(-(i + 1.0));
    }
  Series hline{"partition",
               {0.5, cols + 0.5},
               {-(e.states + 0.5), -(e.states + 0.5)},
               SeriesKind::kLine,
               LineStyle::kDashed,
               7,
               1.0f};
  panel.series = {std::move(vary), std::move(fixed), std::move(zero), std::move(hline)};
  panel.marker_lines.push_back({e.states + 0.5, "", 7});
  panel.x_limits = std::make_pair(0.0, cols + 1.0);
  panel.y_limits = std::make_pair(-(rows + 1.0), 0.0);
  fig.panels.push_back(std::move(panel));
  return fig;
}

struct OrderResult {
  int mo = 0;
  pdss::PdssModel model;
  pdss::ValidationResult validation;
};

double Reference(const StudySpec& spec, const std::string& q) {
  for (const auto& r : spec.references)
    if (r.quantity == q) return r.value;
  return std::nan("");
}

// Table 4-1 / 6-2 / 6-3 as a figure: the four indicators against mo (from the quantities of
// `r`), with the references of the study's validation block beside them.
Figure ValidationFigure(const StudyResult& r, const std::vector<int>& orders,
                        const StudySpec& spec) {
  Figure fig;
  fig.name = "validation";
  fig.title = "Accuracy of the PDSS models against mo (thesis A Table 4-1 / 6-2 / 6-3)";
  const char* names[4] = {"r2", "Etot", "Evg_inf", "Evg_2"};
  const char* labels[4] = {"r2 = |eps|_2 (4-14)", "E_tot (4-16)", "E_vg_inf (4-18)",
                           "E_vg2 (4-19)"};
  for (int q = 0; q < 4; ++q) {
    Panel panel;
    panel.title = labels[q];
    panel.x_label = "maximum polynomial order mo";
    panel.y_scale = q == 1 ? AxisScale::kLinear : AxisScale::kLog10;
    Series ours{"eigenwork", {}, {}, SeriesKind::kLineMarkers, LineStyle::kSolid, 0};
    Series ref{"reference (validation block)", {}, {}, SeriesKind::kMarkers, LineStyle::kSolid, 1};
    ref.marker = MarkerShape::kCross;
    for (int mo : orders) {
      const std::string quantity = std::string(names[q]) + "_mo" + std::to_string(mo);
      if (const double* v = r.Find(quantity)) {
        ours.x.push_back(mo);
        ours.y.push_back(*v);
      }
      const double t = Reference(spec, quantity);
      if (std::isfinite(t)) {
        ref.x.push_back(mo);
        ref.y.push_back(t);
      }
    }
    panel.series.push_back(std::move(ours));
    if (!ref.x.empty()) panel.series.push_back(std::move(ref));
    panel.legend = q == 0;
    fig.panels.push_back(std::move(panel));
  }
  return fig;
}

// Figure 4-4: |E(jω)/G_true(jω)| of a selection of validation models and their envelope (the
// summand of eq. (4-16)); the ν-gap against the first parameter for every order.
Figure ErrorFigure(const std::vector<OrderResult>& res, const OrderResult& shown,
                   const PdssSettings& w, const Eigen::MatrixXd& vpoints) {
  Figure fig;
  fig.name = "error";
  fig.title = "Error of the PDSS model (thesis A figure 4-4), mo = " + std::to_string(shown.mo);
  fig.link_x = false;
  Panel left;
  left.title = "|E(jw)/G_true(jw)| of validation models";
  left.x_label = "w [rad/s]";
  left.y_label = "|E/G_true|";
  left.x_scale = AxisScale::kLog10;
  left.y_scale = AxisScale::kLog10;
  const auto& v = shown.validation;
  const size_t nv = v.models.size();
  const size_t curves = std::min<size_t>(w.error_curves, nv);
  // A validation model at a sample is exact (|E/G| ~ 1e-16); a floor 6 decades below the
  // envelope's peak keeps the log axis readable.
  double peak = 0.0;
  for (double e : v.envelope) peak = std::max(peak, e);
  const double floor = peak > 0 ? 1e-6 * peak : 1e-16;
  auto floored = [floor](std::vector<double> y) {
    for (double& e : y) e = std::max(e, floor);
    return y;
  };
  for (size_t c = 0; c < curves; ++c) {
    const size_t j = curves == 1 ? 0 : c * (nv - 1) / (curves - 1);
    Series s{c == 0 ? "validation models" : "",
             v.omega,
             floored(v.models[j].relative_error),
             SeriesKind::kLine,
             LineStyle::kSolid,
             0,
             1.0f};
    left.series.push_back(std::move(s));
  }
  left.series.push_back(Series{"max over all " + std::to_string(nv) + " models", v.omega,
                               v.envelope, SeriesKind::kLine, LineStyle::kSolid, 1, 2.5f});
  fig.panels.push_back(std::move(left));
  Panel right;
  right.title = "nu-gap between true and PDSS model";
  right.x_label = w.names[0];
  right.y_label = "delta_nu";
  right.y_scale = AxisScale::kLog10;
  for (const auto& r : res) {
    Series s{"mo = " + std::to_string(r.mo), {}, {}, AlongFirstParameter(w)};
    s.width = r.mo == shown.mo ? 2.5f : 1.2f;
    for (size_t j = 0; j < r.validation.models.size(); ++j) {
      s.x.push_back(vpoints((long)j, 0));
      s.y.push_back(
          std::max(r.validation.models[j].gap, 1e-6 * std::max(r.validation.gap_inf, 1e-300)));
    }
    right.series.push_back(std::move(s));
  }
  fig.panels.push_back(std::move(right));
  return fig;
}

// Figure 4-6: first eigenfrequency against the parameter, and the resonance peak against the
// eigenfrequency, true versus PDSS.
Figure EigenfrequencyFigure(const OrderResult& shown, const PdssSettings& w,
                            const Eigen::MatrixXd& vpoints) {
  Figure fig;
  fig.name = "eigenfrequency";
  fig.title = "First eigenfrequency and resonance peak, true vs PDSS (thesis A figure 4-6), mo = " +
              std::to_string(shown.mo);
  fig.link_x = false;
  Panel a, b;
  a.title = "first eigenfrequency";
  a.x_label = w.names[0];
  a.y_label = "w1 [rad/s]";
  b.title = "resonance peak";
  b.x_label = "w1 [rad/s]";
  b.y_label = "|G(jw)| at the peak";
  b.y_scale = AxisScale::kLog10;
  Series at{"true", {}, {}, AlongFirstParameter(w), LineStyle::kSolid, 0},
      ap{"PDSS", {}, {}, AlongFirstParameter(w), LineStyle::kDashed, 1};
  Series bt{"true", {}, {}, AlongFirstParameter(w), LineStyle::kSolid, 0},
      bp{"PDSS", {}, {}, AlongFirstParameter(w), LineStyle::kDashed, 1};
  for (size_t j = 0; j < shown.validation.models.size(); ++j) {
    const auto& c = shown.validation.models[j];
    if (std::isfinite(c.omega1_true)) {
      at.x.push_back(vpoints((long)j, 0));
      at.y.push_back(c.omega1_true);
      if (std::isfinite(c.peak_true)) {
        bt.x.push_back(c.omega1_true);
        bt.y.push_back(c.peak_true);
      }
    }
    if (std::isfinite(c.omega1_pdss)) {
      ap.x.push_back(vpoints((long)j, 0));
      ap.y.push_back(c.omega1_pdss);
      if (std::isfinite(c.peak_pdss)) {
        bp.x.push_back(c.omega1_pdss);
        bp.y.push_back(c.peak_pdss);
      }
    }
  }
  a.series = {std::move(at), std::move(ap)};
  b.series = {std::move(bt), std::move(bp)};
  b.legend = false;
  fig.panels = {std::move(a), std::move(b)};
  return fig;
}

std::string NumberList(const std::vector<long>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + std::to_string(v[i]);
  return s + "]";
}

// ---------------------------------------------------------------------------------------------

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

// Everything but the validation figure (which shows the study's references), for the memo.
StudyResult Compute(const io::Project& p, const StudySpec& spec, const PdssSettings& w,
                    const std::string& model_key, const RunControl& control) {
  const io::StructuralModel model = StudyModel(p, w);
  StudyResult r;
  core::Control ctl;
  ctl.cancelled = [&control] { return control.Cancelled(); };
  ctl.progress = [&control](double f, const std::string& what) { control.Report(f, what); };

  pdss::SamplingOptions so;
  so.threads = w.threads;
  so.cache_key = model_key;
  // Validation grid over the range of the samples (thesis A: N_v equally spaced points).
  const long np = (long)w.names.size();
  Eigen::VectorXd lo(np), hi(np);
  for (long i = 0; i < np; ++i) {
    lo(i) = w.points.col(i).minCoeff();
    hi(i) = w.points.col(i).maxCoeff();
  }
  const Eigen::MatrixXd vpoints =
      pdss::TensorGrid(lo, hi, std::vector<int>(np, w.validation_points));

  control.Report(0.0, "local models at " + std::to_string(w.points.rows()) + " samples");
  pdss::SampleSet set = pdss::SampleStructure(model, w.names, w.points, so, ctl, 0.0, 0.05);
  if (set.cancelled) return r;
  auto failed = [&r](const std::string& what, const std::string& why) {
    r.status = StudyStatus::kError;
    r.message = what + ": " + why;
    return r;
  };
  if (!set.ok) return failed("local models", set.message);
  pdss::SampleSet vset = pdss::SampleStructure(model, w.names, vpoints, so, ctl, 0.05, 0.6);
  if (vset.cancelled) return r;
  if (!vset.ok) return failed("validation models", vset.message);
  r.log.push_back("samples: " + std::to_string(set.samples.size()) + " local models (" +
                  std::to_string(set.solved) + " solved, the others cached); validation: " +
                  std::to_string(vset.samples.size()) + " true models (" +
                  std::to_string(vset.solved) + " solved) in " +
                  std::to_string(set.seconds + vset.seconds) + " s");

  const std::vector<lti::StateSpace> local = pdss::LocalModels(set, w.local);
  std::vector<lti::StateSpace> truth;
  for (size_t j = 0; j < vset.samples.size(); ++j) truth.push_back(pdss::TrueModel(vset, j));
  pdss::LocalModelOptions vlo = w.local;  // the validation grid's local models, ordered alike
  if (vlo.order == ModeOrder::kShape) {
    const int k = w.local.modes > 0 ? w.local.modes : (int)set.samples[0]->omega.size();
    vlo.reference_shapes = set.samples[w.local.reference_sample]->shapes.leftCols(k);
  }
  const std::vector<lti::StateSpace> vlocal = pdss::LocalModels(vset, vlo);
  if (w.local.order == ModeOrder::kShape) {
    const auto sel = pdss::SelectModes(set, w.local);
    for (size_t k = 0; k < sel.size(); ++k) {
      std::string s;
      for (int m : sel[k]) s += " " + std::to_string(m + 1);
      r.log.push_back("shape ordering at sample " + std::to_string(k + 1) +
                      ": frequency positions" + s);
    }
  }

  std::vector<OrderResult> res;
  for (size_t o = 0; o < w.orders.size(); ++o) {
    OrderResult x;
    x.mo = w.orders[o];
    pdss::PdssOptions fo = w.fit;
    fo.max_order = x.mo;
    x.model = pdss::FitPdss(w.points, local, fo);
    if (!x.model.warning.empty())
      r.log.push_back("mo = " + std::to_string(x.mo) + ": " + x.model.warning);
    const double f0 = 0.6 + 0.4 * o / w.orders.size(), f1 = 0.6 + 0.4 * (o + 1) / w.orders.size();
    x.validation = pdss::ValidatePdss(x.model, vpoints, truth, w.validation, ctl, f0, f1);
    if (x.validation.cancelled) return r;
    if (x.validation.winding_failures)
      r.log.push_back("mo = " + std::to_string(x.mo) + ": " +
                      std::to_string(x.validation.winding_failures) +
                      " validation models violate the winding condition (gap 1, eq. (4-17))");
    res.push_back(std::move(x));
  }

  const pdss::ElementClassification& el = res.front().model.elements;
  r.log.push_back("varying elements (eq. (4-20)): A: " + NumberList(el.VaryingA()) +
                  ", B: " + NumberList(el.VaryingB()) + ", C: " + NumberList(el.VaryingC()));
  r.log.push_back("Q = P =\n" + el.MaskText());
  for (const auto& x : res) {
    const std::string s = std::to_string(x.mo);
    r.Set("r2_mo" + s, x.model.residual_norm);
    r.Set("Etot_mo" + s, x.validation.e_tot);
    r.Set("Evg_inf_mo" + s, x.validation.gap_inf);
    r.Set("Evg_2_mo" + s, x.validation.gap_2);
  }
  r.Set("samples", (double)set.samples.size());
  r.Set("validation_models", (double)vset.samples.size());
  r.Set("varying_A", (double)el.VaryingA().size());
  r.Set("varying_B", (double)el.VaryingB().size());
  r.Set("varying_C", (double)el.VaryingC().size());
  const OrderResult* shown = &res.front();
  for (const auto& x : res)
    if (x.mo == w.figure_order) shown = &x;
  {
    double wt = 0, wp = 0;
    for (const auto& c : shown->validation.models) {
      if (std::isfinite(c.omega1_true)) wt = std::max(wt, c.omega1_true);
      if (std::isfinite(c.omega1_pdss)) wp = std::max(wp, c.omega1_pdss);
    }
    r.Set("omega1_max_true", wt);
    r.Set("omega1_max_pdss", wp);
  }
  double max_residual = 0.0;
  for (const auto& s : vset.samples) max_residual = std::max(max_residual, s->residual_max);
  r.Set("eigen_residual_max", max_residual);
  r.Set("sampling_seconds", set.seconds + vset.seconds);
  double vsec = 0.0;
  for (const auto& x : res) vsec += x.validation.seconds;
  r.Set("validation_seconds", vsec);

  // Tables: the mask (eq. (4-21)/(6-7)), the validation table (Table 4-1) and the per-model data.
  Table mask;
  const long rows = el.states + el.outputs, cols = el.states + el.inputs;
  for (long j = 0; j < cols; ++j)
    mask.columns.push_back(j < el.states ? "x" + std::to_string(j + 1)
                                         : "u" + std::to_string(j - el.states + 1));
  for (long i = 0; i < rows; ++i) {
    std::vector<io::Json> row;
    for (long j = 0; j < cols; ++j)
      row.push_back(el.Kind(i, j) == pdss::ElementKind::kVarying ? io::Json("*")
                                                                 : io::Json(el.fixed_value(i, j)));
    mask.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("mask", std::move(mask));
  Table vt;
  vt.columns = {"indicator"};
  for (const auto& x : res) vt.columns.push_back("mo=" + std::to_string(x.mo));
  const char* ind[4] = {"r2", "E_tot", "E_vg_inf", "E_vg2"};
  for (int q = 0; q < 4; ++q) {
    std::vector<io::Json> row = {ind[q]};
    for (const auto& x : res)
      row.push_back(q == 0   ? x.model.residual_norm
                    : q == 1 ? x.validation.e_tot
                    : q == 2 ? x.validation.gap_inf
                             : x.validation.gap_2);
    vt.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("validation", std::move(vt));
  Table pm;
  pm.columns = w.names;
  for (const auto& x : res) pm.columns.push_back("gap_mo" + std::to_string(x.mo));
  for (const char* c : {"omega1_true", "omega1_pdss", "peak_true", "peak_pdss"})
    pm.columns.push_back(std::string(c) + "_mo" + std::to_string(shown->mo));
  for (long j = 0; j < vpoints.rows(); ++j) {
    std::vector<io::Json> row;
    for (long i = 0; i < np; ++i) row.push_back(vpoints(j, i));
    for (const auto& x : res) row.push_back(x.validation.models[j].gap);
    const auto& c = shown->validation.models[j];
    for (double v : {c.omega1_true, c.omega1_pdss, c.peak_true, c.peak_pdss})
      row.push_back(std::isfinite(v) ? io::Json(v) : io::Json(nullptr));
    pm.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("validation_models", std::move(pm));

  for (char m : {'A', 'B', 'C'})
    r.figures.push_back(ElementFigure(m, shown->model, shown->mo, w, local, vpoints, vlocal));
  r.figures.push_back(MaskFigure(el));
  r.figures.push_back(ErrorFigure(res, *shown, w, vpoints));
  r.figures.push_back(EigenfrequencyFigure(*shown, w, vpoints));
  return r;
}

StudyResult Run(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  const PdssSettings w = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  StudyResult r = Compute(p, spec, w, ModelKey(p, w), control);
  control.Report(1.0, "done");
  return r;
}

// The validation figure shows the study's references: drawn after the cache, so that a result
// serves a study whose references changed.
void Present(const io::Project& p, const StudySpec& spec, StudyResult& r) {
  const PdssSettings w = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  // It sits after the mask (figure order of the study type).
  auto at = std::find_if(r.figures.begin(), r.figures.end(),
                         [](const Figure& f) { return f.name == "mask"; });
  r.figures.insert(at == r.figures.end() ? at : at + 1, ValidationFigure(r, w.orders, spec));
}

}  // namespace

StudyType PdssStudyType() {
  StudyType t;
  t.type = "pdss";
  t.description =
      "Polynomial PDSS model from sampled local modal models: element classification, least "
      "squares "
      "for each order mo, validation indicators r2, E_tot, E_vg_inf, E_vg2 (thesis A ch. 4)";
  t.figures = {"elements_A", "elements_B", "elements_C",    "mask",
               "validation", "error",      "eigenfrequency"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSettings(p, s); };
  t.run = Run;
  t.cache_model_key = [](const io::Project& p, const StudySpec& spec) {
    return ModelKey(p, ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings")));
  };
  t.present = Present;
  return t;
}
EW_REGISTER_STUDY_TYPE(PdssStudyType);

}  // namespace ew
