#include "mechanism/measured_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"

namespace ew::mechanism {

namespace {

long NodalCount(const LinearizedMechanism& lin) { return static_cast<long>(lin.full_names.size()) - lin.n_q; }

bool IsZeroed(const LinearizedMechanism& lin, long d) {
  return std::find(lin.zeroed.begin(), lin.zeroed.end(), d) != lin.zeroed.end();
}

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

Channel ParseChannel(const MechanismSpec& spec, const LinearizedMechanism& lin, const std::string& name,
                     const std::string& where) {
  Channel c;
  c.name = name;
  const size_t c1 = name.find(':');
  if (c1 == std::string::npos) {
    const long d = lin.FullDof(name);
    if (d < 0 || d >= NodalCount(lin))
      throw InputError(where, "<link>:<s>:<X|Y|x|y> or a nodal dof of the mechanism (e.g. \"" + lin.full_names.front() + "\")",
                       "unknown dof \"" + name + "\"");
    if (lin.full_to_free[d] < 0 && !IsZeroed(lin, d))
      throw InputError(where, "a dof that moves", "\"" + name + "\", which is fixed (a ground joint)");
    c.nodal = d;
    return c;
  }
  if (name.rfind("q:", 0) == 0)
    throw InputError(where, "a physical displacement",
                     "\"" + name + "\", a coordinate of the equivalent rigid-link system (measure the joint rotation instead)");
  const size_t c2 = name.find(':', c1 + 1);
  const std::string link = name.substr(0, c1);
  c.link = spec.FindLink(link);
  if (c.link < 0) throw InputError(where, "the name of a link before the first ':'", "\"" + name + "\"");
  if (c2 == std::string::npos || c2 + 2 != name.size() || std::string("XYxy").find(name.back()) == std::string::npos)
    throw InputError(where, "<link>:<s>:<X|Y|x|y> (X along the link, Y normal to it, x, y global)", "\"" + name + "\"");
  c.direction = name.back();
  const std::string pos = name.substr(c1 + 1, c2 - c1 - 1);
  size_t used = 0;
  try {
    c.s = std::stod(pos, &used);
  } catch (...) {
    used = 0;
  }
  const double L = spec.links[c.link].length;
  if (used == 0 || used != pos.size() || !std::isfinite(c.s))
    throw InputError(where, "a distance in metres between the ':'", "\"" + name + "\"");
  if (!(c.s >= -1e-12 * L && c.s <= L * (1 + 1e-12)))
    throw InputError(where, "a point on link " + link + ", s in [0, " + Num(L) + "] m", "\"" + name + "\"");
  return c;
}

Eigen::RowVectorXd ChannelRow(const LinearizedMechanism& lin, const Channel& c) {
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(NodalCount(lin));
  if (c.link < 0) {
    row[c.nodal] = 1.0;
    return row;
  }
  std::vector<const Element*> chain;  // the link's elements, from joint a to joint b
  for (const Element& e : lin.elements)
    if (e.link == c.link) chain.push_back(&e);
  const double le = chain.front()->length;
  const long k = std::clamp<long>(static_cast<long>(std::floor(c.s / le)), 0, static_cast<long>(chain.size()) - 1);
  const Element& e = *chain[k];
  const double xi = std::clamp(c.s / le - static_cast<double>(k), 0.0, 1.0), l = e.length;
  const Node &na = lin.nodes[e.a], &nb = lin.nodes[e.b];
  const double co = std::cos(e.angle), si = std::sin(e.angle);
  // Element frame: u = co x + si y (axial), v = −si x + co y (transverse), θ unchanged.
  Eigen::RowVectorXd u = Eigen::RowVectorXd::Zero(row.size()), v = u;
  const double Na[2] = {1 - xi, xi};
  const double Nv[4] = {1 - 3 * xi * xi + 2 * xi * xi * xi, l * (xi - 2 * xi * xi + xi * xi * xi), 3 * xi * xi - 2 * xi * xi * xi,
                        l * (xi * xi * xi - xi * xi)};
  const Node* ends[2] = {&na, &nb};
  for (int j = 0; j < 2; ++j) {
    u[ends[j]->x] += Na[j] * co;
    u[ends[j]->y] += Na[j] * si;
    v[ends[j]->x] += -Nv[2 * j] * si;
    v[ends[j]->y] += Nv[2 * j] * co;
    v[ends[j]->th] += Nv[2 * j + 1];
  }
  switch (c.direction) {
    case 'X': return u;
    case 'Y': return v;
    case 'x': return co * u - si * v;
    default: return si * u + co * v;  // 'y'
  }
}

Eigen::MatrixXd NodalFromModel(const LinearizedMechanism& lin) {
  const long nb = NodalCount(lin), n = lin.size(), nu = lin.n_elastic;
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nb, n);
  for (long i = 0; i < nu; ++i) T(lin.free_to_full[i], i) = 1.0;
  T.rightCols(lin.n_q) = lin.S;  // S is 0 on fixed nodal dofs
  return T;
}

Eigen::VectorXd ModelFromNodal(const LinearizedMechanism& lin, const Eigen::VectorXd& db) {
  const long nu = lin.n_elastic, nq = lin.n_q;
  Eigen::MatrixXd S0(nq, nq);
  Eigen::VectorXd db0(nq);
  for (long k = 0; k < nq; ++k) S0.row(k) = lin.S.row(lin.zeroed[k]), db0[k] = db[lin.zeroed[k]];
  Eigen::VectorXd z(nu + nq);
  z.tail(nq) = S0.partialPivLu().solve(db0);  // Δq: the ERLS follows the zeroed dofs
  for (long i = 0; i < nu; ++i) {
    const long d = lin.free_to_full[i];
    z[i] = db[d] - lin.S.row(d).dot(z.tail(nq));
  }
  return z;
}

ChannelFit FitChannels(const LinearizedMechanism& lin, const std::vector<Channel>& channels, const std::string& where,
                       bool inextensible) {
  const long n = lin.size();
  Eigen::MatrixXd Phi(static_cast<long>(channels.size()), NodalCount(lin));
  for (size_t c = 0; c < channels.size(); ++c) Phi.row(static_cast<long>(c)) = ChannelRow(lin, channels[c]);
  ChannelFit f;
  const Eigen::MatrixXd T = NodalFromModel(lin);
  f.observe = Phi * T;
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);  // the coordinates the fit may use
  if (inextensible) {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(static_cast<long>(lin.elements.size()), NodalCount(lin));
    for (size_t k = 0; k < lin.elements.size(); ++k) {
      const Element& e = lin.elements[k];
      const double co = std::cos(e.angle), si = std::sin(e.angle);
      const Node &na = lin.nodes[e.a], &nb = lin.nodes[e.b];
      C(k, na.x) -= co, C(k, na.y) -= si, C(k, nb.x) += co, C(k, nb.y) += si;  // u_b − u_a, element frame
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(C * T);
    lu.setThreshold(1e-10);
    N = lu.kernel();
  }
  const Eigen::MatrixXd ON = f.observe * N;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(ON);
  cod.setThreshold(1e-10);
  f.rank = cod.rank() + (n - N.cols());
  if (cod.rank() < N.cols())
    throw InputError(where, "measured channels that determine all " + std::to_string(n) +
                                " coordinates of the linearized mechanism (§5.5.2: at least two transverse points per "
                                "element, spread along it, and an axial one per link)",
                     std::to_string(channels.size()) + " channels determining " + std::to_string(f.rank));
  f.fit = N * cod.pseudoInverse();
  return f;
}

}  // namespace ew::mechanism
