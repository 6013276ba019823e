// Study "cso": controller-structure optimization of thesis A chapter 5 on a parametric structure
// (the 2-mass showcase of §2-6): the columns of Table 5-1 with the settings of Table 5-2.
//
// Methods (quantities prefixed with the method's name, engine/cso/cso_problem.h):
//   true_           true model, p fixed at true_model.p (Table 5-1 "True model")
//   true_free_      true model, p optimized too, integrated settings (m_opt of eq. (2-15))
//   pdss_           PDSS model, all variables, multi-start (Table 5-1 "PDSS model")
//   integrated_     PDSS model, integrated optimization with Table 5-2's settings (§5-2)
//   nested_half_    PDSS model, nested optimization, λ = 0.5 (§5-3)
//   nested_golden_  PDSS model, nested optimization, λ = (√5 − 1)/2 (eq. (5-4))
//
// Settings (docs/schema.md): parameter, input, output, bounds {p-name, Kp, omega_c, omega_b}
// as [lower, upper], start {p-name, Kp, omega_c, omega_b}, alpha, weight {A, M}, pdss {samples,
// order, ordering, scaling, underdetermined}, true_model {p, starts, omega_b0, max_iterations},
// pdss_model {starts, omega_b0, max_iterations}, integrated {starts, omega_b0, max_iterations},
// nested {omega_b0, step0, delta, max_iterations, max_line_iterations}, exchange {w_min, w_max,
// initial_frequencies, max_exchange_rounds, hinf_tolerance}, solver, seed, methods, mesh.
#include <algorithm>
#include <cmath>

#include "cso/cso_problem.h"
#include "cso/plant_family.h"
#include "lti/frequency_response.h"
#include "lti/loop.h"
#include "lti/tunable.h"
#include "study/cso_study.h"
#include "study/presentation.h"

namespace ew {

namespace {

using namespace cso_study;

// |S|, 1/|Wp|, |Wp S| and the Bode data of L at a design, on a log grid.
struct Curves {
  LoopCurves loop;
  std::vector<double> l_phase_deg;
};

Curves CurvesAt(const cso::PlantFamily& f, const cso::DesignPoint& d, const cso::CsoOptions& o) {
  const lti::LeadRollOffController C(d.kp, d.omega_c);
  const lti::StateSpace G = f.plant(d.p);
  const lti::OneDofLoop lp = lti::MakeOneDofLoop(G, C.ToStateSpace());
  const std::vector<double> w = lti::AdaptiveFrequencyGrid(lp.L, 0.1, 1000.0, 400);
  return {LoopCurvesOnGrid(G, C, lti::PerformanceWeight(d.omega_b, o.A, o.M), w), lti::Bode(lp.L, 0, 0, w).phase_deg};
}

StudyResult Compute(const io::Project& p, const StudySpec& spec, const CsoSettings& w,
                    const RunControl& control);

StudyResult Run(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  const CsoSettings w = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  return Compute(p, spec, w, control);
}

// A method's optimum: the plant family it ran on, its result and its check on the true model.
struct Done {
  const Method* method;
  const cso::PlantFamily* family;
  cso::CsoResult result;
  cso::CsoCheck on_truth;
};

// Table 5-1 layout: one column per method.
Table Table51(const std::vector<Done>& done, const CsoSettings& w) {
  Table t;
  t.columns = {"quantity"};
  for (const auto& d : done) t.columns.push_back(d.method->name);
  auto row = [&](const std::string& label, auto get) {
    std::vector<io::Json> cells = {label};
    for (const auto& d : done) cells.push_back(get(d));
    t.rows.push_back(std::move(cells));
  };
  using D = const Done&;
  row("model", [](D d) { return io::Json(d.family->name); });
  row(w.parameter + "*", [](D d) { return io::Json(d.result.x.p); });
  row("omega_b* [rad/s]", [](D d) { return io::Json(d.result.x.omega_b); });
  row("omega_c* [rad/s]", [](D d) { return io::Json(d.result.x.omega_c); });
  row("Kp*", [](D d) { return io::Json(d.result.x.kp); });
  row("iterations", [](D d) { return io::Json(d.result.iterations); });
  row("line-search steps", [](D d) {
    return d.method->nested ? io::Json(d.result.line_iterations) : io::Json("-");
  });
  // "-" where the true structure has no model at the optimum (off the block's mesh).
  auto on_truth = [](D d, double v) { return d.on_truth.evaluated ? io::Json(v) : io::Json("-"); };
  row("PM [deg] (true structure)", [&](D d) { return on_truth(d, d.on_truth.pm_deg); });
  row("GM [dB] (true structure)", [&](D d) { return on_truth(d, d.on_truth.gm_db); });
  row("GM [dB] (true structure, smallest)", [&](D d) { return on_truth(d, d.on_truth.gm_min_db); });
  row("PM [deg] (model)", [](D d) { return io::Json(d.result.check.pm_deg); });
  row("GM [dB] (model, smallest)", [](D d) { return io::Json(d.result.check.gm_min_db); });
  row("||Wp S||inf (model)", [](D d) { return io::Json(d.result.check.hinf_norm); });
  row("||Wp S||inf (true structure)", [&](D d) { return on_truth(d, d.on_truth.hinf_norm); });
  row("solver", [](D d) { return io::Json(d.result.solver); });
  return t;
}

// |Wp S| at the optima (figure 5-7), L at the first one and the nested line searches.
void AddFigures(const std::vector<Done>& done, StudyResult& r) {
  if (!done.empty()) {
    // |Wp S| of every optimum against the bound 1 (thesis A figure 5-7, right).
    Figure fig;
    fig.name = "sensitivity";
    fig.title = "Weighted sensitivity |Wp S| at the optima (bound 1)";
    Panel pn = LogFrequencyPanel("|Wp S|", AxisUnit::kPlain, AxisScale::kLog10);
    pn.x_label = "frequency [rad/s]";
    std::vector<Curves> curves;
    for (const auto& d : done) {
      curves.push_back(CurvesAt(*d.family, d.result.x, d.method->options));
      pn.series.push_back({d.method->name, curves.back().loop.w, curves.back().loop.wps});
    }
    const std::vector<double>& w0 = curves[0].loop.w;
    pn.series.push_back(HorizontalLine("bound 1", w0.front(), w0.back(), 1.0, 2.0f));
    fig.panels.push_back(std::move(pn));
    r.figures.push_back(std::move(fig));

    // Bode of L = CG at the first optimum.
    const Curves& c = curves[0];
    Figure bode;
    bode.name = "open_loop";
    bode.title = "Loop transfer L = CG at the " + done[0].method->name + " optimum";
    BodePanels bp = MakeBodePanels({"|L| [dB]", "arg L [deg]", "frequency [rad/s]"});
    bp.Add("|L|", "arg L", c.loop.w, c.loop.l_mag_db, c.l_phase_deg);
    bode.panels = std::move(bp).Take();
    r.figures.push_back(std::move(bode));
  }
  // Nested line-search histories (thesis A figures 5-5, 5-6).
  Figure ls;
  ls.name = "line_search";
  ls.title = "Nested optimization: bandwidth omega_b(k) of the line search";
  Panel lp;
  lp.x_label = "line-search step k";
  lp.y_label = "omega_b [rad/s]";
  for (const auto& d : done) {
    if (!d.method->nested) continue;
    Series s{d.method->name, {}, {}, SeriesKind::kLineMarkers};
    Series f{d.method->name + " feasible", {}, {}, SeriesKind::kMarkers};
    for (const auto& h : d.result.history) {
      s.x.push_back(h.k);
      s.y.push_back(h.omega_b);
      if (h.feasible) {
        f.x.push_back(h.k);
        f.y.push_back(h.omega_b);
      }
    }
    f.marker = MarkerShape::kSquare;
    lp.series.push_back(std::move(s));
    lp.series.push_back(std::move(f));
  }
  if (!lp.series.empty()) {
    ls.panels.push_back(std::move(lp));
    r.figures.push_back(std::move(ls));
  }
}

StudyResult Compute(const io::Project& p, const StudySpec& spec, const CsoSettings& w,
                    const RunControl& control) {
  const io::StructuralModel model = StudyModel(p, w);
  StudyResult r;
  control.Report(0.0, "plant families");
  const cso::PlantFamily truth = cso::TrueModelFamily(model, w.parameter, w.output, w.input);
  cso::PlantFamily pdss_family;
  bool need_pdss = false;
  for (const auto& m : w.methods) need_pdss |= m.pdss;
  if (need_pdss) {
    try {
      std::shared_ptr<const pdss::PdssModel> fitted;
      pdss_family = cso::PdssModelFamily(model, w.parameter, w.pdss, w.output, w.input, &fitted);
      r.log.push_back(pdss_family.name + " from " + std::to_string(w.pdss.samples.size()) +
                      " samples, r2 = " + optim::FormatNumber(fitted->residual_norm) +
                      (fitted->warning.empty() ? "" : "; " + fitted->warning));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      r.status = StudyStatus::kError;
      r.message = e.what();
      return r;
    }
  }

  std::vector<Done> done;
  int it_offset = 0;
  std::string failures;
  for (size_t k = 0; k < w.methods.size(); ++k) {
    const Method& m = w.methods[k];
    control.Report(double(k) / w.methods.size(), m.name);
    cso::CsoOptions o = m.options;
    o.progress = [&control, &it_offset](const optim::Progress& pr) {
      control.ReportIteration(it_offset + pr.iteration, pr.cost, pr.infeasibility);
      return !control.Cancelled();
    };
    const cso::PlantFamily& fam = m.pdss ? pdss_family : truth;
    cso::CsoResult res = m.nested ? cso::OptimizeNested(fam, o) : cso::OptimizeIntegrated(fam, o);
    it_offset += res.iterations;
    r.log.push_back(m.name + ": " + res.BriefReport());
    if (res.status == cso::CsoStatus::kCancelled) {
      r.status = StudyStatus::kCancelled;
      r.message = "cancelled in method " + m.name;
      return r;
    }
    if (res.status == cso::CsoStatus::kInvalidInput) throw InputError(spec.path + ".settings", res.message);
    const bool usable = res.check.feasible() &&
                        (res.status == cso::CsoStatus::kOk || res.status == cso::CsoStatus::kNotConverged);
    if (!usable) {
      failures += (failures.empty() ? "" : "; ") + m.name + ": " + cso::ToString(res.status) + " (" +
                  res.message + ")";
      continue;
    }
    const std::string pre = m.name + "_";
    // p* and the structure's mass there (the 2-mass p is the mass m itself).
    const auto mass = cso::MassFunction(model, w.parameter);
    r.Set(pre + "m_opt", mass ? mass(res.x.p) : res.x.p);
    if (w.parameter != "m")
      r.Set(pre + (w.parameter == "Hy_percent" ? std::string("Hy_opt_percent") : w.parameter + "_opt"), res.x.p);
    r.Set(pre + "wb_opt", res.x.omega_b);
    r.Set(pre + "wc_opt", res.x.omega_c);
    r.Set(pre + "Kp_opt", res.x.kp);
    // PM and GM as Table 5-1 reports them: of the controller on the true structure at the
    // optimum (for the true-model methods that is the optimization model itself; for the PDSS
    // methods see docs/validation_notes/two_mass.md), and on the optimization model.
    const cso::CsoCheck on_truth = m.pdss ? cso::CheckDesign(truth, res.x, o.A, o.M) : res.check;
    if (on_truth.evaluated) {
      r.Set(pre + "pm_deg", on_truth.pm_deg);
      r.Set(pre + "gm_db", on_truth.gm_db);
      r.Set(pre + "gm_min_db", on_truth.gm_min_db);
    } else {
      // E.g. a hole height between the grid lines of the block's mesh: the PDSS model has a
      // value there, the finite-element model does not.
      r.log.push_back(m.name + ": the true structure cannot be evaluated at " + w.parameter + " = " +
                      optim::FormatNumber(res.x.p) + "; PM and GM are the model's");
    }
    r.Set(pre + "hinf_ok", res.check.feasible() && res.check.spectral_abscissa < 0 ? 1.0 : 0.0);
    r.Set(pre + "iterations", res.iterations);
    r.Set(pre + "evaluations", res.evaluations);
    r.Set(pre + "hinf_norm", res.check.hinf_norm);
    r.Set(pre + "hinf_margin", res.check.margin);
    r.Set(pre + "exchange_rounds", res.exchange_rounds);
    if (m.pdss) {
      r.Set(pre + "pm_deg_model", res.check.pm_deg);
      r.Set(pre + "gm_db_model", res.check.gm_db);
      if (on_truth.evaluated) r.Set(pre + "hinf_norm_true_model", on_truth.hinf_norm);
      r.Set(pre + "gm_min_db_model", res.check.gm_min_db);
    }
    if (m.nested) r.Set(pre + "line_iterations", res.line_iterations);
    done.push_back({&m, &fam, std::move(res), on_truth});
  }
  if (!failures.empty()) {
    r.status = StudyStatus::kError;
    r.message = failures;
  }

  r.tables.emplace_back("table_5_1", Table51(done, w));
  AddFigures(done, r);
  return r;
}

}  // namespace

StudyType CsoStudyType() {
  StudyType t;
  t.type = "cso";
  t.description = "Controller-structure optimization (thesis A chapter 5): true and PDSS model, "
                  "integrated and nested (dichotomous, golden) methods, Table 5-1";
  t.figures = {"sensitivity", "open_loop", "line_search"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSettings(p, s); };
  t.run = Run;
  t.cache_model_key = ModelKey;
  return t;
}
EW_REGISTER_STUDY_TYPE(CsoStudyType);

}  // namespace ew