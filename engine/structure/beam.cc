#include "structure/beam.h"

#include <cmath>

#include "core/input_error.h"

namespace ew::structure {

Eigen::Matrix4d BeamElementMass(const BeamElement& e) {
  const double l = e.length;
  Eigen::Matrix4d m;
  m << 156, 22 * l, 54, -13 * l,
       22 * l, 4 * l * l, 13 * l, -3 * l * l,
       54, 13 * l, 156, -22 * l,
       -13 * l, -3 * l * l, -22 * l, 4 * l * l;
  return e.rhoA * l / 420.0 * m;
}

Eigen::Matrix4d BeamElementStiffness(const BeamElement& e) {
  const double l = e.length;
  Eigen::Matrix4d k;
  k << 12, 6 * l, -12, 6 * l,
       6 * l, 4 * l * l, -6 * l, 2 * l * l,
       -12, -6 * l, 12, -6 * l,
       6 * l, 2 * l * l, -6 * l, 4 * l * l;
  return e.EJ / (l * l * l) * k;
}

void BeamModel::Validate(const std::string& prefix) const {
  if (elements.empty()) throw InputError(prefix + ".elements", "at least one element", "none");
  for (size_t i = 0; i < elements.size(); ++i) {
    std::string p = prefix + ".elements[" + std::to_string(i) + "]";
    const auto& e = elements[i];
    auto positive = [&](double x, const char* name) {
      if (!(x > 0) || !std::isfinite(x))
        throw InputError(p + "." + name, "a positive number", std::to_string(x));
    };
    positive(e.length, "length");
    positive(e.rhoA, "rhoA");
    positive(e.EJ, "EJ");
  }
  auto check_node = [&](int node, const std::string& p) {
    if (node < 0 || node >= nodes())
      throw InputError(p + ".node", "a node index in [0, " + std::to_string(nodes() - 1) + "]",
                       std::to_string(node));
  };
  auto non_negative = [](double x, const std::string& p) {
    if (!(x >= 0) || !std::isfinite(x))
      throw InputError(p, "a non-negative number", std::to_string(x));
  };
  for (size_t i = 0; i < supports.size(); ++i)
    check_node(supports[i].node, prefix + ".supports[" + std::to_string(i) + "]");
  for (size_t i = 0; i < masses.size(); ++i) {
    std::string p = prefix + ".masses[" + std::to_string(i) + "]";
    check_node(masses[i].node, p);
    non_negative(masses[i].mass, p + ".mass");
    non_negative(masses[i].rotational_inertia, p + ".rotational_inertia");
  }
  for (size_t i = 0; i < springs.size(); ++i) {
    std::string p = prefix + ".springs[" + std::to_string(i) + "]";
    check_node(springs[i].node, p);
    non_negative(springs[i].translational, p + ".translational");
    non_negative(springs[i].rotational, p + ".rotational");
  }
}

AssembledModel AssembleBeam(const BeamModel& beam) {
  beam.Validate("beam");
  const long n_full = 2L * beam.nodes();
  Triplets K, M;
  double mass = 0.0;
  for (size_t e = 0; e < beam.elements.size(); ++e) {
    Eigen::Matrix4d ke = BeamElementStiffness(beam.elements[e]);
    Eigen::Matrix4d me = BeamElementMass(beam.elements[e]);
    const int base = 2 * static_cast<int>(e);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        K.emplace_back(base + r, base + c, ke(r, c));
        M.emplace_back(base + r, base + c, me(r, c));
      }
    mass += beam.elements[e].rhoA * beam.elements[e].length;
  }
  for (const auto& m : beam.masses) {
    M.emplace_back(2 * m.node, 2 * m.node, m.mass);
    M.emplace_back(2 * m.node + 1, 2 * m.node + 1, m.rotational_inertia);
    mass += m.mass;
  }
  for (const auto& s : beam.springs) {
    K.emplace_back(2 * s.node, 2 * s.node, s.translational);
    K.emplace_back(2 * s.node + 1, 2 * s.node + 1, s.rotational);
  }
  std::vector<bool> fixed(n_full, false);
  for (const auto& s : beam.supports) {
    if (s.kind != BeamSupport::kFree) fixed[2 * s.node] = true;
    if (s.kind == BeamSupport::kClamped) fixed[2 * s.node + 1] = true;
  }
  return EliminateDofs(n_full, K, M, fixed, mass);
}

BeamElementBasis BeamElementMatrices(const BeamModel& beam) {
  BeamElementBasis out;
  const AssembledModel whole = AssembleBeam(beam);  // validates; gives the free numbering
  const long n = whole.size();
  for (size_t e = 0; e < beam.elements.size(); ++e) {
    BeamElement unit = beam.elements[e];
    unit.rhoA = 1.0;
    unit.EJ = 1.0;
    const Eigen::Matrix4d me = BeamElementMass(unit), ke = BeamElementStiffness(unit);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = Eigen::MatrixXd::Zero(n, n);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        const long fr = whole.FreeIndex(2 * static_cast<long>(e) + r);
        const long fc = whole.FreeIndex(2 * static_cast<long>(e) + c);
        if (fr < 0 || fc < 0) continue;
        M(fr, fc) += me(r, c);
        K(fr, fc) += ke(r, c);
      }
    out.M.push_back(std::move(M));
    out.K.push_back(std::move(K));
  }
  return out;
}

BeamModel ThesisBCantilever(double element_length) {
  BeamModel beam;
  beam.elements.assign(3, BeamElement{element_length, 1.4, 27.0});
  beam.supports.push_back({3, BeamSupport::kClamped});
  return beam;
}

}  // namespace ew::structure
