// Continuous-time state-space models x' = A x + B u, y = C x + D u.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace ew::lti {

struct StateSpace {
  Eigen::MatrixXd A;  // n x n
  Eigen::MatrixXd B;  // n x m
  Eigen::MatrixXd C;  // p x n
  Eigen::MatrixXd D;  // p x m

  long states() const { return A.rows(); }
  long inputs() const { return B.cols(); }
  long outputs() const { return C.rows(); }

  /// Throws ew::InputError (path = `prefix.A` etc.) unless the shapes agree and all entries are
  /// finite. A model with zero states (a static gain) is allowed; zero inputs or outputs is not.
  void Validate(const std::string& prefix) const;

  /// The SISO channel from input `in` to output `out`.
  StateSpace Channel(long out, long in) const;
};

/// Eigenvalues of A (poles of the model), sorted by increasing |λ| then by imaginary part.
/// Computed on the balanced A (Balanced below).
Eigen::VectorXcd Poles(const StateSpace& sys);
/// The same for a state matrix A (square).
Eigen::VectorXcd Poles(const Eigen::MatrixXd& A);

/// The same model in balanced coordinates: x = T x̃ with T diagonal, powers of 2, chosen so that
/// the off-diagonal row and column 1-norms of T⁻¹AT agree within a factor 2 (Parlett–Reinsch, the
/// scaling step of LAPACK's gebal); B → T⁻¹B, C → CT. The transfer function is the same to the
/// last bit (scaling by powers of 2 is exact). Structural models mix entries of ω² ~ 1e9 with
/// ones: balanced, their eigenvalues and Hamiltonian tests are accurate to rounding relative to
/// |λ| instead of to ‖A‖.
StateSpace Balanced(const StateSpace& sys);
/// The diagonal of that T for a square A (ones for n < 2).
Eigen::VectorXd BalancingScaling(const Eigen::MatrixXd& A);

/// Natural frequency |λ| and damping ratio −Re(λ)/|λ| of a pole (ζ = 1 for λ = 0 by convention,
/// because a pole at the origin does not ring).
struct PoleInfo {
  std::complex<double> pole;
  double natural_frequency;
  double damping;
};
std::vector<PoleInfo> DescribePoles(const Eigen::VectorXcd& poles);

}  // namespace ew::lti
