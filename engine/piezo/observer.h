// Reduced modal Kalman observer and the sampled closed loop of the piezo beam (thesis B §8.5, §8.7).
//
// Reduction (8.9)–(8.11). Rayleigh damping is proportional, so the undamped mass-normalized modes
// Φ_R (the r lowest) decouple (8.5): η̈ + diag(2ζω) η̇ + diag(ω²) η = Φ_Rᵀ b u − Φ_Rᵀ M S ẍ, with
// 2ζ_iω_i = α + βω_i². The real modal state z_R = {η̇; η} is a similarity of the thesis's 2 × 2
// blocks [σ ν; −ν σ] per mode (same subspace); χ̂ = {Φ_R η̂̇; Φ_R η̂} is (8.13) with ẑ_N = 0.
// Observer (8.12): ż = A_R z + B_R u + E_R ẍ + L (y − C_R z); the slip-table acceleration ẍ is
// measured (B&K 4508 in §8.7) and fed to the observer. Outputs y = {ε (8.7), ż_node}.
//
// Kalman gain (§8.5): the noise covariances are not printed. Process noise enters every modal
// state with intensity W = q² diag(I_r, Ω_r⁻²) (equal shares of modal energy: with noise on the
// accelerations only, G = [I_r; 0], mode 1 splits into a pole at −0.05 rad/s and one at −2e5
// rad/s, far outside RK4's stability at 1 ms, |λh| < 2.78); the sensors are sampled every h with
// standard deviations σ_ε, σ_v, i.e. intensities R = h diag(σ_ε², σ_v²). Stationary filter Riccati
// equation A P + P Aᵀ + G Q Gᵀ − P Cᵀ R⁻¹ C P = 0, L = P Cᵀ R⁻¹, solved by Newton–Kleinman from
// L_0 = 0 (A_R is stable: Rayleigh damping), each step one Lyapunov equation by Kronecker products
// (2r ≤ 40 states). engine/lti has no Riccati solver (checked: hinf_norm uses Hamiltonian
// eigenvalues only), so the solver lives here.
//
// Sampled loop (§8.7): sample time h = 1 ms; the plant (full model, 2N states) is integrated
// exactly between samples with u and ẍ held (zero-order hold, lti::DiscretizeZoh); the observer by
// one classical RK4 step per sample with u, ẍ and y held. Both are linear, so the loop is one
// linear map per sample whose eigenvalues ρ give the loop's poles log(ρ)/h; the simulation runs
// that same map. Control u = −fᵀ û̇ − gᵀ û from the observer's estimate.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "lti/state_space.h"
#include "piezo/piezo_beam.h"

namespace ew::piezo {

/// Solution of A P + P Aᵀ + W − P Cᵀ R⁻¹ C P = 0 (filter form).
struct RiccatiResult {
  bool ok = false;
  std::string message;
  MatrixXd P;
  int iterations = 0;
  double residual = 0.0;  // ‖A P + P Aᵀ + W − P Cᵀ R⁻¹ C P‖_F / (‖W‖_F + ‖P Cᵀ R⁻¹ C P‖_F)
};
/// Newton–Kleinman from L_0 = 0; requires A stable (else ok = false with the reason).
RiccatiResult SolveFilterRiccati(const MatrixXd& A, const MatrixXd& C, const MatrixXd& W, const MatrixXd& R);
/// X with A X + X Aᵀ + W = 0 (Kronecker form, small n).
MatrixXd SolveLyapunov(const MatrixXd& A, const MatrixXd& W);

struct ObserverOptions {
  int modes = 3;                  // retained modes (§8.5: the 3 lowest)
  double process_std = 3e-5;      // q of W = q² diag(I_r, Ω_r⁻²) (modal units, per sqrt(Hz))
  double curvature_std = 5e-4;    // σ_ε [1/m] per sample (≈ 1 µstrain at h/2 = 2 mm)
  double velocity_std = 1e-4;     // σ_v [m/s] per sample
  double h = 1e-3;                // s, sample time (§8.7)
};

struct ModalObserver {
  bool ok = false;
  std::string message;
  MatrixXd phi;            // N × r
  VectorXd hz;             // r retained frequencies
  MatrixXd A, B, E, C, L;  // 2r×2r, 2r×1 (volts), 2r×1 (ẍ), 2×2r, 2r×2
  RiccatiResult riccati;
  Eigen::VectorXcd poles;  // eig(A − L C)
};
ModalObserver DesignObserver(const PiezoPlant& plant, const ObserverOptions& o);

/// Full plant (8.6): states {u̇; u}, inputs {u (volts), ẍ}, outputs {ε, ż_node}.
lti::StateSpace PlantStateSpace(const PiezoPlant& plant);

struct SimulationOptions {
  double h = 1e-3;             // s
  double duration = 1.0;       // s
  double excitation_hz = 50.0; // base acceleration a sin(2π f t)
  double excitation_amplitude = 1.0;  // m/s^2
  double initial_tip = 1e-3;   // m: plant starts in the first mode with this tip deflection, observer at 0
  bool control = true;
  bool noise = true;           // add the sensor noise of ObserverOptions (seeded, portable)
  unsigned long long seed = 1;
};

struct Simulation {
  std::vector<double> t;
  std::vector<double> curvature, curvature_hat, velocity, velocity_hat, tip, voltage;
  // Modal energy norms in the retained modes, z_true = {Φ_RᵀM u̇; Φ_RᵀM u}:
  // ‖z‖_E² = Σ η̇_i² + ω_i² η_i² (twice the modal energy).
  std::vector<double> error_norm;  // ‖z_true − ẑ‖_E
  std::vector<double> state_norm;  // ‖z_true‖_E
  double observer_error_rms = 0.0;  // RMS ‖z_true − ẑ‖_E / RMS ‖z_true‖_E over the second half
  double curvature_error_rms = 0.0; // RMS (ε − ε̂) / RMS ε over the second half (includes the
                                    // truncated modes' curvature, which the observer cannot see)
  double error_decay = 0.0;        // mean error norm of the last tenth / of the first sample
  double tip_rms = 0.0;            // m, second half
};

/// The one-sample map of plant + observer with (K_f, K_g) gains: {x; z}⁺ = Ad {x; z} + Bd ẍ.
struct SampledLoop {
  MatrixXd Ad, Bd;
  Eigen::VectorXcd poles;  // log(eig(Ad)) / h
  double h = 0;
};
SampledLoop BuildSampledLoop(const PiezoPlant& plant, const ModalObserver& obs, const VectorXd& f,
                             const VectorXd& g, double h, bool control);

/// The cosine between the desired shape and the displacement part of the loop's eigenvector whose
/// pole is nearest `target` (the shape the controlled beam actually vibrates in at that pole).
double PoleShapeCosine(const SampledLoop& loop, std::complex<double> target, const VectorXd& desired, long dofs);

Simulation Simulate(const PiezoPlant& plant, const ModalObserver& obs, const VectorXd& f, const VectorXd& g,
                    const ObserverOptions& noise, const SimulationOptions& o);

/// Continuous plant + observer + state feedback from ẍ to {ε, ż_node} (control = false: the plant).
lti::StateSpace ClosedLoopStateSpace(const PiezoPlant& plant, const ModalObserver& obs, const VectorXd& f,
                                     const VectorXd& g, bool control);

}  // namespace ew::piezo
