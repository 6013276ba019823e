#include "lti/loop.h"

#include <cmath>

#include "core/input_error.h"
#include "lti/interconnect.h"

namespace ew::lti {

OneDofLoop MakeOneDofLoop(const StateSpace& G, const StateSpace& C) {
  G.Validate("G");
  C.Validate("C");
  for (auto [s, name] : {std::pair{&G, "G"}, std::pair{&C, "C"}})
    if (s->inputs() != 1 || s->outputs() != 1)
      throw InputError(name, "a SISO model",
                       "a " + std::to_string(s->outputs()) + "x" + std::to_string(s->inputs()) +
                           " model");
  OneDofLoop lp;
  lp.L = Series(C, G);
  const StateSpace one = StaticGain(Eigen::MatrixXd::Identity(1, 1));
  lp.S = Feedback(one, lp.L);  // e = r − L e
  lp.T = Feedback(lp.L);
  lp.SG = Feedback(G, C);
  lp.closed_loop_poles = Poles(lp.T);
  lp.closed_loop_stable = true;
  for (long i = 0; i < lp.closed_loop_poles.size(); ++i)
    if (!(lp.closed_loop_poles[i].real() < -1e-12 * std::max(1.0, std::abs(lp.closed_loop_poles[i]))))
      lp.closed_loop_stable = false;
  return lp;
}

}  // namespace ew::lti
