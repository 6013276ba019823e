#include "assign/assignment_problem.h"

#include "assign/bounded_least_squares.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace ew::assign {

namespace {

double MaxAbs(const Mat& A) { return A.size() == 0 ? 0.0 : A.cwiseAbs().maxCoeff(); }

// ω_h² dM_r − dK_r, N × N (an empty topology is zero).
Mat Dynamic(const ModificationParameter& p, double w2, int n) {
  Mat D = Mat::Zero(n, n);
  if (p.dM.size() > 0) D += w2 * p.dM;
  if (p.dK.size() > 0) D -= p.dK;
  return D;
}

double Omega2(const TargetSpec& t) {
  const double w = 2 * M_PI * t.frequency_hz;
  return w * w;
}

}  // namespace

AssignmentProblem::AssignmentProblem(const AssignmentSpec& spec) : spec_(&spec) {
  const int n = spec.dofs(), ne = static_cast<int>(spec.targets.size());
  nx_ = static_cast<int>(spec.parameters.size());
  scale_.resize(nx_);
  for (int r = 0; r < nx_; ++r) {
    const double s = std::max(std::abs(spec.parameters[r].lower), std::abs(spec.parameters[r].upper));
    scale_[r] = s > 0 ? s : 1.0;
  }
  // Unknowns: one per unknown entry, or per shared label within a target.
  unknown_of_.assign(ne, std::vector<int>(n, -1));
  for (int h = 0; h < ne; ++h) {
    std::map<std::string, int> shared;
    for (int j = 0; j < n; ++j) {
      const EntrySpec& e = spec.targets[h].entries[j];
      if (e.prescribed) continue;
      if (!e.shared.empty()) {
        auto it = shared.find(e.shared);
        if (it != shared.end()) {
          unknown_of_[h][j] = it->second;
          unknowns_[it->second].entries.push_back(j);
          continue;
        }
        shared[e.shared] = static_cast<int>(unknowns_.size());
      }
      unknown_of_[h][j] = static_cast<int>(unknowns_.size());
      const std::string name = e.shared.empty()
          ? "u[" + std::to_string(h) + "][" + std::to_string(j) + "]"
          : "u[" + std::to_string(h) + "][" + e.shared + "]";
      unknowns_.push_back({h, {j}, e.lower, e.upper, name});
    }
  }
  const int ny = this->ny(), nz = nx_ + ny;
  rho_ = 0.0;
  for (const TargetSpec& t : spec.targets) rho_ = std::max({rho_, Omega2(t) * MaxAbs(spec.M), MaxAbs(spec.K)});
  if (!(rho_ > 0)) rho_ = 1.0;

  const bool penalized = spec.regularization.gamma > 0 && !spec.regularization.parameters.empty();
  const int eigen_rows = n * ne;
  const int rows = eigen_rows + (penalized ? static_cast<int>(spec.regularization.parameters.size()) : 0);
  r0_ = Vec::Zero(rows);
  Jz_ = Mat::Zero(rows, nz);
  std::vector<Vec> term_columns;
  for (int h = 0; h < ne; ++h) {
    const TargetSpec& t = spec.targets[h];
    const double w2 = Omega2(t), c = std::sqrt(t.weight) / rho_;
    const Mat A = w2 * spec.M - spec.K;
    Vec u0 = Vec::Zero(n);
    for (int j = 0; j < n; ++j)
      if (t.entries[j].prescribed) u0[j] = t.entries[j].value;
    auto block = [&](Mat& J) { return J.middleRows(h * n, n); };
    r0_.segment(h * n, n) = c * A * u0;
    std::vector<Vec> E(ny);  // E[:, s] restricted to the unknowns of this target
    for (int s = 0; s < ny; ++s) {
      if (unknowns_[s].target != h) continue;
      E[s] = Vec::Zero(n);
      for (int j : unknowns_[s].entries) E[s][j] = 1.0;
      block(Jz_).col(nx_ + s) = c * A * E[s];
    }
    for (int r = 0; r < nx_; ++r) {
      const Mat D = Dynamic(spec.parameters[r], w2, n) * (c * scale_[r]);
      block(Jz_).col(r) = D * u0;
      for (int s = 0; s < ny; ++s) {
        if (unknowns_[s].target != h) continue;
        Vec col = Vec::Zero(rows);
        col.segment(h * n, n) = D * E[s];
        if (col.cwiseAbs().maxCoeff() == 0.0) continue;  // x_r does not act on this entry
        terms_.push_back({r, nx_ + s});
        term_columns.push_back(std::move(col));
      }
    }
  }
  if (penalized) {
    const double c = std::sqrt(spec.regularization.gamma) / rho_;
    for (size_t k = 0; k < spec.regularization.parameters.size(); ++k) {
      const int r = spec.regularization.parameters[k];
      Jz_(eigen_rows + k, r) = c * scale_[r] / spec.parameters[r].upper;
    }
  }
  Jw_ = Mat::Zero(rows, static_cast<int>(terms_.size()));
  for (size_t i = 0; i < terms_.size(); ++i) Jw_.col(i) = term_columns[i];

  for (int r = 0; r < nx_; ++r)
    base_.AddVariable(spec.parameters[r].name, spec.parameters[r].lower / scale_[r],
                      spec.parameters[r].upper / scale_[r]);
  for (const Unknown& u : unknowns_) base_.AddVariable(u.name, u.lower, u.upper);
  if (!spec.constraints.empty()) {
    const int nc = static_cast<int>(spec.constraints.size());
    Mat A = Mat::Zero(nc, nz);
    Vec lo(nc), hi(nc);
    for (int k = 0; k < nc; ++k) {
      const LinearConstraintSpec& lc = spec.constraints[k];
      for (const ConstraintTerm& term : lc.terms) {
        if (term.parameter >= 0) A(k, term.parameter) += term.coefficient * scale_[term.parameter];
        else A(k, nx_ + unknown_of_[term.target][term.entry]) += term.coefficient;
      }
      lo[k] = lc.lower;
      hi[k] = lc.upper;
    }
    base_.AddLinearConstraint("assignment constraints (eq. 2.1)", A, lo, hi);
    Ac_ = A;
    ac_lo_ = lo;
    ac_hi_ = hi;
  } else {
    Ac_ = Mat::Zero(0, nz);
  }
}

double AssignmentProblem::ScaledCost(const Vec& z) const {
  Vec w(terms_.size());
  for (size_t i = 0; i < terms_.size(); ++i) w[i] = z[terms_[i].x] * z[terms_[i].y];
  return (r0_ + Jz_ * z + Jw_ * w).squaredNorm();
}

void AssignmentProblem::Affine(const Vec& z, bool x_block, Mat& A, Vec& b) const {
  const int first = x_block ? 0 : nx_, count = x_block ? nx_ : ny();
  A = Jz_.middleCols(first, count);
  b = r0_ + Jz_ * z - A * z.segment(first, count);
  // w_i = x̂_r y_s: its column joins x̂_r's (scaled by the held y_s) or y_s's (by the held x̂_r).
  for (size_t i = 0; i < terms_.size(); ++i) {
    const int r = terms_[i].x, s = terms_[i].y;
    if (x_block) A.col(r) += Jw_.col(i) * z[s];
    else A.col(s - nx_) += Jw_.col(i) * z[r];
  }
}

Vec AssignmentProblem::SolveBlock(const Vec& z, bool x_block) const {
  const int first = x_block ? 0 : nx_, count = x_block ? nx_ : ny();
  if (count == 0) return z;
  Mat A;
  Vec b;
  Affine(z, x_block, A, b);
  const Vec lo = base_.lower_bounds().segment(first, count), hi = base_.upper_bounds().segment(first, count);
  const Mat C = Ac_.middleCols(first, count);
  const Vec held = Ac_ * z - C * z.segment(first, count);
  Vec clo(Ac_.rows()), chi(Ac_.rows());
  if (Ac_.rows() > 0) {
    clo = ac_lo_ - held;
    chi = ac_hi_ - held;
  }
  const BoundedLeastSquaresResult r = SolveBoundedLeastSquares(A, b, lo, hi, C, clo, chi, z.segment(first, count));
  Vec out = z;
  // The active-set result is no worse than the (clipped) start by construction; keep z if
  // rounding says otherwise.
  Vec candidate = z;
  candidate.segment(first, count) = r.v;
  if (ScaledCost(candidate) <= ScaledCost(z) || BoundsViolation(z) > 0) out = candidate;
  return out;
}

Vec AssignmentProblem::SolveXGivenY(const Vec& z) const { return SolveBlock(z, true); }
Vec AssignmentProblem::SolveYGivenX(const Vec& z) const { return SolveBlock(z, false); }

Vec AssignmentProblem::AlternatingLeastSquares(const Vec& z0, int sweeps, double rel_tol, double abs_tol,
                                               int* done) const {
  Vec z = z0;
  double cost = ScaledCost(z);
  int k = 0;
  while (k < sweeps && cost > abs_tol) {
    z = SolveYGivenX(SolveXGivenY(z));
    ++k;
    const double next = ScaledCost(z);
    const bool stalled = next > cost * (1 - rel_tol);
    cost = next;
    if (stalled) break;
  }
  if (done) *done = k;
  return z;
}

optim::McCormickHomotopy AssignmentProblem::Homotopy() const {
  optim::BilinearResidual res;
  res.residuals = static_cast<int>(r0_.size());
  const Vec r0 = r0_;
  const Mat Jz = Jz_, Jw = Jw_;
  res.value = [r0, Jz, Jw](const Vec& z, const Vec& w, Vec& r) { r = r0 + Jz * z + Jw * w; };
  res.jacobian = [Jz, Jw](const Vec&, const Vec&, Mat& dz, Mat& dw) {
    dz = Jz;
    dw = Jw;
  };
  return optim::McCormickHomotopy(base_, terms_, std::move(res));
}

optim::Problem AssignmentProblem::Original() const {
  if (!terms_.empty()) return Homotopy().Original();
  // No bilinear term (complete assignment, or unknowns no parameter acts on): linear least squares.
  optim::Problem p = base_;
  const Vec r0 = r0_;
  const Mat Jz = Jz_;
  p.AddLeastSquaresCost(
      "eigenproblem residual (eq. 2.3)", static_cast<int>(r0.size()),
      [r0, Jz](const Vec& z, Vec& r) { r = r0 + Jz * z; }, [Jz](const Vec&, Mat& J) { J = Jz; });
  return p;
}

Vec AssignmentProblem::Z(const Vec& x, const Vec& y) const {
  Vec z(nz());
  z << x.cwiseQuotient(scale_), y;
  return z;
}

std::vector<Vec> AssignmentProblem::Vectors(const Vec& z) const {
  const AssignmentSpec& spec = *spec_;
  std::vector<Vec> u;
  for (size_t h = 0; h < spec.targets.size(); ++h) {
    Vec v(spec.dofs());
    for (int j = 0; j < spec.dofs(); ++j) {
      const int s = unknown_of_[h][j];
      v[j] = s < 0 ? spec.targets[h].entries[j].value : z[nx_ + s];
    }
    u.push_back(std::move(v));
  }
  return u;
}

double AssignmentProblem::Residual(const Vec& z) const {
  const AssignmentSpec& spec = *spec_;
  const Vec x = X(z);
  Mat M = spec.M, K = spec.K;
  for (int r = 0; r < nx_; ++r) {
    if (spec.parameters[r].dM.size() > 0) M += x[r] * spec.parameters[r].dM;
    if (spec.parameters[r].dK.size() > 0) K += x[r] * spec.parameters[r].dK;
  }
  const std::vector<Vec> u = Vectors(z);
  double f = 0.0;
  for (size_t h = 0; h < spec.targets.size(); ++h)
    f += spec.targets[h].weight * ((Omega2(spec.targets[h]) * M - K) * u[h]).squaredNorm();
  return f;
}

double AssignmentProblem::Penalty(const Vec& z) const {
  const AssignmentSpec& spec = *spec_;
  const Vec x = X(z);
  double p = 0.0;
  for (int r : spec.regularization.parameters) p += std::pow(x[r] / spec.parameters[r].upper, 2);
  return spec.regularization.gamma * p;
}

double AssignmentProblem::BoundsViolation(const Vec& z) const {
  const AssignmentSpec& spec = *spec_;
  const Vec x = X(z);
  double v = 0.0;
  for (int r = 0; r < nx_; ++r)
    v = std::max({v, spec.parameters[r].lower - x[r], x[r] - spec.parameters[r].upper});
  for (int s = 0; s < ny(); ++s) v = std::max({v, unknowns_[s].lower - z[nx_ + s], z[nx_ + s] - unknowns_[s].upper});
  for (const LinearConstraintSpec& lc : spec.constraints) {
    double a = 0.0;
    for (const ConstraintTerm& t : lc.terms)
      a += t.coefficient * (t.parameter >= 0 ? x[t.parameter] : z[nx_ + unknown_of_[t.target][t.entry]]);
    v = std::max({v, lc.lower - a, a - lc.upper});
  }
  return v;
}

Vec AssignmentProblem::DefaultStart() const {
  Vec z(nz());
  const Vec lo = base_.lower_bounds(), hi = base_.upper_bounds();
  for (int r = 0; r < nx_; ++r) z[r] = std::clamp(0.0, lo[r], hi[r]);
  for (int s = 0; s < ny(); ++s) z[nx_ + s] = 0.5 * (lo[nx_ + s] + hi[nx_ + s]);
  return z;
}

}  // namespace ew::assign
