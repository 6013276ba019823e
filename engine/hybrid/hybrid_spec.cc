#include "hybrid/hybrid_spec.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/input_error.h"

namespace ew::hybrid {
namespace {

std::string Str(int v) { return std::to_string(v); }

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

bool Symmetric(const Eigen::MatrixXd& A) {
  const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
  return (A - A.transpose()).cwiseAbs().maxCoeff() <= 1e-10 * scale;
}

Eigen::MatrixXd Remove(const Eigen::MatrixXd& A, const std::vector<int>& keep) {
  if (A.size() == 0) return A;
  Eigen::MatrixXd R(keep.size(), keep.size());
  for (size_t i = 0; i < keep.size(); ++i)
    for (size_t j = 0; j < keep.size(); ++j) R(i, j) = A(keep[i], keep[j]);
  return R;
}

}  // namespace

void HybridSpec::Validate(const std::string& prefix, const std::string& vector_key) const {
  const int n = dofs();
  if (n == 0 || M.cols() != n || K.rows() != n || K.cols() != n)
    throw InputError(prefix + ".K", "M and K must be square of one size (M is " + Str(M.rows()) +
                                        "x" + Str(M.cols()) + ", K is " + Str(K.rows()) + "x" +
                                        Str(K.cols()) + ")");
  if (!M.allFinite() || !K.allFinite()) throw InputError(prefix + ".M", "M and K must be finite");
  if (!Symmetric(M)) throw InputError(prefix + ".M", "M must be symmetric");
  if (!Symmetric(K)) throw InputError(prefix + ".K", "K must be symmetric");
  if (!dof_names.empty() && static_cast<int>(dof_names.size()) != n)
    throw InputError(prefix + ".dof_names", Str(n) + " names", Str(dof_names.size()));
  std::set<int> fixed;
  for (size_t a = 0; a < clamped.size(); ++a) {
    const std::string p = prefix + ".clamped[" + Str(a) + "]";
    if (clamped[a] < 0 || clamped[a] >= n) throw InputError(p, "a dof in 0.." + Str(n - 1), Str(clamped[a]));
    fixed.insert(clamped[a]);
  }
  if (static_cast<int>(fixed.size()) >= n) throw InputError(prefix + ".clamped", "every dof is clamped");
  for (size_t r = 0; r < parameters.size(); ++r) {
    const auto& q = parameters[r];
    const std::string p = prefix + ".parameters[" + Str(r) + "]";
    if (!std::isfinite(q.lower) || !std::isfinite(q.upper))
      throw InputError(p + ".bounds", "finite bounds", Num(q.lower) + " .. " + Num(q.upper));
    if (q.lower > q.upper)
      throw InputError(p + ".bounds", "lower <= upper", "lower " + Num(q.lower) + " > upper " + Num(q.upper));
    for (const auto* T : {&q.dM, &q.dK}) {
      const std::string f = p + (T == &q.dM ? ".dM" : ".dK");
      if (T->size() == 0) continue;
      if (T->rows() != n || T->cols() != n)
        throw InputError(f, Str(n) + "x" + Str(n), Str(T->rows()) + "x" + Str(T->cols()));
      if (!T->allFinite() || !Symmetric(*T)) throw InputError(f, "a finite symmetric matrix");
    }
  }
  if (targets.empty()) throw InputError(prefix + ".targets", "at least one desired eigenpair");
  for (size_t i = 0; i < targets.size(); ++i) {
    const auto& t = targets[i];
    const std::string p = prefix + ".targets[" + Str(i) + "]";
    if (!(t.frequency_hz > 0) || !std::isfinite(t.frequency_hz))
      throw InputError(p + ".frequency_hz", "a positive frequency", Num(t.frequency_hz));
    if (t.u.size() != n)
      throw InputError(p + "." + vector_key, "a vector of " + Str(n) + " entries (one per dof)",
                       Str(t.u.size()) + " entries");
    if (!t.u.allFinite()) throw InputError(p + "." + vector_key, "finite entries");
    if (t.u.norm() == 0) throw InputError(p + "." + vector_key, "a nonzero vector");
    for (int d : fixed)
      if (t.u(d) != 0)
        throw InputError(p + "." + vector_key + "[" + Str(d) + "]", "0 (dof " + Str(d) + " is clamped)",
                         Num(t.u(d)));
  }
  if (actuators.empty()) throw InputError(prefix + ".actuators", "at least one actuated dof");
  std::set<int> seen;
  for (size_t a = 0; a < actuators.size(); ++a) {
    const std::string p = prefix + ".actuators[" + Str(a) + "]";
    const int d = actuators[a];
    if (d < 0 || d >= n) throw InputError(p, "a dof in 0.." + Str(n - 1), Str(d));
    if (fixed.count(d))
      throw InputError(p, "dof " + Str(d) + " is clamped: a force there does not act on the structure");
    if (!seen.insert(d).second) throw InputError(p, "dof " + Str(d) + " is actuated twice (B would lose rank)");
  }
}

HybridSpec HybridSpec::Reduced() const {
  if (clamped.empty()) return *this;
  std::vector<int> keep, index(dofs(), -1);
  for (int j = 0; j < dofs(); ++j)
    if (std::find(clamped.begin(), clamped.end(), j) == clamped.end()) {
      index[j] = static_cast<int>(keep.size());
      keep.push_back(j);
    }
  HybridSpec r;
  r.M = Remove(M, keep);
  r.K = Remove(K, keep);
  for (int j : keep)
    if (!dof_names.empty()) r.dof_names.push_back(dof_names[j]);
  for (auto q : parameters) {
    q.dM = Remove(q.dM, keep);
    q.dK = Remove(q.dK, keep);
    r.parameters.push_back(std::move(q));
  }
  for (auto t : targets) {
    Eigen::VectorXd u(keep.size());
    for (size_t j = 0; j < keep.size(); ++j) u(j) = t.u(keep[j]);
    t.u = u;
    r.targets.push_back(std::move(t));
  }
  for (int a : actuators) r.actuators.push_back(index[a]);
  return r;
}

Eigen::MatrixXd HybridSpec::InputMatrix() const {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(dofs(), actuators.size());
  for (size_t a = 0; a < actuators.size(); ++a) B(actuators[a], a) = 1.0;
  return B;
}

Eigen::MatrixXd HybridSpec::ModifiedMass(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd R = M;
  for (size_t r = 0; r < parameters.size(); ++r)
    if (parameters[r].dM.size()) R += x(r) * parameters[r].dM;
  return R;
}

Eigen::MatrixXd HybridSpec::ModifiedStiffness(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd R = K;
  for (size_t r = 0; r < parameters.size(); ++r)
    if (parameters[r].dK.size()) R += x(r) * parameters[r].dK;
  return R;
}

assign::AssignmentSpec HybridSpec::ToAssignment() const {
  assign::AssignmentSpec s;
  s.M = M;
  s.K = K;
  s.dof_names = dof_names;
  s.parameters = parameters;
  for (const auto& t : targets) {
    assign::TargetSpec a;
    a.name = t.name;
    a.frequency_hz = t.frequency_hz;
    for (int j = 0; j < t.u.size(); ++j) a.entries.push_back(assign::EntrySpec::Prescribed(t.u(j)));
    s.targets.push_back(std::move(a));
  }
  return s;
}

Eigen::VectorXd HybridSpec::Lower() const {
  Eigen::VectorXd v(parameters.size());
  for (size_t r = 0; r < parameters.size(); ++r) v(r) = parameters[r].lower;
  return v;
}

Eigen::VectorXd HybridSpec::Upper() const {
  Eigen::VectorXd v(parameters.size());
  for (size_t r = 0; r < parameters.size(); ++r) v(r) = parameters[r].upper;
  return v;
}

Eigen::MatrixXd AffineResiduals::At(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd c = c0;
  for (size_t i = 0; i < C.size(); ++i) c.col(i) += C[i] * x;
  return c;
}

AffineResiduals MakeAffineResiduals(const HybridSpec& spec) {
  const int n = spec.dofs();
  const int ne = static_cast<int>(spec.targets.size());
  const int nx = static_cast<int>(spec.parameters.size());
  AffineResiduals a;
  a.c0.resize(n, ne);
  for (int i = 0; i < ne; ++i) {
    const double w = 2 * M_PI * spec.targets[i].frequency_hz;
    const Eigen::VectorXd& u = spec.targets[i].u;
    a.c0.col(i) = (spec.K - w * w * spec.M) * u;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, nx);
    for (int r = 0; r < nx; ++r) {
      const auto& q = spec.parameters[r];
      if (q.dK.size()) C.col(r) += q.dK * u;
      if (q.dM.size()) C.col(r) -= w * w * (q.dM * u);
    }
    a.C.push_back(std::move(C));
  }
  return a;
}

Eigen::VectorXd ColumnScales(const HybridSpec& spec, const AffineResiduals& c) {
  Eigen::VectorXd s(c.c0.cols());
  for (int i = 0; i < s.size(); ++i) {
    double norm = c.c0.col(i).norm();
    if (!(norm > 0)) norm = (spec.K * spec.targets[i].u).norm();
    s(i) = norm > 0 ? 1.0 / norm : 1.0;
  }
  return s;
}

Eigen::MatrixXd RankMatrix(const Eigen::MatrixXd& B, const AffineResiduals& c,
                           const Eigen::VectorXd& scales, const Eigen::VectorXd& x) {
  Eigen::MatrixXd X(B.rows(), B.cols() + c.c0.cols());
  X.leftCols(B.cols()) = B;
  X.rightCols(c.c0.cols()) = c.At(x) * scales.asDiagonal();
  return X;
}

double RankResidual(const Eigen::MatrixXd& X, int nb) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(X.leftCols(nb));
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(X.rows(), nb);
  double worst = 0.0;
  for (Eigen::Index i = nb; i < X.cols(); ++i) {
    const Eigen::VectorXd c = X.col(i);
    const double norm = c.norm();
    if (norm > 0) worst = std::max(worst, (c - Q * (Q.transpose() * c)).norm() / norm);
  }
  return worst;
}

}  // namespace ew::hybrid
