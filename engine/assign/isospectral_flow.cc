#include "assign/isospectral_flow.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "assign/direct_update.h"
#include "assign/rosenbrock_stepper.h"
#include "core/input_error.h"
#include "optim/problem.h"

namespace ew::assign {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

MatrixXd Combine(const MatrixXd& base, double base_scale, const std::vector<MatrixXd>& T, const VectorXd& c) {
  MatrixXd X = base_scale * base;
  for (size_t i = 0; i < T.size(); ++i) X += c[i] * T[i];
  return X;
}

std::string Path(const AffineFamily& f, int i, const std::string& prefix, const char* what) {
  if (i < static_cast<int>(f.paths.size()) && !f.paths[i].empty()) return f.paths[i];
  return prefix + "." + what + "[" + std::to_string(i) + "]";
}

void CheckFamily(const AffineFamily& f, int n, const std::string& prefix, const char* what) {
  const int k = f.size();
  if (f.base.rows() != n || f.base.cols() != n)
    throw InputError(prefix + "." + what, "a base matrix of " + std::to_string(n) + " x " + std::to_string(n),
                     std::to_string(f.base.rows()) + " x " + std::to_string(f.base.cols()));
  if (f.lower.size() != k || f.upper.size() != k)
    throw InputError(prefix + "." + what, std::to_string(k) + " bounds", std::to_string(f.lower.size()));
  MatrixXd S(n * n, k);
  for (int i = 0; i < k; ++i) {
    const std::string at = Path(f, i, prefix, what);
    const MatrixXd& T = f.topology[i];
    if (T.rows() != n || T.cols() != n)
      throw InputError(at, "a topology matrix of " + std::to_string(n) + " x " + std::to_string(n),
                       std::to_string(T.rows()) + " x " + std::to_string(T.cols()));
    if (T.cwiseAbs().maxCoeff() == 0) throw InputError(at, "a parameter with a topology (a nonzero matrix)", "a zero matrix");
    if (!(f.lower[i] <= f.upper[i]))
      throw InputError(at + ".bounds", "lower <= upper",
                       "[" + optim::FormatNumber(f.lower[i]) + ", " + optim::FormatNumber(f.upper[i]) + "]");
    if (f.lower[i] > 0 || f.upper[i] < 0)
      throw InputError(at + ".bounds", "bounds that include the unmodified design (modification 0)",
                       "[" + optim::FormatNumber(f.lower[i]) + ", " + optim::FormatNumber(f.upper[i]) + "]");
    S.col(i) = Eigen::Map<const VectorXd>(T.data(), n * n) / T.norm();
  }
  if (k > 0) {
    Eigen::JacobiSVD<MatrixXd> svd(S);
    const VectorXd sv = svd.singularValues();
    if (sv[k - 1] < 1e-10 * sv[0])
      throw InputError(prefix + "." + what, "linearly independent topology matrices (the projection (4.13) is unique)",
                       "dependent ones (rank " + std::to_string((sv.array() > 1e-10 * sv[0]).count()) + " of " +
                           std::to_string(k) + ")");
  }
  if (f.A.rows() > 0) {
    if (f.A.cols() != k || f.A_lower.size() != f.A.rows() || f.A_upper.size() != f.A.rows())
      throw InputError(prefix + "." + what, "constraints over the " + std::to_string(k) + " coefficients",
                       std::to_string(f.A.cols()) + " columns");
    for (long r = 0; r < f.A.rows(); ++r) {
      const std::string at = r < static_cast<long>(f.row_paths.size()) ? f.row_paths[r]
                                                                         : prefix + ".constraints[" + std::to_string(r) + "]";
      if (!(f.A_lower[r] <= f.A_upper[r])) throw InputError(at, "lower <= upper", "lower > upper");
      if (f.A_lower[r] > 0 || f.A_upper[r] < 0)
        throw InputError(at, "a constraint that the unmodified design (all modifications 0) satisfies",
                         "[" + optim::FormatNumber(f.A_lower[r]) + ", " + optim::FormatNumber(f.A_upper[r]) + "]");
    }
  }
}

}  // namespace

void CheckFeasibleSpace(const AffineFamily& mass, const AffineFamily& stiffness, int n, const std::string& prefix) {
  CheckFamily(mass, n, prefix, "mass");
  CheckFamily(stiffness, n, prefix, "stiffness");
}

const char* ToString(FlowStop s) {
  switch (s) {
    case FlowStop::kFinalTime: return "reached T_f";
    case FlowStop::kGradientTolerance: return "gradient below tolerance";
    case FlowStop::kCancelled: return "cancelled";
    case FlowStop::kStepFailure: return "step failure";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
BoundedProjection::BoundedProjection(const std::vector<MatrixXd>& topology, const VectorXd& lower,
                                     const VectorXd& upper, const MatrixXd& A, const VectorXd& A_lower,
                                     const VectorXd& A_upper, const VectorXd& start) {
  const int k = static_cast<int>(topology.size());
  const long nn = k ? topology[0].size() : 0;
  S_.resize(nn, k);
  d_.resize(k);
  for (int i = 0; i < k; ++i) {
    d_[i] = 1.0 / topology[i].norm();
    S_.col(i) = Eigen::Map<const VectorXd>(topology[i].data(), nn) * d_[i];
  }
  H_ = S_.transpose() * S_;
  llt_.compute(H_);
  rank_ = k;
  for (int i = 0; i < k; ++i) rows_.push_back({VectorXd::Unit(k, i), lower[i] / d_[i], upper[i] / d_[i]});
  for (long r = 0; r < A.rows(); ++r)
    rows_.push_back({VectorXd(A.row(r).transpose().cwiseProduct(d_)), A_lower[r], A_upper[r]});
  c_ = start.cwiseQuotient(d_);
  // Working set at the start: equalities and the inequalities active there, kept independent.
  MatrixXd C(0, k);
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const double v = row.a.dot(c_), tol = 1e-12 * (1 + std::abs(v));
    int side = 0;
    if (std::isfinite(row.lo) && std::abs(v - row.lo) <= tol) side = +1;
    else if (std::isfinite(row.hi) && std::abs(v - row.hi) <= tol) side = -1;
    if (!side) continue;
    MatrixXd C2(C.rows() + 1, k);
    C2 << C, row.a.transpose();
    if (Eigen::FullPivLU<MatrixXd>(C2).rank() == C2.rows()) {
      C = C2;
      working_.push_back(side * static_cast<int>(r + 1));
    }
  }
}

VectorXd BoundedProjection::Solve(const MatrixXd& D) {
  const int k = static_cast<int>(c_.size());
  if (k == 0) return VectorXd();
  const VectorXd g = S_.transpose() * Eigen::Map<const VectorXd>(D.data(), D.size());
  const long limit = 50L * static_cast<long>(rows_.size() + k);
  for (long it = 0; it < limit; ++it) {
    ++iterations_;
    const int w = static_cast<int>(working_.size());
    const VectorXd q = H_ * c_ - g;
    VectorXd p, lambda;
    if (w == 0) {
      p = -llt_.solve(q);
    } else {
      MatrixXd Kkt = MatrixXd::Zero(k + w, k + w);
      Kkt.topLeftCorner(k, k) = H_;
      for (int j = 0; j < w; ++j) {
        const int r = std::abs(working_[j]) - 1;
        const double s = working_[j] > 0 ? 1.0 : -1.0;
        Kkt.block(k + j, 0, 1, k) = s * rows_[r].a.transpose();
        Kkt.block(0, k + j, k, 1) = s * rows_[r].a;
      }
      VectorXd rhs = VectorXd::Zero(k + w);
      rhs.head(k) = -q;
      const VectorXd sol = Kkt.partialPivLu().solve(rhs);
      p = sol.head(k);
      lambda = -sol.tail(w);
    }
    if (p.lpNorm<Eigen::Infinity>() <= 1e-13 * (1 + c_.lpNorm<Eigen::Infinity>())) {
      // Optimal on the working set: drop the inequality with the most negative multiplier.
      int drop = -1;
      double most = -1e-12 * (1 + q.lpNorm<Eigen::Infinity>());
      for (int j = 0; j < w; ++j) {
        const Row& row = rows_[std::abs(working_[j]) - 1];
        if (row.lo == row.hi) continue;  // equality
        if (lambda[j] < most) {
          most = lambda[j];
          drop = j;
        }
      }
      if (drop < 0) break;
      working_.erase(working_.begin() + drop);
      continue;
    }
    double alpha = 1.0;
    int block = 0;
    for (size_t r = 0; r < rows_.size(); ++r) {
      const int id = static_cast<int>(r + 1);
      if (std::find(working_.begin(), working_.end(), id) != working_.end() ||
          std::find(working_.begin(), working_.end(), -id) != working_.end())
        continue;
      const Row& row = rows_[r];
      const double ap = row.a.dot(p), v = row.a.dot(c_);
      if (ap < 0 && std::isfinite(row.lo)) {
        const double t = std::max(0.0, (row.lo - v) / ap);
        if (t < alpha) alpha = t, block = +id;
      } else if (ap > 0 && std::isfinite(row.hi)) {
        const double t = std::max(0.0, (row.hi - v) / ap);
        if (t < alpha) alpha = t, block = -id;
      }
    }
    c_ += alpha * p;
    if (block) working_.push_back(block);
  }
  active_.clear();
  for (int id : working_) active_.push_back(std::abs(id) - 1);
  return c_.cwiseProduct(d_);
}

// ---------------------------------------------------------------------------------------------
FlowResult IsospectralFlow(const MatrixXd& Ms, const MatrixXd& Ks, const AffineFamily& mass,
                           const AffineFamily& stiffness, const FlowOptions& o, const std::string& prefix) {
  const auto t0 = Clock::now();
  const int n = static_cast<int>(Ms.rows());
  if (Ms.cols() != n || Ks.rows() != n || Ks.cols() != n)
    throw InputError(prefix, "square M_s, K_s of one size", std::to_string(Ms.rows()) + " x " + std::to_string(Ms.cols()));
  CheckFeasibleSpace(mass, stiffness, n, prefix);
  if (!(o.mass_scale > 0) || !(o.stiffness_scale > 0) || !(o.t_final > 0))
    throw InputError(prefix, "positive scalings and T_f", "a non-positive one");
  const double alpha = o.mass_scale, beta = o.stiffness_scale;
  const MatrixXd Mt = alpha * Ms, Kt = beta * Ks;  // (4.24)
  // The scaled feasible space (4.25)-(4.26): coefficients x̃ = α x, ỹ = β y.
  auto make = [](const AffineFamily& f, double s) {
    return BoundedProjection(f.topology, s * f.lower, s * f.upper, f.A, s * f.A_lower, s * f.A_upper,
                             VectorXd::Zero(f.size()));
  };
  BoundedProjection proj_m = make(mass, alpha), proj_k = make(stiffness, beta);
  FlowResult r;
  double proj_seconds = 0.0;
  // γ1, γ2 and the coefficients at P.
  struct Eval {
    MatrixXd g1, g2;
    VectorXd xt, yt;
  };
  auto evaluate = [&](const MatrixXd& P) {
    const auto tp = Clock::now();
    Eval e;
    const MatrixXd X = P.transpose() * Mt * P, Y = P.transpose() * Kt * P;
    e.xt = proj_m.Solve(X - alpha * mass.base);
    e.yt = proj_k.Solve(Y - beta * stiffness.base);
    e.g1 = X - Combine(mass.base, alpha, mass.topology, e.xt);
    e.g2 = Y - Combine(stiffness.base, beta, stiffness.topology, e.yt);
    proj_seconds += Seconds(tp);
    return e;
  };
  auto gradient = [&](const MatrixXd& P, const Eval& e) -> MatrixXd { return 2.0 * (Mt * P * e.g1 + Kt * P * e.g2); };
  const long nn = static_cast<long>(n) * n;
  auto rhs = [&](const double* x, double* dxdt) {
    ++r.rhs_evaluations;
    const Eigen::Map<const MatrixXd> P(x, n, n);
    Eigen::Map<MatrixXd>(dxdt, n, n) = -gradient(P, evaluate(P));
  };
  // Forward differences, column-major n² × n² (the projection's active set makes F piecewise
  // smooth, so an analytic Jacobian would be no more exact across a change of active set).
  std::vector<double> f0(nn), f1(nn), xp(nn);
  auto jacobian = [&](const double* x, double* J) {
    ++r.jacobian_evaluations;
    rhs(x, f0.data());
    std::copy(x, x + nn, xp.begin());
    for (long j = 0; j < nn; ++j) {
      const double h = 1.5e-8 * std::max(1.0, std::abs(x[j]));
      xp[j] = x[j] + h;
      rhs(xp.data(), f1.data());
      xp[j] = x[j];
      for (long i = 0; i < nn; ++i) J[j * nn + i] = (f1[i] - f0[i]) / h;
    }
  };
  const VectorXd lambda_s = PencilEigenvalues(Ms, Ks);
  auto sample = [&](double t, const MatrixXd& P) {
    FlowSample s;
    s.t = t;
    const Eval e = evaluate(P);
    s.F = 0.5 * (e.g1.squaredNorm() + e.g2.squaredNorm());
    s.gradient_norm = gradient(P, e).norm();
    s.x = e.xt / alpha;
    s.y = e.yt / beta;
    const MatrixXd M = Combine(mass.base, 1.0, mass.topology, s.x), K = Combine(stiffness.base, 1.0, stiffness.topology, s.y);
    if (Eigen::LLT<MatrixXd>(M).info() == Eigen::Success) s.lambda_projected = PencilEigenvalues(M, K);
    const MatrixXd Mp = P.transpose() * Ms * P, Kp = P.transpose() * Ks * P;
    if (Eigen::LLT<MatrixXd>(Mp).info() == Eigen::Success)
      s.isospectral_error = ((PencilEigenvalues(Mp, Kp) - lambda_s).cwiseAbs().array() / lambda_s.cwiseAbs().array()).maxCoeff();
    else
      s.isospectral_error = 1.0;  // P lost rank: not isospectral any more
    return s;
  };

  std::vector<double> x(nn, 0.0);
  for (long i = 0; i < nn; i += n + 1) x[i] = 1.0;  // P(0) = I
  MatrixXd P = MatrixXd::Identity(n, n);
  r.history.push_back(sample(0.0, P));
  const double g0 = r.history[0].gradient_norm;
  RosenbrockStepper stepper(static_cast<int>(nn), rhs, jacobian, o.abs_tol, o.rel_tol);
  double t = 0.0, dt = std::min(1e-6, o.t_final);
  r.stop = FlowStop::kFinalTime;
  if (g0 == 0) r.stop = FlowStop::kGradientTolerance;
  long fails_in_row = 0;
  while (r.stop == FlowStop::kFinalTime && t < o.t_final) {
    if (r.steps >= o.max_steps) {
      r.stop = FlowStop::kStepFailure;
      r.message = "more than " + std::to_string(o.max_steps) + " steps before T_f";
      break;
    }
    dt = std::min(dt, o.t_final - t);
    if (!stepper.TryStep(x, t, dt)) {
      ++r.rejected;
      if (++fails_in_row > 200 || !(dt > 1e-14 * std::max(1.0, t))) {
        r.stop = FlowStop::kStepFailure;
        r.message = "step size underflow at t = " + optim::FormatNumber(t);
      }
      continue;
    }
    fails_in_row = 0;
    ++r.steps;
    P = Eigen::Map<const MatrixXd>(x.data(), n, n);
    if (!P.allFinite()) {
      r.stop = FlowStop::kStepFailure;
      r.message = "the flow diverged at t = " + optim::FormatNumber(t);
      break;
    }
    r.history.push_back(sample(t, P));
    if (r.history.back().gradient_norm <= o.gradient_tolerance * g0) r.stop = FlowStop::kGradientTolerance;
    if (o.on_step && !o.on_step(r.history.back())) r.stop = FlowStop::kCancelled;
  }
  if (t >= o.t_final && r.stop == FlowStop::kFinalTime) t = o.t_final;
  r.t_end = t;
  r.P = P;
  r.M_inf = P.transpose() * Ms * P;
  r.K_inf = P.transpose() * Ks * P;
  const FlowSample& last = r.history.back();
  r.x = last.x;
  r.y = last.y;
  r.M = Combine(mass.base, 1.0, mass.topology, r.x);  // (4.20)
  r.K = Combine(stiffness.base, 1.0, stiffness.topology, r.y);
  auto active = [](const AffineFamily& f, const VectorXd& c) {
    std::vector<bool> a(c.size());
    for (long i = 0; i < c.size(); ++i) {
      const double tol = 1e-9 * std::max({1.0, std::abs(c[i]), std::isfinite(f.lower[i]) ? std::abs(f.lower[i]) : 0.0,
                                           std::isfinite(f.upper[i]) ? std::abs(f.upper[i]) : 0.0});
      a[i] = std::abs(c[i] - f.lower[i]) <= tol || std::abs(c[i] - f.upper[i]) <= tol;
    }
    return a;
  };
  r.x_active = active(mass, r.x);
  r.y_active = active(stiffness, r.y);
  r.projection_iterations = proj_m.iterations() + proj_k.iterations();
  r.projection_seconds = proj_seconds;
  r.seconds = Seconds(t0);
  if (r.message.empty())
    r.message = std::string(ToString(r.stop)) + " at t = " + optim::FormatNumber(r.t_end) + " after " +
                std::to_string(r.steps) + " steps, |grad F| = " + optim::FormatNumber(last.gradient_norm) +
                " (" + optim::FormatNumber(g0 > 0 ? last.gradient_norm / g0 : 0.0) + " of the start)";
  return r;
}

}  // namespace ew::assign
