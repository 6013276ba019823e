#include "poles/lmi_region.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/input_error.h"

namespace ew::poles {

Eigen::MatrixXcd LmiRegion::Evaluate(std::complex<double> z) const {
  Eigen::MatrixXcd f = R.cast<std::complex<double>>();
  f += z * S.cast<std::complex<double>>() + std::conj(z) * S.transpose().cast<std::complex<double>>();
  return f;
}

double LmiRegion::Margin(std::complex<double> z) const {
  const Eigen::MatrixXcd f = Evaluate(z);
  // Hermitian: take the Hermitian part to remove rounding asymmetry.
  const Eigen::MatrixXcd h = 0.5 * (f + f.adjoint());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(h, Eigen::EigenvaluesOnly);
  return -eig.eigenvalues().maxCoeff() * margin_scale;
}

static std::string Num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

LmiRegion LmiRegion::HalfPlane(double alpha) {
  LmiRegion r;
  r.name = "half_plane";
  r.describe = "Re(z) < " + Num(-alpha);
  r.R = Eigen::MatrixXd::Constant(1, 1, 2.0 * alpha);
  r.S = Eigen::MatrixXd::Ones(1, 1);
  r.margin_scale = 0.5;  // λ = 2(α + Re z)
  return r;
}

LmiRegion LmiRegion::Sector(double zeta_min) {
  const double phi = std::acos(zeta_min);
  LmiRegion r;
  r.name = "sector";
  r.describe = "damping ratio > " + Num(zeta_min) + " (half-aperture " + Num(phi) + " rad)";
  r.R = Eigen::MatrixXd::Zero(2, 2);
  r.S.resize(2, 2);
  r.S << std::sin(phi), -std::cos(phi), std::cos(phi), std::sin(phi);
  r.margin_scale = 0.5;  // λ_max = 2(x sin φ + |y| cos φ), the distance to the line times 2
  return r;
}

LmiRegion LmiRegion::Disk(double center, double radius) {
  LmiRegion r;
  r.name = "disk";
  r.describe = "|z - " + Num(center) + "| < " + Num(radius);
  r.R.resize(2, 2);
  r.R << -radius, -center, -center, -radius;
  r.S.resize(2, 2);
  r.S << 0.0, 1.0, 0.0, 0.0;
  r.margin_scale = 1.0;  // λ_max = |z − c| − r
  return r;
}

LmiRegion LmiRegion::Strip(double omega) {
  LmiRegion r;
  r.name = "strip";
  r.describe = "|Im(z)| < " + Num(omega);
  r.R = -2.0 * omega * Eigen::MatrixXd::Identity(2, 2);
  r.S.resize(2, 2);
  r.S << 0.0, 1.0, -1.0, 0.0;
  r.margin_scale = 0.5;  // λ_max = 2(|Im z| − ω)
  return r;
}

LmiRegion LmiRegion::Custom(const Eigen::MatrixXd& R, const Eigen::MatrixXd& S,
                            const std::string& prefix) {
  if (R.rows() == 0 || R.rows() != R.cols())
    throw InputError(prefix + ".R", "expected a non-empty square matrix, got " +
                     std::to_string(R.rows()) + " x " + std::to_string(R.cols()));
  if (S.rows() != R.rows() || S.cols() != R.cols())
    throw InputError(prefix + ".S", "expected " + std::to_string(R.rows()) + " x " +
                     std::to_string(R.rows()) + " like R, got " + std::to_string(S.rows()) +
                     " x " + std::to_string(S.cols()));
  if (!R.allFinite() || !S.allFinite())
    throw InputError(prefix, "expected finite entries in R and S");
  if ((R - R.transpose()).norm() > 1e-12 * (1.0 + R.norm()))
    throw InputError(prefix + ".R", "expected a symmetric matrix");
  const double s_norm = Eigen::JacobiSVD<Eigen::MatrixXd>(S).singularValues()(0);
  if (!(s_norm > 0.0)) throw InputError(prefix + ".S", "expected a nonzero matrix");
  LmiRegion r;
  r.name = "custom";
  r.describe = "R + zS + conj(z)S^T < 0 (" + std::to_string(R.rows()) + " x " +
               std::to_string(R.rows()) + ")";
  r.R = R;
  r.S = S;
  r.margin_scale = 0.5 / s_norm;
  return r;
}

double RegionSpec::Margin(std::complex<double> z) const {
  double m = std::numeric_limits<double>::infinity();
  for (const LmiRegion& p : parts) m = std::min(m, p.Margin(z));
  return m;
}

std::string RegionSpec::Describe() const {
  std::string out;
  for (const LmiRegion& p : parts) out += (out.empty() ? "" : " and ") + p.describe;
  return out.empty() ? "the whole plane" : out;
}

}  // namespace ew::poles
