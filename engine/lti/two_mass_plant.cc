#include "lti/two_mass_plant.h"

#include <cmath>

#include "core/input_error.h"

namespace ew::lti {

double TwoMassStiffness(double m) {
  constexpr double f0 = 900.0, f1 = 700.0, f2 = -2000.0, a = 1.0;
  return f0 + f1 * (m - a) + 0.5 * f2 * (m - a) * (m - a);
}

StateSpace TwoMassPlant(double m, double zeta) {
  if (!(m > 0) || !std::isfinite(m)) throw InputError("m", "a positive mass [kg]", std::to_string(m));
  if (!(zeta >= 0) || !std::isfinite(zeta))
    throw InputError("zeta_flex", "a damping ratio >= 0", std::to_string(zeta));
  const double k = TwoMassStiffness(m);
  if (!(k > 0))
    throw InputError("m", "a mass with positive stiffness k(m) of eq. (2-14)",
                     std::to_string(m) + " (k = " + std::to_string(k) + ")");
  const double w2 = std::sqrt(2.0 * k / m);
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(4, 4);
  s.A(0, 2) = 1.0;
  s.A(1, 3) = 1.0;
  s.A(3, 1) = -w2 * w2;
  s.A(3, 3) = -2.0 * zeta * w2;
  s.B = (Eigen::MatrixXd(4, 1) << 0, 0, 1.0 / (2 * m), 1.0 / (2 * m)).finished();
  s.C = (Eigen::MatrixXd(1, 4) << 1, -1, 0, 0).finished();
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

}  // namespace ew::lti
