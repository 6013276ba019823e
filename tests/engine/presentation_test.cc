// The shared figure builders of study/presentation.h: values on known systems (a first-order lag,
// the loop identity S + T = 1), the conventions studies rely on (series order, axes, markers) and
// the shapes of pole maps, bar charts and heat maps.
#include "study/presentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "lti/frequency_response.h"
#include "lti/state_space.h"
#include "lti/tunable.h"

namespace ew {
namespace {

// G(s) = k / (s/a + 1): |G(ja)| = k/√2 (−3 dB below 20 log10 k), arg G(ja) = −45°,
// arg G(j10a) = −atan 10.
lti::StateSpace FirstOrderLag(double k, double a) {
  lti::StateSpace g;
  g.A = Eigen::MatrixXd::Constant(1, 1, -a);
  g.B = Eigen::MatrixXd::Constant(1, 1, a);
  g.C = Eigen::MatrixXd::Constant(1, 1, k);
  g.D = Eigen::MatrixXd::Zero(1, 1);
  return g;
}

TEST(Presentation, BodePanelsOfAFirstOrderLagHaveItsCornerValues) {
  const double k = 10.0, a = 5.0;
  const std::vector<double> w = {0.01 * a, a, 10 * a};
  const lti::BodeData d = lti::Bode(FirstOrderLag(k, a), 0, 0, w);
  BodePanels b = MakeBodePanels();
  b.Add("G", "arg G", d.omega, d.magnitude_db, d.phase_deg);
  b.Mark({a, "corner", 3});
  b.Mark({10 * a, "phase only", 2}, false, true);
  const std::vector<Panel> p = std::move(b).Take();
  ASSERT_EQ(p.size(), 2u);
  const Panel &mag = p[0], &ph = p[1];
  EXPECT_EQ(mag.x_scale, AxisScale::kLog10);
  EXPECT_EQ(mag.y_unit, AxisUnit::kDecibel);
  EXPECT_EQ(ph.y_unit, AxisUnit::kDegree);
  EXPECT_EQ(mag.y_label, "Magnitude [dB]");
  EXPECT_EQ(ph.x_label, "Frequency [rad/s]");
  EXPECT_TRUE(mag.x_label.empty());
  EXPECT_FALSE(mag.legend);
  ASSERT_EQ(mag.series.size(), 1u);
  EXPECT_EQ(mag.series[0].label, "G");
  EXPECT_EQ(ph.series[0].label, "arg G");
  EXPECT_NEAR(mag.series[0].y[0], 20.0, 1e-3);                             // DC gain 10
  EXPECT_NEAR(mag.series[0].y[1], 20.0 - 10.0 * std::log10(2.0), 1e-12);  // −3.01 dB at the corner
  EXPECT_NEAR(ph.series[0].y[1], -45.0, 1e-12);
  EXPECT_NEAR(ph.series[0].y[2], -std::atan(10.0) * 180.0 / M_PI, 1e-12);
  ASSERT_EQ(mag.marker_lines.size(), 1u);
  ASSERT_EQ(ph.marker_lines.size(), 2u);
  EXPECT_EQ(ph.marker_lines[1].label, "phase only");
}

TEST(Presentation, BodeLabelsAndLegendAreTheCallers) {
  BodePanels b = MakeBodePanels({"|L| [dB]", "arg L [deg]", "frequency [rad/s]", true});
  b.Add("|L|", "arg L", {1, 2}, {0, -6}, {-90, -120}, LineStyle::kDashed);
  EXPECT_EQ(b.magnitude.y_label, "|L| [dB]");
  EXPECT_EQ(b.phase.y_label, "arg L [deg]");
  EXPECT_EQ(b.phase.x_label, "frequency [rad/s]");
  EXPECT_TRUE(b.magnitude.legend);
  EXPECT_FALSE(b.phase.legend);
  EXPECT_EQ(b.magnitude.series[0].style, LineStyle::kDashed);
  EXPECT_EQ(b.phase.series[0].style, LineStyle::kDashed);
}

TEST(Presentation, LoopCurvesSatisfyTheSensitivityIdentities) {
  // S + T = 1 with T = L/(1 + L): |T| = |1 − S| ≤ 1 + |S|; and |Wp S| = |S| / (1/|Wp|).
  const lti::StateSpace G = FirstOrderLag(50.0, 2.0);
  const lti::LeadRollOffController C(1.5, 20.0);
  const lti::PerformanceWeight Wp(3.0, 0.001, 2.0);
  const std::vector<double> w = {1e-5, 0.3, 3.0, 30.0, 300.0, 3000.0};
  const LoopCurves c = LoopCurvesOnGrid(G, C, Wp, w);
  ASSERT_EQ(c.s.size(), w.size());
  const lti::FrequencyResponseEvaluator ev(G);
  for (size_t i = 0; i < w.size(); ++i) {
    const std::complex<double> l = ev.Evaluate(w[i])(0, 0) * C.Response(w[i]);
    const std::complex<double> s = 1.0 / (1.0 + l), t = l / (1.0 + l);
    EXPECT_NEAR(std::abs(s + t - 1.0), 0.0, 1e-12);
    EXPECT_NEAR(c.s[i], std::abs(s), 1e-14 * std::max(1.0, c.s[i]));
    EXPECT_NEAR(c.wps[i], c.s[i] / c.inv_wp[i], 1e-12 * c.wps[i]);
    EXPECT_NEAR(c.l_mag_db[i], 20 * std::log10(std::abs(l)), 1e-12);
  }
  // Low frequency: the loop gain is high, |S| ≈ 1/|L| is small and the bound 1/|Wp| → A.
  EXPECT_LT(c.s[0], 0.05);
  EXPECT_NEAR(c.inv_wp[0], 1e-3, 1e-4);
  // High frequency: L → 0, so | |S| − 1 | ≤ |L| / (1 − |L|); 1/|Wp| → M.
  const double l_hf = std::pow(10.0, c.l_mag_db.back() / 20.0);
  ASSERT_LT(l_hf, 0.05);
  EXPECT_NEAR(c.s.back(), 1.0, l_hf / (1.0 - l_hf));
  EXPECT_NEAR(c.inv_wp.back(), 2.0, 1e-2);

  const Panel p = SensitivityPanel(c, "frequency [rad/s]", "magnitude");
  ASSERT_EQ(p.series.size(), 3u);
  EXPECT_EQ(p.series[0].label, "|S|");
  EXPECT_EQ(p.series[1].label, "1/|Wp|");
  EXPECT_EQ(p.series[1].style, LineStyle::kDashed);
  EXPECT_EQ(p.series[2].label, "|Wp S|");
  EXPECT_EQ(p.series[2].style, LineStyle::kDotted);
  EXPECT_EQ(p.x_scale, AxisScale::kLog10);
  EXPECT_EQ(p.y_scale, AxisScale::kLog10);
  EXPECT_EQ(SensitivityPanel(c, "", "|S|", false).series.size(), 2u);
}

TEST(Presentation, SensitivityPanelsInDecibelsMirrorTheWeight) {
  const std::vector<double> w = {1, 10, 100};
  const MarkerLine peak{10, "peak", 3};
  const std::vector<Panel> p = SensitivityPanelsDb(w, {-40, -3, 1}, {60, 6, -6}, {20, 3, -5}, &peak);
  ASSERT_EQ(p.size(), 2u);
  ASSERT_EQ(p[0].series.size(), 2u);
  EXPECT_EQ(p[0].series[1].y, (std::vector<double>{-60, -6, 6}));  // 1/|Wp| in dB = −|Wp| dB
  ASSERT_EQ(p[1].series.size(), 2u);
  EXPECT_EQ(p[1].series[1].label, "0 dB (|Wp S| = 1)");
  EXPECT_EQ(p[1].series[1].x, (std::vector<double>{1, 100}));
  EXPECT_EQ(p[1].series[1].y, (std::vector<double>{0, 0}));
  EXPECT_EQ(p[0].marker_lines.size(), 1u);
  EXPECT_EQ(p[1].marker_lines.size(), 1u);
  EXPECT_TRUE(SensitivityPanelsDb(w, {0, 0, 0}, {0, 0, 0}, {0, 0, 0})[0].marker_lines.empty());
}

TEST(Presentation, PoleZeroMapPlacesPolesAndFiniteZeros) {
  Eigen::VectorXcd poles(3), zeros(2);
  poles << std::complex<double>(-1, 0), std::complex<double>(-0.1, 40), std::complex<double>(-0.1, -40);
  zeros << std::complex<double>(-2, 0), std::complex<double>(INFINITY, 0);
  const Panel p = PoleZeroMap(poles, zeros);
  ASSERT_EQ(p.series.size(), 2u);
  const Series &sp = p.series[0], &sz = p.series[1];
  EXPECT_EQ(sp.label, "poles");
  EXPECT_EQ(sp.kind, SeriesKind::kMarkers);
  EXPECT_EQ(sp.marker, MarkerShape::kCross);
  EXPECT_EQ(sp.x, (std::vector<double>{-1, -0.1, -0.1}));
  EXPECT_EQ(sp.y, (std::vector<double>{0, 40, -40}));
  EXPECT_EQ(sz.marker, MarkerShape::kCircle);
  EXPECT_EQ(sz.x, (std::vector<double>{-2}));  // the zero at infinity is left out
  EXPECT_EQ(p.x_label, "Real axis [rad/s]");
}

TEST(Presentation, BarChartHasOneLabelledBarPerValue) {
  const Panel p = BarChart({"r2", "E_tot", "E_vg_inf", "E_vg2"}, {1e-3, 0.2, 0.05, 0.01}, "mo = 3");
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.series[0].kind, SeriesKind::kBars);
  EXPECT_EQ(p.series[0].x, (std::vector<double>{1, 2, 3, 4}));
  ASSERT_EQ(p.x_ticks.size(), 4u);
  EXPECT_EQ(p.x_ticks[2].value, 3.0);
  EXPECT_EQ(p.x_ticks[2].label, "E_vg_inf");
  EXPECT_TRUE(p.legend);
  ASSERT_TRUE(p.x_limits);
  EXPECT_LT(p.x_limits->first, 1.0 - 0.4);
  EXPECT_GT(p.x_limits->second, 4.0 + 0.4);
}

TEST(Presentation, HeatMapKeepsShapeLabelsAndScale) {
  Eigen::MatrixXd mac(2, 3);
  mac << 1.0, 0.1, 0.0,  //
      0.2, 0.9, 0.3;
  const Panel p = HeatMapPanel(mac, {"FE 1", "FE 2"}, {"test 1", "test 2", "test 3"}, 0.0, 1.0);
  ASSERT_TRUE(p.heat_map);
  const HeatMap& h = *p.heat_map;
  EXPECT_EQ(h.rows, 2);
  EXPECT_EQ(h.cols, 3);
  ASSERT_EQ(h.values.size(), 6u);
  EXPECT_EQ(h.At(0, 0), 1.0);
  EXPECT_EQ(h.At(1, 2), 0.3);
  EXPECT_EQ(h.At(0, 1), 0.1);
  EXPECT_EQ(h.scale_min, 0.0);
  EXPECT_EQ(h.scale_max, 1.0);
  ASSERT_EQ(p.x_ticks.size(), 3u);
  EXPECT_EQ(p.x_ticks[1].label, "test 2");
  EXPECT_EQ(p.x_ticks[1].value, 2.0);
  ASSERT_EQ(p.y_ticks.size(), 2u);
  EXPECT_EQ(p.y_ticks[0].label, "FE 1");  // row 1 at the top
  EXPECT_EQ(p.y_ticks[0].value, 2.0);
  EXPECT_EQ(p.y_ticks[1].value, 1.0);
  EXPECT_EQ(p.x_limits, std::make_pair(0.5, 3.5));
  EXPECT_EQ(p.y_limits, std::make_pair(0.5, 2.5));
  EXPECT_FALSE(p.legend);

  // Without labels and scale: 1, 2, … and the values' range.
  const Panel q = HeatMapPanel(mac);
  EXPECT_EQ(q.y_ticks[1].label, "2");
  EXPECT_EQ(q.heat_map->scale_min, 0.0);
  EXPECT_EQ(q.heat_map->scale_max, 1.0);
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(2, 2, 0.5);
  EXPECT_GT(HeatMapPanel(c).heat_map->scale_max, HeatMapPanel(c).heat_map->scale_min);
}

}  // namespace
}  // namespace ew
