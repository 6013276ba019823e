#include "modal/modal_json.h"

namespace ew::modal {

ModalOptions ParseModalOptions(const io::JsonReader& in) {
  in.RejectUnknownKeys({"num_modes", "method", "shift", "dense_limit", "ncv", "max_iterations",
                        "tolerance", "rigid_body_tolerance", "linear_solver"});
  ModalOptions o;
  if (auto v = in.Optional("num_modes")) o.num_modes = static_cast<int>(v->IntegerInRange(1, 10000));
  if (auto v = in.Optional("method")) {
    const std::string m = v->OneOf({"auto", "dense", "shift_invert"});
    o.method = m == "auto" ? ModalMethod::kAuto
               : m == "dense" ? ModalMethod::kDense
                              : ModalMethod::kShiftInvert;
  }
  if (auto v = in.Optional("shift")) {
    o.shift = v->Number();
    if (!(o.shift < 0)) v->Fail("a negative shift (below the rigid-body eigenvalue 0)");
  }
  if (auto v = in.Optional("dense_limit")) o.dense_limit = v->IntegerInRange(0, 1000000);
  if (auto v = in.Optional("ncv")) {
    o.ncv = static_cast<int>(v->IntegerInRange(0, 100000));
    if (o.ncv != 0 && o.ncv <= o.num_modes) v->Fail("0 (automatic) or more than num_modes");
  }
  if (auto v = in.Optional("max_iterations"))
    o.max_iterations = static_cast<int>(v->IntegerInRange(1, 1000000));
  if (auto v = in.Optional("tolerance")) o.tolerance = v->PositiveNumber();
  if (auto v = in.Optional("rigid_body_tolerance")) o.rigid_body_tolerance = v->NonNegativeNumber();
  if (auto v = in.Optional("linear_solver")) {
    const std::string m =
        v->OneOf({"auto", "supernodal_llt", "simplicial_ldlt", "cholmod_supernodal"});
    o.linear_solver = m == "auto"              ? LinearSolver::kAuto
                      : m == "supernodal_llt"  ? LinearSolver::kSupernodalLlt
                      : m == "simplicial_ldlt" ? LinearSolver::kSimplicialLdlt
                                               : LinearSolver::kCholmodSupernodal;
    if (o.linear_solver == LinearSolver::kCholmodSupernodal && !CholmodAvailable())
      v->Fail("a linear solver of this build: cholmod_supernodal is native-only (auto, "
              "supernodal_llt or simplicial_ldlt)");
  }
  return o;
}

}  // namespace ew::modal
