// Study "bode": frequency response of one channel of the project's state-space model.
#include <cmath>

#include "lti/frequency_response.h"
#include "lti/interconnect.h"
#include "study/registry.h"

namespace ew {

namespace {

struct BodeSettings {
  long input = 0, output = 0;
  double w_min = 0, w_max = 0;  // 0: automatic from the poles
  int points = 400;
};

BodeSettings ReadSettings(const io::Project& p, const io::JsonReader& s) {
  BodeSettings b;
  const auto& m = p.model;
  if (auto r = s.Optional("input")) b.input = ChannelIndex(*r, m.inputs(), m.input_names, "inputs");
  if (auto r = s.Optional("output")) b.output = ChannelIndex(*r, m.outputs(), m.output_names, "outputs");
  ReadFrequencyRange(s, &b.w_min, &b.w_max);
  if (auto r = s.Optional("points")) b.points = (int)r->IntegerInRange(16, 20000);
  return b;
}

// Poles (crosses) and transmission zeros (circles) of the channel in the complex plane.
Figure PoleZeroMap(const Eigen::VectorXcd& poles, const Eigen::VectorXcd& zeros, const std::string& channel) {
  Figure f;
  f.name = "pzmap";
  f.title = "Pole-zero map: " + channel;
  Panel p;
  p.x_label = "Real axis [rad/s]";
  p.y_label = "Imaginary axis [rad/s]";
  Series sp{"poles"}, sz{"zeros"};
  sp.kind = sz.kind = SeriesKind::kMarkers;
  sp.marker = MarkerShape::kCross;
  sp.color = 0;
  sz.color = 3;
  for (long i = 0; i < poles.size(); ++i) { sp.x.push_back(poles[i].real()); sp.y.push_back(poles[i].imag()); }
  for (long i = 0; i < zeros.size(); ++i) {
    if (!std::isfinite(zeros[i].real()) || !std::isfinite(zeros[i].imag())) continue;
    sz.x.push_back(zeros[i].real());
    sz.y.push_back(zeros[i].imag());
  }
  p.series = {sp, sz};
  f.panels.push_back(std::move(p));
  return f;
}

StudyResult Run(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  BodeSettings b = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  const lti::StateSpace& sys = p.model.System();
  if (b.w_min == 0) std::tie(b.w_min, b.w_max) = lti::DefaultFrequencyRange(sys);
  control.Report(0.1, "frequency grid");
  std::vector<double> w = lti::AdaptiveFrequencyGrid(sys, b.w_min, b.w_max, b.points);
  lti::BodeData d = lti::Bode(sys, b.output, b.input, w);
  control.Report(0.7, "peak gain");
  auto [peak, w_peak] = lti::PeakGain(sys, b.output, b.input, w);

  StudyResult r;
  if (!std::isfinite(peak)) {
    r.status = StudyStatus::kError;
    r.message = "the model has a pole on the imaginary axis inside the frequency range; the "
                "peak gain is infinite";
  }
  r.Set("peak_gain_db", 20.0 * std::log10(peak));
  r.Set("peak_frequency_rad_s", w_peak);
  r.Set("states", (double)sys.states());
  r.Set("w_min_rad_s", b.w_min);
  r.Set("w_max_rad_s", b.w_max);
  r.Set("grid_points", (double)w.size());

  Table poles;
  poles.columns = {"real", "imag", "natural_frequency_rad_s", "damping"};
  for (const auto& pi : lti::DescribePoles(lti::Poles(sys)))
    poles.rows.push_back({pi.pole.real(), pi.pole.imag(), pi.natural_frequency, pi.damping});
  r.tables.emplace_back("poles", std::move(poles));

  auto name = [](const std::vector<std::string>& names, long i, const char* fallback) {
    return i < (long)names.size() ? names[i] : std::string(fallback) + std::to_string(i + 1);
  };
  const std::string channel = name(p.model.output_names, b.output, "y") + " / " +
                              name(p.model.input_names, b.input, "u");
  Figure fig;
  fig.name = "bode";
  fig.title = "Bode diagram: " + channel;
  Panel mag;
  mag.y_label = "Magnitude [dB]";
  mag.x_scale = AxisScale::kLog10;
  mag.y_unit = AxisUnit::kDecibel;
  mag.legend = false;
  mag.series.push_back({channel, d.omega, d.magnitude_db});
  mag.marker_lines.push_back({w_peak, "peak", 3});
  Panel ph = mag;
  ph.series = {{channel, d.omega, d.phase_deg}};
  ph.y_label = "Phase [deg]";
  ph.y_unit = AxisUnit::kDegree;
  ph.x_label = "Frequency [rad/s]";
  ph.marker_lines = mag.marker_lines;
  fig.panels = {std::move(mag), std::move(ph)};
  r.figures.push_back(std::move(fig));
  r.figures.push_back(PoleZeroMap(lti::Poles(sys), lti::TransmissionZeros(sys.Channel(b.output, b.input)), channel));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType BodeStudyType() {
  StudyType t;
  t.type = "bode";
  t.description = "Bode diagram (magnitude and unwrapped phase) of one channel of the model";
  t.figures = {"bode", "pzmap"};
  t.settings_keys = {"input", "output", "w_min", "w_max", "points"};
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSettings(p, s); };
  t.run = Run;
  return t;
}

}  // namespace ew
