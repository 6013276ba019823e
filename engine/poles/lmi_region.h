// LMI regions of the complex plane (thesis B §6.2.1, eq. (6.9); Chilali and Gahinet 1996):
//   D = { z : f_D(z) = R + z S + z̄ Sᵀ ≺ 0 },  R symmetric m × m, S m × m,
// and intersections of them (block-diagonal stacking of the (R, S) pairs). Each elementary region
// also knows how to turn λ_max(f_D(z)) into a margin to its boundary: for the named regions the
// margin is the exact Euclidean distance of z to the boundary (positive inside, negative outside);
// for a region given as a raw (R, S) pair it is −λ_max(f_D(z)) / (2‖S‖₂), which is that distance
// for half-planes, sectors and strips written with a unit-norm S.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace ew::poles {

struct LmiRegion {
  std::string name;       // "half_plane", "sector", "disk", "strip" or "custom"
  std::string describe;   // human-readable, e.g. "Re(z) < -1000"
  Eigen::MatrixXd R, S;   // m × m
  double margin_scale = 0.5;  // margin = −λ_max(f_D(z)) · margin_scale

  int size() const { return static_cast<int>(R.rows()); }
  /// f_D(z) = R + z S + z̄ Sᵀ (Hermitian).
  Eigen::MatrixXcd Evaluate(std::complex<double> z) const;
  /// Signed distance-like margin of z to the boundary (positive inside).
  double Margin(std::complex<double> z) const;

  /// Re(z) < −alpha  (R = 2α, S = 1).
  static LmiRegion HalfPlane(double alpha);
  /// Damping ratio of z at least zeta_min: the conic sector with apex at 0 around the negative
  /// real axis of half-aperture φ = acos(ζ_min) (thesis B eq. (6.24) with ϑ = 2φ).
  static LmiRegion Sector(double zeta_min);
  /// |z − center| < radius (center real).
  static LmiRegion Disk(double center, double radius);
  /// |Im(z)| < omega.
  static LmiRegion Strip(double omega);
  /// A raw pair; throws ew::InputError naming `prefix` if R is not symmetric or sizes differ.
  static LmiRegion Custom(const Eigen::MatrixXd& R, const Eigen::MatrixXd& S,
                          const std::string& prefix);
};

/// The intersection of elementary regions (all must hold).
struct RegionSpec {
  std::vector<LmiRegion> parts;
  /// min over the parts of LmiRegion::Margin (+inf for no parts).
  double Margin(std::complex<double> z) const;
  bool Contains(std::complex<double> z) const { return Margin(z) > 0.0; }
  std::string Describe() const;
};

}  // namespace ew::poles
