// Loops of the pareto study at chosen designs: the optimum of the first front inspected (Bode,
// sensitivity, step responses) and one fixed controller on several structures (thesis A §6-7).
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
#include "study/pareto_study.h"

namespace ew::pareto_study {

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

void FixedControllerFigure(const std::vector<Front>& fronts, const ParetoSettings& w, const MassOf& mass,
                           StudyResult& r) {
  const cso::CsoOptions& o = w.front.cso;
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
}

}  // namespace ew::pareto_study
