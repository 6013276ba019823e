#include "piezo/observer.h"

#include <cmath>
#include <complex>
#include <random>

#include "core/input_error.h"
#include "lti/time_response.h"

namespace ew::piezo {

namespace {

constexpr double kTwoPi = 6.283185307179586;

/// Standard normal numbers from mt19937_64's raw output (portable: std::normal_distribution is
/// not the same across standard libraries, and the WASM build uses another one).
class PortableNormal {
 public:
  explicit PortableNormal(unsigned long long seed) : gen_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = 0;
    while (u1 <= 0) u1 = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  std::mt19937_64 gen_;
  double spare_ = 0;
  bool has_spare_ = false;
};

double MaxReal(const MatrixXd& A) {
  const Eigen::VectorXcd ev = A.eigenvalues();
  double m = -INFINITY;
  for (long i = 0; i < ev.size(); ++i) m = std::max(m, ev[i].real());
  return m;
}

}  // namespace

MatrixXd SolveLyapunov(const MatrixXd& A, const MatrixXd& W) {
  const long n = A.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd big(n * n, n * n);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j) big.block(i * n, j * n, n, n) = A(i, j) * I + (i == j ? A : MatrixXd::Zero(n, n));
  // vec(A X + X Aᵀ) = (I ⊗ A + A ⊗ I) vec(X): the block (i, j) above is A(i,j) I + δ_ij A.
  const Eigen::VectorXd x = big.partialPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(W.data(), n * n));
  MatrixXd X = Eigen::Map<const MatrixXd>(x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

RiccatiResult SolveFilterRiccati(const MatrixXd& A, const MatrixXd& C, const MatrixXd& W, const MatrixXd& R) {
  RiccatiResult r;
  if (!(MaxReal(A) < 0)) {
    r.message = "Newton-Kleinman needs a stable A to start from L = 0 (largest Re = " + std::to_string(MaxReal(A)) + ")";
    return r;
  }
  const MatrixXd Ri = R.inverse();
  MatrixXd L = MatrixXd::Zero(A.rows(), C.rows());
  MatrixXd P = MatrixXd::Zero(A.rows(), A.rows());
  for (r.iterations = 1; r.iterations <= 100; ++r.iterations) {
    const MatrixXd Ak = A - L * C;
    const MatrixXd Pn = SolveLyapunov(Ak, W + L * R * L.transpose());
    const double change = (Pn - P).norm() / std::max(Pn.norm(), 1e-300);
    P = Pn;
    L = P * C.transpose() * Ri;
    if (change < 1e-13) break;
  }
  const MatrixXd PCRCP = P * C.transpose() * Ri * C * P;
  r.residual = (A * P + P * A.transpose() + W - PCRCP).norm() / (W.norm() + PCRCP.norm());
  r.P = P;
  r.ok = P.allFinite() && r.residual < 1e-8;
  r.message = r.ok ? "stationary Riccati solved (Newton-Kleinman, " + std::to_string(r.iterations) +
                         " iterations, relative residual " + std::to_string(r.residual) + ")"
                   : "Riccati not solved: relative residual " + std::to_string(r.residual);
  return r;
}

lti::StateSpace PlantStateSpace(const PiezoPlant& p) {
  const long n = p.dofs();
  const Eigen::PartialPivLU<MatrixXd> lu(p.M);
  lti::StateSpace s;
  s.A = MatrixXd::Zero(2 * n, 2 * n);
  s.A.topLeftCorner(n, n) = -lu.solve(p.C);
  s.A.topRightCorner(n, n) = -lu.solve(p.K);
  s.A.bottomLeftCorner(n, n).setIdentity();
  s.B = MatrixXd::Zero(2 * n, 2);
  s.B.col(0).head(n) = lu.solve(p.b);
  s.B.col(1).head(n) = -lu.solve(p.MS);  // −S (8.6)
  s.C = MatrixXd::Zero(2, 2 * n);
  s.C.row(0).tail(n) = p.c_curv.transpose();
  s.C.row(1).head(n) = p.c_vel.transpose();
  s.D = MatrixXd::Zero(2, 2);
  return s;
}

ModalObserver DesignObserver(const PiezoPlant& plant, const ObserverOptions& o) {
  ModalObserver ob;
  const long n = plant.dofs();
  if (o.modes < 1 || o.modes > n) throw InputError("observer.modes", "1.." + std::to_string(n), std::to_string(o.modes));
  if (!(o.process_std > 0) || !(o.curvature_std > 0) || !(o.velocity_std > 0))
    throw InputError("observer", "positive noise standard deviations", "a value <= 0");
  if (!(o.h > 0)) throw InputError("observer.h", "a positive sample time", std::to_string(o.h));
  const Modes m = UndampedModes(plant.M, plant.K);
  const int r = o.modes;
  ob.phi = m.phi.leftCols(r);
  ob.hz = m.hz.head(r);
  const VectorXd w = kTwoPi * ob.hz;
  const VectorXd c2zw = (ob.phi.transpose() * plant.C * ob.phi).diagonal();  // α + βω² (Rayleigh)
  ob.A = MatrixXd::Zero(2 * r, 2 * r);
  ob.A.topLeftCorner(r, r) = MatrixXd((-c2zw).asDiagonal());
  ob.A.topRightCorner(r, r) = MatrixXd((-w.cwiseAbs2()).asDiagonal());
  ob.A.bottomLeftCorner(r, r).setIdentity();
  ob.B = MatrixXd::Zero(2 * r, 1);
  ob.B.col(0).head(r) = ob.phi.transpose() * plant.b;
  ob.E = MatrixXd::Zero(2 * r, 1);
  ob.E.col(0).head(r) = -ob.phi.transpose() * plant.MS;
  ob.C = MatrixXd::Zero(2, 2 * r);
  ob.C.row(0).tail(r) = plant.c_curv.transpose() * ob.phi;
  ob.C.row(1).head(r) = plant.c_vel.transpose() * ob.phi;
  VectorXd wd(2 * r);
  wd << VectorXd::Ones(r), w.cwiseAbs2().cwiseInverse();
  const MatrixXd W = MatrixXd((o.process_std * o.process_std * wd).asDiagonal());
  MatrixXd R = MatrixXd::Zero(2, 2);
  R(0, 0) = o.h * o.curvature_std * o.curvature_std;
  R(1, 1) = o.h * o.velocity_std * o.velocity_std;
  ob.riccati = SolveFilterRiccati(ob.A, ob.C, W, R);
  ob.ok = ob.riccati.ok;
  ob.message = ob.riccati.message;
  if (!ob.ok) return ob;
  ob.L = ob.riccati.P * ob.C.transpose() * R.inverse();
  ob.poles = (ob.A - ob.L * ob.C).eigenvalues();
  return ob;
}

SampledLoop BuildSampledLoop(const PiezoPlant& plant, const ModalObserver& obs, const VectorXd& f,
                             const VectorXd& g, double h, bool control) {
  const lti::StateSpace ps = PlantStateSpace(plant);
  const lti::DiscreteStateSpace d = lti::DiscretizeZoh(ps, h);
  const long nx = ps.states(), nz = obs.A.rows(), r = obs.phi.cols();
  MatrixXd Kz = MatrixXd::Zero(1, nz);  // u = −Kz z
  if (control) {
    Kz.leftCols(r) = f.transpose() * obs.phi;
    Kz.rightCols(r) = g.transpose() * obs.phi;
  }
  const MatrixXd F = obs.A - obs.L * obs.C;
  const MatrixXd I = MatrixXd::Identity(nz, nz);
  const MatrixXd hF = h * F, hF2 = hF * hF, hF3 = hF2 * hF, hF4 = hF3 * hF;
  const MatrixXd Rk = I + hF + hF2 / 2 + hF3 / 6 + hF4 / 24;      // RK4 for ż = F z + w, w held
  const MatrixXd Pk = h * (I + hF / 2 + hF2 / 6 + hF3 / 24);
  SampledLoop s;
  s.Ad = MatrixXd::Zero(nx + nz, nx + nz);
  s.Ad.topLeftCorner(nx, nx) = d.Phi;
  s.Ad.topRightCorner(nx, nz) = -d.Gamma.col(0) * Kz;
  s.Ad.bottomLeftCorner(nz, nx) = Pk * obs.L * ps.C;
  s.Ad.bottomRightCorner(nz, nz) = Rk - Pk * obs.B * Kz;
  s.Bd = MatrixXd::Zero(nx + nz, 1);
  s.Bd.topRows(nx) = d.Gamma.col(1);
  s.Bd.bottomRows(nz) = Pk * obs.E;
  const Eigen::VectorXcd rho = s.Ad.eigenvalues();
  s.poles.resize(rho.size());
  for (long i = 0; i < rho.size(); ++i) s.poles[i] = std::log(rho[i]) / h;
  s.h = h;
  return s;
}

double PoleShapeCosine(const SampledLoop& loop, std::complex<double> target, const VectorXd& desired, long dofs) {
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(loop.Ad.cast<std::complex<double>>());
  long best = 0;
  for (long i = 0; i < es.eigenvalues().size(); ++i)
    if (std::abs(std::log(es.eigenvalues()[i]) / loop.h - target) < std::abs(std::log(es.eigenvalues()[best]) / loop.h - target))
      best = i;
  const Eigen::VectorXcd q = es.eigenvectors().col(best).segment(dofs, dofs);  // the u part of {u̇; u}
  return std::abs(q.dot(desired.cast<std::complex<double>>())) / (q.norm() * desired.norm());
}

Simulation Simulate(const PiezoPlant& plant, const ModalObserver& obs, const VectorXd& f, const VectorXd& g,
                    const ObserverOptions& noise, const SimulationOptions& o) {
  if (!(o.h > 0) || !(o.duration > o.h)) throw InputError("simulation.duration", "a duration longer than one sample", std::to_string(o.duration));
  const SampledLoop loop = BuildSampledLoop(plant, obs, f, g, o.h, o.control);
  const lti::StateSpace ps = PlantStateSpace(plant);
  const long n = plant.dofs(), nx = 2 * n, nz = obs.A.rows(), r = obs.phi.cols();
  const Modes m = UndampedModes(plant.M, plant.K);
  Eigen::VectorXd s(nx + nz);
  s.setZero();
  const long tip = PiezoPlant::W(static_cast<int>(plant.node_x.size()) - 1);
  s.segment(n, n) = m.phi.col(0) * (o.initial_tip / m.phi(tip, 0));
  // Sensor noise enters the observer like y does: through the RK4 input map of BuildSampledLoop.
  const MatrixXd F = obs.A - obs.L * obs.C, I = MatrixXd::Identity(nz, nz);
  const MatrixXd hF = o.h * F, hF2 = hF * hF, hF3 = hF2 * hF;
  const MatrixXd Pn = o.h * (I + hF / 2 + hF2 / 6 + hF3 / 24) * obs.L;
  PortableNormal normal(o.seed);
  const long steps = static_cast<long>(std::llround(o.duration / o.h));
  Simulation out;
  const VectorXd w = kTwoPi * obs.hz;
  const MatrixXd PhiTM = obs.phi.transpose() * plant.M;
  for (long k = 0; k <= steps; ++k) {
    const double t = k * o.h;
    const VectorXd x = s.head(nx), z = s.tail(nz);
    const Eigen::Vector2d y = ps.C * x, yh = obs.C * z;
    double u = 0;
    if (o.control) u = -(f.dot(obs.phi * z.head(r)) + g.dot(obs.phi * z.tail(r)));
    const VectorXd ztrue_v = PhiTM * x.head(n), ztrue_q = PhiTM * x.tail(n);
    double e2 = 0, n2 = 0;
    for (long i = 0; i < r; ++i) {
      e2 += std::pow(ztrue_v[i] - z[i], 2) + std::pow(w[i] * (ztrue_q[i] - z[r + i]), 2);
      n2 += std::pow(ztrue_v[i], 2) + std::pow(w[i] * ztrue_q[i], 2);
    }
    out.state_norm.push_back(std::sqrt(n2));
    out.t.push_back(t);
    out.curvature.push_back(y[0]);
    out.curvature_hat.push_back(yh[0]);
    out.velocity.push_back(y[1]);
    out.velocity_hat.push_back(yh[1]);
    out.tip.push_back(x[n + tip]);
    out.voltage.push_back(u);
    out.error_norm.push_back(std::sqrt(e2));
    if (k == steps) break;
    const double a = o.excitation_amplitude * std::sin(kTwoPi * o.excitation_hz * t);
    s = loop.Ad * s + loop.Bd.col(0) * a;
    if (o.noise) {
      const Eigen::Vector2d nse(noise.curvature_std * normal(), noise.velocity_std * normal());
      s.tail(nz) += Pn * nse;
    }
  }
  const size_t half = out.t.size() / 2;
  double se = 0, sy = 0, st = 0, sz = 0, szn = 0;
  for (size_t k = half; k < out.t.size(); ++k) {
    se += std::pow(out.curvature[k] - out.curvature_hat[k], 2);
    sy += std::pow(out.curvature[k], 2);
    st += std::pow(out.tip[k], 2);
    sz += std::pow(out.error_norm[k], 2);
    szn += std::pow(out.state_norm[k], 2);
  }
  out.curvature_error_rms = sy > 0 ? std::sqrt(se / sy) : 0.0;
  out.observer_error_rms = szn > 0 ? std::sqrt(sz / szn) : 0.0;
  out.tip_rms = std::sqrt(st / static_cast<double>(out.t.size() - half));
  const size_t tenth = out.t.size() - out.t.size() / 10;
  double tail = 0;
  for (size_t k = tenth; k < out.t.size(); ++k) tail += out.error_norm[k];
  tail /= static_cast<double>(out.t.size() - tenth);
  out.error_decay = out.error_norm[0] > 0 ? tail / out.error_norm[0] : 0.0;
  return out;
}

lti::StateSpace ClosedLoopStateSpace(const PiezoPlant& plant, const ModalObserver& obs, const VectorXd& f,
                                     const VectorXd& g, bool control) {
  const lti::StateSpace ps = PlantStateSpace(plant);
  lti::StateSpace s;
  if (!control) {
    s.A = ps.A;
    s.B = ps.B.col(1);
    s.C = ps.C;
    s.D = MatrixXd::Zero(2, 1);
    return s;
  }
  const long nx = ps.states(), nz = obs.A.rows(), r = obs.phi.cols();
  MatrixXd Kz(1, nz);
  Kz.leftCols(r) = f.transpose() * obs.phi;
  Kz.rightCols(r) = g.transpose() * obs.phi;
  s.A = MatrixXd::Zero(nx + nz, nx + nz);
  s.A.topLeftCorner(nx, nx) = ps.A;
  s.A.topRightCorner(nx, nz) = -ps.B.col(0) * Kz;
  s.A.bottomLeftCorner(nz, nx) = obs.L * ps.C;
  s.A.bottomRightCorner(nz, nz) = obs.A - obs.B * Kz - obs.L * obs.C;
  s.B = MatrixXd::Zero(nx + nz, 1);
  s.B.topRows(nx) = ps.B.col(1);
  s.B.bottomRows(nz) = obs.E;
  s.C = MatrixXd::Zero(2, nx + nz);
  s.C.leftCols(nx) = ps.C;
  s.D = MatrixXd::Zero(2, 1);
  return s;
}

}  // namespace ew::piezo
