// Frequency response of modal models: Hessenberg evaluation against a dense LU per frequency.
#include <benchmark/benchmark.h>

#include <complex>

#include "lti/frequency_response.h"

namespace {

ew::lti::StateSpace ModalModel(int modes) {
  ew::lti::StateSpace s;
  const int n = 2 * modes;
  s.A = Eigen::MatrixXd::Zero(n, n);
  s.B = Eigen::MatrixXd::Zero(n, 1);
  s.C = Eigen::MatrixXd::Zero(1, n);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  for (int k = 0; k < modes; ++k) {
    double w = 10.0 * (k + 1), z = 0.005;
    s.A(2 * k, 2 * k + 1) = 1;
    s.A(2 * k + 1, 2 * k) = -w * w;
    s.A(2 * k + 1, 2 * k + 1) = -2 * z * w;
    s.B(2 * k + 1, 0) = 1;
    s.C(0, 2 * k) = (k % 2 ? -1.0 : 1.0);
  }
  return s;
}

void BM_HessenbergResponse(benchmark::State& state) {
  auto s = ModalModel((int)state.range(0) / 2);
  for (auto _ : state) {
    ew::lti::FrequencyResponseEvaluator eval(s);
    double acc = 0;
    for (int i = 0; i < 1000; ++i) acc += std::abs(eval.Evaluate(1.0 + i)(0, 0));
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_HessenbergResponse)->Arg(8)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_DenseLuResponse(benchmark::State& state) {
  auto s = ModalModel((int)state.range(0) / 2);
  const long n = s.states();
  for (auto _ : state) {
    double acc = 0;
    for (int i = 0; i < 1000; ++i) {
      Eigen::MatrixXcd M = std::complex<double>(0, 1.0 + i) * Eigen::MatrixXcd::Identity(n, n) -
                           s.A.cast<std::complex<double>>();
      acc += std::abs((s.C.cast<std::complex<double>>() * M.partialPivLu().solve(s.B.cast<std::complex<double>>()))(0, 0));
    }
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_DenseLuResponse)->Arg(8)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

}  // namespace
