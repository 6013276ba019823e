// Controller-structure optimization of the 2-mass showcase (thesis A §5-4, issue 6): the
// integrated method of Table 5-2 (one start from ωb(0) = 1, all of m, Kp, ωc, ωb) on the PDSS
// model (mo = 3) and on the true model, and both nested line searches, with every backend of the
// build that supports the problem (Ipopt natively, NLopt SLSQP natively and in WASM). Issue 6
// asks for the integrated optimization in under 1 s natively. Each case prints its optimum and
// iteration count next to its time, so a wrong answer is visible. Built natively and to WASM.
#include <cstdio>
#include <string>

#include "cross_timing.h"
#include "cso/cso_problem.h"
#include "cso/plant_family.h"
#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

int main() {
  using namespace ew;
  const io::Project project = ew::LoadProjectFile(ew_test::SourcePath("/assets/examples/two_mass.json"));
  const io::StructuralModel& model = *project.model.structure;
  cso::PdssFamilyOptions po;
  po.samples = {0.35, 0.70, 1.05, 1.40};
  po.order = 3;
  po.local.scaling = pdss::ModeScaling::kFirstEntry;
  po.fit.underdetermined = pdss::Underdetermined::kBasic;
  po.threads = 1;
  const cso::PlantFamily pdss = cso::PdssModelFamily(model, "m", po);
  const cso::PlantFamily truth = cso::TrueModelFamily(model, "m");

  for (const std::string solver : {"Ipopt", "NLopt SLSQP"}) {
    bool available = false;
    for (const auto& s : optim::AllSolvers())
      if (s->name() == solver) available = s->available();
    if (!available) {
      std::printf("(%s is not in this build)\n", solver.c_str());
      continue;
    }
    const std::string tag = solver == "Ipopt" ? "ipopt" : "slsqp";
    cso::CsoOptions o;  // Table 5-2, integrated: 1 start, 100 iterations, ωb(0) = 1
    o.solver = solver;
    o.starts = 1;
    o.max_iterations = 100;
    o.start.omega_b = 1.0;
    for (const auto* family : {&pdss, &truth}) {
      cso::CsoResult r;
      const std::string name = "cso_integrated_" + std::string(family == &pdss ? "pdss" : "true") +
                               "_" + tag;
      ew::bench::Case(name, [&] { r = cso::OptimizeIntegrated(*family, o); }, 7, 20.0);
      std::printf("  %s\n", r.BriefReport().c_str());
    }
    // The nested line searches make 80–130 NLP solves; with Ipopt each solve pays its MUMPS
    // set-up (10–30 s per run natively), so only the SLSQP backend is timed for them.
    if (solver == "Ipopt") continue;
    for (const double lambda : {0.5, cso::kGoldenLambda}) {
      cso::CsoOptions n = o;
      n.lambda = lambda;
      n.step0 = 5.0;
      n.delta = 0.1;
      cso::CsoResult r;
      const std::string name =
          std::string("cso_nested_") + (lambda == 0.5 ? "half" : "golden") + "_pdss_" + tag;
      ew::bench::Case(name, [&] { r = cso::OptimizeNested(pdss, n); }, 5, 30.0);
      std::printf("  %s\n", r.BriefReport().c_str());
    }
  }
  return 0;
}
