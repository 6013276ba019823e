// Shared presentation: the panels and figures several studies draw, built from numbers (the
// frequency responses, poles, indicators a study computed). A study's `Compute` produces the
// numbers; these builders turn them into figure data (study/figure.h) that the UI and the
// headless PNGs draw alike. Labels, names and styles are the callers'; the builders fix the axes
// (log ω, dB, degrees), the series order and the conventions shared between studies.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "study/figure.h"

namespace ew {

namespace lti {
class StateSpace;
class LeadRollOffController;
class PerformanceWeight;
}  // namespace lti

// ---- frequency-domain panels ---------------------------------------------------------------

/// An empty panel over log ω with the given y label, unit and scale.
Panel LogFrequencyPanel(const std::string& y_label, AxisUnit y_unit = AxisUnit::kPlain,
                        AxisScale y_scale = AxisScale::kLinear);

/// A dashed horizontal reference line y from x0 to x1 (0 dB, −180°, the bound 1, a final value).
Series HorizontalLine(const std::string& label, double x0, double x1, double y, float width = 1.0f);

/// The magnitude (dB) and phase (deg) panels of a Bode diagram over log ω; the phase panel
/// carries the frequency label. Series and markers are added in pairs so that both panels list
/// the same responses in the same order.
struct BodePanels {
  Panel magnitude, phase;

  /// One response: 20 log10 |G(jω)| and the unwrapped arg G(jω) on the grid `w`.
  void Add(const std::string& magnitude_label, const std::string& phase_label,
           const std::vector<double>& w, const std::vector<double>& magnitude_db,
           const std::vector<double>& phase_deg, LineStyle style = LineStyle::kSolid);
  /// A vertical marker (a crossover, a peak) on the magnitude panel, the phase panel or both.
  void Mark(const MarkerLine& m, bool on_magnitude = true, bool on_phase = true);
  /// {magnitude, phase}, the panels of a Figure.
  std::vector<Panel> Take() &&;
};

struct BodeLabels {
  std::string magnitude = "Magnitude [dB]";
  std::string phase = "Phase [deg]";
  std::string frequency = "Frequency [rad/s]";
  bool legend = false;  // the magnitude panel's legend (the phase panel has none)
};
BodePanels MakeBodePanels(const BodeLabels& labels = {});

/// Frequency responses of the one-degree-of-freedom loop of thesis A figure 5-1 with plant G
/// (SISO), controller C and weight Wp on a grid: L = G C, S = 1/(1 + L) (eq. (2-5)), |S|,
/// 1/|Wp| and |Wp S| (eq. (2-6): ‖Wp S‖∞ < 1 iff |S(jω)| < 1/|Wp(jω)| at every ω).
struct LoopCurves {
  std::vector<double> w;            // rad/s
  std::vector<double> s, inv_wp, wps;  // magnitudes (not dB)
  std::vector<double> l_mag_db;     // 20 log10 |L|
};
LoopCurves LoopCurvesOnGrid(const lti::StateSpace& G, const lti::LeadRollOffController& C,
                            const lti::PerformanceWeight& Wp, const std::vector<double>& w);

/// |S| against the bound 1/|Wp| and, with `with_wps`, |Wp S| (dotted) as magnitudes on log–log
/// axes: one panel reading eq. (2-6) off directly.
Panel SensitivityPanel(const LoopCurves& c, const std::string& x_label, const std::string& y_label,
                       bool with_wps = true);

/// The same in dB as two panels (thesis A figure 5-7): |S| with 1/|Wp| above, |Wp S| against
/// 0 dB (|Wp S| = 1) below, with a common marker at the peak of |Wp S| if `peak` is given.
std::vector<Panel> SensitivityPanelsDb(const std::vector<double>& w, const std::vector<double>& s_db,
                                       const std::vector<double>& wp_db, const std::vector<double>& wps_db,
                                       const MarkerLine* peak = nullptr);

// ---- other panels --------------------------------------------------------------------------

/// Poles (crosses, palette colour 0) and zeros (circles, colour 3) in the complex plane; zeros
/// at infinity (non-finite entries) are left out.
Panel PoleZeroMap(const Eigen::VectorXcd& poles, const Eigen::VectorXcd& zeros);

/// One bar per label (e.g. the indicators r2, E_tot, E_νg∞, E_νg2 of Table 4-1), bars at
/// x = 1, 2, … with the labels as x ticks.
Panel BarChart(const std::vector<std::string>& labels, const std::vector<double>& values,
               const std::string& series_label = "", int color = 0);

/// A matrix as coloured cells (e.g. a MAC matrix, thesis B): `values` is rows × cols, row 1 at
/// the top; the labels name the rows and columns (empty: 1, 2, …); the colour scale runs over
/// [scale_min, scale_max] (both NaN: the values' range).
Panel HeatMapPanel(const Eigen::MatrixXd& values, std::vector<std::string> row_labels = {},
                   std::vector<std::string> col_labels = {}, double scale_min = std::nan(""),
                   double scale_max = std::nan(""));

}  // namespace ew
