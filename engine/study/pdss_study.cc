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

#include "pdss/pdss_model.h"
#include "pdss/sampling.h"
#include "pdss/validation.h"
#include "study/pdss_study.h"

namespace ew {

namespace {

using namespace pdss_study;
using pdss::ModeOrder;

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