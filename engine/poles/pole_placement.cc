#include "poles/pole_placement.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/input_error.h"
#include "optim/problem.h"
#include "optim/solver.h"

namespace ew::poles {
namespace {

using Complex = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string Num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
std::string Num(Complex z) {
  std::ostringstream s;
  s.precision(8);
  s << z.real() << (z.imag() < 0 ? "-" : "+") << std::abs(z.imag()) << "i";
  return s.str();
}

MatrixXcd Pencil(const SecondOrderSystem& sys, Complex mu) {
  return mu * mu * sys.M.cast<Complex>() + mu * sys.C.cast<Complex>() + sys.K.cast<Complex>();
}

// x = {q̇; q}: A = [−M⁻¹C −M⁻¹K; I 0], B = {M⁻¹b; 0}.
void StateSpace(const SecondOrderSystem& sys, MatrixXd& A, VectorXd& B) {
  const int n = sys.dofs();
  Eigen::PartialPivLU<MatrixXd> lu(sys.M);
  A = MatrixXd::Zero(2 * n, 2 * n);
  A.topLeftCorner(n, n) = -lu.solve(sys.C);
  A.topRightCorner(n, n) = -lu.solve(sys.K);
  A.bottomLeftCorner(n, n).setIdentity();
  B = VectorXd::Zero(2 * n);
  B.head(n) = lu.solve(sys.b);
}

}  // namespace

void SecondOrderSystem::Validate(const std::string& prefix) const {
  const long n = M.rows();
  if (n == 0 || M.cols() != n)
    throw InputError(prefix + ".M", "expected a non-empty square matrix, got " +
                     std::to_string(M.rows()) + " x " + std::to_string(M.cols()));
  auto check = [&](const MatrixXd& X, const char* name) {
    if (X.rows() != n || X.cols() != n)
      throw InputError(prefix + "." + name, "expected " + std::to_string(n) + " x " +
                       std::to_string(n) + " like M, got " + std::to_string(X.rows()) + " x " +
                       std::to_string(X.cols()));
    if (!X.allFinite()) throw InputError(prefix + "." + name, "expected finite entries");
  };
  check(M, "M");
  check(C, "C");
  check(K, "K");
  if (b.size() != n)
    throw InputError(prefix + ".b", "expected " + std::to_string(n) + " entries, got " +
                     std::to_string(b.size()));
  if (!b.allFinite() || b.norm() == 0.0)
    throw InputError(prefix + ".b", "expected a finite, nonzero vector");
  Eigen::JacobiSVD<MatrixXd> svd(M);
  const VectorXd s = svd.singularValues();
  if (!(s(n - 1) > 1e-13 * s(0)))
    throw InputError(prefix + ".M", "expected a nonsingular mass matrix (smallest singular value " +
                     Num(s(n - 1)) + ", largest " + Num(s(0)) + ")");
}

VectorXd BalancingScaling(const MatrixXd& A0) {
  MatrixXd A = A0;
  const int n = static_cast<int>(A.rows());
  VectorXd d = VectorXd::Ones(n);
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (int i = 0; i < n; ++i) {
      const double c = A.col(i).lpNorm<1>() - std::abs(A(i, i));
      const double r = A.row(i).lpNorm<1>() - std::abs(A(i, i));
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      double cc = c, rr = r;
      const double s = c + r;
      while (cc < rr / 2.0) { cc *= 2.0; rr /= 2.0; f *= 2.0; }
      while (cc >= rr * 2.0) { cc /= 2.0; rr *= 2.0; f /= 2.0; }
      if ((cc + rr) < 0.95 * s) {
        converged = false;
        d(i) *= f;
        A.col(i) *= f;
        A.row(i) /= f;
      }
    }
  }
  return d;  // D⁻¹ A D is balanced, D = diag(d)
}

CVec BalancedEigenvalues(const MatrixXd& A) {
  const VectorXd d = BalancingScaling(A);
  const MatrixXd Ab = d.cwiseInverse().asDiagonal() * A * d.asDiagonal();
  Eigen::EigenSolver<MatrixXd> eig(Ab, false);
  return eig.eigenvalues();
}

CVec OpenLoopPoles(const SecondOrderSystem& sys) {
  MatrixXd A;
  VectorXd B;
  StateSpace(sys, A, B);
  return BalancedEigenvalues(A);
}

double ControllabilityMeasure(const SecondOrderSystem& sys, Complex lambda) {
  Eigen::JacobiSVD<MatrixXcd> svd(Pencil(sys, lambda), Eigen::ComputeFullU);
  const Eigen::VectorXcd w = svd.matrixU().col(sys.dofs() - 1);
  return std::abs(w.dot(sys.b.cast<Complex>())) / sys.b.norm();  // dot conjugates w
}

CVec ReceptanceTimesB(const SecondOrderSystem& sys, Complex mu) {
  Eigen::PartialPivLU<MatrixXcd> lu(Pencil(sys, mu));
  return lu.solve(sys.b.cast<Complex>());
}

double CharacteristicResidual(const SecondOrderSystem& sys, const VectorXd& f, const VectorXd& g,
                              Complex mu) {
  const CVec t = ReceptanceTimesB(sys, mu);
  const Complex a = mu * (f.cast<Complex>().transpose() * t)(0);
  const Complex c = (g.cast<Complex>().transpose() * t)(0);
  return std::abs(1.0 + a + c) / (1.0 + std::abs(a) + std::abs(c));
}

PlacementResult PlacePoles(const SecondOrderSystem& sys, const CVec& targets,
                           const RegionSpec& region, const PlacementOptions& options,
                           const std::string& prefix) {
  sys.Validate(prefix + ".system");
  PlacementResult res;
  const int n = sys.dofs();
  res.n = n;
  res.desired = targets;
  res.p = static_cast<int>(targets.size());
  const int p = res.p;
  if (!targets.allFinite())
    throw InputError(prefix + ".targets", "expected finite poles");

  // Open loop and controllability (6.2).
  res.open_loop = OpenLoopPoles(sys);
  res.controllability.resize(2 * n);
  for (int i = 0; i < 2 * n; ++i) res.controllability(i) = ControllabilityMeasure(sys, res.open_loop(i));
  double rho = 0.0;
  for (int i = 0; i < 2 * n; ++i) rho = std::max(rho, std::abs(res.open_loop(i)));
  res.margin_used = options.margin > 0.0 ? options.margin : 1e-4 * std::max(rho, 1.0);

  auto fail = [&](std::string why) {
    res.ok = false;
    res.message = std::move(why);
    return res;
  };
  if (p == 0) return fail("no poles to assign: give at least one target");
  if (p > 2 * n)
    return fail(std::to_string(p) + " targets for a system with " + std::to_string(2 * n) +
                " poles: at most 2N can be assigned");
  for (int i = 0; i < 2 * n; ++i)
    if (res.controllability(i) < options.controllability_tolerance)
      return fail("open-loop pole " + Num(res.open_loop(i)) +
                  " is uncontrollable (rank condition (6.2) fails: |w^H b|/|b| = " +
                  Num(res.controllability(i)) + "): no feedback u = -f'q' - g'q moves it");

  // Self-conjugate targets: pair every non-real μ with its conjugate.
  std::vector<int> rows_of;  // targets that contribute rows (real ones, and Im > 0 of each pair)
  {
    std::vector<bool> used(p, false);
    for (int i = 0; i < p; ++i) {
      if (used[i]) continue;
      const Complex mu = targets(i);
      const double scale = std::max(1.0, std::abs(mu));
      if (std::abs(mu.imag()) <= options.conjugate_tolerance * scale) {
        used[i] = true;
        rows_of.push_back(i);
        continue;
      }
      int partner = -1;
      for (int j = 0; j < p; ++j)
        if (j != i && !used[j] && std::abs(targets(j) - std::conj(mu)) <= options.conjugate_tolerance * scale) {
          partner = j;
          break;
        }
      if (partner < 0)
        return fail("targets are not self-conjugate: " + prefix + ".targets[" + std::to_string(i) +
                    "] = " + Num(mu) + " has no conjugate among the targets");
      used[i] = used[partner] = true;
      rows_of.push_back(mu.imag() > 0 ? i : partner);
    }
  }

  // Real form of T (6.5) and the right-hand side of (6.4).
  MatrixXd T(p, 2 * n);
  VectorXd rhs(p);
  {
    int r = 0;
    for (int i : rows_of) {
      const Complex mu = targets(i);
      const CVec t = ReceptanceTimesB(sys, mu);
      Eigen::RowVectorXcd row(2 * n);
      row.head(n) = (mu * t).transpose();
      row.tail(n) = t.transpose();
      const double scale = std::max(1.0, std::abs(mu));
      if (std::abs(mu.imag()) <= options.conjugate_tolerance * scale) {
        T.row(r) = row.real();
        rhs(r++) = -1.0;
      } else {
        T.row(r) = row.real();
        rhs(r++) = -1.0;
        T.row(r) = row.imag();
        rhs(r++) = 0.0;
      }
    }
  }
  Eigen::JacobiSVD<MatrixXd> svd(T, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const VectorXd sv = svd.singularValues();
  if (!(sv(p - 1) > 1e-13 * sv(0)))
    return fail("the receptance matrix T of (6.5) has rank < p = " + std::to_string(p) +
                " (singular values " + Num(sv(0)) + " ... " + Num(sv(p - 1)) +
                "): a target repeated, or a target equal to an uncontrollable open-loop pole");
  // Minimum-norm solution (6.7) = pseudo-inverse, and the null space.
  VectorXd k0 = svd.matrixV().leftCols(p) *
                (sv.cwiseInverse().asDiagonal() * (svd.matrixU().leftCols(p).transpose() * rhs));
  res.f0 = k0.head(n);
  res.g0 = k0.tail(n);
  const int nf = 2 * n - p;
  VectorXd k = k0;

  MatrixXd A;
  VectorXd B;
  StateSpace(sys, A, B);

  if (nf > 0) {
    // Reduced coordinates. Any basis of ker T gives the same free poles (a similarity of the
    // reduced system); for conditioning we take it orthonormal in the scaled state
    // x̃ = D x = {√m_jj q̇_j / ω_s; √m_jj q_j} (ω_s the geometric mean of the smallest and
    // largest nonzero open-loop |λ|), where q̇ and q weigh alike: k̃ = D⁻¹k, T̃ = T D.
    double wmin = std::numeric_limits<double>::infinity(), wmax = 0.0;
    for (int i = 0; i < 2 * n; ++i) {
      const double a = std::abs(res.open_loop(i));
      if (a > 1e-12 * std::max(rho, 1e-300)) wmin = std::min(wmin, a);
      wmax = std::max(wmax, a);
    }
    const double ws = (wmax > 0.0 && std::isfinite(wmin)) ? std::sqrt(wmin * wmax) : 1.0;
    VectorXd dsc(2 * n);
    for (int j = 0; j < n; ++j) {
      const double mj = std::sqrt(std::max(std::abs(sys.M(j, j)), 1e-300));
      dsc(j) = mj / ws;
      dsc(n + j) = mj;
    }
    Eigen::JacobiSVD<MatrixXd> svd_s(T * dsc.asDiagonal(), Eigen::ComputeFullV);
    const MatrixXd Vt = svd_s.matrixV().rightCols(nf);
    const MatrixXd V = dsc.asDiagonal() * Vt;  // spans ker T
    const MatrixXd At = dsc.asDiagonal() * A * dsc.cwiseInverse().asDiagonal();
    const VectorXd Bt = dsc.asDiagonal() * B;
    const VectorXd kt0 = dsc.cwiseInverse().asDiagonal() * k0;
    const MatrixXd Ahat = Vt.transpose() * (At - Bt * kt0.transpose()) * Vt;
    const VectorXd Bhat = Vt.transpose() * Bt;
    VectorXd khat = VectorXd::Zero(nf);
    if (!region.parts.empty()) {
      // Balance Â (D⁻¹ÂD), scale l by σ, the region LMIs by 1/ω0.
      // Similarity G of the reduced system for the SDP: the real modal basis of Â (columns
      // Re v, Im v of its unit eigenvectors, after balancing) when it is well conditioned,
      // otherwise the balancing alone. Then Â_G = G⁻¹ÂG is nearly normal, X ⪰ I is a sensible
      // normalization, and k̂ = G⁻ᵀ k̂_G.
      const VectorXd d = BalancingScaling(Ahat);
      MatrixXd G = d.asDiagonal();
      {
        const MatrixXd Abal = d.cwiseInverse().asDiagonal() * Ahat * d.asDiagonal();
        Eigen::EigenSolver<MatrixXd> es(Abal, true);
        if (es.info() == Eigen::Success) {
          MatrixXd Gm(nf, nf);
          for (int i = 0; i < nf; ++i) {
            const Eigen::VectorXcd v = es.eigenvectors().col(i).normalized();
            const Complex lam = es.eigenvalues()(i);
            if (std::abs(lam.imag()) <= 1e-12 * std::max(1.0, std::abs(lam))) {
              Gm.col(i) = v.real().normalized();
            } else if (lam.imag() > 0) {
              Gm.col(i) = v.real();
              Gm.col(i + 1 < nf ? i + 1 : i) = v.imag();
            }
          }
          Eigen::JacobiSVD<MatrixXd> gs(Gm);
          const VectorXd gsv = gs.singularValues();
          // Eigen stores each conjugate pair adjacently (+ then −), which the loop assumes.
          if (gsv(nf - 1) > 1e-8 * gsv(0)) G = d.asDiagonal() * Gm;
        }
      }
      Eigen::PartialPivLU<MatrixXd> Glu(G);
      const MatrixXd Ab = Glu.solve(Ahat * G);
      // l is solved for as l/σ. The optimum does not depend on σ but CSDP's success does
      // (it reports infeasible or stalls for a σ too small): try σ = max(1, ‖k0‖)·100^j,
      // j = 0..3, and keep the first solved one; sdp_iterations counts all attempts.
      const double sigma0 = std::max(1.0, k0.norm());
      double sigma = sigma0;
      std::vector<std::pair<int, int>> xij;
      int lvar = 0, total_iterations = 0;
      optim::Result r;
      for (int attempt = 0; attempt < 4; ++attempt) {
        sigma = sigma0 * std::pow(100.0, attempt);
      xij.clear();
      res.sdp_blocks.clear();
      const VectorXd Bb = sigma * Glu.solve(Bhat);
      double omega0 = 1.0;
      {
        Eigen::EigenSolver<MatrixXd> e(Ab, false);
        for (int i = 0; i < nf; ++i) omega0 = std::max(omega0, std::abs(e.eigenvalues()(i)));
      }
      optim::Problem prob;
      for (int i = 0; i < nf; ++i)
        for (int j = i; j < nf; ++j) {
          prob.AddVariable("X[" + std::to_string(i) + "," + std::to_string(j) + "]");
          xij.emplace_back(i, j);
        }
      lvar = prob.AddVariables("l", nf);
      const int tau = prob.AddVariable("tau");
      auto E = [&](int i, int j) {
        MatrixXd m = MatrixXd::Zero(nf, nf);
        m(i, j) = 1.0;
        m(j, i) = 1.0;
        return m;
      };
      {  // X − I ⪰ 0
        optim::LinearMatrixInequality lmi;
        lmi.name = "X >= I";
        lmi.F0 = -MatrixXd::Identity(nf, nf);
        for (size_t v = 0; v < xij.size(); ++v) {
          lmi.vars.push_back(static_cast<int>(v));
          lmi.F.push_back(E(xij[v].first, xij[v].second));
        }
        prob.AddLmi(lmi);
        res.sdp_blocks.push_back(nf);
      }
      for (size_t k_part = 0; k_part < region.parts.size(); ++k_part) {
        const LmiRegion& part = region.parts[k_part];
        const int m = part.size();
        const MatrixXd Rt = part.R + (res.margin_used / part.margin_scale) * MatrixXd::Identity(m, m);
        auto F = [&](const MatrixXd& X, const MatrixXd& AXmBl) -> MatrixXd {
          MatrixXd out(m * nf, m * nf);
          for (int a = 0; a < m; ++a)
            for (int c = 0; c < m; ++c)
              out.block(a * nf, c * nf, nf, nf) =
                  Rt(a, c) * X + part.S(a, c) * AXmBl + part.S(c, a) * AXmBl.transpose();
          return -out / omega0;
        };
        optim::LinearMatrixInequality lmi;
        lmi.name = "region " + part.name;
        lmi.F0 = MatrixXd::Zero(m * nf, m * nf);
        for (size_t v = 0; v < xij.size(); ++v) {
          const MatrixXd Ev = E(xij[v].first, xij[v].second);
          lmi.vars.push_back(static_cast<int>(v));
          lmi.F.push_back(F(Ev, Ab * Ev));
        }
        for (int j = 0; j < nf; ++j) {
          MatrixXd ej = MatrixXd::Zero(1, nf);
          ej(0, j) = 1.0;
          lmi.vars.push_back(lvar + j);
          lmi.F.push_back(F(MatrixXd::Zero(nf, nf), -Bb * ej));
        }
        prob.AddLmi(lmi);
        res.sdp_blocks.push_back(m * nf);
      }
      {  // [τ l; lᵀ I] ⪰ 0  ⇔  τ ≥ ‖l‖²
        optim::LinearMatrixInequality lmi;
        lmi.name = "epigraph";
        lmi.F0 = MatrixXd::Zero(nf + 1, nf + 1);
        lmi.F0.bottomRightCorner(nf, nf).setIdentity();
        MatrixXd Et = MatrixXd::Zero(nf + 1, nf + 1);
        Et(0, 0) = 1.0;
        lmi.vars.push_back(tau);
        lmi.F.push_back(Et);
        for (int j = 0; j < nf; ++j) {
          MatrixXd El = MatrixXd::Zero(nf + 1, nf + 1);
          El(0, j + 1) = El(j + 1, 0) = 1.0;
          lmi.vars.push_back(lvar + j);
          lmi.F.push_back(El);
        }
        prob.AddLmi(lmi);
        res.sdp_blocks.push_back(nf + 1);
      }
      VectorXd c = VectorXd::Zero(prob.num_variables());
      c(tau) = 1.0;
      prob.AddLinearCost(c);
      res.sdp_variables = prob.num_variables();
      auto solver = optim::FindSolver(options.solver);
      if (!solver) return fail("unknown SDP solver '" + options.solver + "'");
      if (!solver->available()) return fail(solver->unavailable_reason());
      VectorXd x0 = VectorXd::Zero(prob.num_variables());
      r = solver->Solve(prob, x0);
      total_iterations += r.iterations;
      res.sdp_sigma = sigma;
      if (r.ok()) break;
      }
      res.sdp_status = std::string(optim::ToString(r.status)) +
                       (r.backend_message.empty() ? "" : " (" + r.backend_message + ")");
      res.sdp_iterations = total_iterations;
      res.sdp_seconds = r.wall_seconds;
      if (!r.ok())
        return fail("the LMI problem (6.17)-(6.18) has no solution with X >= I for the region " +
                    region.Describe() + " (margin " + Num(res.margin_used) + "): " + options.solver +
                    " " + res.sdp_status + "; the free poles cannot be placed there");
      MatrixXd X(nf, nf);
      for (size_t v = 0; v < xij.size(); ++v) {
        X(xij[v].first, xij[v].second) = r.x(static_cast<int>(v));
        X(xij[v].second, xij[v].first) = r.x(static_cast<int>(v));
      }
      const VectorXd l = r.x.segment(lvar, nf);
      // Balanced, scaled coordinates: k̂_bᵀ = σ l X⁻¹ and k̂ᵀ = k̂_bᵀ D⁻¹.
      const VectorXd khat_b = sigma * X.llt().solve(l);
      khat = G.transpose().partialPivLu().solve(khat_b);
    }
    k = k0 + V * khat;
    const MatrixXd Ared = Ahat - Bhat * khat.transpose();
    res.free_poles = BalancedEigenvalues(Ared);
  }
  // Iterative refinement of the assignment conditions T k = rhs (6.4): k = k0 + V k̂ meets them
  // only to the rounding of the large null-space part V k̂ (the four-bar: ‖g‖ = 4e8 for a
  // particular gain of 8.7e6); a minimum-norm correction T⁺(rhs − T k) lies in the row space of T
  // and is of the size of that rounding, so the free poles move by a negligible amount.
  // Without a region k is the pseudo-inverse solution itself and is left as it is.
  for (int sweep = 0; sweep < 2 && nf > 0 && !region.parts.empty() && k.allFinite(); ++sweep) {
    const VectorXd defect = rhs - T * k;
    k += svd.matrixV().leftCols(p) * (sv.cwiseInverse().asDiagonal() * (svd.matrixU().leftCols(p).transpose() * defect));
  }
  res.f = k.head(n);
  res.g = k.tail(n);
  if (!k.allFinite()) return fail("the gains are not finite");

  // Checks.
  res.residuals.resize(p);
  for (int i = 0; i < p; ++i) res.residuals(i) = CharacteristicResidual(sys, res.f, res.g, targets(i));
  res.assigned_residual_max = p > 0 ? res.residuals.maxCoeff() : 0.0;
  res.free_margins.resize(nf);
  res.free_pole_margin_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nf; ++i) {
    res.free_margins(i) = region.Margin(res.free_poles(i));
    res.free_pole_margin_min = std::min(res.free_pole_margin_min, res.free_margins(i));
  }
  res.free_poles_in_region = nf == 0 || res.free_pole_margin_min > 0.0;
  res.closed_loop = BalancedEigenvalues(A - B * k.transpose());
  res.assigned_closed_loop.resize(p);
  {
    std::vector<bool> taken(2 * n, false);
    for (int i = 0; i < p; ++i) {
      int best = -1;
      for (int j = 0; j < 2 * n; ++j)
        if (!taken[j] && (best < 0 || std::abs(res.closed_loop(j) - targets(i)) <
                                          std::abs(res.closed_loop(best) - targets(i))))
          best = j;
      taken[best] = true;
      res.assigned_closed_loop(i) = res.closed_loop(best);
    }
  }
  if (!res.free_poles_in_region)
    return fail("the synthesized gains leave a free pole outside " + region.Describe() +
                " (smallest margin " + Num(res.free_pole_margin_min) + ")");
  res.ok = true;
  res.message = std::to_string(p) + " poles assigned (largest relative residual " +
                Num(res.assigned_residual_max) + "), " + std::to_string(nf) + " free poles in " +
                region.Describe() + " (smallest margin " + Num(res.free_pole_margin_min) + ")";
  return res;
}

}  // namespace ew::poles
