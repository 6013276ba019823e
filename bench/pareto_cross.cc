// Pareto front of the block with a hole (thesis A §6-5, figure 6-6, issue 6): the nested
// optimization of x_c = {Kp, ωc} at each of the 81 hole heights Hy = 5, 6, …, 85 % on the PDSS
// model (mo = 3, 4 modes ordered by shape, samples Hy = 5, 32, 59, 85 % of the full 201 × 401
// mesh) with the settings of §6-5 (λ = 0.5, δ = 1 rad/s, ωb(0) = 600 rad/s, s(0) = 200 rad/s) and
// the bounds of eq. (6-2), points on 2 threads. Issue 6 asks for under 60 s natively and within 3×
// of that in the browser. The local models are solved once before the timing (the front is what
// is timed); the program prints the optimum, evaluations per second and a few front points so a
// wrong answer is visible. Built natively and to WASM.
//
//   pareto_cross [--mesh NX NY] [--values FROM TO STEP] [--reps N] [--print] [--integrated] [--starts N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "cross_timing.h"
#include "cso/pareto.h"
#include "cso/plant_family.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

int Run(int argc, char** argv);

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pareto_cross: %s\n", e.what());
    return 1;
  }
}

int Run(int argc, char** argv) {
  using namespace ew;
  int nx = 201, ny = 401, reps = 3;
  double from = 5, to = 85, step = 1;
  bool print = false, integrated = false;
  int starts = 1, threads = 2;
  std::string file = ew_test::SourcePath("/assets/examples/block_with_hole.json");
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--mesh") && i + 2 < argc) {
      nx = std::atoi(argv[++i]);
      ny = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--values") && i + 3 < argc) {
      from = std::atof(argv[++i]);
      to = std::atof(argv[++i]);
      step = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) {
      reps = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--starts") && i + 1 < argc) {
      starts = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--project") && i + 1 < argc) {
      file = argv[++i];
    } else if (!std::strcmp(argv[i], "--print")) {
      print = true;
    } else if (!std::strcmp(argv[i], "--integrated")) {
      integrated = true;
    } else {
      std::fprintf(stderr, "usage: %s [--mesh NX NY] [--values FROM TO STEP] [--reps N] [--print] [--integrated] [--starts N] [--threads N] [--project FILE]\n", argv[0]);
      return 2;
    }
  }
  const io::Project project = ew::LoadProjectFile(file);
  io::StructuralModel model = *project.model.structure;
  auto& spec = std::get<structure::BlockWithHoleSpec>(model.spec);
  spec.nx = nx;
  spec.ny = ny;

  cso::PdssFamilyOptions po;
  po.samples = {5, 32, 59, 85};
  po.order = 3;
  po.local.modes = 4;
  po.local.order = pdss::ModeOrder::kShape;
  po.local.scaling = pdss::ModeScaling::kMass;
  po.fit.underdetermined = pdss::Underdetermined::kMinimumNormScaled;
  po.threads = 2;
  const double t0 = bench::Now();
  const cso::PlantFamily pdss = cso::PdssModelFamily(model, "Hy_percent", po);
  std::printf("PDSS model from 4 samples of the %d x %d mesh: %.2f s\n", nx, ny, bench::Now() - t0);

  cso::ParetoOptions o;
  for (double v = from; v <= to + 1e-9; v += step) o.values.push_back(v);
  o.cso.p = {5, 85};  // eq. (6-2)
  o.cso.kp = {1e8, 1e10};
  o.cso.omega_c = {2e3, 5e3};
  o.cso.omega_b = {5e2, 5e3};
  o.cso.start = {5, 1e9, 3e3, 600};
  o.cso.step0 = 200;
  o.cso.delta = 1;
  o.cso.lambda = 0.5;
  o.cso.w_min = 10;
  o.cso.w_max = 1e6;
  o.cso.solver = "NLopt SLSQP";
  o.cso.max_iterations = 100;
  o.cso.starts = starts;
  o.nested = !integrated;
  o.threads = threads;
  cso::ParetoFront f;
  const std::string name = std::string("pareto_block_") + (integrated ? "integrated" : "nested") +
                           "_" + std::to_string(o.values.size()) + "_points";
  bench::Case(name, [&] { f = cso::ComputeParetoFront(pdss, o); }, reps, 600.0);
  std::printf("  %s: %s; %d iterations, %d evaluations, %.0f evaluations/s\n", cso::ToString(f.status),
              f.message.c_str(), f.iterations, f.evaluations, f.evaluations / f.wall_seconds);
  if (f.best >= 0) {
    const cso::ParetoPoint& b = f.points[f.best];
    std::printf("  optimum: Hy %.4g %%, m %.1f kg, wb %.1f rad/s, wc %.1f rad/s, Kp %.4g, PM %.1f deg, GM %.1f dB\n",
                b.p, b.mass, b.result.x.omega_b, b.result.x.omega_c, b.result.x.kp, b.result.check.pm_deg,
                b.result.check.gm_db);
  }
  for (const auto& s : cso::ModeSwitches(pdss, o.values))
    std::printf("  mode switch (PDSS slots %d, %d) between Hy %.4g and %.4g %%\n", s.slot_a + 1,
                s.slot_b + 1, s.p_before, s.p_after);
  for (size_t k = 0; k < f.points.size(); ++k) {
    const cso::ParetoPoint& pt = f.points[k];
    if (!print && k % 10 != 0 && (long)k != f.best) continue;
    std::printf("  Hy %6.2f  m %6.1f  %s  wb %8.2f  wc %8.1f  Kp %.4g  it %d  %s\n", pt.p, pt.mass,
                cso::ToString(pt.result.status), pt.result.x.omega_b, pt.result.x.omega_c, pt.result.x.kp,
                pt.result.iterations, pt.ok() ? "" : pt.result.message.c_str());
  }
  return 0;
}
