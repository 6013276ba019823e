// Settings of the frequency_assignment study (thesis B ch. 4) and the specification they give.
//
// Settings (studies[i].settings, every path named in errors):
//   "assigned": [{"mode": 1, "target": 0.05}]     mode numbers (1-based, ascending eigenvalues)
//                                                 and targets μ in rad²/s² (or "target_hz")
//   "auxiliary_dofs": ["m1", ...]                 dofs added after the model's free dofs
//   "elements": [{"name", "mass": dof | "spring": [dof, dof|"ground"], "value", "bounds"}]
//   "parameters": [{"name", "model": ["elements[2].rhoA", ...], "bounds": [lo, hi|null], "unit",
//                   "original"}]                  sums of the model's parameter bases
//   "constraints": [{"name", "coefficients": {"p": c}, "lower", "upper"}]  (4.21)
// An element or parameter with "bounds" is modifiable; null is an infinite bound.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "assign/assignment_spec.h"
#include "assign/direct_update.h"
#include "study/common_settings.h"
#include "study/spillover_study.h"

namespace ew::spillover_study {

using Eigen::MatrixXd;
using Eigen::VectorXd;

double Spec::Coefficient(size_t k, const VectorXd& x, const VectorXd& y) const {
  const auto [m, j] = Side(k);
  return m ? x[j] : y[j];
}

std::pair<bool, long> Spec::Side(size_t k) const {
  const auto itm = std::find(mass_index.begin(), mass_index.end(), static_cast<int>(k));
  if (itm != mass_index.end()) return {true, itm - mass_index.begin()};
  return {false, std::find(stiffness_index.begin(), stiffness_index.end(), static_cast<int>(k)) - stiffness_index.begin()};
}

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("assigned", SettingKind::kCustom).Required().Type("array of {mode, target | target_hz}")
        .Doc("eigenvalues to move: mode number (1-based, ascending) and target mu (rad^2/s^2) or its frequency in Hz")
        .Ref("thesis B eq. (4.1)");
    s.Add("auxiliary_dofs", SettingKind::kCustom).Type("array of names").DefaultText("none")
        .Doc("dofs added after the model's free dofs (the feeder's actuator masses)");
    s.Add("elements", SettingKind::kCustom)
        .Type("array of {name, mass: dof | spring: [dof, dof|\"ground\"], value, bounds: [lo, hi|null], unit}")
        .DefaultText("none").Doc("point masses (kg) and springs (N/m) added to the base system; bounds make them modifiable");
    s.Add("parameters", SettingKind::kCustom).Type("array of {name, model: [basis names], bounds: [lo, hi|null], unit, original}")
        .DefaultText("none").Doc("modifiable sums of the model's parameter bases (beam: elements[e].rhoA, elements[e].EJ)")
        .Ref("thesis B eq. (4.9)");
    s.Add("constraints", SettingKind::kCustom).Type("array of {name, coefficients: {parameter: c}, lower, upper}")
        .DefaultText("none").Doc("linear constraints on the modifications of one side (mass or stiffness)").Ref("thesis B eq. (4.21)");
    s.Add("direct_solution", SettingKind::kChoice).Choices({"minimum_norm", "basic", "given"}).Default("minimum_norm")
        .Doc("which solution of the non-unique problem (4.6): minimum-norm, a basic QR solution, or Ms/Ks as given")
        .Ref("thesis B §4.2.1");
    s.Add("Ms", SettingKind::kCustom).Type("N x N matrix").DefaultText("none").Doc("with direct_solution given: M_s");
    s.Add("Ks", SettingKind::kCustom).Type("N x N matrix").DefaultText("none").Doc("with direct_solution given: K_s");
    s.Add("t_final", SettingKind::kPositive).Default(100.0).Doc("T_f of the flow (4.17)").Ref("thesis B §4.3");
    s.Add("mass_scale", SettingKind::kPositive).Default(1.0).Doc("alpha of (4.24) (\"eta\" in §4.3)").Ref("thesis B eq. (4.24)");
    s.Add("stiffness_scale", SettingKind::kPositive).Default(1.0).Doc("beta of (4.24) (\"tau\" in §4.3)").Ref("thesis B eq. (4.24)");
    s.Add("gradient_tolerance", SettingKind::kNonNegative).Default(1e-10).Doc("stop when |grad F| <= this x |grad F(I)|");
    s.Add("rel_tol", SettingKind::kPositive).Default(1e-8).Doc("relative error tolerance of the Rosenbrock4 steps");
    s.Add("abs_tol", SettingKind::kPositive).Default(1e-10).Doc("absolute error tolerance of the Rosenbrock4 steps (P is dimensionless)");
    return s;
  }();
  return schema;
}

namespace {

double Bound(const io::JsonReader& r, double infinite) { return r.value().is_null() ? infinite : r.Number(); }

std::pair<double, double> ReadBounds(const io::JsonReader& b) {
  if (b.ArraySize() != 2) b.Fail("[lower, upper] (null: infinite)");
  return {Bound(b.At(0), -assign::kInf), Bound(b.At(1), assign::kInf)};
}

int ReadDof(const io::JsonReader& r, int n, const std::map<std::string, int>& names, bool ground) {
  if (r.value().is_string()) {
    const std::string s = r.String();
    if (ground && s == "ground") return assign::SystemBuilder::kGround;
    auto it = names.find(s);
    if (it == names.end()) r.Fail(std::string("a dof index or an auxiliary dof's name") + (ground ? " or \"ground\"" : ""));
    return it->second;
  }
  return static_cast<int>(r.IntegerInRange(0, n - 1));
}

}  // namespace

Spec ReadSpec(const io::Project& p, const io::JsonReader& s) {
  if (!p.model.IsStructural())
    throw InputError(s.path(), "a project whose model is structural (lumped, beam) for a frequency_assignment study",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  const model::StructuralAnalysis& a = p.model.Analysis();
  assign::SystemBuilder b{MatrixXd(a.matrices.M), MatrixXd(a.matrices.K)};
  std::map<std::string, int> names;
  if (auto aux = s.Optional("auxiliary_dofs"))
    for (size_t k = 0; k < aux->ArraySize(); ++k) {
      const std::string name = aux->At(k).String();
      if (name.empty() || name == "ground" || names.count(name)) aux->At(k).Fail("a new, non-empty dof name other than \"ground\"");
      names[name] = b.AddDof(name);
    }
  std::vector<std::pair<std::string, std::string>> element_meta;  // (path, unit) of modifiable elements
  std::vector<std::pair<double, double>> element_bounds;
  if (auto list = s.Optional("elements"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const io::JsonReader e = list->At(k);
      e.RejectUnknownKeys({"name", "mass", "spring", "value", "bounds", "unit"});
      const std::string name = e.Required("name").String();
      const double value = e.Has("value") ? e.Required("value").Number() : 0.0;
      std::optional<std::pair<double, double>> bounds;
      if (auto bd = e.Optional("bounds")) bounds = ReadBounds(*bd);
      if (e.Has("mass") == e.Has("spring")) e.Fail("an element with either \"mass\": dof or \"spring\": [dof, dof]");
      int r;
      if (e.Has("mass")) {
        r = b.AddMass(name, ReadDof(e.Required("mass"), b.dofs(), names, false), value, bounds);
      } else {
        const io::JsonReader sp = e.Required("spring");
        if (sp.ArraySize() != 2) sp.Fail("[dof, dof] (a dof may be \"ground\")");
        const int i = ReadDof(sp.At(0), b.dofs(), names, true), j = ReadDof(sp.At(1), b.dofs(), names, true);
        if (i == j) sp.Fail("two different dofs");
        r = b.AddSpring(name, i, j, value, bounds);
      }
      if (r >= 0) {
        element_meta.push_back({e.path(), e.Has("unit") ? e.Required("unit").String() : (e.Has("mass") ? "kg" : "N/m")});
        element_bounds.push_back(*bounds);
      }
    }
  const assign::AssignmentSpec built = b.Build();
  Spec spec;
  spec.M0 = built.M;
  spec.K0 = built.K;
  const int n = built.dofs();
  for (size_t k = 0; k < built.parameters.size(); ++k) {
    const auto& q = built.parameters[k];
    Parameter pr{q.name, element_meta[k].second, element_meta[k].first, q.original, element_bounds[k].first,
                 element_bounds[k].second, q.dM, q.dK};
    spec.params.push_back(std::move(pr));
  }
  auto pad = [n](const structure::SparseMatrix& A) {
    MatrixXd D = MatrixXd::Zero(n, n);
    if (A.size()) D.topLeftCorner(A.rows(), A.cols()) = MatrixXd(A);
    return D;
  };
  if (auto list = s.Optional("parameters"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const io::JsonReader q = list->At(k);
      q.RejectUnknownKeys({"name", "model", "bounds", "unit", "original"});
      Parameter pr;
      pr.name = q.Required("name").String();
      pr.path = q.path();
      pr.dM = MatrixXd::Zero(n, n);
      pr.dK = MatrixXd::Zero(n, n);
      const io::JsonReader list_m = q.Required("model");
      if (list_m.ArraySize() == 0) list_m.Fail("the names of one or more of the model's parameter bases (a topology)");
      for (size_t j = 0; j < list_m.ArraySize(); ++j) {
        const long idx = a.FindParameter(list_m.At(j).String());
        if (idx < 0) list_m.At(j).Fail("the name of a parameter basis of the model (beam: elements[e].rhoA, elements[e].EJ)");
        pr.dM += pad(a.parameters[idx].dM);
        pr.dK += pad(a.parameters[idx].dK);
        if (j == 0) pr.original = a.parameters[idx].value;
      }
      std::tie(pr.lower, pr.upper) = ReadBounds(q.Required("bounds"));
      if (auto u = q.Optional("unit")) pr.unit = u->String();
      if (auto o = q.Optional("original")) pr.original = o->Number();
      spec.params.push_back(std::move(pr));
    }
  if (spec.params.empty()) s.FailMessage("at least one modifiable parameter (elements with bounds or parameters)");
  // Each parameter changes one side: M (x_i, M_i) or K (y_i, K_i) of (4.9).
  spec.mass.base = spec.M0;
  spec.stiffness.base = spec.K0;
  std::map<std::string, int> by_name;
  for (size_t k = 0; k < spec.params.size(); ++k) {
    const Parameter& q = spec.params[k];
    if (by_name.count(q.name)) throw InputError(q.path + ".name", "a parameter name used once", q.name);
    by_name[q.name] = static_cast<int>(k);
    const bool m = q.dM.size() && q.dM.cwiseAbs().maxCoeff() > 0, kk = q.dK.size() && q.dK.cwiseAbs().maxCoeff() > 0;
    if (m && kk) throw InputError(q.path, "a parameter that changes either M or K (thesis B eq. (4.9))", "one that changes both");
    if (!m && !kk) throw InputError(q.path, "a parameter with a topology (a nonzero dM or dK)", "zero matrices");
    assign::AffineFamily& f = m ? spec.mass : spec.stiffness;
    (m ? spec.mass_index : spec.stiffness_index).push_back(static_cast<int>(k));
    f.topology.push_back(m ? q.dM : q.dK);
    f.paths.push_back(q.path);
  }
  for (auto* f : {&spec.mass, &spec.stiffness}) {
    const auto& idx = f == &spec.mass ? spec.mass_index : spec.stiffness_index;
    f->lower.resize(idx.size());
    f->upper.resize(idx.size());
    for (size_t i = 0; i < idx.size(); ++i) {
      f->lower[i] = spec.params[idx[i]].lower;
      f->upper[i] = spec.params[idx[i]].upper;
    }
    f->A.resize(0, static_cast<long>(idx.size()));
  }
  if (auto list = s.Optional("constraints"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const io::JsonReader c = list->At(k);
      c.RejectUnknownKeys({"name", "coefficients", "lower", "upper"});
      const io::JsonReader coef = c.Required("coefficients");
      if (!coef.IsObject() || coef.value().empty()) coef.Fail("an object {parameter name: coefficient}");
      int side = -1;  // 0 mass, 1 stiffness
      std::vector<std::pair<int, double>> terms;
      for (const auto& [key, v] : coef.value().items()) {
        auto it = by_name.find(key);
        if (it == by_name.end()) coef.Required(key).Fail("the name of a modifiable parameter");
        const auto& mi = spec.mass_index;
        const int sd = std::find(mi.begin(), mi.end(), it->second) != mi.end() ? 0 : 1;
        if (side >= 0 && sd != side)
          coef.FailMessage("a constraint couples mass and stiffness parameters; (4.21) constrains x and y separately");
        side = sd;
        terms.push_back({it->second, coef.Required(key).Number()});
      }
      if (!c.Has("lower") && !c.Has("upper")) c.Fail("a constraint with \"lower\" or \"upper\"");
      assign::AffineFamily& f = side == 0 ? spec.mass : spec.stiffness;
      const auto& idx = side == 0 ? spec.mass_index : spec.stiffness_index;
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(f.size());
      for (auto [pi, v] : terms) row[std::find(idx.begin(), idx.end(), pi) - idx.begin()] = v;
      const long r = f.A.rows();
      f.A.conservativeResize(r + 1, f.size());
      f.A.row(r) = row;
      f.A_lower.conservativeResize(r + 1);
      f.A_upper.conservativeResize(r + 1);
      f.A_lower[r] = c.Has("lower") ? c.Required("lower").Number() : -assign::kInf;
      f.A_upper[r] = c.Has("upper") ? c.Required("upper").Number() : assign::kInf;
      f.row_paths.push_back(c.path());
    }
  const io::JsonReader as = s.Required("assigned");
  if (as.ArraySize() == 0) as.Fail("at least one {mode, target}");
  spec.mu.resize(static_cast<long>(as.ArraySize()));
  for (size_t k = 0; k < as.ArraySize(); ++k) {
    const io::JsonReader e = as.At(k);
    e.RejectUnknownKeys({"mode", "target", "target_hz"});
    spec.modes.push_back(static_cast<int>(e.Required("mode").IntegerInRange(1, n)) - 1);
    if (e.Has("target") == e.Has("target_hz")) e.Fail("either \"target\" (rad^2/s^2) or \"target_hz\"");
    if (e.Has("target")) spec.mu[k] = e.Required("target").PositiveNumber();
    else spec.mu[k] = std::pow(2 * M_PI * e.Required("target_hz").PositiveNumber(), 2);
  }
  if (in.String("direct_solution") == "given") {
    for (const char* key : {"Ms", "Ks"})
      if (!s.Has(key)) s.Fail(std::string("\"") + key + "\" with direct_solution \"given\"");
    s.Required("Ms").Matrix(n, n);
    s.Required("Ks").Matrix(n, n);
  }
  return spec;
}

void Validate(const io::Project& p, const io::JsonReader& s) {
  const Spec spec = ReadSpec(p, s);
  assign::DirectUpdate(spec.M0, spec.K0, spec.modes, spec.mu, {}, s.path());  // targets that reorder the spectrum
  assign::CheckFeasibleSpace(spec.mass, spec.stiffness, static_cast<int>(spec.M0.rows()), s.path() + ".parameters");
}

}  // namespace ew::spillover_study
