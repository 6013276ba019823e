#include "update/model_updating.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "optim/problem.h"
#include "optim/solver.h"

namespace ew::update {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kNoBound = 1e299;

std::string Num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Bounds of χ_j from the absolute bounds of p_j (5.16).
void ChiBounds(const UpdatingParameter& q, double& lo, double& hi) {
  lo = q.lower <= -kNoBound ? -optim::kInf : (q.lower - q.nominal) / q.reference;
  hi = q.upper >= kNoBound ? optim::kInf : (q.upper - q.nominal) / q.reference;
}

// The rows E χ ≤ f: finite bounds, the total mass (5.18), then G χ ≤ γ.
void Constraints(const UpdatingProblem& p, MatrixXd& E, VectorXd& f) {
  const long P = static_cast<long>(p.parameters.size());
  std::vector<VectorXd> rows;
  std::vector<double> rhs;
  for (long j = 0; j < P; ++j) {
    double lo, hi;
    ChiBounds(p.parameters[j], lo, hi);
    if (std::isfinite(hi)) rows.push_back(VectorXd::Unit(P, j)), rhs.push_back(hi);
    if (std::isfinite(lo)) rows.push_back(-VectorXd::Unit(P, j)), rhs.push_back(-lo);
  }
  if (p.total_mass.enabled) {
    VectorXd m(P);
    for (long j = 0; j < P; ++j) m[j] = p.parameters[j].dmass * p.parameters[j].reference;
    rows.push_back(m), rhs.push_back(p.total_mass.upper - p.total_mass.nominal);
    rows.push_back(-m), rhs.push_back(p.total_mass.nominal - p.total_mass.lower);
  }
  for (long i = 0; i < p.G.rows(); ++i) rows.push_back(p.G.row(i).transpose()), rhs.push_back(p.gamma[i]);
  E.resize(static_cast<long>(rows.size()), P);
  f.resize(static_cast<long>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) E.row(static_cast<long>(i)) = rows[i].transpose(), f[static_cast<long>(i)] = rhs[i];
}

// (5.24) through the general optimization layer: residual [χ − t; λΩχ], box bounds, E χ ≤ f.
QpResult SolveThroughOptim(const std::string& name, const VectorXd& t, const VectorXd& lam_omega,
                           const UpdatingProblem& p, const MatrixXd& E, const VectorXd& f) {
  QpResult res;
  const int P = static_cast<int>(t.size());
  optim::Problem prob;
  for (int j = 0; j < P; ++j) {
    double lo, hi;
    ChiBounds(p.parameters[j], lo, hi);
    prob.AddVariable(p.parameters[j].name, lo, hi);
  }
  prob.AddLeastSquaresCost(
      "eq. (5.24)", 2 * P,
      [t, lam_omega, P](const VectorXd& x, VectorXd& r) {
        r.head(P) = x - t;
        r.tail(P) = lam_omega.cwiseProduct(x);
      },
      [lam_omega, P](const VectorXd&, MatrixXd& J) {
        J.topRows(P) = MatrixXd::Identity(P, P);
        J.bottomRows(P) = lam_omega.asDiagonal();
      });
  // Bounds are variables' bounds; the other rows (mass, G) are linear inequalities.
  const long nb = E.rows() - (p.total_mass.enabled ? 2 : 0) - p.G.rows();
  if (E.rows() > nb) prob.AddLinearInequality("mass and polyhedron (5.18)", E.bottomRows(E.rows() - nb), f.tail(E.rows() - nb));
  std::unique_ptr<optim::Solver> solver = name == "auto" ? optim::ChooseSolver(prob) : optim::FindSolver(name);
  if (!solver || !solver->available()) {
    res.status = QpStatus::kIterationLimit;
    res.message = "solver \"" + name + "\" is not available in this build";
    return res;
  }
  VectorXd x0 = VectorXd::Zero(P);
  for (int j = 0; j < P; ++j) x0[j] = std::clamp(0.0, prob.variables()[j].lower, prob.variables()[j].upper);
  optim::SolveOptions o;
  o.tolerance = 1e-12;
  o.constraint_tolerance = 1e-7;
  o.progress = [&](const optim::Progress& pr) {
    res.history.push_back({pr.iteration, pr.cost, pr.infeasibility});
    return true;
  };
  const optim::Result r = solver->Solve(prob, x0, o);
  res.x = r.x;
  res.iterations = r.iterations;
  res.message = r.BriefReport();
  res.status = r.ok() ? QpStatus::kSolved : r.status == optim::SolveStatus::kInfeasible ? QpStatus::kInfeasible : QpStatus::kIterationLimit;
  res.violation = r.constraint_violation;
  // History costs in the form ½xᵀHx − gᵀx like the active-set solver's: J/2 − ‖t‖²/2.
  for (auto& h : res.history) h.cost = 0.5 * h.cost - 0.5 * t.squaredNorm();
  return res;
}

}  // namespace

void UpdatingProblem::CheckSizes() const {
  const long N = M0.rows();
  if (M0.cols() != N || K0.rows() != N || K0.cols() != N) throw std::invalid_argument("UpdatingProblem: M0, K0 must be N x N");
  for (const auto& q : parameters) {
    if ((q.dM.size() && (q.dM.rows() != N || q.dM.cols() != N)) || (q.dK.size() && (q.dK.rows() != N || q.dK.cols() != N)))
      throw std::invalid_argument("UpdatingProblem: sub-matrices of " + q.name + " must be N x N");
    if (!(q.reference != 0.0) || !std::isfinite(q.reference))
      throw std::invalid_argument("UpdatingProblem: parameter " + q.name + " needs a non-zero reference");
  }
  for (const auto& m : modes)
    if (m.shape.size() && m.shape.size() != N) throw std::invalid_argument("UpdatingProblem: shape of " + m.label + " must have N entries");
  if (G.rows() != gamma.size() || (G.rows() && G.cols() != static_cast<long>(parameters.size())))
    throw std::invalid_argument("UpdatingProblem: G must be rows x parameters with gamma of its rows");
}

std::vector<std::string> UpdatingProblem::InputWarnings() const {
  std::vector<std::string> w;
  for (size_t j = 0; j < parameters.size(); ++j) {
    const auto& q = parameters[j];
    if (q.nominal < q.lower || q.nominal > q.upper)
      w.push_back("parameter " + std::to_string(j + 1) + " (" + q.name + "): nominal value " + Num(q.nominal) +
                  " lies outside its own bounds [" + Num(q.lower) + ", " + Num(q.upper) + "]");
  }
  if (total_mass.enabled && (total_mass.nominal < total_mass.lower || total_mass.nominal > total_mass.upper))
    w.push_back("total mass: nominal " + Num(total_mass.nominal) + " kg lies outside its bounds [" + Num(total_mass.lower) +
                ", " + Num(total_mass.upper) + "]");
  return w;
}

double Mac(const VectorXd& a, const VectorXd& b) {
  const double d = a.squaredNorm() * b.squaredNorm();
  if (!(d > 0)) return 0.0;
  const double n = a.dot(b);
  return n * n / d;
}

double FrequencyErrorPercent(double model_hz, double measured_hz) { return 100.0 * (model_hz - measured_hz) / measured_hz; }

DenseModes SolveModes(const MatrixXd& M, const MatrixXd& K) {
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(K, M);
  DenseModes d;
  if (es.info() != Eigen::Success) return d;
  d.hz = es.eigenvalues().unaryExpr([](double l) { return std::sqrt(std::max(l, 0.0)) / kTwoPi; });
  d.shapes = es.eigenvectors();
  return d;
}

ModalComparison CompareModes(const DenseModes& model, const std::vector<MeasuredMode>& measured) {
  ModalComparison c;
  const long nm = model.hz.size();
  long with_shape = 0;
  for (const auto& m : measured) with_shape += m.shape.size() > 0;
  const long cols = std::min<long>(nm, std::max<long>(static_cast<long>(measured.size()) + 3, 1));
  c.mac = MatrixXd::Zero(with_shape, cols);
  long row = 0;
  double sum_err = 0, sum_mac = 0;
  for (size_t i = 0; i < measured.size(); ++i) {
    const auto& m = measured[i];
    ModeComparison mc;
    mc.measured_hz = m.frequency_hz;
    if (m.shape.size()) {
      double best = -1;
      for (long k = 0; k < nm; ++k) {
        const double v = Mac(model.shapes.col(k), m.shape);
        if (k < cols) c.mac(row, k) = v;
        if (v > best + 1e-12) best = v, mc.model_mode = static_cast<int>(k);
      }
      mc.mac = best;
      sum_mac += best;
      ++row;
    } else {
      mc.model_mode = m.model_mode >= 0 ? m.model_mode : static_cast<int>(i);
    }
    if (mc.model_mode >= 0 && mc.model_mode < nm) {
      mc.model_hz = model.hz[mc.model_mode];
      mc.error_percent = FrequencyErrorPercent(mc.model_hz, m.frequency_hz);
    } else {
      mc.model_hz = std::nan("");
      mc.error_percent = std::nan("");
    }
    sum_err += std::abs(mc.error_percent);
    c.modes.push_back(mc);
  }
  c.mean_abs_error_percent = measured.empty() ? 0.0 : sum_err / measured.size();
  c.mean_mac = with_shape ? sum_mac / with_shape : -1.0;
  return c;
}

void UpdatedMatrices(const UpdatingProblem& p, const VectorXd& chi, MatrixXd& M, MatrixXd& K) {
  M = p.M0;
  K = p.K0;
  for (size_t j = 0; j < p.parameters.size(); ++j) {
    const auto& q = p.parameters[j];
    if (q.dM.size()) M += (q.reference * chi[static_cast<long>(j)]) * q.dM;
    if (q.dK.size()) K += (q.reference * chi[static_cast<long>(j)]) * q.dK;
  }
}

void UpdatingEquations(const UpdatingProblem& p, const std::vector<VectorXd>& shapes, MatrixXd& A, VectorXd& b) {
  const long n = static_cast<long>(p.modes.size()), P = static_cast<long>(p.parameters.size());
  A.resize(n, P);
  b.resize(n);
  for (long i = 0; i < n; ++i) {
    const VectorXd& e = shapes[i];
    const double w2 = std::pow(kTwoPi * p.modes[i].frequency_hz, 2);
    for (long j = 0; j < P; ++j) {
      const auto& q = p.parameters[j];
      double a = 0;
      if (q.dM.size()) a += w2 * e.dot(q.dM * e);
      if (q.dK.size()) a -= e.dot(q.dK * e);
      A(i, j) = q.reference * a;  // A_j = p^ref ∂M/∂p (5.17)
    }
    b[i] = -e.dot((w2 * p.M0 - p.K0) * e);
  }
}

UpdatingResult SolveUpdating(const UpdatingProblem& p, const UpdatingOptions& options) {
  p.CheckSizes();
  UpdatingResult r;
  const long P = static_cast<long>(p.parameters.size()), n = static_cast<long>(p.modes.size());
  r.warnings = p.InputWarnings();
  const DenseModes nominal = SolveModes(p.M0, p.K0);
  r.before = CompareModes(nominal, p.modes);
  r.mass_before = p.total_mass.nominal;
  if (P == 0 || n == 0) {
    r.message = "nothing to update: " + std::to_string(P) + " parameters, " + std::to_string(n) + " measured modes";
    return r;
  }
  MatrixXd E;
  VectorXd f;
  Constraints(p, E, f);
  VectorXd lam_omega(P);
  for (long j = 0; j < P; ++j) lam_omega[j] = p.lambda * p.parameters[j].omega;
  const MatrixXd H = MatrixXd::Identity(P, P) + MatrixXd(lam_omega.cwiseAbs2().asDiagonal());
  const VectorXd W = [&] {
    VectorXd w(n);
    for (long i = 0; i < n; ++i) w[i] = p.modes[i].weight;
    return w;
  }();
  bool need_outer = false;
  for (const auto& m : p.modes) need_outer = need_outer || m.shape.size() == 0;
  VectorXd chi = VectorXd::Zero(P);
  DenseModes current = nominal;
  const int max_outer = need_outer ? std::max(1, options.max_outer_iterations) : 1;
  QpResult qp;
  bool converged = !need_outer;
  for (int outer = 0; outer < max_outer; ++outer) {
    std::vector<VectorXd> shapes;
    for (long i = 0; i < n; ++i) {
      const auto& m = p.modes[i];
      if (m.shape.size()) {
        shapes.push_back(m.shape);
        continue;
      }
      const int k = m.model_mode >= 0 ? m.model_mode : static_cast<int>(i);
      if (k >= current.shapes.cols()) {
        r.message = "mode " + m.label + " is paired with model mode " + std::to_string(k + 1) + ", but the model has " +
                    std::to_string(current.shapes.cols());
        return r;
      }
      shapes.push_back(current.shapes.col(k));
    }
    UpdatingEquations(p, shapes, r.A, r.b);
    const MatrixXd WA = W.asDiagonal() * r.A;
    Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(WA);
    cod.setThreshold(options.rank_tolerance);
    r.rank = static_cast<int>(cod.rank());
    r.target = cod.solve(W.asDiagonal() * r.b);  // (W A)† W b: the minimum-norm least-squares solution
    const VectorXd g = r.target;
    if (options.solver == "active_set") {
      qp = SolveConvexQp(H, g, E, f);
    } else {
      qp = SolveThroughOptim(options.solver, r.target, lam_omega, p, E, f);
    }
    for (auto h : qp.history) {
      h.iteration = static_cast<int>(r.history.size()) + 1;
      h.cost = 2.0 * h.cost + r.target.squaredNorm();  // back to ‖χ − t‖² + ‖λΩχ‖²
      r.history.push_back(h);
    }
    r.outer_iterations = outer + 1;
    if (!qp.ok()) {
      r.message = std::string("the constrained least-squares problem (5.24) was not solved: ") + ToString(qp.status) + ", " + qp.message;
      return r;
    }
    const double step = (qp.x - chi).cwiseAbs().maxCoeff();
    chi = qp.x;
    if (!need_outer) break;
    MatrixXd M, K;
    UpdatedMatrices(p, chi, M, K);
    current = SolveModes(M, K);
    if (step <= options.outer_tolerance * (1.0 + chi.cwiseAbs().maxCoeff())) {
      converged = true;
      break;
    }
  }
  r.chi = chi;
  r.values.resize(P);
  r.at_bound.assign(P, 0);
  for (long j = 0; j < P; ++j) {
    const auto& q = p.parameters[j];
    r.values[j] = q.nominal + q.reference * chi[j];
    const double tol = 1e-9 * std::max(1.0, std::abs(q.reference));
    if (std::abs(r.values[j] - q.lower) <= tol) r.at_bound[j] = -1;
    else if (std::abs(r.values[j] - q.upper) <= tol) r.at_bound[j] = 1;
  }
  UpdatedMatrices(p, chi, r.M, r.K);
  r.after = CompareModes(SolveModes(r.M, r.K), p.modes);
  r.mass_after = p.total_mass.nominal;
  for (long j = 0; j < P; ++j) r.mass_after += p.parameters[j].dmass * p.parameters[j].reference * chi[j];
  r.ok = true;
  r.message = "rank(W A) = " + std::to_string(r.rank) + " of " + std::to_string(P) + " parameters, " + std::to_string(n) +
              " modes; " + qp.message;
  if (need_outer)
    r.message += converged ? "; outer iterations converged in " + std::to_string(r.outer_iterations)
                           : "; outer iterations stopped at the limit " + std::to_string(r.outer_iterations) + " (chi still changing)";
  return r;
}

std::vector<MeasuredMode> SyntheticModes(const UpdatingProblem& p, const VectorXd& chi_true, int n_modes,
                                         double shape_noise, double frequency_noise, unsigned long long seed,
                                         const MatrixXd& observe) {
  MatrixXd M, K;
  UpdatedMatrices(p, chi_true, M, K);
  const DenseModes d = SolveModes(M, K);
  std::mt19937_64 rng(seed);
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
  auto normal = [&] { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(kTwoPi * uniform()); };
  std::vector<MeasuredMode> out;
  for (int i = 0; i < std::min<int>(n_modes, static_cast<int>(d.hz.size())); ++i) {
    MeasuredMode m;
    m.label = "mode " + std::to_string(i + 1);
    m.frequency_hz = d.hz[i] * (1.0 + frequency_noise * normal());
    m.shape = observe.size() ? VectorXd(observe * d.shapes.col(i)) : VectorXd(d.shapes.col(i));
    const double amp = m.shape.cwiseAbs().maxCoeff();
    for (long k = 0; k < m.shape.size(); ++k) m.shape[k] += shape_noise * amp * normal();
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace ew::update
