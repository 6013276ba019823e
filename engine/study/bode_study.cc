// Study "bode": frequency response of one channel of the project's state-space model; with an
// "overlay", the response of a lumped model re-evaluated for several values of one of its named
// parameters, all in one diagram (thesis A figure 2-5: the two-mass plant for eleven masses m).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "lti/frequency_response.h"
#include "lti/interconnect.h"
#include "study/presentation.h"
#include "study/registry.h"

namespace ew {

namespace {

// At most this many overlaid responses (a legend of more is unreadable).
constexpr int kMaxOverlay = 32;

/// `"overlay": {"parameter": "m", "values": [...]}` or `{"parameter": "m", "from", "to",
/// "count"}` (equally spaced, both ends included): the model re-evaluated for every value of one
/// plain parameter of its lumped network (derived parameters, e.g. k(m) of thesis A eq. (2-14),
/// follow).
struct OverlaySettings {
  std::string parameter;
  std::vector<double> values;
};

struct BodeSettings {
  long input = 0, output = 0;
  double w_min = 0, w_max = 0;  // 0: automatic from the poles
  int points = 0;
  std::optional<OverlaySettings> overlay;
};

// The project's lumped network with `parameter` set to `value`.
structure::LumpedNetwork WithParameter(const io::Project& p, const std::string& parameter, double value) {
  auto net = std::get<structure::LumpedNetwork>(p.model.structure->spec);
  for (auto& q : net.parameters)
    if (q.name == parameter) q.value = value;
  return net;
}

OverlaySettings ReadOverlay(const io::Project& p, const io::JsonReader& o) {
  if (p.model.kind != ModelKind::kLumped)
    throw InputError(o.path(), "an overlay only for a lumped model (it varies a named parameter of the network)",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  if (!o.IsObject())
    o.Fail("an object {\"parameter\", \"values\"} or {\"parameter\", \"from\", \"to\", \"count\"}");
  o.RejectUnknownKeys({"parameter", "values", "from", "to", "count"});
  OverlaySettings ov;
  const auto& net = std::get<structure::LumpedNetwork>(p.model.structure->spec);
  io::JsonReader name = o.Required("parameter");
  ov.parameter = name.String();
  std::string plain;
  const structure::LumpedParameter* found = nullptr;
  for (const auto& q : net.parameters) {
    if (q.of.empty()) plain += (plain.empty() ? "\"" : ", \"") + q.name + "\"";
    if (q.name == ov.parameter) found = &q;
  }
  if (!found) name.Fail("the name of a plain parameter of model.network (" + (plain.empty() ? "it has none" : plain) + ")");
  if (!found->of.empty())
    name.Fail("a plain parameter (\"" + found->name + "\" is derived from \"" + found->of + "\"; vary that one)");

  const bool range = o.Has("from") || o.Has("to") || o.Has("count");
  if (auto v = o.Optional("values")) {
    if (range) v->FailMessage("give either values or from, to and count, not both");
    const size_t n = v->ArraySize();
    if (n < 1 || n > (size_t)kMaxOverlay) v->Fail("an array of 1 to " + std::to_string(kMaxOverlay) + " numbers");
    for (size_t i = 0; i < n; ++i) ov.values.push_back(v->At(i).Number());
  } else if (range) {
    const double from = o.Required("from").Number();
    io::JsonReader to = o.Required("to");
    const double hi = to.Number();
    if (!(hi > from)) to.Fail("a number larger than from = " + std::to_string(from));
    const int count = (int)o.Required("count").IntegerInRange(2, kMaxOverlay);
    for (int i = 0; i < count; ++i) ov.values.push_back(from + (hi - from) * i / (count - 1));
  } else {
    o.FailMessage("give the parameter's values: \"values\": [...], or \"from\", \"to\" and \"count\"");
  }
  // Every value must give a valid network (positive masses, finite derived parameters).
  for (size_t i = 0; i < ov.values.size(); ++i) {
    const std::string where = o.Has("values") ? o.path() + ".values[" + std::to_string(i) + "]" : o.path();
    const std::string what = ov.parameter + " = " + io::Json(ov.values[i]).dump();
    const structure::LumpedNetwork varied = WithParameter(p, ov.parameter, ov.values[i]);
    try {
      varied.Validate("model.network");
    } catch (const InputError& e) {
      throw InputError(where, what + " makes the model invalid (" + e.what() + ")");
    }
    for (const auto& [q, x] : structure::EvaluateParameters(varied))
      if (!std::isfinite(x)) throw InputError(where, what + " makes parameter " + q + " non-finite");
  }
  return ov;
}

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("input", SettingKind::kChannel).Default(0).Doc("input of the channel");
    s.Add("output", SettingKind::kChannel).Output().Default(0).Doc("output of the channel");
    s.Add("w_min", SettingKind::kPositive).Unit("rad/s").DefaultText("two decades below the poles")
        .Doc("lower end of the frequency range; give w_min and w_max both or neither");
    s.Add("w_max", SettingKind::kPositive).Unit("rad/s").DefaultText("two decades above the poles")
        .Doc("upper end, larger than w_min, at most 12 decades above it");
    s.Add("points", SettingKind::kInteger).Range(16, 20000).Default(400)
        .Doc("base points of the log grid (resonances add more)");
    s.Add("overlay", SettingKind::kCustom).Type("object, lumped models only")
        .Doc("several systems in one diagram: {\"parameter\": \"m\", \"values\": [0.35, 0.7]} or "
             "{\"parameter\": \"m\", \"from\": 0.35, \"to\": 1.4, \"count\": 11} (ends included); a plain "
             "parameter of model.network, derived ones follow; 1 … 32 values, each giving a valid network")
        .Ref("thesis A figure 2-5");
    return s;
  }();
  return schema;
}

BodeSettings ReadSettings(const io::Project& p, const io::JsonReader& s) {
  const StudySettings in(Schema(), s, &p.model);
  BodeSettings b;
  b.input = in.Channel("input");
  b.output = in.Channel("output");
  ReadFrequencyRange(s, &b.w_min, &b.w_max);
  b.points = (int)in.Integer("points");
  if (in.Has("overlay")) b.overlay = ReadOverlay(p, in.Reader("overlay"));
  return b;
}

/// The highest interior local maximum of |G| on the grid (a resonance peak, as opposed to the
/// largest gain, which for a plant with rigid-body modes lies at the low end of the range),
/// refined by golden-section search in log ω between its grid neighbours. {NaN, NaN} if |G| has
/// no interior maximum on the grid.
std::pair<double, double> ResonancePeak(const lti::StateSpace& sys, long out, long in,
                                        const std::vector<double>& w) {
  lti::FrequencyResponseEvaluator eval(sys);
  auto gain = [&](double x) { return std::abs(eval.Evaluate(x)(out, in)); };
  std::vector<double> g(w.size());
  for (size_t i = 0; i < w.size(); ++i) g[i] = gain(w[i]);
  long best = -1;
  for (size_t i = 1; i + 1 < w.size(); ++i)
    if (std::isfinite(g[i]) && g[i] > g[i - 1] && g[i] >= g[i + 1] && (best < 0 || g[i] > g[best])) best = (long)i;
  const double nan = std::nan("");
  if (best < 0) return {nan, nan};
  double a = std::log(w[best - 1]), b = std::log(w[best + 1]);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 100 && b - a > 1e-14; ++it) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (gain(std::exp(c)) > gain(std::exp(d))) b = d; else a = c;
  }
  const double wm = std::exp(0.5 * (a + b)), gm = gain(wm);
  return gm >= g[best] ? std::make_pair(gm, wm) : std::make_pair(g[best], w[best]);
}

std::string FormatValue(const std::string& name, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s = %.4g", name.c_str(), v);
  return buf;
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
  // Poles at the origin (rigid-body modes, integrators): |G| grows without bound towards 0 rad/s
  // and the largest gain on the grid is just its value at the band edge w_min. The peak a reader
  // wants is then the resonance (the highest interior local maximum).
  const int origin = lti::OriginPoleExcess(sys, b.output, b.input, w.front());
  if (origin > 0) std::tie(peak, w_peak) = ResonancePeak(sys, b.output, b.input, w);

  StudyResult r;
  if (origin > 0) {
    r.log.push_back("gain unbounded towards 0 rad/s (" + std::to_string(origin) +
                    " pole(s) at the origin): peak_gain_db is the resonance peak");
  }
  if (origin > 0 && std::isnan(peak)) {
    r.log.push_back("peak_gain_db not reported: no resonance peak on the grid");
  } else if (!std::isfinite(peak)) {
    r.status = StudyStatus::kError;
    r.message = "the model has a pole on the imaginary axis inside the frequency range; the "
                "peak gain is infinite";
  }
  if (!std::isnan(peak)) {
    r.Set("peak_gain_db", 20.0 * std::log10(peak));
    r.Set("peak_frequency_rad_s", w_peak);
  }
  r.Set("states", (double)sys.states());
  r.Set("w_min_rad_s", b.w_min);
  r.Set("w_max_rad_s", b.w_max);
  r.Set("grid_points", (double)w.size());
  if (origin > 0) r.Set("poles_at_origin", (double)origin);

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
  BodePanels bode = MakeBodePanels();
  if (!b.overlay) {
    bode.Add(channel, channel, d.omega, d.magnitude_db, d.phase_deg);
    if (!std::isnan(peak)) bode.Mark({w_peak, origin > 0 ? "resonance peak" : "peak", 3});
  } else {
    // One response per parameter value, each on its own adaptive grid (every value moves the
    // resonances), over the nominal model's frequency range.
    const OverlaySettings& ov = *b.overlay;
    fig.title += " for " + std::to_string(ov.values.size()) + " values of " + ov.parameter;
    bode.magnitude.legend = true;
    Table t;
    t.columns = {ov.parameter, "peak_gain_db", "peak_frequency_rad_s", "resonance_gain_db",
                 "resonance_frequency_rad_s", "first_flexible_mode_rad_s"};
    double best_mode = -1, best_at = 0;
    io::StructuralModel varied = *p.model.structure;
    for (size_t i = 0; i < ov.values.size(); ++i) {
      if (control.Cancelled()) break;
      control.Report(0.7 + 0.3 * i / ov.values.size(), FormatValue(ov.parameter, ov.values[i]));
      varied.spec = WithParameter(p, ov.parameter, ov.values[i]);
      const io::StructuralAnalysis an = io::AnalyzeStructure(varied);
      if (!an.modes.ok())
        throw InputError(spec.path + ".settings.overlay", FormatValue(ov.parameter, ov.values[i]) +
                                                              ": modal analysis failed: " + an.modes.message);
      const lti::StateSpace& si = an.state_space;
      const std::vector<double> wi = lti::AdaptiveFrequencyGrid(si, b.w_min, b.w_max, b.points);
      const lti::BodeData di = lti::Bode(si, b.output, b.input, wi);
      const auto [pk, wpk] = lti::PeakGain(si, b.output, b.input, wi);
      const auto [rg, wr] = ResonancePeak(si, b.output, b.input, wi);
      // Lowest flexible (nonzero) undamped natural frequency of the modal analysis.
      double flex = std::nan("");
      for (long k = 0; k < an.modes.omega.size(); ++k)
        if (an.modes.omega[k] > 0) { flex = an.modes.omega[k]; break; }
      const io::Json none = "-";
      auto cell = [&](double x) { return std::isfinite(x) ? io::Json(x) : none; };
      t.rows.push_back({ov.values[i], cell(20 * std::log10(pk)), cell(wpk), cell(20 * std::log10(rg)), cell(wr),
                        cell(flex)});
      if (std::isfinite(flex) && flex > best_mode) best_mode = flex, best_at = ov.values[i];
      const std::string label = FormatValue(ov.parameter, ov.values[i]);
      // The palette has 10 colours: from the 11th response on, dashed lines tell them apart.
      bode.Add(label, label, di.omega, di.magnitude_db, di.phase_deg, i >= 10 ? LineStyle::kDashed : LineStyle::kSolid);
    }
    r.tables.emplace_back("overlay", std::move(t));
    r.Set("overlay_count", (double)ov.values.size());
    if (best_mode > 0) {
      r.Set("overlay_max_flexible_mode_rad_s", best_mode);
      r.Set("overlay_max_flexible_mode_at", best_at);
    }
  }
  fig.panels = std::move(bode).Take();
  r.figures.push_back(std::move(fig));
  // Poles (crosses) and transmission zeros (circles) of the channel in the complex plane.
  Figure pz;
  pz.name = "pzmap";
  pz.title = "Pole-zero map: " + channel;
  pz.panels.push_back(PoleZeroMap(lti::Poles(sys), lti::TransmissionZeros(sys.Channel(b.output, b.input))));
  r.figures.push_back(std::move(pz));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType BodeStudyType() {
  StudyType t;
  t.type = "bode";
  t.description =
      "Bode diagram (magnitude and unwrapped phase) of one channel of the model, optionally "
      "overlaid for several values of a parameter of a lumped model";
  t.figures = {"bode", "pzmap"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSettings(p, s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(BodeStudyType);

}  // namespace ew
