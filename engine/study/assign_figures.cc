#include "study/assign_figures.h"

#include <algorithm>
#include <cmath>

#include "study/readout.h"

namespace ew {

using assign::AssignmentSpec;

Figure AssignFrfFigure(const AssignmentSpec& spec, const assign::AssignmentReport& rep, int input, double eta, int points) {
  double lo = 1e300, hi = 0;
  for (const auto& t : spec.targets) {
    lo = std::min(lo, t.frequency_hz);
    hi = std::max(hi, t.frequency_hz);
  }
  lo *= 0.5;
  hi *= 1.5;
  Eigen::VectorXd hz = Eigen::VectorXd::LinSpaced(points, lo, hi);
  std::vector<int> outputs;
  for (int j = 0; j < spec.dofs(); ++j) outputs.push_back(j);
  const Eigen::MatrixXd H0 = assign::FrequencyResponse(spec.M, spec.K, outputs, input, hz, eta);
  const Eigen::MatrixXd H1 = assign::FrequencyResponse(rep.M, rep.K, outputs, input, hz, eta);
  Figure f;
  f.name = "frf";
  f.title = "Frequency responses H_i," + std::to_string(input) + " before (dashed) and after (solid) the modification";
  Panel panel;
  panel.x_label = "Frequency [Hz]";
  panel.y_label = "|H| [m/N]";
  panel.y_scale = AxisScale::kLog10;
  const int shown = std::min(spec.dofs(), 10);
  for (int i = 0; i < shown; ++i) {
    for (int after = 0; after < 2; ++after) {
      Series s;
      s.label = spec.DofName(i) + (after ? "" : " (original)");
      s.style = after ? LineStyle::kSolid : LineStyle::kDashed;
      s.color = i;
      s.width = after ? 2.0f : 1.0f;
      const Eigen::MatrixXd& H = after ? H1 : H0;
      for (int k = 0; k < points; ++k) {
        s.x.push_back(hz[k]);
        s.y.push_back(std::max(H(i, k), 1e-300));
      }
      panel.series.push_back(std::move(s));
    }
  }
  // The desired frequencies as grey dashed lines, each named at its foot (one legend entry).
  for (size_t h = 0; h < spec.targets.size(); ++h) {
    const auto& t = spec.targets[h];
    panel.marker_lines.push_back({t.frequency_hz, h == 0 ? "target frequencies" : "##target" + std::to_string(h), 7,
                                  t.name + ": " + FormatSignificant(t.frequency_hz, 6) + " Hz"});
  }
  f.panels.push_back(std::move(panel));
  return f;
}

// The mode-shape comparison (the shapes of thesis B figures 2.4, 2.5 and the vectors of Tables
// 2.3, 3.3 on one axis), one panel per target: the desired entries (markers),
// the bounds of the unknown entries (shaded), and the original and obtained matched modes over
// all dofs, each scaled to the desired entries by least squares (MatchTargets: sign and scale
// of the desired vector), so the three read on one axis.
Figure AssignModeComparisonFigure(const AssignmentSpec& spec, const assign::AssignmentReport& rep) {
  Figure f;
  f.name = "mode_comparison";
  f.title = "Mode shapes: desired, original and obtained (scaled to the desired entries)";
  f.columns = std::min<int>(2, std::max<size_t>(1, spec.targets.size()));
  f.link_x = false;
  const int n = spec.dofs();
  for (size_t h = 0; h < spec.targets.size(); ++h) {
    const assign::TargetSpec& t = spec.targets[h];
    Panel panel;
    panel.title = t.name + " at " + FormatSignificant(t.frequency_hz, 6) + " Hz: cosine " +
                  FormatFixed(rep.before[h].cosine, 4) + " -> " + FormatFixed(rep.after[h].cosine, 4);
    panel.x_label = "dof";
    panel.y_label = "entry";
    panel.x_limits = std::make_pair(0.5, n + 0.5);
    if (n <= 12)
      for (int j = 0; j < n; ++j) panel.x_ticks.push_back({j + 1.0, spec.DofName(j)});
    else
      panel.x_unit = AxisUnit::kInteger;
    Series desired;
    desired.label = "desired";
    desired.kind = SeriesKind::kMarkers;
    desired.marker = MarkerShape::kSquare;
    desired.color = 0;
    for (int j = 0; j < n; ++j) {
      const assign::EntrySpec& e = t.entries[j];
      if (e.HasDesired()) {
        desired.x.push_back(j + 1.0);
        desired.y.push_back(e.desired);
      }
      if (!e.prescribed) {
        ShadedRegion b;
        b.label = panel.regions.empty() ? "bounds of the unknowns" : "##bounds" + std::to_string(j);
        b.x = {j + 0.75, j + 1.25};
        b.y_low = {e.lower, e.lower};
        b.y_high = {e.upper, e.upper};
        b.color = 0;
        panel.regions.push_back(std::move(b));
      }
    }
    const auto shape = [&](const assign::MatchedPair& m, const char* what, LineStyle style, int color) {
      Series s;
      s.label = std::string(what) + " (" + FormatFixed(m.frequency_hz, 2) + " Hz)";
      s.kind = SeriesKind::kLineMarkers;
      s.style = style;
      s.color = color;
      s.width = style == LineStyle::kSolid ? 2.0f : 1.5f;
      s.marker = style == LineStyle::kSolid ? MarkerShape::kCircle : MarkerShape::kDiamond;
      for (int j = 0; j < m.vector.size(); ++j) {
        s.x.push_back(j + 1.0);
        s.y.push_back(m.vector[j]);
      }
      return s;
    };
    if (rep.before[h].vector.size()) panel.series.push_back(shape(rep.before[h], "original", LineStyle::kDashed, 1));
    if (rep.after[h].vector.size()) panel.series.push_back(shape(rep.after[h], "obtained", LineStyle::kSolid, 2));
    panel.series.push_back(std::move(desired));  // on top
    f.panels.push_back(std::move(panel));
  }
  return f;
}

}  // namespace ew
