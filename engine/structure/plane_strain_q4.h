// Bilinear rectangular Q4 elements in plane strain (thesis A appendix B).
#pragma once

#include <Eigen/Dense>

namespace ew::structure {

struct ElasticMaterial {
  double E = 210e9;   // Young's modulus (Pa)
  double nu = 0.33;   // Poisson's ratio
  double rho = 7000;  // density (kg/m³)
};

/// Plane-strain Hooke matrix H (3 × 3) on (ε11, ε22, γ12), thesis A eq. (B-11) with
/// λ = Eν / ((1+ν)(1−2ν)) (eq. (B-8)) and G = E / (2(1+ν)).
Eigen::Matrix3d PlaneStrainHooke(const ElasticMaterial& mat);

/// Element matrices of a width × height rectangle of depth `thickness` (thesis A eq. (B-19),
/// (B-20), shape functions (B-31)). Local dof order (u1, v1, u2, v2, u3, v3, u4, v4) with the
/// nodes of figure B-1: 1 bottom-left, 2 bottom-right, 3 top-left, 4 top-right.
/// Both integrals are evaluated by 2 × 2 Gauss quadrature, which is exact for a rectangle.
struct Q4Matrices {
  Eigen::Matrix<double, 8, 8> K;  // N/m
  Eigen::Matrix<double, 8, 8> M;  // kg (consistent mass)
};
Q4Matrices PlaneStrainQ4(double width, double height, double thickness,
                         const ElasticMaterial& mat);

}  // namespace ew::structure
