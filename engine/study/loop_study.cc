// Study "loop_analysis": the one-degree-of-freedom loop of thesis A figure 5-1 with the plant G =
// one channel of the project's state-space model, the lead/roll-off controller of eq. (2-1) and
// the performance weight Wp of eq. (2-8). Margins of L = GC (every crossover, like MATLAB's
// allmargin), Ms, ‖Wp S‖∞ (eq. (2-6)), closed-loop poles, step and disturbance responses.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

#include "lti/frequency_response.h"
#include "lti/interconnect.h"
#include "lti/loop.h"
#include "lti/time_response.h"
#include "lti/tunable.h"
#include "study/presentation.h"
#include "study/registry.h"

namespace ew {

namespace {

// Samples of the step responses: enough to resolve the ~40 rad/s resonance of the showcase over a
// few seconds, and cheap (the study must stay far below 50 ms).
constexpr int kStepSamples = 1000;
constexpr int kBodePoints = 400;

struct LoopSettings {
  long input = 0, output = 0;
  double kp = 0, omega_c = 0;      // controller, thesis A eq. (2-1)
  double omega_b = 0, A = 0, M = 0;  // weight, thesis A eq. (2-8)
  double w_min = 0, w_max = 0;     // figures' frequency range; 0: automatic
  double t_final = 0;              // s; 0: automatic from the closed-loop poles
};

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("input", SettingKind::kChannel).Default(0).Doc("input of the plant channel G");
    s.Add("output", SettingKind::kChannel).Output().Default(0).Doc("output of the plant channel G");
    s.Add("controller", SettingKind::kObject).Required()
        .Type("an object {\"type\": \"lead_rolloff\", \"Kp\", \"omega_c\"}")
        .Doc("the lead/roll-off controller").Ref("thesis A eq. (2-1)");
    s.Add("controller.type", SettingKind::kChoice).Choices({"lead_rolloff"}).Required();
    s.Add("controller.Kp", SettingKind::kPositive).Required().Doc("gain");
    s.Add("controller.omega_c", SettingKind::kPositive).Unit("rad/s").Required().Doc("lead frequency");
    s.Add("weight", SettingKind::kObject).Required().Type("an object {\"omega_b\", \"A\", \"M\"}")
        .Doc("the performance weight Wp").Ref("thesis A eq. (2-8)");
    s.Add("weight.omega_b", SettingKind::kPositive).Unit("rad/s").Required().Doc("bandwidth");
    s.Add("weight.A", SettingKind::kPositive).Default(0.001).Doc("low-frequency bound of |S|").Ref("thesis A §5-1");
    s.Add("weight.M", SettingKind::kPositive).Default(2.0).Doc("high-frequency bound of |S|").Ref("thesis A §5-1");
    s.Add("w_min", SettingKind::kPositive).Unit("rad/s").DefaultText("two decades below the poles of L")
        .Doc("lower end of the figures' frequency range (margins and norms always use the full range); "
             "w_min and w_max both or neither");
    s.Add("w_max", SettingKind::kPositive).Unit("rad/s").DefaultText("two decades above the poles of L")
        .Doc("upper end, larger than w_min");
    s.Add("t_final", SettingKind::kPositive).Unit("s")
        .DefaultText("8 time constants of the slowest closed-loop pole, within 10 … 100 periods of the gain crossover")
        .Doc("end time of the step responses (1000 samples, exact ZOH)");
    return s;
  }();
  return schema;
}

LoopSettings ReadSettings(const io::Project& p, const io::JsonReader& s) {
  const StudySettings in(Schema(), s, &p.model);
  LoopSettings b;
  b.input = in.Channel("input");
  b.output = in.Channel("output");
  b.kp = in.Number("controller.Kp");
  b.omega_c = in.Number("controller.omega_c");
  b.omega_b = in.Number("weight.omega_b");
  b.A = in.Number("weight.A");
  b.M = in.Number("weight.M");
  ReadFrequencyRange(s, &b.w_min, &b.w_max);
  if (in.Has("t_final")) b.t_final = in.Number("t_final");
  return b;
}

/// End time of the step responses: 8 time constants of the slowest closed-loop pole (its
/// transient decays to e⁻⁸ ≈ 3e-4), at least 10 periods of the gain crossover frequency and at
/// most 100 of them (a nearly undamped pole must not stretch the plot to hours).
double AutomaticFinalTime(const Eigen::VectorXcd& poles, double wc) {
  double slowest = std::numeric_limits<double>::infinity();
  for (long i = 0; i < poles.size(); ++i) slowest = std::min(slowest, -poles[i].real());
  const double period = 2 * M_PI / wc;
  return std::clamp(8.0 / slowest, 10 * period, 100 * period);
}

std::string Format(const char* fmt, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

Figure OpenLoopFigure(const lti::StateSpace& L, const lti::MarginsResult& mg, double w_min,
                      double w_max) {
  std::vector<double> w = lti::AdaptiveFrequencyGrid(L, w_min, w_max, kBodePoints);
  lti::BodeData d = lti::Bode(L, 0, 0, w);
  Figure fig;
  fig.name = "open_loop";
  fig.title = "Open loop L = G C";
  BodePanels bode = MakeBodePanels({.legend = true});  // the magnitude legend names the crossovers
  bode.Add("L", "L", d.omega, d.magnitude_db, d.phase_deg);
  bode.magnitude.series.push_back(HorizontalLine("0 dB", w.front(), w.back(), 0.0));
  for (const auto& c : mg.gain_crossovers)
    bode.Mark({c.omega, Format("PM %.1f deg at %.3g rad/s", c.phase_margin_deg, c.omega), 2});
  for (const auto& c : mg.phase_crossovers)
    bode.Mark({c.omega, Format("GM %.1f dB at %.3g rad/s", c.gain_margin_db, c.omega), 3});
  // −180° modulo 360°: the level nearest to the low-frequency phase (the unwrapped phase starts
  // there), so that the reference line lies inside the plotted range.
  const double ref = d.phase_deg.front();
  const double minus180 = -180.0 + 360.0 * std::round((ref + 180.0) / 360.0);
  bode.phase.series.push_back(HorizontalLine("-180 deg", w.front(), w.back(), minus180));
  fig.panels = std::move(bode).Take();
  return fig;
}

Figure SensitivityFigure(const lti::OneDofLoop& lp, const lti::StateSpace& W,
                         const lti::StateSpace& WpS, const lti::HinfResult& wps, double w_min,
                         double w_max) {
  std::vector<double> w = lti::AdaptiveFrequencyGrid(WpS, w_min, w_max, kBodePoints);
  lti::BodeData s = lti::Bode(lp.S, 0, 0, w), wp = lti::Bode(W, 0, 0, w),
                ws = lti::Bode(WpS, 0, 0, w);
  Figure fig;
  fig.name = "sensitivity";
  fig.title = "Sensitivity S and the bound 1/|Wp| (thesis A figure 5-7)";
  MarkerLine peak{wps.peak_frequency, Format("||Wp S|| = %.4f at %.3g rad/s", wps.norm, wps.peak_frequency), 3};
  fig.panels = SensitivityPanelsDb(w, s.magnitude_db, wp.magnitude_db, ws.magnitude_db,
                                   std::isfinite(wps.peak_frequency) ? &peak : nullptr);
  return fig;
}

Figure StepFigure(const lti::TimeResponse& ref, const lti::TimeResponse& dist) {
  Figure fig;
  fig.name = "step";
  fig.title = "Step responses (thesis A figure 5-8)";
  Panel top;
  top.y_label = "Output y";
  top.series.push_back({"reference step r -> y (T)", ref.t, ref.y});
  top.series.push_back(HorizontalLine("final value", ref.t.front(), ref.t.back(), 1.0));
  Panel bottom;
  bottom.y_label = "Output y";
  bottom.x_label = "Time [s]";
  bottom.series.push_back({"input disturbance step d -> y (S G)", dist.t, dist.y});
  fig.panels = {std::move(top), std::move(bottom)};
  return fig;
}

Table CrossoverTable(const lti::MarginsResult& mg) {
  Table t;
  t.columns = {"crossover", "omega_rad_s", "phase_margin_deg", "gain_margin_db", "delay_margin_s"};
  const io::Json none = "-";  // not defined for this kind of crossover
  for (const auto& c : mg.gain_crossovers)
    t.rows.push_back({"gain", c.omega, c.phase_margin_deg, none, c.delay_margin});
  for (const auto& c : mg.phase_crossovers)
    t.rows.push_back({"phase", c.omega, none, c.gain_margin_db, none});
  return t;
}

Table PoleTable(const Eigen::VectorXcd& poles) {
  Table t;
  t.columns = {"real", "imag", "natural_frequency_rad_s", "damping"};
  for (const auto& pi : lti::DescribePoles(poles))
    t.rows.push_back({pi.pole.real(), pi.pole.imag(), pi.natural_frequency, pi.damping});
  return t;
}

StudyResult Fail(StudyResult r, const std::string& message) {
  r.status = StudyStatus::kError;
  r.message = message;
  return r;
}

/// Sets a quantity that can legitimately be infinite or undefined (no crossover, not settled):
/// then it is left out and the reason goes to the log, so no non-finite number is reported.
void SetIfFinite(StudyResult& r, const std::string& name, double value, const std::string& why) {
  if (std::isfinite(value))
    r.Set(name, value);
  else
    r.log.push_back(name + " not reported: " + why);
}

StudyResult Run(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  const LoopSettings b = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  const lti::StateSpace G = p.model.System().Channel(b.output, b.input);
  const lti::LeadRollOffController C(b.kp, b.omega_c);
  const lti::PerformanceWeight Wp(b.omega_b, b.A, b.M);

  control.Report(0.1, "margins and H-infinity norm");
  const lti::LoopAnalysis a = lti::AnalyzeLoop(G, C, Wp);
  const lti::MarginsResult& mg = a.margins;
  StudyResult r;
  r.tables.emplace_back("closed_loop_poles", PoleTable(a.loop.closed_loop_poles));
  r.tables.emplace_back("crossovers", CrossoverTable(mg));
  if (!mg.message.empty()) r.log.push_back("margins: " + mg.message);

  double w_min = b.w_min, w_max = b.w_max;
  if (w_min == 0) std::tie(w_min, w_max) = lti::DefaultFrequencyRange(a.loop.L);
  r.figures.push_back(OpenLoopFigure(a.loop.L, mg, w_min, w_max));

  if (!a.loop.closed_loop_stable) {
    r.Set("closed_loop_stable", 0.0);
    int unstable = 0;  // the criterion of lti::MakeOneDofLoop
    for (long i = 0; i < a.loop.closed_loop_poles.size(); ++i) {
      const std::complex<double> l = a.loop.closed_loop_poles[i];
      unstable += !(l.real() < -1e-12 * std::max(1.0, std::abs(l)));
    }
    return Fail(std::move(r),
                "the closed loop is unstable (" + std::to_string(unstable) +
                    " closed-loop pole(s) on or right of the imaginary axis): margins, "
                    "Ms and ||Wp S|| are not defined; see the closed_loop_poles table");
  }
  if (a.wps.status != lti::HinfStatus::kOk) {
    r.Set("closed_loop_stable", 1.0);
    return Fail(std::move(r),
                std::string("||Wp S||: ") + lti::ToString(a.wps.status) + ": " + a.wps.message);
  }
  if (control.Cancelled()) return r;

  SetIfFinite(r, "pm_deg", mg.pm_deg, "|L| never crosses 1 (no gain crossover)");
  SetIfFinite(r, "gm_db", mg.gm_db, "arg L never crosses -180 deg (no phase crossover)");
  SetIfFinite(r, "wc_gain_rad_s", mg.wc_gain, "no gain crossover");
  SetIfFinite(r, "wc_phase_rad_s", mg.wc_phase, "no phase crossover");
  SetIfFinite(r, "ms", mg.ms, "||S|| is infinite");
  r.Set("hinf_WpS", a.wps.norm);
  r.Set("closed_loop_stable", 1.0);
  SetIfFinite(r, "delay_margin_s", mg.delay_margin, "no gain crossover");
  SetIfFinite(r, "hinf_WpS_frequency_rad_s", a.wps.peak_frequency,
              "the peak of |Wp S| is attained as the frequency goes to infinity");

  control.Report(0.5, "figures");
  const lti::StateSpace W = Wp.ToStateSpace();
  const lti::StateSpace WpS = lti::Series(a.loop.S, W);
  r.figures.push_back(SensitivityFigure(a.loop, W, WpS, a.wps, w_min, w_max));

  control.Report(0.7, "step responses");
  const double t_final = b.t_final > 0
                             ? b.t_final
                             : AutomaticFinalTime(a.loop.closed_loop_poles,
                                                  std::isfinite(mg.wc_gain) ? mg.wc_gain : 1.0);
  const lti::TimeResponse ref = lti::StepResponse(a.loop.T, t_final, kStepSamples);
  const lti::TimeResponse dist = lti::StepResponse(a.loop.SG, t_final, kStepSamples);
  for (const auto* resp : {&ref, &dist})
    for (double y : resp->y)
      if (!std::isfinite(y))
        return Fail(std::move(r), "the step response is not finite (t_final = " +
                                      std::to_string(t_final) + " s is too long for this loop)");
  const lti::StepInfo info = lti::ComputeStepInfo(ref, lti::DcGain(a.loop.T));
  SetIfFinite(r, "rise_time_s", info.rise_time,
              "the step response never reaches 90 % of its final value");
  r.Set("overshoot_pct", info.overshoot_percent);
  if (info.settled)
    r.Set("settling_time_s", info.settling_time);
  else
    r.log.push_back(
        "settling_time_s not reported: the step response is not within 2 % of its "
        "final value at t_final = " +
        std::to_string(t_final) + " s");
  r.figures.push_back(StepFigure(ref, dist));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType LoopAnalysisStudyType() {
  StudyType t;
  t.type = "loop_analysis";
  t.description =
      "One-degree-of-freedom loop (thesis A figure 5-1) of one channel of the model "
      "with the lead/roll-off controller of eq. (2-1) and the weight Wp of eq. (2-8): "
      "margins, Ms, ||Wp S||, closed-loop poles, step and disturbance responses";
  t.figures = {"open_loop", "sensitivity", "step"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSettings(p, s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(LoopAnalysisStudyType);

}  // namespace ew
