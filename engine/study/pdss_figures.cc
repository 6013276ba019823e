// Figures of the pdss study (thesis A chapters 3, 4 and §6-4).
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

namespace {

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
}  // namespace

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

static double Reference(const StudySpec& spec, const std::string& q) {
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

}  // namespace ew::pdss_study
