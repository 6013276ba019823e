#include "assign/assignment_report.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

namespace ew::assign {

Mat ModifiedMass(const AssignmentSpec& spec, const Vec& x) {
  Mat M = spec.M;
  for (size_t r = 0; r < spec.parameters.size(); ++r)
    if (spec.parameters[r].dM.size() > 0) M += x[r] * spec.parameters[r].dM;
  return M;
}

Mat ModifiedStiffness(const AssignmentSpec& spec, const Vec& x) {
  Mat K = spec.K;
  for (size_t r = 0; r < spec.parameters.size(); ++r)
    if (spec.parameters[r].dK.size() > 0) K += x[r] * spec.parameters[r].dK;
  return K;
}

Modes SolveModes(const Mat& M, const Mat& K) {
  Modes out;
  const int n = static_cast<int>(M.rows());
  // A dof is massless when its mass row is zero to rounding of the largest mass (1e-12).
  const double mscale = std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  const double kscale = std::max(K.cwiseAbs().maxCoeff(), 1e-300);
  std::vector<int> keep, condense;
  for (int j = 0; j < n; ++j) {
    const bool massless = M.row(j).cwiseAbs().maxCoeff() <= 1e-12 * mscale;
    if (!massless) keep.push_back(j);
    else if (K.row(j).cwiseAbs().maxCoeff() <= 1e-12 * kscale) out.removed.push_back(j);
    else condense.push_back(j);
  }
  const int na = static_cast<int>(keep.size()), nc = static_cast<int>(condense.size());
  if (na == 0) {
    out.error = "no dof has mass";
    return out;
  }
  auto sub = [](const Mat& A, const std::vector<int>& r, const std::vector<int>& c) {
    Mat B(r.size(), c.size());
    for (size_t i = 0; i < r.size(); ++i)
      for (size_t j = 0; j < c.size(); ++j) B(i, j) = A(r[i], c[j]);
    return B;
  };
  Mat Ma = sub(M, keep, keep), Ka = sub(K, keep, keep);
  Mat T;  // u_c = T u_a (static condensation of the massless, connected dofs)
  if (nc > 0) {
    const Mat Kcc = sub(K, condense, condense), Kca = sub(K, condense, keep);
    Eigen::FullPivLU<Mat> lu(Kcc);
    if (!lu.isInvertible()) {
      out.error = "a massless auxiliary dof is connected only to other massless dofs (singular stiffness)";
      return out;
    }
    T = -lu.solve(Kca);
    Ka += Kca.transpose() * T;
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(0.5 * (Ka + Ka.transpose()), 0.5 * (Ma + Ma.transpose()));
  if (es.info() != Eigen::Success) {
    out.error = "the mass matrix of the kept dofs is not positive definite";
    return out;
  }
  out.frequency_hz = es.eigenvalues().unaryExpr([](double l) { return std::sqrt(std::max(l, 0.0)) / (2 * M_PI); });
  out.shapes = Mat::Zero(n, na);
  for (int i = 0; i < na; ++i) out.shapes(keep[i], Eigen::all) = es.eigenvectors().row(i);
  if (nc > 0) {
    const Mat uc = T * es.eigenvectors();
    for (int i = 0; i < nc; ++i) out.shapes(condense[i], Eigen::all) = uc.row(i);
  }
  return out;
}

double DesiredCosine(const TargetSpec& t, const Vec& u) {
  double ab = 0, aa = 0, bb = 0;
  for (size_t j = 0; j < t.entries.size(); ++j) {
    if (!t.entries[j].HasDesired()) continue;
    ab += t.entries[j].desired * u[j];
    aa += t.entries[j].desired * t.entries[j].desired;
    bb += u[j] * u[j];
  }
  return aa > 0 && bb > 0 ? std::abs(ab) / std::sqrt(aa * bb) : 0.0;
}

std::vector<MatchedPair> MatchTargets(const AssignmentSpec& spec, const Modes& modes, double band) {
  std::vector<MatchedPair> out;
  for (const TargetSpec& t : spec.targets) {
    MatchedPair m;
    m.target = t.name;
    m.target_hz = t.frequency_hz;
    bool any = false;
    for (int k = 0; k < modes.frequency_hz.size(); ++k)
      any = any || std::abs(modes.frequency_hz[k] - t.frequency_hz) <= band * t.frequency_hz;
    for (int k = 0; k < modes.frequency_hz.size(); ++k) {
      if (any && std::abs(modes.frequency_hz[k] - t.frequency_hz) > band * t.frequency_hz) continue;
      const double c = DesiredCosine(t, modes.shapes.col(k));
      const double d = std::abs(modes.frequency_hz[k] - t.frequency_hz);
      // Best cosine; within 1e-9 of it, the nearer frequency.
      if (m.mode < 0 || c > m.cosine + 1e-9 || (c > m.cosine - 1e-9 && d < std::abs(m.error_hz))) {
        m.mode = k;
        m.cosine = c;
        m.frequency_hz = modes.frequency_hz[k];
        m.error_hz = modes.frequency_hz[k] - t.frequency_hz;
      }
    }
    if (m.mode >= 0) {
      const Vec u = modes.shapes.col(m.mode);
      double ab = 0, bb = 0;
      for (size_t j = 0; j < t.entries.size(); ++j)
        if (t.entries[j].HasDesired()) {
          ab += t.entries[j].desired * u[j];
          bb += u[j] * u[j];
        }
      m.vector = bb > 0 ? Vec(u * (ab / bb)) : u;
    }
    out.push_back(std::move(m));
  }
  return out;
}

Mat FrequencyResponse(const Mat& M, const Mat& K, const std::vector<int>& outputs, int input,
                      const Vec& hz, double eta) {
  using C = std::complex<double>;
  const int n = static_cast<int>(M.rows());
  // Dofs without mass and connection (an auxiliary dof not added, or removed) would make the
  // dynamic stiffness singular: they respond with 0 and are left out of the solve.
  std::vector<int> keep(n, -1);
  int nk = 0;
  for (int j = 0; j < n; ++j)
    if (M.row(j).cwiseAbs().maxCoeff() > 0 || K.row(j).cwiseAbs().maxCoeff() > 0) keep[j] = nk++;
  Mat H = Mat::Zero(outputs.size(), hz.size());
  if (input < 0 || input >= n || keep[input] < 0) return H;
  Mat Mk(nk, nk), Kk(nk, nk);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (keep[i] >= 0 && keep[j] >= 0) {
        Mk(keep[i], keep[j]) = M(i, j);
        Kk(keep[i], keep[j]) = K(i, j);
      }
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(nk);
  f[keep[input]] = 1.0;
  for (int k = 0; k < hz.size(); ++k) {
    const double w = 2 * M_PI * hz[k];
    const Eigen::MatrixXcd D = Kk.cast<C>() * C(1.0, eta) - (w * w) * Mk.cast<C>();
    const Eigen::VectorXcd q = D.fullPivLu().solve(f);
    for (size_t i = 0; i < outputs.size(); ++i) {
      const int o = outputs[i];
      const double v = o >= 0 && o < n && keep[o] >= 0 ? std::abs(q[keep[o]]) : 0.0;
      H(i, k) = std::isfinite(v) ? v : 0.0;
    }
  }
  return H;
}

AssignmentReport MakeReport(const AssignmentSpec& spec, const Vec& x, double bounds_violation, double band) {
  AssignmentReport r;
  r.M = ModifiedMass(spec, x);
  r.K = ModifiedStiffness(spec, x);
  r.original = SolveModes(spec.M, spec.K);
  r.modified = SolveModes(r.M, r.K);
  r.before = MatchTargets(spec, r.original, band);
  r.after = MatchTargets(spec, r.modified, band);
  r.bounds_violation = bounds_violation;
  return r;
}

}  // namespace ew::assign
