// The piezo-actuated beam of thesis B ch. 8 (issue 19) on the example's beam (16 dofs): the
// added-mass design (a 21 × 21 grid of the cosine (7.22) and the bounded local solve), the
// single-input pole assignment with the reduced observer's Riccati equation, and one second of
// the sampled closed loop (1000 steps of the 38-state map: ZOH plant, RK4 observer). Native
// Google Benchmark; the engine code has nothing platform-specific (WASM times: the lead's run).
#include <benchmark/benchmark.h>

#include "io/project.h"
#include "piezo/observer.h"
#include "piezo/piezo_beam.h"
#include "study/study.h"
#include "support/paths.h"

namespace {

using namespace ew;
constexpr double kOmega = 2 * 3.141592653589793 * 50;

piezo::PiezoBeamSpec Spec() {
  const io::Project p = LoadProjectFile(ew_test::SourcePath("/assets/examples/piezo_beam.json"));
  piezo::PiezoBeamSpec s;
  s.beam = std::get<structure::BeamModel>(p.model.structure->spec);
  return s;
}

void BM_PiezoMassDesign(benchmark::State& state) {
  const piezo::PiezoBeamSpec s = Spec();
  const Eigen::VectorXd d = piezo::ConfinedDesiredShape(s, 4);
  for (auto _ : state) {
    const piezo::MassDesignResult r = piezo::DesignAddedMasses(s, d, kOmega, {}, "bench");
    if (!r.ok) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r.cosine);
  }
}
BENCHMARK(BM_PiezoMassDesign)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_PiezoAssignAndObserver(benchmark::State& state) {
  const piezo::PiezoBeamSpec s = Spec();
  const Eigen::VectorXd d = piezo::ConfinedDesiredShape(s, 4);
  const piezo::PiezoPlant p = piezo::BuildPlant(s, piezo::DesignMasses(s, Eigen::Vector2d(0.0, 0.168)));
  for (auto _ : state) {
    const piezo::ActiveAssignment a = piezo::AssignPole(p, d, kOmega, 0.01, 0.25, 3);
    const piezo::ModalObserver o = piezo::DesignObserver(p, {});
    if (!a.ok || !o.ok) state.SkipWithError("assignment or observer failed");
    benchmark::DoNotOptimize(o.L.data());
  }
}
BENCHMARK(BM_PiezoAssignAndObserver)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_PiezoClosedLoopOneSecond(benchmark::State& state) {
  const piezo::PiezoBeamSpec s = Spec();
  const Eigen::VectorXd d = piezo::ConfinedDesiredShape(s, 4);
  const piezo::PiezoPlant p = piezo::BuildPlant(s, piezo::DesignMasses(s, Eigen::Vector2d(0.0, 0.168)));
  const piezo::ActiveAssignment a = piezo::AssignPole(p, d, kOmega, 0.01, 0.25, 3);
  const piezo::ModalObserver o = piezo::DesignObserver(p, {});
  if (!a.ok || !o.ok) {
    state.SkipWithError("assignment or observer failed");
    return;
  }
  for (auto _ : state) {
    const piezo::Simulation sim = piezo::Simulate(p, o, a.f, a.g, {}, {});
    benchmark::DoNotOptimize(sim.observer_error_rms);
  }
}
BENCHMARK(BM_PiezoClosedLoopOneSecond)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_PiezoStudy(benchmark::State& state) {
  const io::Project p = LoadProjectFile(ew_test::SourcePath("/assets/examples/piezo_beam.json"));
  for (auto _ : state) {
    const StudyResult r = RunStudy(p, *p.FindStudy("ch8"), {});
    if (r.status != StudyStatus::kOk) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r.quantities.size());
  }
}
BENCHMARK(BM_PiezoStudy)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
