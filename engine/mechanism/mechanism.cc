#include "mechanism/mechanism.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"

namespace ew::mechanism {

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The link joining joints i and j, or −1.
int LinkBetween(const MechanismSpec& s, int i, int j) {
  for (size_t l = 0; l < s.links.size(); ++l)
    if ((s.links[l].a == i && s.links[l].b == j) || (s.links[l].a == j && s.links[l].b == i)) return (int)l;
  return -1;
}

int OtherEnd(const Link& l, int j) { return l.a == j ? l.b : l.a; }

bool IsActuatedLink(const MechanismSpec& s, int l) {
  for (const auto& a : s.actuated)
    if (a.link == l) return true;
  return false;
}

// Unknowns: the positions of the non-ground joints (2 each). Equations: two per actuated link
// (P_j − P_g − L e(q) = 0), one per other link (½(|P_a − P_b|² − L²) = 0).
struct Closure {
  std::vector<int> var;  // joint -> first unknown index, −1 for ground
  long n = 0;            // unknowns
  long eqs = 0;
};

Closure NumberClosure(const MechanismSpec& s) {
  Closure c;
  c.var.assign(s.joints.size(), -1);
  for (size_t j = 0; j < s.joints.size(); ++j)
    if (!s.joints[j].ground) {
      c.var[j] = (int)c.n;
      c.n += 2;
    }
  for (size_t l = 0; l < s.links.size(); ++l) c.eqs += IsActuatedLink(s, (int)l) ? 2 : 1;
  return c;
}

Eigen::Vector2d E(double q) { return {std::cos(q), std::sin(q)}; }
Eigen::Vector2d Ep(double q) { return {-std::sin(q), std::cos(q)}; }

// Φ(P, q) and its Jacobian in the unknowns.
void Residual(const MechanismSpec& s, const Closure& c, const Eigen::MatrixXd& P, const Eigen::VectorXd& q,
              Eigen::VectorXd& phi, Eigen::MatrixXd& J) {
  phi = Eigen::VectorXd::Zero(c.eqs);
  J = Eigen::MatrixXd::Zero(c.eqs, c.n);
  long row = 0;
  for (size_t l = 0; l < s.links.size(); ++l) {
    const Link& L = s.links[l];
    int k = -1;
    for (size_t a = 0; a < s.actuated.size(); ++a)
      if (s.actuated[a].link == (int)l) k = (int)a;
    if (k >= 0) {
      const int g = s.actuated[k].joint, j = OtherEnd(L, g);
      const Eigen::Vector2d r = P.row(j).transpose() - P.row(g).transpose() - L.length * E(q(k));
      phi.segment<2>(row) = r;
      if (c.var[j] >= 0) J.block<2, 2>(row, c.var[j]) += Eigen::Matrix2d::Identity();
      if (c.var[g] >= 0) J.block<2, 2>(row, c.var[g]) -= Eigen::Matrix2d::Identity();
      row += 2;
    } else {
      const Eigen::Vector2d d = P.row(L.a).transpose() - P.row(L.b).transpose();
      phi(row) = 0.5 * (d.squaredNorm() - L.length * L.length);
      if (c.var[L.a] >= 0) J.block<1, 2>(row, c.var[L.a]) += d.transpose();
      if (c.var[L.b] >= 0) J.block<1, 2>(row, c.var[L.b]) -= d.transpose();
      row += 1;
    }
  }
}

// The rate (per unit of the unknowns' rate) of joint j from a vector of unknown rates.
Eigen::Vector2d JointRate(const Closure& c, const Eigen::VectorXd& x, int j) {
  return c.var[j] >= 0 ? Eigen::Vector2d(x.segment<2>(c.var[j])) : Eigen::Vector2d::Zero();
}

// Mesh and full numbering.
struct Mesh {
  std::vector<Node> nodes;
  std::vector<Element> elements;
  std::vector<std::string> names;  // nodal dofs
  std::vector<bool> fixed;
  long nb = 0;
  std::vector<long> end_rotation_a, end_rotation_b;  // per link: full dof of its end rotations
};

Mesh BuildMesh(const MechanismSpec& s, const Eigen::MatrixXd& P) {
  Mesh m;
  const long nj = (long)s.joints.size();
  for (long j = 0; j < nj; ++j) {
    m.names.push_back(s.joints[j].name + ".x");
    m.names.push_back(s.joints[j].name + ".y");
    m.fixed.push_back(s.joints[j].ground);
    m.fixed.push_back(s.joints[j].ground);
  }
  long next = 2 * nj;
  auto add = [&](const std::string& name) {
    m.names.push_back(name);
    m.fixed.push_back(false);
    return next++;
  };
  for (size_t l = 0; l < s.links.size(); ++l) {
    const Link& L = s.links[l];
    const Eigen::Vector2d pa = P.row(L.a).transpose(), pb = P.row(L.b).transpose();
    const Eigen::Vector2d d = pb - pa;
    const double angle = std::atan2(d.y(), d.x());
    std::vector<int> chain;
    Node na;
    na.r = pa;
    na.x = 2L * L.a;
    na.y = 2L * L.a + 1;
    na.th = add(L.name + "@" + s.joints[L.a].name + ".th");
    na.link = (int)l;
    na.joint = L.a;
    na.xi = 0.0;
    m.end_rotation_a.push_back(na.th);
    chain.push_back((int)m.nodes.size());
    m.nodes.push_back(na);
    for (int k = 1; k < L.elements; ++k) {
      Node ni;
      ni.xi = (double)k / L.elements;
      ni.r = pa + ni.xi * d;
      const std::string base = L.name + "#" + std::to_string(k);
      ni.x = add(base + ".x");
      ni.y = add(base + ".y");
      ni.th = add(base + ".th");
      ni.link = (int)l;
      chain.push_back((int)m.nodes.size());
      m.nodes.push_back(ni);
    }
    Node nb;
    nb.r = pb;
    nb.x = 2L * L.b;
    nb.y = 2L * L.b + 1;
    nb.th = add(L.name + "@" + s.joints[L.b].name + ".th");
    nb.link = (int)l;
    nb.joint = L.b;
    nb.xi = 1.0;
    m.end_rotation_b.push_back(nb.th);
    chain.push_back((int)m.nodes.size());
    m.nodes.push_back(nb);
    for (size_t e = 0; e + 1 < chain.size(); ++e)
      m.elements.push_back({(int)l, chain[e], chain[e + 1], d.norm() / L.elements, angle});
  }
  m.nb = next;
  return m;
}

// Element matrices in global dofs (x_a, y_a, θ_a, x_b, y_b, θ_b).
void ElementMatrices(const Section& sec, double l, double angle, Eigen::Matrix<double, 6, 6>& Kg,
                     Eigen::Matrix<double, 6, 6>& Mg) {
  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero(), M = K, T = K;
  const double ea = sec.E * sec.A / l, ej = sec.E * sec.J / (l * l * l);
  K(0, 0) = K(3, 3) = ea;
  K(0, 3) = K(3, 0) = -ea;
  const int bi[4] = {1, 2, 4, 5};
  const double kb[4][4] = {{12, 6 * l, -12, 6 * l},
                           {6 * l, 4 * l * l, -6 * l, 2 * l * l},
                           {-12, -6 * l, 12, -6 * l},
                           {6 * l, 2 * l * l, -6 * l, 4 * l * l}};
  const double mb[4][4] = {{156, 22 * l, 54, -13 * l},
                           {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                           {54, 13 * l, 156, -22 * l},
                           {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
  const double m = sec.rhoA * l;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      K(bi[i], bi[j]) = ej * kb[i][j];
      M(bi[i], bi[j]) = m / 420.0 * mb[i][j];
    }
  M(0, 0) = M(3, 3) = m / 3.0;
  M(0, 3) = M(3, 0) = m / 6.0;
  const double c = std::cos(angle), s = std::sin(angle);
  for (int b = 0; b < 2; ++b) {  // local = T · global
    T(3 * b, 3 * b) = c;
    T(3 * b, 3 * b + 1) = s;
    T(3 * b + 1, 3 * b) = -s;
    T(3 * b + 1, 3 * b + 1) = c;
    T(3 * b + 2, 3 * b + 2) = 1.0;
  }
  Kg = T.transpose() * K * T;
  Mg = T.transpose() * M * T;
}

struct Assembly {
  Mesh mesh;
  Eigen::MatrixXd Me, Ke, S;  // S: nb × nq
  std::vector<Eigen::MatrixXd> d2r;  // [k * nq + m]: nb × 1 second derivatives (translations only)
  Eigen::VectorXd fg;                // Me · g
  double mass = 0.0;
};

Assembly Assemble(const MechanismSpec& s, const Configuration& cfg) {
  Assembly a;
  a.mesh = BuildMesh(s, cfg.P);
  const Mesh& m = a.mesh;
  const long nb = m.nb, nq = (long)s.actuated.size();
  a.Me = Eigen::MatrixXd::Zero(nb, nb);
  a.Ke = Eigen::MatrixXd::Zero(nb, nb);
  for (const Element& e : m.elements) {
    Eigen::Matrix<double, 6, 6> Kg, Mg;
    ElementMatrices(s.links[e.link].section, e.length, e.angle, Kg, Mg);
    const Node &na = m.nodes[e.a], &nb_ = m.nodes[e.b];
    const long d[6] = {na.x, na.y, na.th, nb_.x, nb_.y, nb_.th};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        a.Me(d[i], d[j]) += Mg(i, j);
        a.Ke(d[i], d[j]) += Kg(i, j);
      }
    a.mass += s.links[e.link].section.rhoA * e.length;
  }
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const Joint& J = s.joints[j];
    a.Me(2 * j, 2 * j) += J.mass;
    a.Me(2 * j + 1, 2 * j + 1) += J.mass;
    a.mass += J.mass;
    if (J.inertia > 0) {
      int l = J.inertia_link;
      if (l < 0)
        for (size_t k = 0; k < s.links.size() && l < 0; ++k)
          if (s.links[k].a == (int)j || s.links[k].b == (int)j) l = (int)k;
      if (l >= 0) {
        const long th = s.links[l].a == (int)j ? m.end_rotation_a[l] : m.end_rotation_b[l];
        a.Me(th, th) += J.inertia;
      }
    }
  }
  // Sensitivities: nodes of a link interpolate its joints; rotations follow the link angle.
  a.S = Eigen::MatrixXd::Zero(nb, nq);
  a.d2r.assign(nq * nq, Eigen::VectorXd::Zero(nb));
  for (const Node& n : m.nodes) {
    const Link& L = s.links[n.link];
    const Eigen::Vector2d d = cfg.P.row(L.b).transpose() - cfg.P.row(L.a).transpose();
    for (long k = 0; k < nq; ++k) {
      const Eigen::Vector2d va = cfg.dP[k].row(L.a).transpose(), vb = cfg.dP[k].row(L.b).transpose();
      const Eigen::Vector2d v = (1 - n.xi) * va + n.xi * vb;
      a.S(n.x, k) = v.x();
      a.S(n.y, k) = v.y();
      a.S(n.th, k) = Cross(d, vb - va) / d.squaredNorm();
      for (long q2 = 0; q2 < nq; ++q2) {
        const Eigen::MatrixXd& D2 = cfg.d2P[k * nq + q2];
        const Eigen::Vector2d w = (1 - n.xi) * D2.row(L.a).transpose() + n.xi * D2.row(L.b).transpose();
        a.d2r[k * nq + q2](n.x) = w.x();
        a.d2r[k * nq + q2](n.y) = w.y();
      }
    }
  }
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nb);
  if (s.gravity)
    for (const Node& n : m.nodes) {
      g(n.x) = s.g.x();
      g(n.y) = s.g.y();
    }
  a.fg = a.Me * g;  // fixed nodes' translations included: their columns load the free dofs
  return a;
}

}  // namespace

int MechanismSpec::FindJoint(const std::string& name) const {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return (int)j;
  return -1;
}
int MechanismSpec::FindLink(const std::string& name) const {
  for (size_t l = 0; l < links.size(); ++l)
    if (links[l].name == name) return (int)l;
  return -1;
}

Configuration SolveConfiguration(const MechanismSpec& s, const Eigen::VectorXd& q, const std::string& path) {
  const long nj = (long)s.joints.size(), nq = (long)s.actuated.size();
  if (q.size() != nq) throw InputError(path + ".actuated", std::to_string(nq) + " angles", std::to_string(q.size()));
  Configuration c;
  c.P = Eigen::MatrixXd::Zero(nj, 2);
  std::vector<bool> known(nj, false);
  for (long j = 0; j < nj; ++j)
    if (s.joints[j].ground) {
      c.P.row(j) = s.joints[j].position.transpose();
      known[j] = true;
    }
  for (bool progress = true; progress;) {
    progress = false;
    for (long k = 0; k < nq; ++k) {
      const Actuated& a = s.actuated[k];
      const int j = OtherEnd(s.links[a.link], a.joint);
      if (known[j]) continue;
      c.P.row(j) = c.P.row(a.joint) + s.links[a.link].length * E(q(k)).transpose();
      known[j] = progress = true;
    }
    for (long j = 0; j < nj; ++j) {
      const Joint& J = s.joints[j];
      if (known[j] || J.side == 0 || !known[J.branch_from] || !known[J.branch_to]) continue;
      const double r1 = s.links[LinkBetween(s, (int)j, J.branch_from)].length;
      const double r2 = s.links[LinkBetween(s, (int)j, J.branch_to)].length;
      const Eigen::Vector2d p1 = c.P.row(J.branch_from).transpose(), p2 = c.P.row(J.branch_to).transpose();
      const double d = (p2 - p1).norm();
      const std::string a = s.joints[J.branch_from].name, b = s.joints[J.branch_to].name, n = J.name;
      if (d > r1 + r2 || d < std::abs(r1 - r2) || d == 0.0)
        throw InputError(path + ".joints[" + std::to_string(j) + "]",
                         "the linkage cannot close at joint " + n + ": |" + a + b + "| = " + Num(d) + " m, but |" + a +
                             n + "| = " + Num(r1) + " m and |" + n + b + "| = " + Num(r2) +
                             " m need " + Num(std::abs(r1 - r2)) + " m <= |" + a + b + "| <= " + Num(r1 + r2) +
                             " m (at the actuated angles given)");
      const Eigen::Vector2d u = (p2 - p1) / d, nrm(-u.y(), u.x());
      const double along = (r1 * r1 - r2 * r2 + d * d) / (2 * d);
      const double h = std::sqrt(std::max(r1 * r1 - along * along, 0.0));
      c.P.row(j) = (p1 + along * u + J.side * h * nrm).transpose();
      known[j] = progress = true;
    }
  }
  for (long j = 0; j < nj; ++j)
    if (!known[j])
      throw InputError(path + ".joints[" + std::to_string(j) + "]",
                       "joint " + s.joints[j].name +
                           " is not placed by the actuated links or a dyad: give it \"branch\": {\"of\": [joint, joint], "
                           "\"side\": \"left\" | \"right\"} with two joints it is linked to");
  const Closure cl = NumberClosure(s);
  const long lengths = (long)s.links.size() - nq;
  if (cl.eqs != cl.n)
    throw InputError(path, "the linkage has " + std::to_string(cl.n - lengths) + " degrees of freedom (" +
                               std::to_string(cl.n / 2) + " moving joints, " + std::to_string(s.links.size()) +
                               " links) but " + std::to_string(nq) + " actuated coordinates");
  Eigen::VectorXd phi;
  Eigen::MatrixXd J;
  const double scale = 1.0 + c.P.cwiseAbs().maxCoeff();
  for (int it = 0; it < 30; ++it) {
    Residual(s, cl, c.P, q, phi, J);
    if (phi.cwiseAbs().maxCoeff() < 1e-15 * scale * scale) break;
    const Eigen::VectorXd dx = J.fullPivLu().solve(-phi);
    for (long j = 0; j < nj; ++j)
      if (cl.var[j] >= 0) c.P.row(j) += dx.segment<2>(cl.var[j]).transpose();
  }
  Residual(s, cl, c.P, q, phi, J);
  if (!J.allFinite() || !phi.allFinite() || !c.P.allFinite())
    throw InputError(path, "the closure equations are not finite at this geometry (positions or lengths too large)");
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd sv = svd.singularValues();
  if (sv.size() == 0 || sv(sv.size() - 1) < 1e-7 * sv(0))
    throw InputError(path, "the configuration is singular (the closure Jacobian has rank < " + std::to_string(cl.n) +
                               ": two links are aligned, a dead point of the linkage)");
  // Residual as distances: |‖P_a − P_b‖ − L| and the actuated ends' offsets.
  c.closure_residual = 0.0;
  for (size_t l = 0; l < s.links.size(); ++l) {
    const Link& L = s.links[l];
    int k = -1;
    for (size_t a = 0; a < s.actuated.size(); ++a)
      if (s.actuated[a].link == (int)l) k = (int)a;
    if (k >= 0) {
      const int g = s.actuated[k].joint, j = OtherEnd(L, g);
      c.closure_residual = std::max(
          c.closure_residual, (c.P.row(j).transpose() - c.P.row(g).transpose() - L.length * E(q(k))).cwiseAbs().maxCoeff());
    } else {
      c.closure_residual = std::max(c.closure_residual, std::abs((c.P.row(L.a) - c.P.row(L.b)).norm() - L.length));
    }
  }
  for (long j = 0; j < nj; ++j) {  // Newton stays on the branch stated
    const Joint& Jt = s.joints[j];
    if (Jt.side == 0) continue;
    const Eigen::Vector2d p1 = c.P.row(Jt.branch_from).transpose(), p2 = c.P.row(Jt.branch_to).transpose();
    if (Cross(p2 - p1, c.P.row(j).transpose() - p1) * Jt.side < 0)
      throw InputError(path + ".joints[" + std::to_string(j) + "].branch", "the closure left the branch stated");
  }
  // Velocities and accelerations (eq. (5.3)): Φ_x x' = −Φ_q, Φ_x x'' = −(Φ_xx[x', x'] + Φ_qq).
  const auto lu = J.fullPivLu();
  std::vector<Eigen::VectorXd> xp(nq);
  for (long k = 0; k < nq; ++k) {
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(cl.eqs);
    long row = 0;
    for (size_t l = 0; l < s.links.size(); ++l) {
      if (IsActuatedLink(s, (int)l)) {
        if (s.actuated[k].link == (int)l) rhs.segment<2>(row) = s.links[l].length * Ep(q(k));
        row += 2;
      } else {
        row += 1;
      }
    }
    xp[k] = lu.solve(rhs);
    c.dP.push_back(Eigen::MatrixXd::Zero(nj, 2));
    for (long j = 0; j < nj; ++j) c.dP[k].row(j) = JointRate(cl, xp[k], (int)j).transpose();
  }
  for (long k = 0; k < nq; ++k)
    for (long m = 0; m < nq; ++m) {
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(cl.eqs);
      long row = 0;
      for (size_t l = 0; l < s.links.size(); ++l) {
        const Link& L = s.links[l];
        if (IsActuatedLink(s, (int)l)) {
          if (s.actuated[k].link == (int)l && k == m) rhs.segment<2>(row) = -L.length * E(q(k));
          row += 2;
        } else {
          const Eigen::Vector2d vk = JointRate(cl, xp[k], L.a) - JointRate(cl, xp[k], L.b);
          const Eigen::Vector2d vm = JointRate(cl, xp[m], L.a) - JointRate(cl, xp[m], L.b);
          rhs(row) = -vk.dot(vm);
          row += 1;
        }
      }
      const Eigen::VectorXd x2 = lu.solve(rhs);
      Eigen::MatrixXd D = Eigen::MatrixXd::Zero(nj, 2);
      for (long j = 0; j < nj; ++j) D.row(j) = JointRate(cl, x2, (int)j).transpose();
      c.d2P.push_back(D);
    }
  return c;
}

long LinearizedMechanism::FullDof(const std::string& name) const {
  for (size_t d = 0; d < full_names.size(); ++d)
    if (full_names[d] == name) return (long)d;
  return -1;
}

Eigen::MatrixXd LinearizedMechanism::InputMatrix(const std::vector<long>& full_dofs) const {
  const long nb = S.rows();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(size(), (long)full_dofs.size());
  for (size_t c = 0; c < full_dofs.size(); ++c) {
    const long d = full_dofs[c];
    if (d < 0 || d >= (long)full_names.size())
      throw InputError("mechanism input", "a dof in [0, " + std::to_string(full_names.size() - 1) + "]", std::to_string(d));
    if (d >= nb) {
      B(n_elastic + (d - nb), (long)c) = 1.0;
      continue;
    }
    if (S.row(d).isZero(0.0) && full_to_free[d] < 0)
      throw InputError("mechanism input", "a dof that moves", "fixed dof " + full_names[d]);
    if (full_to_free[d] >= 0) B(full_to_free[d], (long)c) = 1.0;
    B.block(n_elastic, (long)c, n_q, 1) = S.row(d).transpose();
  }
  return B;
}

Eigen::VectorXcd LinearizedMechanism::Poles() const {
  const long n = size();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  const auto lu = M.lu();
  A.bottomLeftCorner(n, n) = -lu.solve(K);
  A.bottomRightCorner(n, n) = -lu.solve(C);
  Eigen::VectorXcd p = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  std::vector<std::complex<double>> v(p.data(), p.data() + p.size());
  std::sort(v.begin(), v.end(), [](auto a, auto b) {
    const double ia = std::abs(a.imag()), ib = std::abs(b.imag());
    if (std::abs(ia - ib) > 1e-9 * std::max(1.0, std::max(ia, ib))) return ia < ib;
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  for (size_t i = 0; i < v.size(); ++i) p((long)i) = v[i];
  return p;
}

LinearizedMechanism Linearize(const MechanismSpec& s, const std::string& path) {
  const long nq = (long)s.actuated.size();
  Eigen::VectorXd q(nq);
  for (long k = 0; k < nq; ++k) q(k) = s.actuated[k].angle;
  LinearizedMechanism out;
  out.config = SolveConfiguration(s, q, path);
  out.closure_residual = out.config.closure_residual;
  Assembly a = Assemble(s, out.config);
  const Mesh& m = a.mesh;
  const long nb = m.nb;
  out.full_names = m.names;
  for (long k = 0; k < nq; ++k) out.full_names.push_back("q:" + s.links[s.actuated[k].link].name);
  // Zeroed dofs (eq. (5.7)).
  for (long k = 0; k < nq; ++k) {
    const Actuated& ac = s.actuated[k];
    const std::string name = ac.zeroed.empty() ? s.links[ac.link].name + "@" + s.joints[ac.joint].name + ".th" : ac.zeroed;
    const std::string zp = path + ".actuated[" + std::to_string(k) + "].zeroed";
    long d = -1;
    for (long i = 0; i < nb; ++i)
      if (m.names[i] == name) d = i;
    if (d < 0) throw InputError(zp, "the name of an elastic dof (e.g. \"" + m.names.back() + "\")", "\"" + name + "\"");
    if (m.fixed[d]) throw InputError(zp, "an elastic dof that is not fixed", "\"" + name + "\" (a ground joint)");
    if (std::find(out.zeroed.begin(), out.zeroed.end(), d) != out.zeroed.end())
      throw InputError(zp, "a dof not zeroed already", "\"" + name + "\"");
    out.zeroed.push_back(d);
  }
  if (!a.S.allFinite() || !a.Me.allFinite() || !a.Ke.allFinite())
    throw InputError(path, "the mesh matrices are not finite (material or section values too large)");
  Eigen::MatrixXd S0(nq, nq);
  for (long k = 0; k < nq; ++k) S0.row(k) = a.S.row(out.zeroed[k]);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(S0).singularValues();
  const double smax = std::max(a.S.cwiseAbs().maxCoeff(), 1e-300);
  out.s0_condition = nq == 0 ? 1.0 : sv(nq - 1) / smax;
  if (nq > 0 && out.s0_condition < 1e-9)
    throw InputError(path + ".actuated", "the zeroed dofs make [I S] singular (eq. (5.7)): S_0 has rank < " +
                                             std::to_string(nq) + " here (the zeroed dof does not move with q); zero another dof");
  // Independent coordinates.
  out.full_to_free.assign(nb + nq, -1);
  std::vector<long> in;
  for (long d = 0; d < nb; ++d) {
    if (m.fixed[d] || std::find(out.zeroed.begin(), out.zeroed.end(), d) != out.zeroed.end()) continue;
    out.full_to_free[d] = (long)in.size();
    in.push_back(d);
  }
  const long nu = (long)in.size(), n = nu + nq;
  out.n_elastic = nu;
  out.n_q = nq;
  for (long d : in) out.free_to_full.push_back(d);
  for (long k = 0; k < nq; ++k) {
    out.full_to_free[nb + k] = nu + k;
    out.free_to_full.push_back(nb + k);
  }
  for (long f : out.free_to_full) out.dof_names.push_back(out.full_names[f]);
  Eigen::MatrixXd Pin = Eigen::MatrixXd::Zero(nb, nu);  // selects u_in
  for (long i = 0; i < nu; ++i) Pin(in[i], i) = 1.0;
  const Eigen::MatrixXd Mii = Pin.transpose() * a.Me * Pin, Kii = Pin.transpose() * a.Ke * Pin;
  out.M = Eigen::MatrixXd::Zero(n, n);
  out.C = Eigen::MatrixXd::Zero(n, n);
  out.K = Eigen::MatrixXd::Zero(n, n);
  out.M.topLeftCorner(nu, nu) = Mii;
  out.M.topRightCorner(nu, nq) = Pin.transpose() * a.Me * a.S;
  out.M.bottomLeftCorner(nq, nu) = out.M.topRightCorner(nu, nq).transpose();
  out.M.bottomRightCorner(nq, nq) = a.S.transpose() * a.Me * a.S;
  out.C.topLeftCorner(nu, nu) = s.alpha * Mii + s.beta * Kii;
  out.C.bottomLeftCorner(nq, nu) = s.alpha * a.S.transpose() * a.Me * Pin;
  out.K.topLeftCorner(nu, nu) = Kii;
  // Gravity (eq. (5.10)): −d(Sᵀ Me g)/dq. The translational part of Me g is constant in q
  // (ρAl/2 at each element end), the moments of an element's two ends cancel in Sᵀ since both
  // rotate with the link, so d(Sᵀ Me g)/dq_m = Σ_d (Me g)_d ∂²r_d/∂q∂q_m over translations.
  out.K_qq_gravity = Eigen::MatrixXd::Zero(nq, nq);
  for (long k = 0; k < nq; ++k)
    for (long j = 0; j < nq; ++j) {
      double v = 0.0;
      for (const Node& nd : m.nodes) {
        if (nd.xi != 0.0 && nd.xi != 1.0) {
          v += a.fg(nd.x) * a.d2r[k * nq + j](nd.x) + a.fg(nd.y) * a.d2r[k * nq + j](nd.y);
        }
      }
      for (size_t jt = 0; jt < s.joints.size(); ++jt)  // joint translations once
        v += a.fg(2 * jt) * a.d2r[k * nq + j](2 * jt) + a.fg(2 * jt + 1) * a.d2r[k * nq + j](2 * jt + 1);
      out.K_qq_gravity(k, j) = -v;
    }
  out.gravity_load = a.fg;
  out.generalized_gravity = a.S.transpose() * a.fg;
  out.K.bottomRightCorner(nq, nq) += out.K_qq_gravity;
  // Balancing springs: tangent stiffness on db = du + S dq of the joint, and the force on ∂²r.
  Eigen::VectorXd Qs = Eigen::VectorXd::Zero(nq);
  for (const Spring& sp : s.springs) {
    const Eigen::Vector2d p = out.config.P.row(sp.joint).transpose();
    const Eigen::Vector2d dvec = p - sp.anchor;
    const double len = dvec.norm();
    Eigen::Matrix2d Ks;
    Eigen::Vector2d nrm(1.0, 0.0);
    double T = 0.0;
    if (len > 0) {
      nrm = dvec / len;
      T = sp.k * (len - sp.free_length);
      Ks = sp.k * nrm * nrm.transpose() + T / len * (Eigen::Matrix2d::Identity() - nrm * nrm.transpose());
    } else {
      Ks = sp.k * Eigen::Matrix2d::Identity();
    }
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2, n);
    for (int c = 0; c < 2; ++c) {
      const long f = out.full_to_free[2L * sp.joint + c];
      if (f >= 0) B(c, f) = 1.0;
      B.block(c, nu, 1, nq) = a.S.row(2L * sp.joint + c);
    }
    out.K += B.transpose() * Ks * B;
    for (long k = 0; k < nq; ++k)
      for (long j = 0; j < nq; ++j)
        out.K(nu + k, nu + j) += T * nrm.dot(out.config.d2P[k * nq + j].row(sp.joint).transpose());
    for (long k = 0; k < nq; ++k) Qs(k) -= T * nrm.dot(out.config.dP[k].row(sp.joint).transpose());
  }
  out.static_torque = -(out.generalized_gravity + Qs);
  out.S = a.S;
  out.Me = a.Me;
  out.Ke = a.Ke;
  out.total_mass = a.mass;
  out.nodes = m.nodes;
  out.elements = m.elements;
  return out;
}

Eigen::VectorXd GeneralizedGravity(const MechanismSpec& spec, const Eigen::VectorXd& q) {
  const Configuration c = SolveConfiguration(spec, q);
  const Assembly a = Assemble(spec, c);
  return a.S.transpose() * a.fg;
}

double PotentialEnergy(const MechanismSpec& s, const Eigen::VectorXd& q) {
  const Configuration c = SolveConfiguration(s, q);
  double V = 0.0;
  if (s.gravity) {
    for (const Link& L : s.links) {
      const Eigen::Vector2d mid = 0.5 * (c.P.row(L.a) + c.P.row(L.b)).transpose();
      V -= L.section.rhoA * (c.P.row(L.a) - c.P.row(L.b)).norm() * s.g.dot(mid);
    }
    for (size_t j = 0; j < s.joints.size(); ++j) V -= s.joints[j].mass * s.g.dot(c.P.row(j).transpose());
  }
  for (const Spring& sp : s.springs) {
    const double e = (c.P.row(sp.joint).transpose() - sp.anchor).norm() - sp.free_length;
    V += 0.5 * sp.k * e * e;
  }
  return V;
}

// ---- JSON ----------------------------------------------------------------------------------

namespace {

Section ReadSection(const JsonReader& r, Section s) {
  if (auto v = r.Optional("E")) s.E = v->PositiveNumber();
  if (auto v = r.Optional("A")) s.A = v->PositiveNumber();
  if (auto v = r.Optional("J")) s.J = v->PositiveNumber();
  if (auto v = r.Optional("rhoA")) s.rhoA = v->PositiveNumber();
  return s;
}

int ReadJointName(const MechanismSpec& s, const JsonReader& r) {
  const std::string name = r.String();
  const int j = s.FindJoint(name);
  if (j < 0) r.Fail("the name of a joint");
  return j;
}

}  // namespace

MechanismSpec ParseMechanism(const JsonReader& in) {
  in.RejectUnknownKeys({"section", "joints", "links", "actuated", "gravity", "springs", "damping"});
  MechanismSpec s;
  Section base;
  if (auto v = in.Optional("section")) {
    v->RejectUnknownKeys({"E", "A", "J", "rhoA"});
    base = ReadSection(*v, base);
  }
  JsonReader js = in.Required("joints");
  for (size_t i = 0; i < js.ArraySize(); ++i) {
    JsonReader j = js.At(i);
    j.RejectUnknownKeys({"name", "ground", "position", "mass", "inertia", "inertia_link", "branch"});
    Joint J;
    J.name = j.Required("name").String();
    if (J.name.empty() || s.FindJoint(J.name) >= 0) j.Required("name").Fail("a unique, non-empty joint name");
    if (auto g = j.Optional("ground")) J.ground = g->Boolean();
    if (J.ground) {
      Eigen::VectorXd p = j.Required("position").Vector(2);
      J.position = p;
    } else if (j.Has("position")) {
      j.Required("position").FailMessage("the position of a moving joint follows from the closure (give it only for ground joints)");
    }
    if (auto v = j.Optional("mass")) J.mass = v->NonNegativeNumber();
    if (auto v = j.Optional("inertia")) J.inertia = v->NonNegativeNumber();
    s.joints.push_back(J);
  }
  if (s.joints.size() < 2) js.Fail("at least two joints");
  JsonReader ls = in.Required("links");
  for (size_t i = 0; i < ls.ArraySize(); ++i) {
    JsonReader l = ls.At(i);
    l.RejectUnknownKeys({"name", "joints", "length", "elements", "E", "A", "J", "rhoA"});
    Link L;
    L.name = l.Required("name").String();
    if (L.name.empty() || s.FindLink(L.name) >= 0) l.Required("name").Fail("a unique, non-empty link name");
    JsonReader ends = l.Required("joints");
    if (ends.ArraySize() != 2) ends.Fail("two joint names");
    L.a = ReadJointName(s, ends.At(0));
    L.b = ReadJointName(s, ends.At(1));
    if (L.a == L.b) ends.At(1).Fail("a joint other than the first end");
    if (s.joints[L.a].ground && s.joints[L.b].ground)
      ends.FailMessage("a link between two ground joints is the frame: it is given by the joints' positions");
    for (const Link& o : s.links)
      if ((o.a == L.a && o.b == L.b) || (o.a == L.b && o.b == L.a)) ends.FailMessage("a second link between the same joints");
    L.length = l.Required("length").PositiveNumber();
    if (auto v = l.Optional("elements")) L.elements = (int)v->IntegerInRange(1, 200);
    L.section = ReadSection(l, base);
    s.links.push_back(L);
  }
  if (s.links.empty()) ls.Fail("at least one link");
  for (size_t i = 0; i < js.ArraySize(); ++i) {  // references to links and joints
    JsonReader j = js.At(i);
    Joint& J = s.joints[i];
    if (auto v = j.Optional("inertia_link")) {
      J.inertia_link = s.FindLink(v->String());
      if (J.inertia_link < 0) v->Fail("the name of a link");
      const Link& L = s.links[J.inertia_link];
      if (L.a != (int)i && L.b != (int)i) v->Fail("a link with an end at joint " + J.name);
    }
    if (auto b = j.Optional("branch")) {
      if (J.ground) b->FailMessage("a ground joint has no assembly branch");
      b->RejectUnknownKeys({"of", "side"});
      JsonReader of = b->Required("of");
      if (of.ArraySize() != 2) of.Fail("two joint names");
      J.branch_from = ReadJointName(s, of.At(0));
      J.branch_to = ReadJointName(s, of.At(1));
      for (int e = 0; e < 2; ++e) {
        const int o = e == 0 ? J.branch_from : J.branch_to;
        if (o == (int)i || LinkBetween(s, (int)i, o) < 0) of.At(e).Fail("a joint linked to " + J.name);
      }
      if (J.branch_from == J.branch_to) of.At(1).Fail("a joint other than the first");
      J.side = b->Required("side").OneOf({"left", "right"}) == "left" ? 1 : -1;
    }
  }
  JsonReader as = in.Required("actuated");
  for (size_t i = 0; i < as.ArraySize(); ++i) {
    JsonReader a = as.At(i);
    a.RejectUnknownKeys({"link", "joint", "angle_deg", "zeroed"});
    Actuated A;
    JsonReader ln = a.Required("link");
    A.link = s.FindLink(ln.String());
    if (A.link < 0) ln.Fail("the name of a link");
    for (const Actuated& o : s.actuated)
      if (o.link == A.link) ln.Fail("a link not actuated already");
    JsonReader jn = a.Required("joint");
    A.joint = ReadJointName(s, jn);
    const Link& L = s.links[A.link];
    if (L.a != A.joint && L.b != A.joint) jn.Fail("an end of link " + L.name);
    if (!s.joints[A.joint].ground) jn.Fail("a ground joint (the angle of the link is measured at its fixed pivot)");
    A.angle = a.Required("angle_deg").NumberInRange(-360.0, 360.0) * M_PI / 180.0;
    if (auto z = a.Optional("zeroed")) A.zeroed = z->String();
    s.actuated.push_back(A);
  }
  if (s.actuated.empty()) as.Fail("at least one actuated coordinate");
  if (auto g = in.Optional("gravity")) {
    if (g->value().is_boolean()) {
      s.gravity = g->Boolean();
    } else {
      g->RejectUnknownKeys({"enabled", "g"});
      s.gravity = g->Required("enabled").Boolean();
      if (auto v = g->Optional("g")) s.g = v->Vector(2);
    }
  }
  if (auto sp = in.Optional("springs"))
    for (size_t i = 0; i < sp->ArraySize(); ++i) {
      JsonReader r = sp->At(i);
      r.RejectUnknownKeys({"joint", "anchor", "k", "free_length"});
      Spring S;
      JsonReader jn = r.Required("joint");
      S.joint = ReadJointName(s, jn);
      if (s.joints[S.joint].ground) jn.Fail("a moving joint (a spring on a ground joint does nothing)");
      S.anchor = r.Required("anchor").Vector(2);
      S.k = r.Required("k").PositiveNumber();
      if (auto v = r.Optional("free_length")) S.free_length = v->NonNegativeNumber();
      s.springs.push_back(S);
    }
  if (auto d = in.Optional("damping")) {
    d->RejectUnknownKeys({"alpha", "beta"});
    if (auto v = d->Optional("alpha")) s.alpha = v->NonNegativeNumber();
    if (auto v = d->Optional("beta")) s.beta = v->NonNegativeNumber();
  }
  // Geometry now (cheap): a linkage that cannot close fails when the file is opened.
  const LinearizedMechanism lin = Linearize(s, in.path());
  if (!lin.M.allFinite() || !lin.K.allFinite() || !lin.C.allFinite())
    in.FailMessage("the linearized matrices are not finite (values too large)");
  return s;
}

MechanismSpec FourBarTable61(double J, bool gravity) {
  MechanismSpec s;
  Section sec;
  sec.E = 210e9;
  sec.A = 6e-3 * 6e-3;
  sec.J = J;
  sec.rhoA = 272e-3;
  auto joint = [&](const char* name, bool ground, double x, double mass, double inertia) {
    Joint j;
    j.name = name;
    j.ground = ground;
    j.position = Eigen::Vector2d(x, 0.0);
    j.mass = mass;
    j.inertia = inertia;
    s.joints.push_back(j);
  };
  joint("A", true, 0.0, 0.0, 5e-4);
  joint("B", false, 0.0, 70e-3, 0.0);
  joint("C", false, 0.0, 70e-3, 0.0);
  joint("D", true, 0.632, 0.0, 12e-6);
  s.joints[2].branch_from = 1;  // C left of B → D: above the frame
  s.joints[2].branch_to = 3;
  s.joints[2].side = 1;
  s.links.push_back({"crank", 0, 1, 0.360, 1, sec});
  s.links.push_back({"coupler", 1, 2, 0.390, 2, sec});
  s.links.push_back({"follower", 3, 2, 0.535, 2, sec});
  s.joints[3].inertia_link = 2;
  s.actuated.push_back({0, 0, 0.0, ""});
  s.gravity = gravity;
  s.alpha = 8.5e-2;
  s.beta = 2e-5;
  return s;
}

}  // namespace ew::mechanism
