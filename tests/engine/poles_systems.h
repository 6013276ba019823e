// Second-order reference systems of the pole-placement tests (thesis B ch. 6): the 5-dof chain of
// Table 7.1 and a cantilever beam, each with one force input b.
#pragma once

#include "poles/pole_placement.h"
#include "structure/beam.h"

namespace ew::poles::test {

// Table 7.1 nominal row: masses, springs between neighbours, ground springs 98.9 kN/m on each
// mass; Rayleigh damping C = 1 s⁻¹ M + 1e-5 s K (the table gives none; assumed).
inline SecondOrderSystem FiveDof() {
  const double m[5] = {1.34, 2.61, 8.21, 5.12, 1.73};
  const double kc[4] = {82.1e3, 73.5e3, 68.2e3, 73.6e3};
  const double kg = 98.9e3;
  SecondOrderSystem s;
  s.M = Eigen::MatrixXd::Zero(5, 5);
  s.K = Eigen::MatrixXd::Zero(5, 5);
  for (int i = 0; i < 5; ++i) {
    s.M(i, i) = m[i];
    s.K(i, i) += kg;
  }
  for (int i = 0; i < 4; ++i) {
    s.K(i, i) += kc[i];
    s.K(i + 1, i + 1) += kc[i];
    s.K(i, i + 1) -= kc[i];
    s.K(i + 1, i) -= kc[i];
  }
  s.C = 1.0 * s.M + 1e-5 * s.K;
  s.b = Eigen::VectorXd::Zero(5);
  s.b(0) = 1.0;  // force on mass 1
  return s;
}

// Cantilever: 4 elements of 1 m, ρA = 1.4 kg/m, EJ = 27 N·m² (thesis B §4.3.1's section),
// node 0 free, node 4 clamped; C = 0.02 M + 1e-4 K (assumed); force on the free-end deflection.
inline SecondOrderSystem Beam() {
  structure::BeamModel beam;
  beam.elements.assign(4, structure::BeamElement{1.0, 1.4, 27.0});
  beam.supports.push_back({4, structure::BeamSupport::kClamped});
  const structure::AssembledModel a = structure::AssembleBeam(beam);
  SecondOrderSystem s;
  s.M = Eigen::MatrixXd(a.M);
  s.K = Eigen::MatrixXd(a.K);
  s.C = 0.02 * s.M + 1e-4 * s.K;
  s.b = Eigen::VectorXd::Zero(s.M.rows());
  s.b(0) = 1.0;
  return s;
}

}  // namespace ew::poles::test
