// Study "piezo_beam": the piezo-actuated cantilever of thesis B chapter 8, simulated. On the
// project's beam model (the patch smeared on its element, as in the model_updating example of
// §8.6): the desired 50 Hz shape, the design of two added masses for it (Table 8.3, figures
// 8.5–8.7), the active assignment of the 50 Hz pole, the reduced modal Kalman observer (§8.5)
// and the sampled closed loop under base excitation (§8.7, figure 8.21). The method and the
// choices the text leaves open are in engine/piezo/piezo_beam.h and observer.h.
#include <algorithm>
#include <cmath>

#include "lti/frequency_response.h"
#include "piezo/observer.h"
#include "piezo/piezo_beam.h"
#include "study/common_settings.h"
#include "study/registry.h"

namespace ew {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kTwoPi = 6.283185307179586;

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("patch_element", SettingKind::kInteger).Range(1, 1e6).Default(6)
        .Doc("element (from 1 at the clamp) of the piezo patch: two opposite torques at its end nodes").Ref("thesis B §8.2, figure 8.2");
    s.Add("torque_gain", SettingKind::kPositive).Unit("N m/V").Default(0.034).Doc("torque per volt of the patch").Ref("thesis B §8.2");
    s.Add("rayleigh", SettingKind::kNumbers).Default(io::Json::array({1.05, 25e-6}))
        .Doc("[alpha, beta] of C = alpha M + beta K").Ref("thesis B eq. (8.1)");
    s.Add("mass_nodes", SettingKind::kNumbers).Default(io::Json::array({8, 4}))
        .Doc("nodes of the two added masses m1, m2 (the nodes of the model_updating example)").Ref("thesis B §8.1, Table 8.3");
    s.Add("mass_bounds", SettingKind::kInterval).Unit("kg").Default(io::Json::array({0.0, 0.2}))
        .Doc("bounds of each added mass").Ref("thesis B Table 8.3");
    s.Add("frequency_hz", SettingKind::kPositive).Unit("Hz").Default(50.0).Doc("frequency of the desired mode").Ref("thesis B §8.4");
    s.Add("desired", SettingKind::kObject).Doc("the desired mode shape (only drawn in figure 8.5)");
    s.Add("desired.still_up_to_node", SettingKind::kInteger).Range(0, 1e6).Default(4)
        .Doc("nodes 1..this at rest, the outer part as the first mode of the beam clamped there");
    s.Add("desired.shape", SettingKind::kNumbers).DefaultText("none (then still_up_to_node)")
        .Doc("explicit desired vector {z1, theta1, ..., zN, thetaN}");
    s.Add("grid", SettingKind::kInteger).Range(2, 401).Default(21).Doc("grid points per mass before the local solve");
    s.Add("solver", SettingKind::kChoice).Choices(SolverChoices()).Default("auto").Doc("backend of the bounded local solve");
    s.Add("pole_damping", SettingKind::kNumber).Range(0, 0.9).Default(0.01).Doc("damping ratio of the assigned pole pair");
    s.Add("free_pole_alpha", SettingKind::kPositive).Unit("rad/s").Default(0.25)
        .Doc("the free closed-loop poles are kept in Re(s) < -free_pole_alpha").Ref("thesis B eq. (6.9)");
    s.Add("gauge_from_free_end", SettingKind::kNonNegative).Unit("m").Default(0.175).Doc("strain-gauge position").Ref("thesis B §8.5");
    s.Add("velocity_node", SettingKind::kInteger).Range(1, 1e6).Default(8).Doc("node measured by the laser vibrometer").Ref("thesis B §8.5");
    s.Add("observer", SettingKind::kObject).Doc("reduced modal Kalman observer").Ref("thesis B §8.5");
    s.Add("observer.modes", SettingKind::kInteger).Range(1, 1e6).Default(3).Doc("retained modes");
    s.Add("observer.process_std", SettingKind::kPositive).Default(3e-5).Doc("process noise q: W = q^2 diag(I, Omega^-2) on the modal states");
    s.Add("observer.curvature_std", SettingKind::kPositive).Unit("1/m").Default(5e-4).Doc("strain-gauge curvature noise per sample");
    s.Add("observer.velocity_std", SettingKind::kPositive).Unit("m/s").Default(1e-4).Doc("vibrometer noise per sample");
    s.Add("observer.noise_scales", SettingKind::kNumbers).Default(io::Json::array({0.1, 1.0, 10.0}))
        .Doc("factors on W/R for the table of their effect (observer poles, estimation error, closed-loop pole)");
    s.Add("simulation", SettingKind::kObject).Doc("sampled closed loop (1 ms, RK4 observer)").Ref("thesis B §8.7");
    s.Add("simulation.h", SettingKind::kPositive).Unit("s").Default(1e-3).Doc("sample time");
    s.Add("simulation.duration", SettingKind::kPositive).Unit("s").Default(1.0).Doc("simulated time");
    s.Add("simulation.excitation_hz", SettingKind::kPositive).Unit("Hz").Default(50.0).Doc("base acceleration a sin(2 pi f t)");
    s.Add("simulation.excitation_amplitude", SettingKind::kNonNegative).Unit("m/s^2").Default(1.0).Doc("its amplitude a");
    s.Add("simulation.initial_tip", SettingKind::kNumber).Unit("m").Default(1e-3)
        .Doc("plant starts in its first mode with this tip deflection, the observer at zero");
    s.Add("simulation.noise", SettingKind::kBoolean).Default(true).Doc("add the sensor noise (seeded)");
    s.Add("simulation.seed", SettingKind::kInteger).Range(0, double(1LL << 53)).Default(1).Doc("seed of the sensor noise");
    s.Add("updated", SettingKind::kObject).Doc("the updated model with the masses as built (figure 8.12)").Ref("thesis B §8.4, Table 8.4");
    s.Add("updated.E_ratio", SettingKind::kPositive).Default(64.0 / 55.0).Doc("factor on every EJ (Table 8.4: 64/55)");
    s.Add("updated.rho_ratio", SettingKind::kPositive).Default(2450.0 / 2400.0).Doc("factor on every rhoA (Table 8.4: 2450/2400)");
    s.Add("updated.masses", SettingKind::kNumbers).Unit("kg").Default(io::Json::array({0.0639, 0.2029})).Doc("m1, m2 as built");
    s.Add("updated.inertias", SettingKind::kNumbers).Unit("kg m^2").Default(io::Json::array({1.185e-5, 6.964e-5}))
        .Doc("J1, J2 as built");
    s.Add("frf_hz", SettingKind::kInterval).Unit("Hz").Default(io::Json::array({1.0, 200.0})).Doc("range of the FRFs (figure 8.21)");
    return s;
  }();
  return schema;
}

struct Setup {
  piezo::PiezoBeamSpec spec;
  VectorXd desired;
  double sub_beam_hz = 0;
  piezo::MassDesignOptions design;
  double omega = 0;
  piezo::ObserverOptions observer;
  piezo::SimulationOptions sim;
  std::vector<double> noise_scales;
  double zeta = 0, free_alpha = 0;
  double E_ratio = 1, rho_ratio = 1;
  std::vector<double> built_m, built_J;
  double frf_lo = 1, frf_hi = 200;
};

int NodeFrom(const StudySettings& in, const std::string& key, double v) {
  if (v != std::floor(v)) in.Reader(key).Fail("whole node numbers");
  return static_cast<int>(v);
}

Setup Build(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural() || p.model.kind != ModelKind::kBeam)
    throw InputError(s.path(), "a beam model for a piezo_beam study", "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  Setup u;
  piezo::PiezoBeamSpec& sp = u.spec;
  sp.beam = std::get<structure::BeamModel>(p.model.structure->spec);
  if (!sp.beam.masses.empty())
    throw InputError("model.beam.masses", "no lumped masses (the study adds m1, m2 itself)",
                     std::to_string(sp.beam.masses.size()) + " mass(es)");
  sp.patch_element = static_cast<int>(in.Integer("patch_element")) - 1;
  sp.torque_gain = in.Number("torque_gain");
  const std::vector<double> ray = in.Numbers("rayleigh");
  if (ray.size() != 2) in.Reader("rayleigh").Fail("[alpha, beta]");
  sp.alpha = ray[0];
  sp.beta = ray[1];
  sp.mass_nodes.clear();
  for (double v : in.Numbers("mass_nodes")) sp.mass_nodes.push_back(NodeFrom(in, "mass_nodes", v));
  sp.gauge_from_free_end = in.Number("gauge_from_free_end");
  sp.velocity_node = static_cast<int>(in.Integer("velocity_node"));
  sp.Validate(s.path());
  const auto [lo, hi] = in.Interval("mass_bounds");
  u.design.lower = lo;
  u.design.upper = hi;
  if (lo < 0) in.Reader("mass_bounds").Fail("non-negative masses");
  u.design.grid = static_cast<int>(in.Integer("grid"));
  u.design.solver = in.String("solver");
  u.omega = kTwoPi * in.Number("frequency_hz");
  const long n = 2L * (sp.beam.nodes() - 1);
  if (in.Has("desired.shape")) {
    const std::vector<double> d = in.Numbers("desired.shape");
    if (static_cast<long>(d.size()) != n)
      in.Reader("desired.shape").Fail("a vector of length " + std::to_string(n) + " (z, theta of nodes 1.." +
                                      std::to_string(sp.beam.nodes() - 1) + ")");
    u.desired = Eigen::Map<const VectorXd>(d.data(), n);
    if (u.desired.norm() == 0) in.Reader("desired.shape").Fail("a non-zero vector");
  } else {
    const long still = in.Integer("desired.still_up_to_node");
    if (still > sp.beam.nodes() - 2)
      in.Reader("desired.still_up_to_node").Fail("a node 0.." + std::to_string(sp.beam.nodes() - 2));
    u.desired = piezo::ConfinedDesiredShape(sp, static_cast<int>(still), &u.sub_beam_hz);
  }
  u.observer.modes = static_cast<int>(in.Integer("observer.modes"));
  if (u.observer.modes > n) in.Reader("observer.modes").Fail("at most " + std::to_string(n) + " modes");
  u.observer.process_std = in.Number("observer.process_std");
  u.observer.curvature_std = in.Number("observer.curvature_std");
  u.observer.velocity_std = in.Number("observer.velocity_std");
  u.noise_scales = in.Numbers("observer.noise_scales");
  for (double v : u.noise_scales)
    if (!(v > 0)) in.Reader("observer.noise_scales").Fail("positive factors");
  u.sim.h = u.observer.h = in.Number("simulation.h");
  u.sim.duration = in.Number("simulation.duration");
  if (u.sim.duration < 10 * u.sim.h) in.Reader("simulation.duration").Fail("at least 10 samples (10 h)");
  if (u.sim.duration / u.sim.h > 2e6) in.Reader("simulation.duration").Fail("at most 2e6 samples");
  u.sim.excitation_hz = in.Number("simulation.excitation_hz");
  u.sim.excitation_amplitude = in.Number("simulation.excitation_amplitude");
  u.sim.initial_tip = in.Number("simulation.initial_tip");
  u.sim.noise = in.Boolean("simulation.noise");
  u.sim.seed = static_cast<unsigned long long>(in.Integer("simulation.seed"));
  u.zeta = in.Number("pole_damping");
  u.free_alpha = in.Number("free_pole_alpha");
  u.E_ratio = in.Number("updated.E_ratio");
  u.rho_ratio = in.Number("updated.rho_ratio");
  u.built_m = in.Numbers("updated.masses");
  u.built_J = in.Numbers("updated.inertias");
  if (u.built_m.size() != sp.mass_nodes.size()) in.Reader("updated.masses").Fail("one mass per mass node");
  if (u.built_J.size() != sp.mass_nodes.size()) in.Reader("updated.inertias").Fail("one inertia per mass node");
  const auto [flo, fhi] = in.Interval("frf_hz");
  if (!(flo > 0)) in.Reader("frf_hz").Fail("positive frequencies");
  u.frf_lo = flo;
  u.frf_hi = fhi;
  return u;
}

Series Curve(const std::string& label, const std::vector<double>& x, const std::vector<double>& y, LineStyle st, int color) {
  Series s;
  s.label = label;
  s.x = x;
  s.y = y;
  s.style = st;
  s.color = color;
  return s;
}

/// A shape scaled onto the desired one (least squares) so that both are drawn on one scale.
VectorXd Fit(const VectorXd& v, const VectorXd& desired) {
  const double vv = v.squaredNorm();
  return vv > 0 ? VectorXd(v * (v.dot(desired) / vv)) : v;
}

Panel ShapePanel(const piezo::PiezoPlant& plant, const std::string& title, const VectorXd& desired, const VectorXd& other,
                 const std::string& other_label) {
  Panel panel;
  panel.title = title;
  panel.x_label = "x from the clamp [m]";
  panel.y_label = "deflection z (desired: unit norm)";
  const auto d = piezo::DeflectionCurve(plant, desired);
  const auto o = piezo::DeflectionCurve(plant, Fit(other, desired));
  panel.series.push_back(Curve("desired", d.first, d.second, LineStyle::kDashed, 0));
  panel.series.push_back(Curve(other_label, o.first, o.second, LineStyle::kSolid, 1));
  return panel;
}

std::complex<double> Nearest(const Eigen::VectorXcd& p, std::complex<double> target) {
  std::complex<double> best = p.size() ? p[0] : target;
  for (long i = 0; i < p.size(); ++i)
    if (std::abs(p[i] - target) < std::abs(best - target)) best = p[i];
  return best;
}

double MaxRealPart(const Eigen::VectorXcd& p) {
  double m = -INFINITY;
  for (long i = 0; i < p.size(); ++i) m = std::max(m, p[i].real());
  return m;
}

StudyResult Run(const io::Project& p, const StudySpec& study, const RunControl& control) {
  StudyResult r;
  const io::JsonReader s(study.settings, study.path + ".settings");
  control.Report(0.02, "model and desired shape");
  const Setup u = Build(p, s);
  const piezo::PiezoPlant bare = piezo::BuildPlant(u.spec, {});
  const piezo::Modes bare_modes = piezo::UndampedModes(bare.M, bare.K);
  r.Set("f2_original_hz", bare_modes.hz[1]);
  for (int i = 0; i < std::min<long>(6, bare_modes.hz.size()); ++i)
    r.Set("frequency_hz_original_" + std::to_string(i + 1), bare_modes.hz[i]);
  if (u.sub_beam_hz > 0) r.Set("desired_sub_beam_hz", u.sub_beam_hz);
  r.log.push_back("strain gauge on element " + std::to_string(bare.gauge_element + 1) + " at s = " +
                  std::to_string(bare.gauge_s) + " m (" + std::to_string(u.spec.gauge_from_free_end) + " m from the free end)");

  control.Report(0.05, "design of the added masses (grid, then bounded local solve)");
  const piezo::MassDesignResult d = piezo::DesignAddedMasses(u.spec, u.desired, u.omega, u.design, s.path());
  r.log.push_back(d.message);
  if (!d.ok) {
    r.status = StudyStatus::kError;
    r.message = "mass design failed: " + d.message;
    return r;
  }
  r.Set("m1_g", 1e3 * d.masses[0]);
  r.Set("m2_g", 1e3 * d.masses[1]);
  r.Set("cos_best", d.cosine);
  r.Set("cos_active_only", d.cosine_active_only);
  const piezo::PiezoPlant plant = piezo::BuildPlant(u.spec, piezo::DesignMasses(u.spec, d.masses));
  const piezo::Modes modes = piezo::UndampedModes(plant.M, plant.K);
  for (int i = 0; i < std::min<long>(5, modes.hz.size()); ++i) r.Set("frequency_hz_designed_" + std::to_string(i + 1), modes.hz[i]);

  // Figure 8.12: the updated model (Table 8.4) with the masses as built, same desired shape.
  piezo::PiezoBeamSpec upd = u.spec;
  for (auto& e : upd.beam.elements) e.EJ *= u.E_ratio, e.rhoA *= u.rho_ratio;
  std::vector<piezo::AddedMass> built;
  for (size_t j = 0; j < u.spec.mass_nodes.size(); ++j) built.push_back({u.spec.mass_nodes[j], u.built_m[j], u.built_J[j]});
  const piezo::PiezoPlant updated = piezo::BuildPlant(upd, built);
  const piezo::SubspaceCosine cu = piezo::CosineAt(updated, u.desired, u.omega);
  r.Set("cos_updated", cu.cosine);
  {
    const piezo::Modes um = piezo::UndampedModes(updated.M, updated.K);
    for (int i = 0; i < std::min<long>(5, um.hz.size()); ++i) r.Set("frequency_hz_updated_built_" + std::to_string(i + 1), um.hz[i]);
  }

  control.Report(0.4, "active assignment of the pole (receptance method, one input)");
  const piezo::ActiveAssignment act = piezo::AssignPole(plant, u.desired, u.omega, u.zeta, u.free_alpha, u.observer.modes);
  r.log.push_back("pole placement: " + act.message);
  if (!act.ok) {
    r.status = StudyStatus::kError;
    r.message = "pole placement failed: " + act.message;
    return r;
  }
  r.Set("cos_assigned", act.cosine);
  r.Set("assigned_residual", act.residual);
  r.Set("state_feedback_max_real", act.max_real);
  r.Set("gain_norm", std::sqrt(act.f.squaredNorm() + act.g.squaredNorm()));

  control.Report(0.55, "reduced modal Kalman observer");
  const piezo::ModalObserver obs = piezo::DesignObserver(plant, u.observer);
  r.log.push_back("observer: " + obs.message);
  if (!obs.ok) {
    r.status = StudyStatus::kError;
    r.message = "observer design failed: " + obs.message;
    return r;
  }
  r.Set("riccati_residual", obs.riccati.residual);

  control.Report(0.65, "sampled closed loop");
  const piezo::SampledLoop loop = piezo::BuildSampledLoop(plant, obs, act.f, act.g, u.sim.h, true);
  const std::complex<double> cl = Nearest(loop.poles, act.target);
  r.Set("closed_loop_pole_hz", std::abs(cl) / kTwoPi);
  r.Set("closed_loop_pole_damping", -cl.real() / std::abs(cl));
  r.Set("closed_loop_max_real", MaxRealPart(loop.poles));
  r.Set("cos_closed_loop", piezo::PoleShapeCosine(loop, act.target, u.desired, plant.dofs()));
  const piezo::Simulation sim_on = piezo::Simulate(plant, obs, act.f, act.g, u.observer, u.sim);
  piezo::SimulationOptions off = u.sim;
  off.control = false;
  const piezo::Simulation sim_off = piezo::Simulate(plant, obs, act.f, act.g, u.observer, off);
  r.Set("observer_error_rms", sim_on.observer_error_rms);
  r.Set("curvature_error_rms", sim_on.curvature_error_rms);
  {
    piezo::SimulationOptions fd = u.sim;  // initial error only: no excitation, no noise
    fd.excitation_amplitude = 0;
    fd.noise = false;
    r.Set("observer_error_decay", piezo::Simulate(plant, obs, act.f, act.g, u.observer, fd).error_decay);
  }
  r.Set("tip_rms_open_mm", 1e3 * sim_off.tip_rms);
  r.Set("tip_rms_closed_mm", 1e3 * sim_on.tip_rms);

  control.Report(0.8, "noise covariances, FRFs, figures");
  Table noise;
  noise.columns = {"scale_W_over_R", "process_std", "slowest_observer_pole_re", "fastest_observer_pole_hz", "observer_error_rms",
                   "curvature_error_rms", "closed_loop_pole_hz", "closed_loop_max_real"};
  for (double f : u.noise_scales) {
    piezo::ObserverOptions o = u.observer;
    o.process_std *= std::sqrt(f);
    const piezo::ModalObserver ob = piezo::DesignObserver(plant, o);
    if (!ob.ok) {
      noise.rows.push_back({f, o.process_std, "-", "-", "-", "-", "-", ob.message});
      continue;
    }
    double slow = -INFINITY, fast = 0;
    for (long i = 0; i < ob.poles.size(); ++i) slow = std::max(slow, ob.poles[i].real()), fast = std::max(fast, std::abs(ob.poles[i]) / kTwoPi);
    const piezo::Simulation sm = piezo::Simulate(plant, ob, act.f, act.g, o, u.sim);
    const piezo::SampledLoop lp = piezo::BuildSampledLoop(plant, ob, act.f, act.g, u.sim.h, true);
    noise.rows.push_back({f, o.process_std, slow, fast, sm.observer_error_rms, sm.curvature_error_rms,
                          std::abs(Nearest(lp.poles, act.target)) / kTwoPi, MaxRealPart(lp.poles)});
  }
  r.tables.emplace_back("observer_noise", std::move(noise));

  Table masses;  // Table 8.3's layout
  masses.columns = {"mass", "node", "lower_g", "upper_g", "optimal_g", "thesis_g"};
  const double thesis_g[2] = {70.6, 200.0};
  for (int j = 0; j < 2; ++j)
    masses.rows.push_back({"m" + std::to_string(j + 1), u.spec.mass_nodes[j], 1e3 * u.design.lower, 1e3 * u.design.upper,
                           1e3 * d.masses[j], thesis_g[j]});
  r.tables.emplace_back("masses", std::move(masses));
  Table cos;
  cos.columns = {"case", "ours", "thesis"};
  cos.rows.push_back({"active only (figure 8.6)", d.cosine_active_only, 0.3767});
  cos.rows.push_back({"hybrid, designed masses (figure 8.7)", d.cosine, 0.9929});
  cos.rows.push_back({"updated model, masses as built (figure 8.12)", cu.cosine, 0.9917});
  cos.rows.push_back({"assigned damped pole, eigenvector H(mu) b", act.cosine, "-"});
  r.tables.emplace_back("cosines", std::move(cos));
  Table poles_t;
  poles_t.columns = {"re", "im", "hz", "zeta"};
  for (long i = 0; i < loop.poles.size(); ++i) {
    const auto z = loop.poles[i];
    if (z.imag() < 0) continue;
    poles_t.rows.push_back({z.real(), z.imag(), std::abs(z) / kTwoPi, std::abs(z) > 0 ? -z.real() / std::abs(z) : 1.0});
  }
  std::sort(poles_t.rows.begin(), poles_t.rows.end(), [](const auto& a, const auto& b) { return a[2].template get<double>() < b[2].template get<double>(); });
  r.tables.emplace_back("closed_loop_poles", std::move(poles_t));
  Table gains;
  gains.columns = {"dof", "f", "g", "desired", "b"};
  for (long i = 0; i < plant.dofs(); ++i)
    gains.rows.push_back({std::string(i % 2 == 0 ? "z" : "theta") + std::to_string(i / 2 + 1), act.f[i], act.g[i], u.desired[i], plant.b[i]});
  r.tables.emplace_back("gains", std::move(gains));
  r.tables.emplace_back("M", MatrixTable(plant.M));
  r.tables.emplace_back("K", MatrixTable(plant.K));
  r.tables.emplace_back("L", MatrixTable(obs.L));

  {
    Figure f;
    f.name = "mode_shapes";
    f.title = "Desired and attainable 50 Hz shapes (thesis B figures 8.5-8.7, 8.12)";
    f.columns = 2;
    f.panels.push_back(ShapePanel(bare, "original mode 2, " + std::to_string(bare_modes.hz[1]).substr(0, 5) + " Hz (fig. 8.5)",
                                  u.desired, bare_modes.phi.col(1), "original mode 2"));
    f.panels.push_back(ShapePanel(bare, "active only (fig. 8.6)", u.desired, d.projected_active_only, "attainable"));
    f.panels.push_back(ShapePanel(plant, "hybrid, designed masses (fig. 8.7)", u.desired, d.projected, "attainable"));
    f.panels.push_back(ShapePanel(updated, "updated model, masses as built (fig. 8.12)", u.desired, cu.projected, "attainable"));
    r.figures.push_back(std::move(f));
  }
  {
    Figure f;
    f.name = "design_grid";
    f.title = "Projection cosine (7.22) over the two masses";
    Panel panel;
    panel.x_label = "m2 [g]";
    panel.y_label = "m1 [g]";
    HeatMap h;
    const long g = d.grid_cosine.rows();
    h.rows = h.cols = g;
    h.show_values = g <= 11;
    for (long i = 0; i < g; ++i)
      for (long j = 0; j < g; ++j) h.values.push_back(d.grid_cosine(g - 1 - i, j));  // m1 grows upwards
    panel.heat_map = h;
    panel.legend = false;
    for (long j = 0; j < g; j += std::max<long>(1, g / 5)) {
      panel.x_ticks.push_back({static_cast<double>(j + 1), std::to_string(static_cast<int>(std::lround(1e3 * d.grid_values[j])))});
      panel.y_ticks.push_back({static_cast<double>(j + 1), std::to_string(static_cast<int>(std::lround(1e3 * d.grid_values[j])))});
    }
    panel.x_limits = std::make_pair(0.5, g + 0.5);
    panel.y_limits = std::make_pair(0.5, g + 0.5);
    f.panels.push_back(std::move(panel));
    f.link_x = false;
    r.figures.push_back(std::move(f));
  }
  {
    Figure f;
    f.name = "observer";
    f.title = "Actual and estimated outputs, closed loop (thesis B figure 8.13)";
    Panel a, b, c;
    a.x_label = b.x_label = c.x_label = "t [s]";
    a.y_label = "curvature [1/m]";
    b.y_label = "velocity [m/s]";
    c.y_label = "modal error (energy norm)";
    a.series = {Curve("actual", sim_on.t, sim_on.curvature, LineStyle::kSolid, 0),
                Curve("estimated", sim_on.t, sim_on.curvature_hat, LineStyle::kDashed, 1)};
    b.series = {Curve("actual", sim_on.t, sim_on.velocity, LineStyle::kSolid, 0),
                Curve("estimated", sim_on.t, sim_on.velocity_hat, LineStyle::kDashed, 1)};
    c.series = {Curve("closed loop", sim_on.t, sim_on.error_norm, LineStyle::kSolid, 2),
                Curve("open loop", sim_off.t, sim_off.error_norm, LineStyle::kDashed, 3)};
    f.panels = {a, b, c};
    r.figures.push_back(std::move(f));
  }
  {
    Figure f;
    f.name = "closed_loop";
    f.title = "Tip deflection and voltage under base excitation, with and without control";
    Panel a, b;
    a.x_label = b.x_label = "t [s]";
    a.y_label = "tip deflection [m]";
    b.y_label = "voltage [V]";
    a.series = {Curve("without control", sim_off.t, sim_off.tip, LineStyle::kSolid, 0),
                Curve("with control", sim_on.t, sim_on.tip, LineStyle::kSolid, 1)};
    b.series = {Curve("with control", sim_on.t, sim_on.voltage, LineStyle::kSolid, 1)};
    f.panels = {a, b};
    r.figures.push_back(std::move(f));
  }
  {
    const lti::StateSpace ol = piezo::ClosedLoopStateSpace(plant, obs, act.f, act.g, false);
    const lti::StateSpace clss = piezo::ClosedLoopStateSpace(plant, obs, act.f, act.g, true);
    std::vector<double> w;
    const int pts = 800;
    for (int i = 0; i < pts; ++i)
      w.push_back(kTwoPi * u.frf_lo * std::pow(u.frf_hi / u.frf_lo, static_cast<double>(i) / (pts - 1)));
    Figure f;
    f.name = "frf";
    f.title = "FRFs from the slip-table acceleration, with and without control (thesis B figure 8.21)";
    const char* outs[2] = {"strain gauge curvature / base acc. [dB]", "vibrometer velocity / base acc. [dB]"};
    for (long out = 0; out < 2; ++out) {
      const lti::BodeData b0 = lti::Bode(ol, out, 0, w), b1 = lti::Bode(clss, out, 0, w);
      Panel panel;
      panel.x_label = "frequency [Hz]";
      panel.y_label = outs[out];
      panel.x_scale = AxisScale::kLog10;
      panel.y_unit = AxisUnit::kDecibel;
      std::vector<double> hz;
      for (double x : w) hz.push_back(x / kTwoPi);
      panel.series = {Curve("without control", hz, b0.magnitude_db, LineStyle::kSolid, 0),
                      Curve("with control", hz, b1.magnitude_db, LineStyle::kSolid, 1)};
      panel.marker_lines.push_back({u.omega / kTwoPi, out == 0 ? "assigned pole" : "", 2, ""});
      f.panels.push_back(std::move(panel));
    }
    r.figures.push_back(std::move(f));
  }
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType PiezoBeamStudyType() {
  StudyType t;
  t.type = "piezo_beam";
  t.description = "Piezo-actuated cantilever in closed loop (thesis B ch. 8): added-mass design for a 50 Hz mode, "
                  "active pole assignment, reduced modal Kalman observer, sampled closed loop";
  t.figures = {"mode_shapes", "design_grid", "observer", "closed_loop", "frf"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { Build(p, s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(PiezoBeamStudyType);

}  // namespace ew
