#include "assign/assign_json.h"

#include <cstdio>
#include <map>

#include "core/input_error.h"
#include "optim/problem.h"
#include "structure/beam.h"
#include "structure/lumped.h"
#include "structure/structure_json.h"

namespace ew::assign {

namespace {

using Bounds = std::pair<double, double>;

Bounds ReadBounds(const JsonReader& r) {
  const Eigen::VectorXd v = r.Vector(2);
  if (v[0] > v[1])
    throw InputError(r.path(), "[lower, upper] with lower <= upper",
                     "[" + optim::FormatNumber(v[0]) + ", " + optim::FormatNumber(v[1]) + "]");
  return {v[0], v[1]};
}

// A dof: an index below n, the name of a dof (auxiliary), or "ground" where allowed.
int ReadDof(const JsonReader& r, const SystemBuilder& b, const std::map<std::string, int>& names,
            bool ground_allowed) {
  if (r.value().is_string()) {
    const std::string s = r.String();
    if (ground_allowed && s == "ground") return SystemBuilder::kGround;
    auto it = names.find(s);
    if (it == names.end())
      r.Fail(std::string("a dof index or the name of an auxiliary dof") + (ground_allowed ? " or \"ground\"" : ""));
    return it->second;
  }
  return static_cast<int>(r.IntegerInRange(0, b.dofs() - 1));
}

void ReadComponents(const JsonReader& list, SystemBuilder& b) {
  for (size_t c = 0; c < list.ArraySize(); ++c) {
    const JsonReader item = list.At(c);
    item.RejectUnknownKeys({"type", "beam", "network", "name"});
    const std::string type = item.Required("type").OneOf({"beam", "lumped"});
    const std::string prefix = item.Has("name") ? item.Required("name").String() + "." : "c" + std::to_string(c) + ".";
    if (type == "beam") {
      const structure::BeamModel beam = structure::ParseBeam(item.Required("beam"));
      const structure::AssembledModel a = structure::AssembleBeam(beam);
      b.AddComponent(Eigen::MatrixXd(a.M), Eigen::MatrixXd(a.K), prefix);
    } else {
      const structure::LumpedNetwork net = structure::ParseLumped(item.Required("network"));
      const structure::LumpedMatrices m = structure::AssembleLumped(net);
      b.AddComponent(m.M, m.K, prefix);
    }
  }
}

EntrySpec ReadEntry(const JsonReader& r) {
  if (r.value().is_number()) return EntrySpec::Prescribed(r.Number());
  r.RejectUnknownKeys({"value", "bounds", "desired", "complete", "shared"});
  if (r.Has("value") && r.Has("bounds"))
    r.FailMessage("an entry is either prescribed (\"value\") or an unknown with \"bounds\", not both");
  if (r.Has("value")) {
    if (r.Has("complete") || r.Has("shared")) r.FailMessage("a prescribed entry takes no \"complete\" or \"shared\"");
    return EntrySpec::Prescribed(r.Required("value").Number());
  }
  if (!r.Has("bounds")) r.Fail("a number, {\"value\": v} or {\"bounds\": [lower, upper], ...}");
  const Bounds bd = ReadBounds(r.Required("bounds"));
  EntrySpec e = EntrySpec::Unknown(bd.first, bd.second);
  if (auto d = r.Optional("desired")) e.desired = d->Number();
  if (auto c = r.Optional("complete")) e.complete = c->Number();
  if (auto s = r.Optional("shared")) e.shared = s->String();
  return e;
}

}  // namespace

AssignmentSpec ReadAssignmentSpec(const JsonReader& in, const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                  const std::vector<std::string>& model_names) {
  SystemBuilder b(M, K, model_names);
  if (auto c = in.Optional("components")) ReadComponents(*c, b);
  std::map<std::string, int> names;
  if (auto aux = in.Optional("auxiliary_dofs"))
    for (size_t a = 0; a < aux->ArraySize(); ++a) {
      const std::string name = aux->At(a).String();
      if (name.empty() || name == "ground" || names.count(name))
        aux->At(a).Fail("a new, non-empty dof name other than \"ground\"");
      names[name] = b.AddDof(name);
    }
  // Elements first (they need the final dof count for their topology, padded by Build).
  if (auto list = in.Optional("elements"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const JsonReader e = list->At(k);
      e.RejectUnknownKeys({"name", "mass", "spring", "value", "bounds", "original"});
      const std::string name = e.Required("name").String();
      const double value = e.Has("value") ? e.Required("value").Number() : 0.0;
      std::optional<Bounds> bounds;
      if (auto bd = e.Optional("bounds")) bounds = ReadBounds(*bd);
      int r = -1;
      if (e.Has("mass") == e.Has("spring")) e.Fail("an element with either \"mass\": dof or \"spring\": [dof, dof]");
      if (e.Has("mass")) {
        const int dof = ReadDof(e.Required("mass"), b, names, false);
        r = b.AddMass(name, dof, value, bounds);
      } else {
        const JsonReader s = e.Required("spring");
        if (s.ArraySize() != 2) s.Fail("[dof, dof] (a dof may be \"ground\")");
        const int i = ReadDof(s.At(0), b, names, true), j = ReadDof(s.At(1), b, names, true);
        if (i == j) s.Fail("two different dofs");
        r = b.AddSpring(name, i, j, value, bounds);
      }
      (void)r;
    }
  AssignmentSpec spec;
  {
    // Explicit topology parameters are sized to the final N: read them after the builder.
    SystemBuilder copy = b;
    if (auto list = in.Optional("parameters"))
      for (size_t k = 0; k < list->ArraySize(); ++k) {
        const JsonReader p = list->At(k);
        p.RejectUnknownKeys({"name", "dM", "dK", "bounds", "unit", "original"});
        ModificationParameter mp;
        mp.name = p.Required("name").String();
        const Bounds bd = ReadBounds(p.Required("bounds"));
        mp.lower = bd.first;
        mp.upper = bd.second;
        if (auto u = p.Optional("unit")) mp.unit = u->String();
        if (auto o = p.Optional("original")) mp.original = o->Number();
        const int n = b.dofs();
        for (const char* key : {"dM", "dK"}) {
          auto m = p.Optional(key);
          if (!m) continue;
          Eigen::MatrixXd A = m->Matrix();
          if (A.rows() != n || A.cols() != n)
            throw InputError(m->path(), "a " + std::to_string(n) + " x " + std::to_string(n) + " matrix (one row per dof)",
                             std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
          if ((A - A.transpose()).cwiseAbs().maxCoeff() > 1e-12 * A.cwiseAbs().maxCoeff())
            throw InputError(m->path(), "a symmetric matrix", "an unsymmetric one");
          (std::string(key) == "dM" ? mp.dM : mp.dK) = std::move(A);
        }
        copy.AddParameter(std::move(mp));
      }
    spec = copy.Build();
  }
  // Element "original" overrides what the table shows.
  if (auto list = in.Optional("elements"))
    for (size_t k = 0; k < list->ArraySize(); ++k)
      if (auto o = list->At(k).Optional("original"))
        for (auto& p : spec.parameters)
          if (p.name == list->At(k).Required("name").String()) p.original = o->Number();
  std::map<std::string, int> param_index;
  for (size_t r = 0; r < spec.parameters.size(); ++r) param_index[spec.parameters[r].name] = static_cast<int>(r);
  const JsonReader targets = in.Required("targets");
  for (size_t h = 0; h < targets.ArraySize(); ++h) {
    const JsonReader t = targets.At(h);
    t.RejectUnknownKeys({"name", "frequency_hz", "weight", "entries"});
    TargetSpec ts;
    ts.name = t.Has("name") ? t.Required("name").String() : "target " + std::to_string(h + 1);
    ts.frequency_hz = t.Required("frequency_hz").PositiveNumber();
    if (auto w = t.Optional("weight")) ts.weight = w->PositiveNumber();
    const JsonReader entries = t.Required("entries");
    if (static_cast<int>(entries.ArraySize()) != spec.dofs())
      throw InputError(entries.path(), std::to_string(spec.dofs()) + " entries (one per dof)",
                       std::to_string(entries.ArraySize()));
    for (size_t j = 0; j < entries.ArraySize(); ++j) ts.entries.push_back(ReadEntry(entries.At(j)));
    spec.targets.push_back(std::move(ts));
  }
  if (auto list = in.Optional("constraints"))
    for (size_t k = 0; k < list->ArraySize(); ++k) {
      const JsonReader c = list->At(k);
      c.RejectUnknownKeys({"name", "coefficients", "lower", "upper"});
      LinearConstraintSpec lc;
      lc.name = c.Has("name") ? c.Required("name").String() : "constraint " + std::to_string(k + 1);
      const JsonReader coef = c.Required("coefficients");
      if (!coef.IsObject()) coef.Fail("an object {parameter name: coefficient}");
      for (const auto& [key, v] : coef.value().items()) {
        const double value = coef.Required(key).Number();
        auto it = param_index.find(key);
        if (it != param_index.end()) {
          lc.terms.push_back({it->second, -1, -1, value});
          continue;
        }
        // An unknown eigenvector entry: "targets[h].entries[j]" (eq. (2.1) constrains [x; y]).
        int h = -1, j = -1;
        char tail = 0;
        if (std::sscanf(key.c_str(), "targets[%d].entries[%d]%c", &h, &j, &tail) == 2 && h >= 0 && j >= 0 &&
            h < static_cast<int>(spec.targets.size()) && j < spec.dofs() && !spec.targets[h].entries[j].prescribed) {
          lc.terms.push_back({-1, h, j, value});
          continue;
        }
        coef.Required(key).Fail("the name of a modifiable parameter or \"targets[h].entries[j]\" of an unknown entry");
      }
      if (auto lo = c.Optional("lower")) lc.lower = lo->Number();
      if (auto hi = c.Optional("upper")) lc.upper = hi->Number();
      if (!c.Has("lower") && !c.Has("upper")) c.Fail("a constraint with \"lower\" or \"upper\"");
      spec.constraints.push_back(std::move(lc));
    }
  if (auto reg = in.Optional("regularization")) {
    reg->RejectUnknownKeys({"gamma", "parameters"});
    spec.regularization.gamma = reg->Required("gamma").NonNegativeNumber();
    const JsonReader ps = reg->Required("parameters");
    for (size_t k = 0; k < ps.ArraySize(); ++k) {
      auto it = param_index.find(ps.At(k).String());
      if (it == param_index.end()) ps.At(k).Fail("the name of a modifiable parameter");
      spec.regularization.parameters.push_back(it->second);
    }
  }
  spec.Validate(in.path());
  return spec;
}

}  // namespace ew::assign
