// Lumped mass–spring–damper networks: point masses on one translational dof each, springs and
// dampers between two masses or from a mass to the ground. Values are numbers or named
// parameters, so a design variable (thesis A: the mass m of §2-6) and the quantities that depend
// on it (k(m) of eq. (2-14)) live in the model itself.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace ew::structure {

/// A named parameter. Plain (`of` empty): value = `value`. Derived: a Taylor polynomial in another
/// parameter p, value = Σ_i coefficients[i] · (p − center)^i / i!, which is exactly the form of
/// thesis A eq. (2-14): k = f0 + f1 (m − a) + f2/2 (m − a)².
struct LumpedParameter {
  std::string name;
  double value = 0.0;
  std::string of;                     // name of the parameter this one depends on, or empty
  double center = 0.0;                // a of eq. (2-14)
  std::vector<double> coefficients;   // f0, f1, f2, … of eq. (2-14)
};

/// A value given either as a number or by the name of a parameter.
struct LumpedValue {
  double number = 0.0;
  std::string parameter;  // empty: use `number`
  static LumpedValue Of(double x) { return {x, {}}; }
  static LumpedValue Param(std::string name) { return {0.0, std::move(name)}; }
};

/// kGround as a mass index means "the fixed frame".
inline constexpr int kGround = -1;

struct LumpedMass {
  std::string name;
  LumpedValue mass;  // kg
  /// Where the drawings (editor, mode shapes) put the mass; no physics. NaN: on a line, mass i
  /// at (i, 0).
  double draw_x = std::numeric_limits<double>::quiet_NaN();
  double draw_y = std::numeric_limits<double>::quiet_NaN();
};

/// A spring (N/m) or a damper (N·s/m) between masses i and j (j may be kGround).
struct LumpedLink {
  int i = 0;
  int j = kGround;
  LumpedValue value;
};

struct LumpedNetwork {
  std::vector<LumpedParameter> parameters;
  std::vector<LumpedMass> masses;
  std::vector<LumpedLink> springs;
  std::vector<LumpedLink> dampers;

  /// Adds a mass and returns its index.
  int AddMass(std::string name, LumpedValue m);
  void AddSpring(int i, int j, LumpedValue k) { springs.push_back({i, j, std::move(k)}); }
  void AddDamper(int i, int j, LumpedValue c) { dampers.push_back({i, j, std::move(c)}); }

  /// Throws ew::InputError (path `prefix.masses[2].mass`, …) for unknown or cyclic parameter
  /// names, link indices out of range, a link from a mass to itself, or a non-positive mass.
  void Validate(const std::string& prefix) const;
};

/// Every parameter's value with the given overrides (a sweep changes `m`; k(m) follows).
/// Throws ew::InputError for an override of an unknown or of a derived parameter.
std::map<std::string, double> EvaluateParameters(
    const LumpedNetwork& net, const std::map<std::string, double>& overrides = {});

/// M, K, C (n × n, n = number of masses). M is diagonal; a link k between i and j adds
/// k [[1, −1], [−1, 1]] on (i, j), a ground link adds k on (i, i) (thesis A eq. (3-13)).
struct LumpedMatrices {
  Eigen::MatrixXd M, K, C;
  double total_mass = 0.0;  // kg
};
LumpedMatrices AssembleLumped(const LumpedNetwork& net,
                              const std::map<std::string, double>& overrides = {});

/// Thesis A §2-6, eq. (2-9)–(2-14): two equal masses m joined by k(m) and c, force on mass 0,
/// sensor on mass 1. k(m) = f0 + f1 (m − a) + f2/2 (m − a)² with f0 = 900, f1 = 700, f2 = −2000,
/// a = 1. The damper c is a plain parameter (default 0; the modal damping is usually given per
/// mode instead, see modal/modal_state_space.h).
LumpedNetwork TwoMassSystem(double m = 0.894, double c = 0.0);

/// Five masses in a chain, a spring between neighbours and a ground spring on every mass (thesis B
/// Fig. 7.1 / Fig. 2.1 / Fig. 3.1). Masses in kg, stiffnesses in N/m; `k_chain[i]` joins masses i
/// and i+1; `k_ground[i]` ties mass i to the frame.
LumpedNetwork FiveDofChain(const std::vector<double>& masses, const std::vector<double>& k_chain,
                           const std::vector<double>& k_ground);
/// Thesis B Table 7.1, numbered as printed (m1 = 1.34 kg … m5 = 1.73 kg, k_g = 98.9 kN/m).
LumpedNetwork ThesisBTable71();
/// Thesis B Tables 2.2 / 3.1 (m1 = 1.727 kg … m5 = 1.339 kg, k_g = 94.26 kN/m).
LumpedNetwork ThesisBTable22();
/// Thesis B Table 3.4: Table 7.1's system numbered in reverse (m1 = 1.73 kg … m5 = 1.34 kg).
LumpedNetwork ThesisBTable34();

}  // namespace ew::structure
