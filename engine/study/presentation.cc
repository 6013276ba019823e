#include "study/presentation.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "lti/frequency_response.h"
#include "lti/tunable.h"

namespace ew {

Panel LogFrequencyPanel(const std::string& y_label, AxisUnit y_unit, AxisScale y_scale) {
  Panel p;
  p.y_label = y_label;
  p.x_scale = AxisScale::kLog10;
  p.y_unit = y_unit;
  p.y_scale = y_scale;
  return p;
}

Series HorizontalLine(const std::string& label, double x0, double x1, double y, float width) {
  Series s{label, {x0, x1}, {y, y}};
  s.style = LineStyle::kDashed;
  s.width = width;
  return s;
}

void BodePanels::Add(const std::string& magnitude_label, const std::string& phase_label,
                     const std::vector<double>& w, const std::vector<double>& magnitude_db,
                     const std::vector<double>& phase_deg, LineStyle style) {
  Series m{magnitude_label, w, magnitude_db}, p{phase_label, w, phase_deg};
  m.style = p.style = style;
  magnitude.series.push_back(std::move(m));
  phase.series.push_back(std::move(p));
}

void BodePanels::Mark(const MarkerLine& m, bool on_magnitude, bool on_phase) {
  if (on_magnitude) magnitude.marker_lines.push_back(m);
  if (on_phase) phase.marker_lines.push_back(m);
}

std::vector<Panel> BodePanels::Take() && {
  std::vector<Panel> out;
  out.push_back(std::move(magnitude));
  out.push_back(std::move(phase));
  return out;
}

BodePanels MakeBodePanels(const BodeLabels& labels) {
  BodePanels b;
  b.magnitude = LogFrequencyPanel(labels.magnitude, AxisUnit::kDecibel);
  b.magnitude.legend = labels.legend;
  b.phase = LogFrequencyPanel(labels.phase, AxisUnit::kDegree);
  b.phase.x_label = labels.frequency;
  b.phase.legend = false;
  return b;
}

LoopCurves LoopCurvesOnGrid(const lti::StateSpace& G, const lti::LeadRollOffController& C,
                            const lti::PerformanceWeight& Wp, const std::vector<double>& w) {
  LoopCurves c;
  c.w = w;
  const lti::FrequencyResponseEvaluator ev(G);
  for (double x : w) {
    const std::complex<double> l = ev.Evaluate(x)(0, 0) * C.Response(x);
    const std::complex<double> s = 1.0 / (1.0 + l);
    const std::complex<double> wp = Wp.Response(x);
    c.s.push_back(std::abs(s));
    c.inv_wp.push_back(1.0 / std::abs(wp));
    c.wps.push_back(std::abs(wp * s));
    c.l_mag_db.push_back(20.0 * std::log10(std::abs(l)));
  }
  return c;
}

Panel SensitivityPanel(const LoopCurves& c, const std::string& x_label, const std::string& y_label,
                       bool with_wps) {
  Panel p = LogFrequencyPanel(y_label, AxisUnit::kPlain, AxisScale::kLog10);
  p.x_label = x_label;
  p.series.push_back({"|S|", c.w, c.s});
  Series b{"1/|Wp|", c.w, c.inv_wp};
  b.style = LineStyle::kDashed;
  p.series.push_back(std::move(b));
  if (with_wps) {
    Series ws{"|Wp S|", c.w, c.wps};
    ws.style = LineStyle::kDotted;
    p.series.push_back(std::move(ws));
  }
  return p;
}

std::vector<Panel> SensitivityPanelsDb(const std::vector<double>& w, const std::vector<double>& s_db,
                                       const std::vector<double>& wp_db, const std::vector<double>& wps_db,
                                       const MarkerLine* peak) {
  Panel top = LogFrequencyPanel("Magnitude [dB]", AxisUnit::kDecibel);
  top.series.push_back({"|S|", w, s_db});
  std::vector<double> bound(wp_db.size());
  for (size_t i = 0; i < bound.size(); ++i) bound[i] = -wp_db[i];
  Series b{"1/|Wp|", w, bound};
  b.style = LineStyle::kDashed;
  top.series.push_back(std::move(b));
  Panel bottom = LogFrequencyPanel("Magnitude [dB]", AxisUnit::kDecibel);
  bottom.series.push_back({"|Wp S|", w, wps_db});
  bottom.series.push_back(HorizontalLine("0 dB (|Wp S| = 1)", w.front(), w.back(), 0.0));
  bottom.x_label = "Frequency [rad/s]";
  if (peak) {
    top.marker_lines.push_back(*peak);
    bottom.marker_lines.push_back(*peak);
  }
  std::vector<Panel> out;
  out.push_back(std::move(top));
  out.push_back(std::move(bottom));
  return out;
}

Panel PoleZeroMap(const Eigen::VectorXcd& poles, const Eigen::VectorXcd& zeros) {
  Panel p;
  p.x_label = "Real axis [rad/s]";
  p.y_label = "Imaginary axis [rad/s]";
  Series sp{"poles"}, sz{"zeros"};
  sp.kind = sz.kind = SeriesKind::kMarkers;
  sp.marker = MarkerShape::kCross;
  sp.color = 0;
  sz.color = 3;
  for (long i = 0; i < poles.size(); ++i) {
    sp.x.push_back(poles[i].real());
    sp.y.push_back(poles[i].imag());
  }
  for (long i = 0; i < zeros.size(); ++i) {
    if (!std::isfinite(zeros[i].real()) || !std::isfinite(zeros[i].imag())) continue;
    sz.x.push_back(zeros[i].real());
    sz.y.push_back(zeros[i].imag());
  }
  p.series = {std::move(sp), std::move(sz)};
  return p;
}

Panel BarChart(const std::vector<std::string>& labels, const std::vector<double>& values,
               const std::string& series_label, int color) {
  Panel p;
  Series s{series_label, {}, values, SeriesKind::kBars};
  s.color = color;
  for (size_t i = 0; i < values.size(); ++i) s.x.push_back(double(i + 1));
  for (size_t i = 0; i < labels.size(); ++i) p.x_ticks.push_back({double(i + 1), labels[i]});
  p.x_limits = std::make_pair(0.4, std::max(labels.size(), values.size()) + 0.6);
  p.legend = !series_label.empty();
  p.series.push_back(std::move(s));
  return p;
}

Panel HeatMapPanel(const Eigen::MatrixXd& values, std::vector<std::string> row_labels,
                   std::vector<std::string> col_labels, double scale_min, double scale_max) {
  HeatMap h;
  h.rows = values.rows();
  h.cols = values.cols();
  for (long i = 0; i < h.rows; ++i)
    for (long j = 0; j < h.cols; ++j) h.values.push_back(values(i, j));
  if (std::isnan(scale_min) && std::isnan(scale_max) && values.size() > 0) {
    scale_min = values.minCoeff();
    scale_max = values.maxCoeff();
  }
  h.scale_min = std::isnan(scale_min) ? 0.0 : scale_min;
  h.scale_max = std::isnan(scale_max) ? 1.0 : scale_max;
  if (!(h.scale_max > h.scale_min)) h.scale_max = h.scale_min + 1.0;  // a constant matrix
  Panel p;
  for (long j = 0; j < h.cols; ++j)
    p.x_ticks.push_back({j + 1.0, j < (long)col_labels.size() ? col_labels[j] : std::to_string(j + 1)});
  for (long i = 0; i < h.rows; ++i)
    p.y_ticks.push_back({double(h.rows - i), i < (long)row_labels.size() ? row_labels[i] : std::to_string(i + 1)});
  p.x_limits = std::make_pair(0.5, h.cols + 0.5);
  p.y_limits = std::make_pair(0.5, h.rows + 0.5);
  p.legend = false;
  p.heat_map = std::move(h);
  return p;
}

}  // namespace ew
