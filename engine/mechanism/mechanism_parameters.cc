#include "mechanism/mechanism_parameters.h"

#include "core/input_error.h"

namespace ew::mechanism {

namespace {

// Visits every parameter of the spec as (name, reference to its value).
template <typename F>
void ForEachParameter(MechanismSpec& s, F f) {
  for (Link& l : s.links) {
    f("links[" + l.name + "].rhoA", l.section.rhoA);
    f("links[" + l.name + "].E", l.section.E);
  }
  for (Joint& j : s.joints) {
    if (!j.ground) f("joints[" + j.name + "].mass", j.mass);
    f("joints[" + j.name + "].inertia", j.inertia);
  }
  for (size_t i = 0; i < s.springs.size(); ++i) f("springs[" + std::to_string(i) + "].k", s.springs[i].k);
}

}  // namespace

std::vector<ParameterDerivative> ParameterDerivatives(const MechanismSpec& spec, const std::string& path) {
  MechanismSpec zero = spec;  // every parameter at 0: M = C = K = 0
  ForEachParameter(zero, [](const std::string&, double& v) { v = 0.0; });
  std::vector<ParameterDerivative> out;
  MechanismSpec walk = spec;
  ForEachParameter(walk, [&](const std::string& name, double& v) {
    ParameterDerivative d;
    d.name = name;
    d.value = v;
    MechanismSpec unit = zero;
    ForEachParameter(unit, [&](const std::string& n, double& u) {
      if (n == name) u = 1.0;
    });
    const LinearizedMechanism lin = Linearize(unit, path);
    d.dM = lin.M;
    d.dC = lin.C;
    d.dK = lin.K;
    d.dmass = lin.total_mass;
    out.push_back(std::move(d));
  });
  return out;
}

MechanismSpec WithParameter(MechanismSpec spec, const std::string& name, double value, const std::string& path) {
  bool found = false;
  std::string first;
  ForEachParameter(spec, [&](const std::string& n, double& v) {
    if (first.empty()) first = n;
    if (n == name) v = value, found = true;
  });
  if (!found) throw InputError(path, "a parameter of the mechanism (e.g. \"" + first + "\")", "\"" + name + "\"");
  return spec;
}

}  // namespace ew::mechanism
