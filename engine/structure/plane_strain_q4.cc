#include "structure/plane_strain_q4.h"

#include <cmath>

namespace ew::structure {

Eigen::Matrix3d PlaneStrainHooke(const ElasticMaterial& mat) {
  const double lambda = mat.E * mat.nu / ((1 + mat.nu) * (1 - 2 * mat.nu));
  const double G = mat.E / (2 * (1 + mat.nu));
  Eigen::Matrix3d H;
  H << lambda + 2 * G, lambda, 0,
       lambda, lambda + 2 * G, 0,
       0, 0, G;
  return H;
}

Q4Matrices PlaneStrainQ4(double width, double height, double thickness,
                         const ElasticMaterial& mat) {
  const double a = width / 2, b = height / 2;
  // Node positions of figure B-1 in the element frame centred on the rectangle.
  const double xs[4] = {-a, a, -a, a};
  const double ys[4] = {-b, -b, b, b};
  const Eigen::Matrix3d H = PlaneStrainHooke(mat);
  Q4Matrices out;
  out.K.setZero();
  out.M.setZero();
  const double g = 1.0 / std::sqrt(3.0);
  for (double gx : {-g, g})
    for (double gy : {-g, g}) {
      const double x = gx * a, y = gy * b;
      const double w = a * b;  // Gauss weight 1 × 1 times the Jacobian a·b
      Eigen::Matrix<double, 2, 8> N = Eigen::Matrix<double, 2, 8>::Zero();
      Eigen::Matrix<double, 3, 8> B = Eigen::Matrix<double, 3, 8>::Zero();
      for (int n = 0; n < 4; ++n) {
        // N_n = (a ± x)(b ± y) / (4ab), eq. (B-31).
        const double sx = xs[n] / a, sy = ys[n] / b;
        const double Nn = (a + sx * x) * (b + sy * y) / (4 * a * b);
        const double dNdx = sx * (b + sy * y) / (4 * a * b);
        const double dNdy = sy * (a + sx * x) / (4 * a * b);
        N(0, 2 * n) = Nn;
        N(1, 2 * n + 1) = Nn;
        B(0, 2 * n) = dNdx;
        B(1, 2 * n + 1) = dNdy;
        B(2, 2 * n) = dNdy;
        B(2, 2 * n + 1) = dNdx;
      }
      out.K += w * thickness * B.transpose() * H * B;
      out.M += w * thickness * mat.rho * N.transpose() * N;
    }
  return out;
}

}  // namespace ew::structure
