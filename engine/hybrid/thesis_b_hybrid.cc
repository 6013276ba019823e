#include "hybrid/thesis_b_hybrid.h"

#include <string>
#include <vector>

#include "assign/assignment_spec.h"

namespace ew::hybrid {
namespace {

using assign::SystemBuilder;
using Bounds = std::pair<double, double>;

// A chain of masses with springs between neighbours and a ground spring on every mass; the
// masses and ground springs are the modifiable parameters (masses first).
HybridSpec Chain(const std::vector<double>& m, const std::vector<double>& k, double kg,
                 Bounds dm, Bounds dkg) {
  const int n = static_cast<int>(m.size());
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back("m" + std::to_string(i + 1));
  SystemBuilder b(Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n), names);
  for (int i = 0; i < n; ++i) b.AddMass("m" + std::to_string(i + 1), i, m[i], dm);
  for (int i = 0; i + 1 < n; ++i)
    b.AddSpring("k" + std::to_string(i + 1) + std::to_string(i + 2), i, i + 1, k[i], std::nullopt);
  for (int i = 0; i < n; ++i) b.AddSpring("kg" + std::to_string(i + 1), i, SystemBuilder::kGround, kg, dkg);
  const assign::AssignmentSpec a = b.Build();
  HybridSpec s;
  s.M = a.M;
  s.K = a.K;
  s.dof_names = a.dof_names;
  s.parameters = a.parameters;
  return s;
}

Eigen::VectorXd Table74(const double (&v)[10]) {
  Eigen::VectorXd x(10);
  for (int r = 0; r < 10; ++r) x(r) = r < 5 ? v[r] : v[r] * 1e3;
  return x;
}

}  // namespace

HybridSpec FiveDof() {
  HybridSpec s = Chain({1.34, 2.61, 8.21, 5.12, 1.73}, {82.1e3, 73.5e3, 68.2e3, 73.6e3}, 98.9e3,
                       {0, 2}, {0, 483e3});
  Eigen::VectorXd u1(5), u2(5);
  u1 << 0.05, 0.00, 0.20, -0.55, 1.00;
  u2 << 1.00, 0.80, -0.10, 0.01, 0.00;
  s.targets = {{"mode 1", 39.0, u1}, {"mode 2", 55.0, u2}};
  s.actuators = {0, 1};
  return s;
}

Eigen::VectorXd FiveDofTable74Dsm() {
  return Table74({0.878, 0.000, 0.808, 1.495, 1.816, 149.69, 153.20, 0.000, 11.94, 0.000});
}
Eigen::VectorXd FiveDofTable74Alg1Guess1() {
  return Table74({1.857, 1.852, 0.045, 1.767, 1.908, 28.948, 22.485, 69.105, 14.094, 5.421});
}
Eigen::VectorXd FiveDofTable74Alg1Guess2() {
  return Table74({2.000, 1.999, 0.239, 1.999, 1.998, 44.360, 150.636, 80.905, 28.096, 10.861});
}
Eigen::VectorXd FiveDofTable74Alg2() {
  return Table74({0.000, 0.965, 0.000, 2.000, 1.927, 47.103, 258.234, 113.385, 22.897, 4.355});
}

HybridSpec ThirtyDof(int nb) {
  std::vector<double> m = {1.34, 2.61, 8.21, 5.12, 1.73, 3, 1, 4, 1, 5, 9, 2, 6, 5, 3,
                           5,    8,    9,    7,    9,    3, 2, 3, 8, 6, 6, 2, 6, 4, 3};
  std::vector<double> k = {82.1, 73.5, 68.2, 73.6, 20, 70, 10, 80, 20, 80, 10, 80, 20, 80, 40,
                           50,   90,   100,  40,   50, 20, 30, 50, 30, 60, 100, 20, 80, 70};
  for (double& v : k) v *= 1e3;
  HybridSpec s = Chain(m, k, 98.9e3, {0, 2}, {0, 4.83e5});
  const double u[30] = {-0.7867, 0.9238,  -0.9907, 0.5498,  0.6346,  0.7374,  -0.8311, -0.2004,
                        -0.4803, 0.6001,  -0.1372, 0.8213,  -0.6363, -0.4724, -0.7089, -0.7279,
                        0.7386,  0.1594,  0.0997,  -0.7101, 0.7061,  0.2441,  -0.2981, 0.0265,
                        -0.1964, -0.8481, -0.5202, -0.7534, -0.6322, -0.5201};
  s.targets = {{"mode 1", 39.0, Eigen::Map<const Eigen::VectorXd>(u, 30)}};
  for (int a = 0; a < nb; ++a) s.actuators.push_back(a);
  return s;
}

}  // namespace ew::hybrid
