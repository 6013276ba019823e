// What the pareto study reads off its fronts (thesis A §6-5 to §6-7): headline quantities and
// tables, the front figure, the optimum against α and the contours of eq. (6-11).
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

void CompareWithTrueModel(const std::vector<Front>& fronts, const cso::ParetoFront& truth, StudyResult& r) {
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
}

void ReportFronts(const std::vector<Front>& fronts, const cso::ParetoFront& truth, const ParetoSettings& w,
                  const MassOf& mass, StudyResult& r) {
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
}

void AddParetoFigure(const std::vector<Front>& fronts, const cso::ParetoFront& truth, const ParetoSettings& w,
                     const MassOf& mass, StudyResult& r) {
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
}

void ReadOffAlpha(const std::vector<Front>& fronts, const ParetoSettings& w, double wb_bar, double m_bar,
                  StudyResult& r) {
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
}

}  // namespace ew::pareto_study
