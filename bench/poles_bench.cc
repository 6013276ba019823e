// Pole placement (issue 18): the synthesis of engine/poles on the two example systems: the
// receptances, the real form of T (6.5), its SVD, the reduced system (6.12)-(6.15) and the SDP
// (6.17)-(6.18) by CSDP, then the checks. Reported as the median of the repetitions (native),
// with the SDP size (variables, block sizes) and CSDP iterations as counters. The four-bar of
// §6.3 (N = 16, 22 assigned, 10 free) is to be added once its model exists (issue 17).
#include <benchmark/benchmark.h>

#include "poles/pole_placement.h"
#include "structure/beam.h"

namespace {

using namespace ew::poles;
using Complex = std::complex<double>;

SecondOrderSystem FiveDof() {
  const double m[5] = {1.34, 2.61, 8.21, 5.12, 1.73};
  const double kc[4] = {82.1e3, 73.5e3, 68.2e3, 73.6e3};
  SecondOrderSystem s;
  s.M = Eigen::MatrixXd::Zero(5, 5);
  s.K = Eigen::MatrixXd::Zero(5, 5);
  for (int i = 0; i < 5; ++i) s.M(i, i) = m[i], s.K(i, i) += 98.9e3;
  for (int i = 0; i < 4; ++i) {
    s.K(i, i) += kc[i], s.K(i + 1, i + 1) += kc[i];
    s.K(i, i + 1) -= kc[i], s.K(i + 1, i) -= kc[i];
  }
  s.C = 1.0 * s.M + 1e-5 * s.K;
  s.b = Eigen::VectorXd::Unit(5, 0);
  return s;
}

SecondOrderSystem Beam() {
  ew::structure::BeamModel beam;
  beam.elements.assign(4, ew::structure::BeamElement{1.0, 1.4, 27.0});
  beam.supports.push_back({4, ew::structure::BeamSupport::kClamped});
  const auto a = ew::structure::AssembleBeam(beam);
  SecondOrderSystem s;
  s.M = Eigen::MatrixXd(a.M);
  s.K = Eigen::MatrixXd(a.K);
  s.C = 0.02 * s.M + 1e-4 * s.K;
  s.b = Eigen::VectorXd::Unit(s.M.rows(), 0);
  return s;
}

void Run(benchmark::State& state, const SecondOrderSystem& s, const CVec& t, const RegionSpec& region) {
  PlacementResult r;
  for (auto _ : state) {
    r = PlacePoles(s, t, region);
    benchmark::DoNotOptimize(r.f.data());
  }
  if (!r.ok) state.SkipWithError(r.message.c_str());
  state.counters["sdp_variables"] = r.sdp_variables;
  state.counters["sdp_iterations"] = r.sdp_iterations;
  int rows = 0;
  for (int b : r.sdp_blocks) rows += b;
  state.counters["sdp_block_rows"] = rows;
  state.counters["residual_max"] = r.assigned_residual_max;
}

void BM_PolePlacement5Dof(benchmark::State& state) {
  CVec t(6);
  t << Complex(-15, 150), Complex(-15, -150), Complex(-30, 230), Complex(-30, -230), Complex(-40, 300),
      Complex(-40, -300);
  Run(state, FiveDof(), t, RegionSpec{{LmiRegion::Sector(0.05), LmiRegion::HalfPlane(10.0)}});
}
BENCHMARK(BM_PolePlacement5Dof)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_PolePlacementBeam(benchmark::State& state) {
  CVec t(4);
  t << Complex(-0.2, 1.2), Complex(-0.2, -1.2), Complex(-1.0, 6.0), Complex(-1.0, -6.0);
  Run(state, Beam(), t, RegionSpec{{LmiRegion::Sector(0.05), LmiRegion::HalfPlane(0.5)}});
}
BENCHMARK(BM_PolePlacementBeam)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
