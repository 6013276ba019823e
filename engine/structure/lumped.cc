#include "structure/lumped.h"

#include <cmath>
#include <set>

#include "core/input_error.h"

namespace ew::structure {

int LumpedNetwork::AddMass(std::string name, LumpedValue m) {
  masses.push_back({std::move(name), std::move(m)});
  return static_cast<int>(masses.size()) - 1;
}

namespace {

const LumpedParameter* Find(const LumpedNetwork& net, const std::string& name) {
  for (const auto& p : net.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

double EvalOne(const LumpedNetwork& net, const LumpedParameter& p,
               const std::map<std::string, double>& overrides, std::set<std::string>& visiting,
               const std::string& path) {
  if (auto it = overrides.find(p.name); it != overrides.end()) return it->second;
  if (p.of.empty()) return p.value;
  if (!visiting.insert(p.name).second)
    throw InputError(path, "parameter \"" + p.name + "\" depends on itself");
  const LumpedParameter* base = Find(net, p.of);
  if (!base) throw InputError(path + ".of", "the name of a parameter", "\"" + p.of + "\"");
  double x = EvalOne(net, *base, overrides, visiting, path) - p.center;
  double sum = 0.0, power = 1.0, factorial = 1.0;
  for (size_t i = 0; i < p.coefficients.size(); ++i) {
    if (i > 0) {
      power *= x;
      factorial *= static_cast<double>(i);
    }
    sum += p.coefficients[i] * power / factorial;
  }
  visiting.erase(p.name);
  return sum;
}

double Resolve(const LumpedValue& v, const std::map<std::string, double>& values,
               const std::string& path) {
  if (v.parameter.empty()) return v.number;
  auto it = values.find(v.parameter);
  if (it == values.end())
    throw InputError(path, "a number or the name of a parameter", "\"" + v.parameter + "\"");
  return it->second;
}

void CheckLinks(const std::vector<LumpedLink>& links, int n, const std::string& path) {
  for (size_t l = 0; l < links.size(); ++l) {
    std::string p = path + "[" + std::to_string(l) + "]";
    const auto& link = links[l];
    if (link.i < 0 || link.i >= n)
      throw InputError(p + ".i", "a mass index in [0, " + std::to_string(n - 1) + "]",
                       std::to_string(link.i));
    if (link.j != kGround && (link.j < 0 || link.j >= n))
      throw InputError(p + ".j", "a mass index in [0, " + std::to_string(n - 1) + "] or ground",
                       std::to_string(link.j));
    if (link.j == link.i)
      throw InputError(p, "a link between two different masses (or a mass and ground)",
                       "a link from mass " + std::to_string(link.i) + " to itself");
  }
}

}  // namespace

std::map<std::string, double> EvaluateParameters(const LumpedNetwork& net,
                                                 const std::map<std::string, double>& overrides) {
  for (const auto& [name, value] : overrides) {
    const LumpedParameter* p = Find(net, name);
    if (!p) throw InputError("parameters." + name, "the name of a parameter of the model",
                             "an unknown name");
    if (!p->of.empty())
      throw InputError("parameters." + name,
                       "a plain parameter (\"" + name + "\" is derived from \"" + p->of + "\")");
  }
  std::map<std::string, double> values;
  for (size_t i = 0; i < net.parameters.size(); ++i) {
    std::set<std::string> visiting;
    values[net.parameters[i].name] = EvalOne(net, net.parameters[i], overrides, visiting,
                                             "parameters[" + std::to_string(i) + "]");
  }
  return values;
}

void LumpedNetwork::Validate(const std::string& prefix) const {
  if (masses.empty()) throw InputError(prefix + ".masses", "at least one mass", "none");
  std::set<std::string> names;
  for (size_t i = 0; i < parameters.size(); ++i)
    if (!names.insert(parameters[i].name).second)
      throw InputError(prefix + ".parameters[" + std::to_string(i) + "].name", "a unique name",
                       "\"" + parameters[i].name + "\" twice");
  auto values = EvaluateParameters(*this);
  int n = static_cast<int>(masses.size());
  for (int i = 0; i < n; ++i) {
    std::string p = prefix + ".masses[" + std::to_string(i) + "].mass";
    double m = Resolve(masses[i].mass, values, p);
    if (!(m > 0) || !std::isfinite(m))
      throw InputError(p, "a positive mass", std::to_string(m));
  }
  CheckLinks(springs, n, prefix + ".springs");
  CheckLinks(dampers, n, prefix + ".dampers");
  for (size_t l = 0; l < springs.size(); ++l)
    Resolve(springs[l].value, values, prefix + ".springs[" + std::to_string(l) + "].k");
  for (size_t l = 0; l < dampers.size(); ++l)
    Resolve(dampers[l].value, values, prefix + ".dampers[" + std::to_string(l) + "].c");
}

LumpedMatrices AssembleLumped(const LumpedNetwork& net,
                              const std::map<std::string, double>& overrides) {
  auto values = EvaluateParameters(net, overrides);
  const long n = static_cast<long>(net.masses.size());
  LumpedMatrices out;
  out.M = Eigen::MatrixXd::Zero(n, n);
  out.K = Eigen::MatrixXd::Zero(n, n);
  out.C = Eigen::MatrixXd::Zero(n, n);
  for (long i = 0; i < n; ++i) {
    out.M(i, i) = Resolve(net.masses[i].mass, values, "masses[" + std::to_string(i) + "].mass");
    out.total_mass += out.M(i, i);
  }
  auto add = [&](Eigen::MatrixXd& X, const std::vector<LumpedLink>& links, const char* what) {
    for (size_t l = 0; l < links.size(); ++l) {
      const auto& link = links[l];
      double v = Resolve(link.value, values, std::string(what) + "[" + std::to_string(l) + "]");
      X(link.i, link.i) += v;
      if (link.j != kGround) {
        X(link.j, link.j) += v;
        X(link.i, link.j) -= v;
        X(link.j, link.i) -= v;
      }
    }
  };
  add(out.K, net.springs, "springs");
  add(out.C, net.dampers, "dampers");
  return out;
}

LumpedNetwork TwoMassSystem(double m, double c) {
  LumpedNetwork net;
  net.parameters.push_back({"m", m, {}, 0.0, {}});
  net.parameters.push_back({"k", 0.0, "m", 1.0, {900.0, 700.0, -2000.0}});
  net.parameters.push_back({"c", c, {}, 0.0, {}});
  int a = net.AddMass("m1", LumpedValue::Param("m"));
  int b = net.AddMass("m2", LumpedValue::Param("m"));
  net.AddSpring(a, b, LumpedValue::Param("k"));
  net.AddDamper(a, b, LumpedValue::Param("c"));
  return net;
}

LumpedNetwork FiveDofChain(const std::vector<double>& masses, const std::vector<double>& k_chain,
                           const std::vector<double>& k_ground) {
  if (k_chain.size() + 1 != masses.size())
    throw InputError("k_chain", std::to_string(masses.size() - 1) + " chain springs",
                     std::to_string(k_chain.size()));
  if (k_ground.size() != masses.size())
    throw InputError("k_ground", std::to_string(masses.size()) + " ground springs",
                     std::to_string(k_ground.size()));
  LumpedNetwork net;
  for (size_t i = 0; i < masses.size(); ++i)
    net.AddMass("m" + std::to_string(i + 1), LumpedValue::Of(masses[i]));
  for (size_t i = 0; i < k_chain.size(); ++i)
    net.AddSpring(static_cast<int>(i), static_cast<int>(i + 1), LumpedValue::Of(k_chain[i]));
  for (size_t i = 0; i < k_ground.size(); ++i)
    net.AddSpring(static_cast<int>(i), kGround, LumpedValue::Of(k_ground[i]));
  return net;
}

LumpedNetwork ThesisBTable71() {
  return FiveDofChain({1.34, 2.61, 8.21, 5.12, 1.73}, {82.1e3, 73.5e3, 68.2e3, 73.6e3},
                      std::vector<double>(5, 98.9e3));
}

LumpedNetwork ThesisBTable22() {
  return FiveDofChain({1.727, 5.123, 8.214, 2.609, 1.339}, {75.14e3, 67.74e3, 75.47e3, 83.40e3},
                      std::vector<double>(5, 94.26e3));
}

LumpedNetwork ThesisBTable34() {
  return FiveDofChain({1.73, 5.12, 8.21, 2.61, 1.34}, {73.6e3, 68.2e3, 73.5e3, 82.1e3},
                      std::vector<double>(5, 98.9e3));
}

}  // namespace ew::structure
