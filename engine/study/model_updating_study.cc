// Study "model_updating": mass and stiffness parameters of the project's structural model
// updated from measured modal data (thesis B §5.4–5.5, eq. (5.14)–(5.27)); the formulation and
// its reading of the text are in engine/update/model_updating.h, the measurement formats in
// engine/update/measurements.h. Results follow Table 5.3 (parameters against their bounds),
// Table 5.4 (frequency errors and MAC before and after) and figure 5.8 (the MAC matrix).
#include <algorithm>
#include <cmath>

#include "mechanism/measured_frame.h"
#include "study/common_settings.h"
#include "study/model_updating_figures.h"
#include "study/registry.h"
#include "update/measurements.h"
#include "update/model_updating.h"

namespace ew {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("parameters", SettingKind::kCustom).Required()
        .Type("array of {name, of: model parameter(s), nominal, bounds: [lower, upper], reference, omega, unit}")
        .Doc("updating parameters: `of` names the model's parameters (lumped: its named parameters; beam: "
             "elements[e].rhoA, elements[e].EJ, elements[*].EJ for all; mechanism: links[l].rhoA, links[l].E, "
             "joints[j].mass, joints[j].inertia, springs[i].k, links[*].E for all), scaled together; bounds are absolute; "
             "reference divides the correction where the nominal is 0 (default: the upper bound); omega is the "
             "parameter's entry of the diagonal regularization operator")
        .Ref("thesis B eq. (5.14)-(5.18)");
    s.Add("measured", SettingKind::kCustom).DefaultText("none (then synthetic)")
        .Type("{dofs, modes: [{frequency_hz, shape, weight}]} or CSV text")
        .Doc("measured modes, shapes at named dofs in any normalization (engine/update/measurements.h); beam "
             "translations at x=<m> are expanded by the element shape functions")
        .Ref("thesis B §5.3.1, §5.5.2");
    s.Add("expansion", SettingKind::kChoice).Choices({"least_squares", "inextensible"}).Default("least_squares")
        .Doc("mechanisms: the least-squares fit of the sensors by the beam shape functions, free or with links that "
             "do not stretch (engine/mechanism/measured_frame.h)")
        .Ref("thesis B §5.5.2");
    s.Add("measured_name", SettingKind::kString).Default("measured").Doc("file name used in messages about `measured`");
    s.Add("synthetic", SettingKind::kCustom).DefaultText("none")
        .Type("{perturbation: {parameter: relative change}, modes, shape_noise, frequency_noise, seed, channels}")
        .Doc("'measured' modes generated from the model with the parameters perturbed (tests of the method); "
             "mechanisms: `channels` names sensors in the physical frame (<link>:<s>:X|Y), where the shapes are "
             "observed and the noise added, then transformed to the ERLS coordinates and expanded")
        .Ref("thesis B §5.3.2, §5.5.2");
    s.Add("lambda", SettingKind::kNonNegative).Default(0.0).Doc("regularization parameter lambda of eq. (5.24)").Ref("thesis B eq. (5.24)");
    s.Add("total_mass", SettingKind::kInterval).Unit("kg").DefaultText("none")
        .Doc("bounds on the total mass of the updated model").Ref("thesis B eq. (5.18)");
    s.Add("solver", SettingKind::kChoice).Choices([] {
      std::vector<std::string> c = {"active_set"};
      for (const auto& n : SolverChoices()) c.push_back(n);
      return c;
    }()).Default("active_set").Doc("active_set: the exact dense QP of engine/update; or a backend of engine/optim");
    s.Add("max_outer_iterations", SettingKind::kInteger).Range(1, 1000).Default(30)
        .Doc("frequency-only modes: re-solves with the updated model's shapes until the corrections settle");
    return s;
  }();
  return schema;
}

struct Setup {
  update::UpdatingProblem problem;
  VectorXd chi_true;  // synthetic only
  bool synthetic = false;
};

Setup Build(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural() || p.model.kind == ModelKind::kBlockWithHole)
    throw InputError(s.path(), "a lumped, beam or mechanism model for a model_updating study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  const model::StructuralAnalysis& a = p.model.Analysis();
  const model::StructuralModel& sm = *p.model.structure;
  Setup out;
  update::UpdatingProblem& up = out.problem;
  up.M0 = MatrixXd(a.matrices.M);
  up.K0 = MatrixXd(a.matrices.K);
  up.total_mass.nominal = a.mass_kg;
  const io::JsonReader params = in.Reader("parameters");
  if (params.ArraySize() == 0) params.Fail("at least one parameter");
  for (size_t i = 0; i < params.ArraySize(); ++i) {
    const io::JsonReader q = params.At(i);
    q.RejectUnknownKeys({"name", "of", "nominal", "bounds", "reference", "omega", "unit"});
    const std::string name = q.Required("name").String();
    for (const auto& o : up.parameters)
      if (o.name == name) q.Required("name").Fail("a name not used by another parameter");
    std::vector<std::string> of;
    const io::JsonReader ofr = q.Required("of");
    if (ofr.value().is_string()) of.push_back(ofr.String());
    else of = ofr.StringArray();
    const double nominal = q.Has("nominal") ? q.Required("nominal").NonNegativeNumber() : 0.0;
    update::UpdatingParameter u = update::ParameterFromBasis(sm, a, name, of, nominal, ofr.path());
    const Eigen::VectorXd b = q.Required("bounds").Vector(2);
    if (!(b[0] <= b[1])) q.Required("bounds").Fail("[lower, upper] with lower <= upper");
    u.lower = b[0];
    u.upper = b[1];
    if (u.nominal == 0) u.reference = u.upper != 0 ? u.upper : 1.0;
    if (q.Has("reference")) u.reference = q.Required("reference").PositiveNumber();
    if (q.Has("omega")) u.omega = q.Required("omega").NonNegativeNumber();
    if (q.Has("unit")) u.unit = q.Required("unit").String();
    up.parameters.push_back(std::move(u));
  }
  up.lambda = in.Number("lambda");
  if (in.Has("total_mass")) {
    const auto [lo, hi] = in.Interval("total_mass");
    up.total_mass.enabled = true;
    up.total_mass.lower = lo;
    up.total_mass.upper = hi;
  }
  const bool has_measured = in.Has("measured"), has_synth = in.Has("synthetic");
  if (has_measured == has_synth) s.Fail("exactly one of \"measured\" and \"synthetic\"");
  if (has_measured) {
    const io::JsonReader m = in.Reader("measured");
    const std::string file = in.String("measured_name");
    update::MeasurementSet set;
    if (m.value().is_string()) {
      set = update::ParseMeasurementsCsv(m.String(), file);
    } else {
      set = update::ParseMeasurementsJson(m.value().dump(), file);
    }
    up.modes = update::MapToModel(set, sm, a, in.String("expansion") == "inextensible");
  } else {
    const io::JsonReader y = in.Reader("synthetic");
    y.RejectUnknownKeys({"perturbation", "modes", "shape_noise", "frequency_noise", "seed", "channels"});
    out.synthetic = true;
    out.chi_true = VectorXd::Zero(static_cast<long>(up.parameters.size()));
    const io::JsonReader pert = y.Required("perturbation");
    if (!pert.IsObject()) pert.Fail("an object {parameter: relative change}");
    for (const auto& [key, v] : pert.value().items()) {
      long j = -1;
      for (size_t k = 0; k < up.parameters.size(); ++k)
        if (up.parameters[k].name == key) j = static_cast<long>(k);
      if (j < 0) pert.Required(key).Fail("the name of an updating parameter");
      const double rel = pert.Required(key).NumberInRange(-0.9, 10.0);
      out.chi_true[j] = rel * up.parameters[j].nominal / up.parameters[j].reference;
    }
    const int modes = y.Has("modes") ? static_cast<int>(y.Required("modes").IntegerInRange(1, a.free_dofs)) : 7;
    const double sn = y.Has("shape_noise") ? y.Required("shape_noise").NumberInRange(0, 1) : 0.0;
    const double fn = y.Has("frequency_noise") ? y.Required("frequency_noise").NumberInRange(0, 1) : 0.0;
    const auto seed = y.Has("seed") ? static_cast<unsigned long long>(y.Required("seed").IntegerInRange(0, 1LL << 53)) : 1ULL;
    if (!y.Has("channels")) {
      up.modes = update::SyntheticModes(up, out.chi_true, modes, sn, fn, seed);
      return out;
    }
    // A mechanism's sensors in the physical frame: the modes are observed there, noise added,
    // and brought back by the transformation and expansion of §5.3.2, §5.5.2 (as measured data).
    const io::JsonReader ch = y.Required("channels");
    if (!a.mechanism) ch.Fail("no channels (they are a mechanism's sensors)");
    update::MeasurementSet set;
    set.file = ch.path();
    set.dofs = ch.StringArray();
    std::vector<mechanism::Channel> channels;
    for (size_t i = 0; i < set.dofs.size(); ++i)
      channels.push_back(mechanism::ParseChannel(std::get<mechanism::MechanismSpec>(sm.spec), *a.mechanism, set.dofs[i],
                                                 ch.At(i).path()));
    const MatrixXd observe = mechanism::FitChannels(*a.mechanism, channels, ch.path()).observe;
    for (const auto& m : update::SyntheticModes(up, out.chi_true, modes, sn, fn, seed, observe))
      set.modes.push_back({m.frequency_hz, m.weight, m.shape, m.label});
    up.modes = update::MapToModel(set, sm, a, in.String("expansion") == "inextensible");
  }
  return out;
}

StudyResult Run(const io::Project& p, const StudySpec& study, const RunControl& control) {
  StudyResult r;
  const io::JsonReader s(study.settings, study.path + ".settings");
  const StudySettings in(Schema(), s, &p.model);
  control.Report(0.05, "assembly and measured data");
  const Setup setup = Build(p, s);
  const update::UpdatingProblem& up = setup.problem;
  update::UpdatingOptions o;
  o.solver = in.String("solver");
  o.max_outer_iterations = static_cast<int>(in.Integer("max_outer_iterations"));
  control.Report(0.2, "constrained least squares (5.24)");
  const update::UpdatingResult res = update::SolveUpdating(up, o);
  for (const auto& w : res.warnings) r.log.push_back("input check: " + w);
  r.log.push_back(res.message);
  for (const auto& h : res.history) {
    r.history.iterations.push_back({h.iteration, h.cost, h.infeasibility});
    control.ReportIteration(h.iteration, h.cost, h.infeasibility);
  }
  if (!res.ok) {
    r.status = StudyStatus::kError;
    r.message = "model updating failed: " + res.message;
    return r;
  }
  r.Set("freq_error_mean_before", res.before.mean_abs_error_percent);
  r.Set("freq_error_mean_after", res.after.mean_abs_error_percent);
  if (res.before.mean_mac >= 0) {
    r.Set("mac_mean_before", res.before.mean_mac);
    r.Set("mac_mean_after", res.after.mean_mac);
  }
  if (setup.synthetic) {
    double e = 0;
    for (size_t j = 0; j < up.parameters.size(); ++j) {
      const auto& q = up.parameters[j];
      const double truth = q.nominal + q.reference * setup.chi_true[static_cast<long>(j)];
      e = std::max(e, 100.0 * std::abs(res.values[static_cast<long>(j)] - truth) / std::abs(truth));
    }
    r.Set("param_error_max", e);
  }
  r.Set("iterations", res.outer_iterations);
  r.Set("qp_iterations", static_cast<double>(res.history.size()));
  r.Set("rank", res.rank);
  r.Set("cost", res.history.empty() ? 0.0 : res.history.back().cost);
  r.Set("input_warnings", static_cast<double>(res.warnings.size()));
  r.Set("mass_before", res.mass_before);
  r.Set("mass_after", res.mass_after);
  for (size_t i = 0; i < res.after.modes.size(); ++i) {
    r.Set("frequency_hz_after_" + std::to_string(i + 1), res.after.modes[i].model_hz);
    r.Set("frequency_hz_before_" + std::to_string(i + 1), res.before.modes[i].model_hz);
    r.Set("freq_error_after_" + std::to_string(i + 1), res.after.modes[i].error_percent);
  }
  for (size_t j = 0; j < up.parameters.size(); ++j) r.Set("updated_" + up.parameters[j].name, res.values[static_cast<long>(j)]);

  Table params;  // Table 5.3's layout
  params.columns = {"index", "name", "unit", "nominal", "lower", "upper", "updated", "correction", "at_bound"};
  for (size_t j = 0; j < up.parameters.size(); ++j) {
    const auto& q = up.parameters[j];
    const int b = res.at_bound[j];
    params.rows.push_back({static_cast<double>(j + 1), q.name, q.unit, q.nominal, q.lower, q.upper,
                           res.values[static_cast<long>(j)], res.chi[static_cast<long>(j)],
                           b < 0 ? "lower" : b > 0 ? "upper" : "-"});
  }
  r.tables.emplace_back("parameters", std::move(params));
  Table modes;  // Table 5.4's layout, errors signed
  modes.columns = {"mode", "measured_hz", "model_hz_before", "model_hz_after", "error_before", "error_after", "mac_before", "mac_after"};
  for (size_t i = 0; i < res.after.modes.size(); ++i) {
    const auto& b = res.before.modes[i];
    const auto& f = res.after.modes[i];
    auto mac = [](double v) { return v >= 0 ? io::Json(v) : io::Json("-"); };
    modes.rows.push_back({static_cast<double>(i + 1), f.measured_hz, b.model_hz, f.model_hz, b.error_percent, f.error_percent,
                          mac(b.mac), mac(f.mac)});
  }
  r.tables.emplace_back("modes", std::move(modes));
  r.tables.emplace_back("M", MatrixTable(res.M));
  r.tables.emplace_back("K", MatrixTable(res.K));

  r.figures = UpdatingFigures(up, res);
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType ModelUpdatingStudyType() {
  StudyType t;
  t.type = "model_updating";
  t.description = "Model updating from measured modal data: mass and stiffness parameters by constrained least squares "
                  "(thesis B ch. 5)";
  t.figures = {"mac", "frequency_errors", "cost", "shape_overlay"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { Build(p, s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(ModelUpdatingStudyType);

}  // namespace ew
