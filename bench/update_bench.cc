// Model updating (issue 17): 30 updating parameters (15 masses, 15 springs of a 15-dof lumped
// chain, each perturbed by up to ±10 %), 7 measured modes with 1 % shape and 0.2 % frequency
// noise, bounds ±12 % and the total-mass constraint (5.18): the equations (5.20), the target
// (5.23) and the constrained least squares (5.24) by the active-set QP, then the modal
// comparison before and after. Reported as the median of the repetitions (native; the engine
// has no WASM-specific code here).
#include <benchmark/benchmark.h>

#include <random>

#include "update/model_updating.h"

namespace {

using namespace ew::update;
using Eigen::MatrixXd;
using Eigen::VectorXd;

UpdatingProblem ThirtyParameters() {
  const int n = 15;
  UpdatingProblem p;
  p.M0 = MatrixXd::Zero(n, n);
  p.K0 = MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    UpdatingParameter q;
    q.name = "m" + std::to_string(i + 1);
    q.nominal = q.reference = 1.0 + 0.05 * i;
    q.dM = MatrixXd::Zero(n, n);
    q.dM(i, i) = 1;
    q.dmass = 1;
    q.lower = 0.88 * q.nominal, q.upper = 1.12 * q.nominal;
    p.parameters.push_back(q);
    p.M0 += q.nominal * q.dM;
    p.total_mass.nominal += q.nominal;
  }
  for (int i = 0; i < n; ++i) {
    UpdatingParameter q;
    q.name = "k" + std::to_string(i + 1);
    q.nominal = q.reference = 1e5 * (1.0 + 0.03 * ((5 * i) % 7));
    q.dK = MatrixXd::Zero(n, n);
    q.dK(i, i) += 1;
    if (i > 0) q.dK(i - 1, i - 1) += 1, q.dK(i - 1, i) -= 1, q.dK(i, i - 1) -= 1;
    q.lower = 0.88 * q.nominal, q.upper = 1.12 * q.nominal;
    p.parameters.push_back(q);
    p.K0 += q.nominal * q.dK;
  }
  p.total_mass.enabled = true;
  p.total_mass.lower = 0.99 * p.total_mass.nominal;
  p.total_mass.upper = 1.01 * p.total_mass.nominal;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  VectorXd chi(30);
  for (int j = 0; j < 30; ++j) chi[j] = u(rng);
  p.modes = SyntheticModes(p, chi, 7, 0.01, 0.002, 1);
  p.lambda = 0.1;
  return p;
}

void BM_Updating30Parameters7Modes(benchmark::State& state) {
  const UpdatingProblem p = ThirtyParameters();
  for (auto _ : state) {
    UpdatingResult r = SolveUpdating(p);
    if (!r.ok) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r.chi.data());
  }
}
BENCHMARK(BM_Updating30Parameters7Modes)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly(true);

}  // namespace
