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
#include <memory>

#include "cso/pareto.h"
#include "cso/plant_family.h"
#include "study/pareto_study.h"

namespace ew {

namespace {

using namespace pareto_study;

StudyResult Compute(const io::Project& p, const ParetoSettings& w, const RunControl& control) {
  const io::StructuralModel model = StudyModel(p, w);
  StudyResult r;
  const cso::CsoOptions& o = w.front.cso;
  const double wb_bar = o.omega_b.upper;
  const auto mass_of = cso::MassFunction(model, w.parameter);
  const MassOf mass = [&mass_of](double v) { return mass_of ? mass_of(v) : v; };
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
    for (const auto& pt : f.result.points) {
      if (!pt.ok())
        r.log.push_back("  " + w.parameter + " = " + Tag(pt.p) + ": " + cso::ToString(pt.result.status) +
                        " (" + pt.result.message + ")");
      else if (pt.result.message.find(": solved") == std::string::npos)
        // The nested method keeps a bandwidth whose design the exact H-infinity norm certifies
        // however the last NLP ended: a feasible point, possibly below the optimum; say so.
        r.log.push_back("  " + w.parameter + " = " + Tag(pt.p) +
                        ": kept, certified by the exact H-infinity norm, but the last NLP did not "
                        "end solved (" + pt.result.message + ")");
    }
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


  CompareWithTrueModel(fronts, truth, r);
  ReportFronts(fronts, truth, w, mass, r);
  AddParetoFigure(fronts, truth, w, mass, r);
  ReadOffAlpha(fronts, w, wb_bar, m_bar, r);
  // The optimum of the first front inspected (the CSO panel's Bode, sensitivity and step
  // buttons): L = CG with its crossovers, |S| against 1/|Wp| and |Wp S|, step and input
  // disturbance responses.
  if (!fronts.empty() && fronts[0].result.best >= 0)
    InspectOptimum(fronts[0].family, fronts[0].result.points[fronts[0].result.best], o, w.parameter, r);
  FixedControllerFigure(fronts, w, mass, r);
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
