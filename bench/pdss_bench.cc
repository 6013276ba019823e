// PDSS fit plus full validation of the block with a hole from cached local models (issue 5):
// 4 samples (Hy = 5, 32, 59, 85 %, 4 modes by shape), mo = 3, 81 validation models with 8 modes,
// 500 frequencies in [5e3, 5e4] rad/s, ν-gaps included. The eigen-solutions are computed once
// before timing (in parallel, like the modal sweep); the mesh is 101 × 201 by default
// (EW_PDSS_BENCH_MESH=201x401 for the thesis mesh: minutes of set-up, the same timed part, since
// the models have the same size).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "io/project.h"
#include "pdss/pdss_model.h"
#include "pdss/sampling.h"
#include "pdss/validation.h"
#include "study/study.h"
#include "support/paths.h"

namespace {

using namespace ew;

struct Setup {
  Eigen::MatrixXd points, vpoints;
  std::vector<lti::StateSpace> local, truth;
};

const Setup& Data() {
  static const Setup s = [] {
    Setup x;
    io::Project p = ew::LoadProjectFile(ew_test::SourcePath("/assets/examples/block_with_hole.json"));
    io::StructuralModel model = *p.model.structure;
    auto& spec = std::get<structure::BlockWithHoleSpec>(model.spec);
    spec.nx = 101;
    spec.ny = 201;
    if (const char* m = std::getenv("EW_PDSS_BENCH_MESH"))
      std::sscanf(m, "%dx%d", &spec.nx, &spec.ny);
    x.points = Eigen::MatrixXd(4, 1);
    x.points << 5, 32, 59, 85;
    x.vpoints =
        pdss::TensorGrid(Eigen::VectorXd::Constant(1, 5), Eigen::VectorXd::Constant(1, 85), {81});
    pdss::SampleSet set = pdss::SampleStructure(model, {"Hy_percent"}, x.points);
    pdss::SampleSet vset = pdss::SampleStructure(model, {"Hy_percent"}, x.vpoints);
    if (!set.ok || !vset.ok) std::abort();
    pdss::LocalModelOptions lo;
    lo.modes = 4;
    lo.order = pdss::ModeOrder::kShape;
    x.local = pdss::LocalModels(set, lo);
    for (size_t j = 0; j < vset.samples.size(); ++j) x.truth.push_back(pdss::TrueModel(vset, j));
    std::fprintf(stderr, "pdss_bench: %d x %d mesh, eigen-solutions %.1f s (not timed)\n", spec.nx,
                 spec.ny, set.seconds + vset.seconds);
    return x;
  }();
  return s;
}

void BM_BlockFitAndValidation(benchmark::State& state) {
  const Setup& d = Data();
  pdss::PdssOptions po;
  po.max_order = 3;
  pdss::ValidationOptions vo;
  vo.w_min = 5e3;
  vo.w_max = 5e4;
  vo.frequencies = 500;
  vo.threads = static_cast<int>(state.range(0));
  double gap = 0;
  for (auto _ : state) {
    const pdss::PdssModel m = pdss::FitPdss(d.points, d.local, po);
    const pdss::ValidationResult v = pdss::ValidatePdss(m, d.vpoints, d.truth, vo);
    // DoNotOptimize on a non-const double ("+r,m") corrupts it with this GCC and Google
    // Benchmark 1.7; the const overload only reads.
    benchmark::DoNotOptimize(v.gap_inf);
    gap = v.gap_inf;
  }
  state.counters["Evg_inf_x1e6"] = gap * 1e6;  // 266 (2.66e-4, as the example study)
}
BENCHMARK(BM_BlockFitAndValidation)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BlockFitOnly(benchmark::State& state) {
  const Setup& d = Data();
  pdss::PdssOptions po;
  po.max_order = 3;
  for (auto _ : state) benchmark::DoNotOptimize(pdss::FitPdss(d.points, d.local, po).residual_norm);
}
BENCHMARK(BM_BlockFitOnly)->Unit(benchmark::kMicrosecond);

}  // namespace
