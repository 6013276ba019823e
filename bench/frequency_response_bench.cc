// Frequency response of modal models: Hessenberg evaluation against a dense LU per frequency.
#include <benchmark/benchmark.h>

#include <complex>

#include "lti/frequency_response.h"
#include "modal_models.h"

namespace {

using ew::bench::LightlyDampedModalModel;

void BM_HessenbergResponse(benchmark::State& state) {
  auto s = LightlyDampedModalModel((int)state.range(0) / 2);
  for (auto _ : state) {
    ew::lti::FrequencyResponseEvaluator eval(s);
    double acc = 0;
    for (int i = 0; i < 1000; ++i) acc += std::abs(eval.Evaluate(1.0 + i)(0, 0));
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_HessenbergResponse)->Arg(8)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_DenseLuResponse(benchmark::State& state) {
  auto s = LightlyDampedModalModel((int)state.range(0) / 2);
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
