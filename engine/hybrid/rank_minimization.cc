#include "hybrid/rank_minimization.h"

#include <chrono>
#include <cmath>

#include "assign/homotopy_assign.h"
#include "core/input_error.h"
#include "optim/solver.h"

namespace ew::hybrid {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double BoundsViolation(const HybridSpec& s, const Eigen::VectorXd& x) {
  double v = 0;
  for (int r = 0; r < x.size(); ++r)
    v = std::max({v, s.parameters[r].lower - x(r), x(r) - s.parameters[r].upper});
  return v;
}

// R⁰ (7.18)–(7.19): rows = the right singular vectors of X of its N_e smallest singular values.
Eigen::MatrixXd InitialR(const Eigen::MatrixXd& X, int ne) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeFullV);
  return svd.matrixV().rightCols(ne).transpose();
}

std::unique_ptr<optim::Solver> Backend(const std::string& name, const optim::Problem& p,
                                       std::string& why) {
  auto s = optim::FindSolver(name);
  if (!s) {
    why = "no optimization backend named \"" + name + "\"";
    return nullptr;
  }
  if (!s->available()) {
    why = s->unavailable_reason();
    return nullptr;
  }
  if (auto sup = s->Supports(p); !sup) {
    why = name + ": " + sup.explanation;
    return nullptr;
  }
  return s;
}

// The data of X(x) (7.12) must be finite: a huge M or K (1e308 kg) overflows c_i, and a backend
// must never see NaN (CSDP ends the process on some numerical failures).
bool FiniteData(const AffineResiduals& c, const Eigen::VectorXd& scales) {
  if (!c.c0.allFinite() || !scales.allFinite()) return false;
  for (const auto& C : c.C)
    if (!C.allFinite()) return false;
  return true;
}
const char* kNotFinite =
    "the residual vectors c_i (7.12) overflow (M, K or a topology matrix too large for double precision)";

std::string StatusText(const optim::Result& r) {
  return std::string(optim::ToString(r.status)) +
         (r.backend_message.empty() ? "" : " (" + r.backend_message + ")");
}

}  // namespace

std::optional<std::string> RankMinOptions::Validate() const {
  if (max_iterations < 1) return "max_iterations: expected >= 1, got " + std::to_string(max_iterations);
  if (!(tolerance > 0)) return "tolerance: expected > 0";
  if (!(sdp_tolerance > 0)) return "sdp_tolerance: expected > 0";
  if (passive_starts < 1) return "passive_starts: expected >= 1";
  return std::nullopt;
}

RankMinResult PassiveAssignment(const HybridSpec& spec, const RankMinOptions& options) {
  spec.Validate();
  const HybridSpec s = spec.Reduced();
  assign::AssignOptions ao;
  ao.starts = options.passive_starts;
  RankMinResult r;
  const auto t0 = Clock::now();
  const assign::AssignOutcome o = assign::SolveAssignment(s.ToAssignment(), ao);
  r.seconds = Since(t0);
  r.solver = o.solver;
  r.status = std::string(optim::ToString(o.status)) + (o.message.empty() ? "" : " (" + o.message + ")");
  r.ok = o.ok();
  r.x = o.ok() ? o.x : Eigen::VectorXd::Zero(s.parameters.size());
  r.cost = o.residual;
  r.iterations = o.solves;
  r.bounds_violation = BoundsViolation(s, r.x);
  r.rank_residual = RankResidual(
      RankMatrix(s.InputMatrix(), MakeAffineResiduals(s), ColumnScales(s, MakeAffineResiduals(s)), r.x),
      static_cast<int>(s.actuators.size()));
  return r;
}

RankMinResult MinimizeRankNonconvexFrom(const HybridSpec& spec, const Eigen::VectorXd& x0,
                                        const RankMinOptions& options) {
  spec.Validate();
  if (auto e = options.Validate()) throw InputError("hybrid.options." + *e, std::string("valid options"));
  const HybridSpec s = spec.Reduced();
  const int nx = static_cast<int>(s.parameters.size());
  if (x0.size() != nx)
    throw InputError("hybrid.x0", std::to_string(nx) + " modifications", std::to_string(x0.size()));
  const Eigen::MatrixXd B = s.InputMatrix();
  const AffineResiduals c = MakeAffineResiduals(s);
  const Eigen::VectorXd scales = ColumnScales(s, c);
  const int n = s.dofs(), nb = static_cast<int>(B.cols()), ne = static_cast<int>(c.c0.cols());
  const int m = nb + ne;
  const Eigen::VectorXd lo = s.Lower(), range = s.Upper() - s.Lower();
  if (!FiniteData(c, scales)) {
    RankMinResult bad;
    bad.status = kNotFinite;
    bad.x = bad.x_start = x0.cwiseMax(s.Lower()).cwiseMin(s.Upper());
    return bad;
  }
  auto X_of = [&](const Eigen::VectorXd& v) {
    const Eigen::VectorXd x = lo + range.cwiseProduct(v.head(nx));
    return RankMatrix(B, c, scales, x);
  };
  auto R_of = [&](const Eigen::VectorXd& v) {
    Eigen::MatrixXd R(ne, m);
    for (int a = 0; a < ne; ++a)
      for (int k = 0; k < m; ++k) R(a, k) = v(nx + a * m + k);
    return R;
  };

  optim::Problem p;
  for (int r = 0; r < nx; ++r) p.AddVariable("x[" + std::to_string(r) + "]", 0.0, 1.0);
  for (int a = 0; a < ne; ++a)
    for (int k = 0; k < m; ++k)
      p.AddVariable("R[" + std::to_string(a) + "," + std::to_string(k) + "]", -1.0, 1.0);
  // Residuals (R Xᵀ)_{a,j} = Σ_k R_{a,k} X_{j,k}, ordered (a, j).
  p.AddLeastSquaresCost(
      "||R X^T||_F^2 (7.17)", ne * n,
      [=](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
        const Eigen::MatrixXd RX = R_of(v) * X_of(v).transpose();
        for (int a = 0; a < ne; ++a)
          for (int j = 0; j < n; ++j) out(a * n + j) = RX(a, j);
      },
      [=](const Eigen::VectorXd& v, Eigen::MatrixXd& J) {
        const Eigen::MatrixXd X = X_of(v);
        const Eigen::MatrixXd R = R_of(v);
        for (int a = 0; a < ne; ++a)
          for (int j = 0; j < n; ++j) {
            const int row = a * n + j;
            for (int k = 0; k < m; ++k) J(row, nx + a * m + k) = X(j, k);
            // ∂X_{j, nb+i}/∂v_r = s_i C_i(j, r) range_r
            for (int i = 0; i < ne; ++i)
              for (int r = 0; r < nx; ++r)
                J(row, r) += R(a, nb + i) * scales(i) * c.C[i](j, r) * range(r);
          }
      });
  const int nq = ne * (ne + 1) / 2;
  p.AddConstraint("R R^T = I", Eigen::VectorXd::Zero(nq), Eigen::VectorXd::Zero(nq),
                  [=](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
                    const Eigen::MatrixXd R = R_of(v);
                    const Eigen::MatrixXd E = R * R.transpose() - Eigen::MatrixXd::Identity(ne, ne);
                    int q = 0;
                    for (int a = 0; a < ne; ++a)
                      for (int b = a; b < ne; ++b) out(q++) = E(a, b);
                  });

  Eigen::VectorXd xs = x0.cwiseMax(s.Lower()).cwiseMin(s.Upper());
  Eigen::VectorXd v0(nx + ne * m);
  for (int r = 0; r < nx; ++r) v0(r) = range(r) > 0 ? (xs(r) - lo(r)) / range(r) : 0.0;
  const Eigen::MatrixXd R0 = InitialR(RankMatrix(B, c, scales, xs), ne);
  for (int a = 0; a < ne; ++a)
    for (int k = 0; k < m; ++k) v0(nx + a * m + k) = R0(a, k);

  RankMinResult res;
  res.x_start = xs;
  std::string why;
  auto solver = Backend(options.solver, p, why);
  if (!solver) {
    res.status = why;
    res.x = xs;
    return res;
  }
  optim::SolveOptions so;
  so.max_iterations = options.max_iterations;
  so.tolerance = options.tolerance;
  const optim::Result r = solver->Solve(p, v0, so);
  res.solver = r.solver;
  res.status = StatusText(r);
  res.iterations = r.iterations;
  res.seconds = r.wall_seconds;
  // An iteration limit at a feasible point of tiny cost is a usable design; report it as is.
  const bool usable = r.x.size() == v0.size() && r.x.allFinite() &&
                      (r.ok() || r.status == optim::SolveStatus::kIterationLimit);
  const Eigen::VectorXd v = usable ? r.x : v0;
  res.x = (lo + range.cwiseProduct(v.head(nx))).cwiseMax(s.Lower()).cwiseMin(s.Upper());
  res.R = R_of(v);
  res.cost = (res.R * X_of(v).transpose()).squaredNorm();
  res.orthogonality = (res.R * res.R.transpose() - Eigen::MatrixXd::Identity(ne, ne)).norm();
  res.bounds_violation = BoundsViolation(s, res.x);
  res.rank_residual = RankResidual(RankMatrix(B, c, scales, res.x), nb);
  res.ok = usable && res.orthogonality < 1e-6;
  if (usable && !res.ok) res.status += "; R R^T = I violated by " + std::to_string(res.orthogonality);
  return res;
}

RankMinResult MinimizeRankNonconvex(const HybridSpec& spec, InitialGuess guess,
                                    const RankMinOptions& options) {
  spec.Validate();
  const HybridSpec s = spec.Reduced();
  if (guess == InitialGuess::kZero)
    return MinimizeRankNonconvexFrom(spec, Eigen::VectorXd::Zero(s.parameters.size()), options);
  const RankMinResult passive = PassiveAssignment(spec, options);
  if (!passive.ok) {
    RankMinResult r = passive;
    r.ok = false;
    r.status = "initial guess 2: the passive assignment failed: " + passive.status;
    return r;
  }
  RankMinResult r = MinimizeRankNonconvexFrom(spec, passive.x, options);
  r.seconds += passive.seconds;
  return r;
}

RankMinResult MinimizeRankTrace(const HybridSpec& spec, const RankMinOptions& options) {
  spec.Validate();
  if (auto e = options.Validate()) throw InputError("hybrid.options." + *e, std::string("valid options"));
  const HybridSpec s = spec.Reduced();
  const int nx = static_cast<int>(s.parameters.size());
  const Eigen::MatrixXd B = s.InputMatrix();
  const AffineResiduals c = MakeAffineResiduals(s);
  const Eigen::VectorXd scales = ColumnScales(s, c);
  const int n = s.dofs(), nb = static_cast<int>(B.cols()), ne = static_cast<int>(c.c0.cols());
  const int m = nb + ne, size = n + m;
  const Eigen::VectorXd lo = s.Lower(), range = s.Upper() - s.Lower();
  if (!FiniteData(c, scales) || !range.allFinite()) {
    RankMinResult bad;
    bad.status = kNotFinite;
    bad.x = bad.x_start = lo;
    return bad;
  }

  optim::Problem p;
  optim::LinearMatrixInequality lmi;
  lmi.name = "[Y X; X^T Z] >= 0 (7.21)";
  // Constant part: X at x = lower (z = 0).
  lmi.F0 = Eigen::MatrixXd::Zero(size, size);
  const Eigen::MatrixXd X0 = RankMatrix(B, c, scales, lo);
  lmi.F0.topRightCorner(n, m) = X0;
  lmi.F0.bottomLeftCorner(m, n) = X0.transpose();
  // The modifications, scaled to z ∈ [0, 1]: ∂X/∂z_r = [0 | s_i C_i(:, r) range_r].
  std::vector<int> zvar;
  for (int r = 0; r < nx; ++r) {
    if (!(range(r) > 0)) continue;  // a fixed parameter stays in F0 (CSDP takes no fixed variables)
    const int v = p.AddVariable("x[" + std::to_string(r) + "]", 0.0, 1.0);
    zvar.push_back(r);
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, m);
    for (int i = 0; i < ne; ++i) D.col(nb + i) = scales(i) * range(r) * c.C[i].col(r);
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(size, size);
    F.topRightCorner(n, m) = D;
    F.bottomLeftCorner(m, n) = D.transpose();
    lmi.vars.push_back(v);
    lmi.F.push_back(std::move(F));
  }
  // Y (n × n) on [0, n), Z (m × m) on [n, size): one variable per upper-triangle entry.
  for (int block = 0; block < 2; ++block) {
    const int off = block == 0 ? 0 : n, dim = block == 0 ? n : m;
    for (int i = 0; i < dim; ++i)
      for (int j = i; j < dim; ++j) {
        const int v = p.AddVariable(std::string(block == 0 ? "Y" : "Z") + "[" + std::to_string(i) +
                                    "," + std::to_string(j) + "]");
        Eigen::MatrixXd F = Eigen::MatrixXd::Zero(size, size);
        F(off + i, off + j) = F(off + j, off + i) = 1.0;
        lmi.vars.push_back(v);
        lmi.F.push_back(std::move(F));
      }
  }
  bool finite = lmi.F0.allFinite();
  for (const auto& F : lmi.F) finite = finite && F.allFinite();
  if (!finite) {
    RankMinResult bad;
    bad.status = kNotFinite;
    bad.x = bad.x_start = lo;
    return bad;
  }
  p.AddLmi(std::move(lmi));
  Eigen::VectorXd cvec = Eigen::VectorXd::Zero(p.num_variables());
  {
    int v = static_cast<int>(zvar.size());
    for (int block = 0; block < 2; ++block) {
      const int dim = block == 0 ? n : m;
      for (int i = 0; i < dim; ++i)
        for (int j = i; j < dim; ++j, ++v)
          if (i == j) cvec(v) = 1.0;
    }
  }
  p.AddLinearCost(cvec);

  RankMinResult res;
  res.x_start = lo;
  std::string why;
  auto solver = Backend(options.sdp_solver, p, why);
  if (!solver) {
    res.status = why;
    res.x = lo;
    return res;
  }
  optim::SolveOptions so;
  so.max_iterations = options.max_iterations;
  so.tolerance = options.sdp_tolerance;
  const optim::Result r = solver->Solve(p, Eigen::VectorXd::Zero(p.num_variables()), so);
  res.solver = r.solver;
  res.status = StatusText(r);
  res.iterations = r.iterations;
  res.seconds = r.wall_seconds;
  res.x = lo;
  if (r.x.size() == p.num_variables() && r.x.allFinite()) {
    for (size_t k = 0; k < zvar.size(); ++k) res.x(zvar[k]) = lo(zvar[k]) + range(zvar[k]) * r.x(k);
    res.x = res.x.cwiseMax(s.Lower()).cwiseMin(s.Upper());
  }
  res.cost = r.cost;
  res.bounds_violation = BoundsViolation(s, res.x);
  res.rank_residual = RankResidual(RankMatrix(B, c, scales, res.x), nb);
  res.ok = r.ok();
  return res;
}

}  // namespace ew::hybrid
