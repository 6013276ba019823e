// Issue 17 (thesis B §5.2, §6.3): median time of the linearized ERLS model of the four-bar of
// Table 6.1 (closure, S and its derivative, mesh, assembly, M, C, K with gravity) and of that
// plus its modal analysis (undamped modes of (K, M) and the 32 poles of the first-order form).
// Built natively and to WASM; make bench prints both medians and their ratio.
#include <cstdio>

#include "cross_timing.h"
#include "mechanism/mechanism.h"
#include "modal/modal_analysis.h"

int main() {
  using namespace ew::mechanism;
  const MechanismSpec spec = FourBarTable61();
  LinearizedMechanism lin;
  ew::bench::Case("mechanism_fourbar_linearize", [&] { lin = Linearize(spec); }, 51, 10.0);
  Eigen::VectorXcd poles;
  ew::modal::ModalResult modes;
  ew::bench::Case("mechanism_fourbar_linearize_modal", [&] {
    lin = Linearize(spec);
    ew::modal::ModalOptions o;
    o.num_modes = 16;
    modes = ew::modal::ComputeModes(lin.K, lin.M, o);
    poles = lin.Poles();
  }, 51, 10.0);
  std::printf("  fourbar: %ld dofs, closure residual %.2g m, first elastic pole %.4g%+.4gi, rigid-body pole %+.4g\n",
              lin.size(), lin.closure_residual, poles(2).real(), poles(2).imag(), poles(0).real());
  MechanismSpec fine = spec;
  for (auto& l : fine.links) l.elements *= 8;
  ew::bench::Case("mechanism_fourbar_40_elements_linearize_modal", [&] {
    lin = Linearize(fine);
    ew::modal::ModalOptions o;
    o.num_modes = 16;
    modes = ew::modal::ComputeModes(lin.K, lin.M, o);
    poles = lin.Poles();
  }, 11, 20.0);
  std::printf("  fourbar 40 elements: %ld dofs\n", lin.size());
  return 0;
}
