// Study "pole_placement": receptance partial pole placement with the free poles in an LMI region
// (thesis B ch. 6) on the project's structural model (lumped or beam: its M, C, K on the free
// dofs), the input b given as a vector or a dof. The method and its documented choices
// (normalization X ⪰ I, margin, no asymmetric extension) are in engine/poles/pole_placement.h.
// Results: Table 6.2's layout (open loop, desired, closed loop, residual), the gains, the
// open-loop M, C, K, b in SI units (so another tool can check the placement) and the pole map
// (figure 6.4) with the region shaded.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "poles/closed_loop_response.h"
#include "poles/pole_placement.h"
#include "study/pole_map.h"
#include "study/registry.h"

namespace ew {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Complex = std::complex<double>;

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("targets", SettingKind::kCustom).Required()
        .Type("array of [re, im] (rad/s), self-conjugate")
        .Doc("the poles assigned exactly; each non-real pole needs its conjugate in the list")
        .Ref("thesis B eq. (6.3)-(6.7)");
    s.Add("b", SettingKind::kNumbers).DefaultText("none (then input_dof)")
        .Doc("input distribution vector on the free dofs (N entries)").Ref("thesis B eq. (6.1)");
    s.Add("input_dof", SettingKind::kInteger).Range(0, 1e9).DefaultText("none (then b)")
        .Doc("free dof (from 0) the single force acts on: b = e_dof");
    s.Add("region", SettingKind::kCustom).DefaultText("none (the minimum-norm gain, free poles unconstrained)")
        .Type("array of {type: half_plane, alpha} | {type: sector, zeta_min} | {type: disk, center, radius} | "
              "{type: strip, omega} | {type: custom, R, S}")
        .Doc("the LMI region of the free poles, the intersection of the parts: Re z < -alpha; damping ratio "
             "> zeta_min; |z - center| < radius; |Im z| < omega; R + zS + conj(z)S' < 0")
        .Ref("thesis B eq. (6.9), (6.24)");
    s.Add("margin", SettingKind::kNonNegative).Default(0.0).Unit("rad/s")
        .Doc("distance each free pole keeps from the region boundary (0: 1e-4 x the largest open-loop |pole|)");
    s.Add("output_dof", SettingKind::kInteger).Range(0, 1e9).DefaultText("input_dof, else the largest entry of b")
        .Doc("free dof (from 0) whose displacement the open- and closed-loop frequency and impulse responses show "
             "(input r through b: M q'' + (C + b f')q' + (K + b g')q = b r)");
    s.Add("rayleigh", SettingKind::kNumbers).DefaultText("none")
        .Doc("[alpha, beta]: adds alpha M + beta K to the model's damping matrix");
    return s;
  }();
  return schema;
}

struct Setup {
  poles::SecondOrderSystem sys;
  poles::CVec targets;
  poles::RegionSpec region;
  poles::PlacementOptions options;
  long output_dof = 0;
};

Setup Build(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural())
    throw InputError(s.path(), "a structural (lumped or beam) model for a pole_placement study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  s.RejectUnknownKeys({"targets", "b", "input_dof", "output_dof", "region", "margin", "rayleigh"});
  const model::StructuralAnalysis& a = p.model.Analysis();
  Setup out;
  out.sys.M = MatrixXd(a.matrices.M);
  out.sys.K = MatrixXd(a.matrices.K);
  const long n = out.sys.M.rows();
  out.sys.C = a.matrices.C.size() == 0 ? MatrixXd::Zero(n, n) : MatrixXd(a.matrices.C);
  if (s.Has("rayleigh")) {
    const VectorXd ab = s.Required("rayleigh").Vector(2);
    out.sys.C += ab[0] * out.sys.M + ab[1] * out.sys.K;
  }
  if (s.Has("b") == s.Has("input_dof")) s.Fail("exactly one of \"b\" and \"input_dof\"");
  if (s.Has("b")) {
    out.sys.b = s.Required("b").Vector(n);
  } else {
    const io::JsonReader d = s.Required("input_dof");
    const long j = static_cast<long>(d.NumberInRange(0, static_cast<double>(n - 1)));
    if (static_cast<double>(j) != d.Number()) d.Fail("an integer dof index");
    out.sys.b = VectorXd::Zero(n);
    out.sys.b[j] = 1.0;
    out.output_dof = j;
  }
  if (s.Has("b")) {
    Eigen::Index largest = 0;
    out.sys.b.cwiseAbs().maxCoeff(&largest);
    out.output_dof = static_cast<long>(largest);
  }
  if (s.Has("output_dof")) {
    const io::JsonReader d = s.Required("output_dof");
    out.output_dof = static_cast<long>(d.NumberInRange(0, static_cast<double>(n - 1)));
    if (static_cast<double>(out.output_dof) != d.Number()) d.Fail("an integer dof index");
  }
  const io::JsonReader t = s.Required("targets");
  if (t.ArraySize() == 0) t.Fail("at least one target pole");
  out.targets.resize(static_cast<long>(t.ArraySize()));
  for (size_t i = 0; i < t.ArraySize(); ++i) {
    const VectorXd z = t.At(i).Vector(2);
    out.targets[static_cast<long>(i)] = Complex(z[0], z[1]);
  }
  if (s.Has("region")) {
    const io::JsonReader r = s.Required("region");
    for (size_t i = 0; i < r.ArraySize(); ++i) {
      const io::JsonReader q = r.At(i);
      const std::string type = q.Required("type").OneOf({"half_plane", "sector", "disk", "strip", "custom"});
      if (type == "half_plane") {
        q.RejectUnknownKeys({"type", "alpha"});
        out.region.parts.push_back(poles::LmiRegion::HalfPlane(q.Required("alpha").Number()));
      } else if (type == "sector") {
        q.RejectUnknownKeys({"type", "zeta_min"});
        out.region.parts.push_back(poles::LmiRegion::Sector(q.Required("zeta_min").NumberInRange(0.0, 0.999)));
      } else if (type == "disk") {
        q.RejectUnknownKeys({"type", "center", "radius"});
        out.region.parts.push_back(
            poles::LmiRegion::Disk(q.Required("center").Number(), q.Required("radius").PositiveNumber()));
      } else if (type == "strip") {
        q.RejectUnknownKeys({"type", "omega"});
        out.region.parts.push_back(poles::LmiRegion::Strip(q.Required("omega").PositiveNumber()));
      } else {
        q.RejectUnknownKeys({"type", "R", "S"});
        out.region.parts.push_back(
            poles::LmiRegion::Custom(q.Required("R").Matrix(), q.Required("S").Matrix(), q.path()));
      }
    }
  }
  out.options.margin = s.Has("margin") ? s.Required("margin").NonNegativeNumber() : 0.0;
  out.sys.Validate(s.path());
  if (out.targets.size() > 2 * n)
    t.Fail("at most 2N = " + std::to_string(2 * n) + " poles");
  return out;
}

Table VectorTable(const VectorXd& v, const char* name) {
  Table t;
  t.columns = {"dof", name};
  for (long i = 0; i < v.size(); ++i) t.rows.push_back({static_cast<double>(i), v[i]});
  return t;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

Series Curve(const std::vector<double>& x, const std::vector<double>& y, const std::string& label, int color,
             LineStyle style) {
  Series c;
  c.label = label;
  c.x = x;
  c.y = y;
  c.color = color;
  c.style = style;
  return c;
}

// Open vs closed loop at the output dof, r -> q_j (input r through b like the control force).
Figure FrequencyResponseFigure(const poles::FeedbackResponses& fr) {
  Figure f;
  f.name = "frequency_response";
  f.title = "Frequency response r -> q" + std::to_string(fr.output_dof) + ", open vs closed loop";
  Panel mag;
  mag.x_label = "frequency [rad/s]";
  mag.y_label = "|q/r| [dB re 1 m/N or rad/(N m)]";
  mag.x_scale = AxisScale::kLog10;
  mag.y_unit = AxisUnit::kDecibel;
  mag.series.push_back(Curve(fr.omega, fr.open_db, "open loop", 0, LineStyle::kDashed));
  mag.series.push_back(Curve(fr.omega, fr.closed_db, "closed loop", 3, LineStyle::kSolid));
  Panel ph = mag;
  ph.y_label = "phase [deg]";
  ph.y_unit = AxisUnit::kDegree;
  ph.legend = false;
  ph.series[0].y = fr.open_phase;
  ph.series[1].y = fr.closed_phase;
  f.panels.push_back(std::move(mag));
  f.panels.push_back(std::move(ph));
  return f;
}

// Impulse r = delta(t): the closed loop decays at the slowest closed-loop pole's rate; the open
// loop (often far slower, or growing with a rigid-body mode) in a panel of its own.
Figure ImpulseResponseFigure(const poles::FeedbackResponses& fr) {
  Figure f;
  f.name = "impulse_response";
  f.title = "Impulse response r = delta(t) -> q" + std::to_string(fr.output_dof);
  Panel cl;
  cl.title = "closed loop (slowest decay rate " + Num(fr.slowest_decay_rate) + " 1/s)";
  cl.x_label = "time [s]";
  cl.y_label = "q [m or rad] per unit impulse";
  cl.series.push_back(Curve(fr.t, fr.closed_impulse, "closed loop", 3, LineStyle::kSolid));
  std::vector<double> env_hi, env_lo;
  double peak = 0.0;
  for (double v : fr.closed_impulse) peak = std::max(peak, std::abs(v));
  if (fr.slowest_decay_rate > 0.0) {
    for (double t : fr.t) env_hi.push_back(peak * std::exp(-fr.slowest_decay_rate * t));
    for (double v : env_hi) env_lo.push_back(-v);
    cl.series.push_back(Curve(fr.t, env_hi, "exp(-sigma t) envelope", 7, LineStyle::kDotted));
    cl.series.push_back(Curve(fr.t, env_lo, "", 7, LineStyle::kDotted));
  }
  Panel ol;
  ol.title = "open loop";
  ol.x_label = cl.x_label;
  ol.y_label = cl.y_label;
  ol.series.push_back(Curve(fr.t, fr.open_impulse, "open loop", 0, LineStyle::kSolid));
  f.panels.push_back(std::move(cl));
  f.panels.push_back(std::move(ol));
  return f;
}

StudyResult Run(const io::Project& p, const StudySpec& study, const RunControl& control) {
  StudyResult r;
  const io::JsonReader s(study.settings, study.path + ".settings");
  control.Report(0.05, "matrices and receptances");
  const Setup setup = Build(p, s);
  control.Report(0.2, "receptance placement and LMI synthesis (6.17)-(6.18)");
  const poles::PlacementResult res =
      poles::PlacePoles(setup.sys, setup.targets, setup.region, setup.options, s.path());
  r.log.push_back(res.message);
  if (!res.sdp_status.empty())
    r.log.push_back("SDP (CSDP): " + res.sdp_status + ", " + std::to_string(res.sdp_iterations) +
                    " iterations, " + std::to_string(res.sdp_variables) + " variables");
  if (!res.ok) {
    r.status = StudyStatus::kError;
    r.message = "pole placement failed: " + res.message;
    return r;
  }
  r.Set("assigned_residual_max", res.assigned_residual_max);
  r.Set("free_poles_in_region", res.free_poles_in_region ? 1.0 : 0.0);
  r.Set("free_pole_margin_min", std::isfinite(res.free_pole_margin_min) ? res.free_pole_margin_min : 0.0);
  r.Set("gain_norm_f", res.f.norm());
  r.Set("gain_norm_g", res.g.norm());
  r.Set("gain_norm_min_norm_particular", std::hypot(res.f0.norm(), res.g0.norm()));
  r.Set("sdp_iterations", res.sdp_iterations);
  r.Set("sdp_variables", res.sdp_variables);
  r.Set("assigned", res.p);
  r.Set("free", static_cast<double>(res.free_poles.size()));

  Table poles;  // Table 6.2's layout: open loop | desired | closed loop (+ residual, margin)
  poles.columns = {"index", "open_loop_re", "open_loop_im", "desired_re", "desired_im",
                   "closed_loop_re", "closed_loop_im", "residual", "region_margin"};
  const long rows = res.open_loop.size();
  for (long i = 0; i < rows; ++i) {
    std::vector<io::Json> row = {static_cast<double>(i + 1), res.open_loop[i].real(), res.open_loop[i].imag()};
    if (i < res.p) {
      row.insert(row.end(), {res.desired[i].real(), res.desired[i].imag(), res.assigned_closed_loop[i].real(),
                             res.assigned_closed_loop[i].imag(), res.residuals[i], "-"});
    } else {
      const long k = i - res.p;
      row.insert(row.end(), {"-", "-", res.free_poles[k].real(), res.free_poles[k].imag(), "-", res.free_margins[k]});
    }
    poles.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("poles", std::move(poles));
  r.tables.emplace_back("f", VectorTable(res.f, "f [N s/m]"));
  r.tables.emplace_back("g", VectorTable(res.g, "g [N/m]"));
  r.tables.emplace_back("M", MatrixTable(setup.sys.M));
  r.tables.emplace_back("C", MatrixTable(setup.sys.C));
  r.tables.emplace_back("K", MatrixTable(setup.sys.K));
  r.tables.emplace_back("b", VectorTable(setup.sys.b, "b"));
  r.figures.push_back(PoleMapFigure(res.open_loop, res.desired, res.closed_loop, setup.region));
  if (control.Cancelled()) {
    r.status = StudyStatus::kCancelled;
    r.message = "cancelled before the closed-loop responses";
    return r;
  }
  control.Report(0.8, "closed-loop frequency and impulse responses");
  poles::ResponseOptions ro;
  ro.output_dof = setup.output_dof;
  const poles::FeedbackResponses fr =
      poles::ComputeFeedbackResponses(setup.sys, res.f, res.g, res.closed_loop, ro, s.path());
  if (!fr.message.empty()) r.log.push_back(fr.message);
  r.Set("output_dof", static_cast<double>(fr.output_dof));
  r.Set("frf_peak_open", fr.open_peak);
  r.Set("frf_peak_closed", fr.closed_peak);
  r.Set("frf_check", fr.frf_check);
  r.Set("slowest_decay_rate", fr.slowest_decay_rate);
  r.figures.push_back(FrequencyResponseFigure(fr));
  r.figures.push_back(ImpulseResponseFigure(fr));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType PolePlacementStudyType() {
  StudyType t;
  t.type = "pole_placement";
  t.description = "Receptance partial pole placement with the free poles in an LMI region (thesis B ch. 6)";
  t.figures = {"pole_map", "frequency_response", "impulse_response"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { Build(p, s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(PolePlacementStudyType);

}  // namespace ew
