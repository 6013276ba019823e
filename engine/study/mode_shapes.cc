#include "study/mode_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "core/input_error.h"

namespace ew {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Builds a layer point by point: Add() appends a point with its displacement in every mode,
// Break() ends the current polyline.
class LayerBuilder {
 public:
  LayerBuilder(ShapeLayer::Role role, std::string name, bool points, bool undeformed, int modes) {
    layer_.role = role;
    layer_.name = std::move(name);
    layer_.points = points;
    layer_.undeformed = undeformed;
    layer_.dx.resize(modes);
    layer_.dy.resize(modes);
  }
  template <typename Disp>  // Disp(mode) -> std::pair<double, double>
  void Add(double x, double y, Disp disp) {
    layer_.x.push_back(x);
    layer_.y.push_back(y);
    for (size_t r = 0; r < layer_.dx.size(); ++r) {
      auto [u, v] = disp((int)r);
      layer_.dx[r].push_back(u);
      layer_.dy[r].push_back(v);
    }
  }
  void Break() {
    if (layer_.x.empty() || std::isnan(layer_.x.back())) return;
    layer_.x.push_back(kNaN);
    layer_.y.push_back(kNaN);
    for (size_t r = 0; r < layer_.dx.size(); ++r) {
      layer_.dx[r].push_back(kNaN);
      layer_.dy[r].push_back(kNaN);
    }
  }
  ShapeLayer Take() {
    if (!layer_.x.empty() && std::isnan(layer_.x.back())) {  // no trailing separator
      layer_.x.pop_back();
      layer_.y.pop_back();
      for (size_t r = 0; r < layer_.dx.size(); ++r) {
        layer_.dx[r].pop_back();
        layer_.dy[r].pop_back();
      }
    }
    return std::move(layer_);
  }

 private:
  ShapeLayer layer_;
};

// Displacements are scaled per mode so that the largest one over every drawn point is 1.
void NormalizeDisplacements(ModeShapeSet& s) {
  for (int r = 0; r < s.modes(); ++r) {
    double peak = 0.0;
    for (const auto& l : s.layers)
      for (size_t k = 0; k < l.x.size(); ++k)
        if (!std::isnan(l.x[k])) peak = std::max(peak, std::hypot(l.dx[r][k], l.dy[r][k]));
    if (!(peak > 0)) continue;
    for (auto& l : s.layers)
      for (size_t k = 0; k < l.x.size(); ++k) {
        l.dx[r][k] /= peak;
        l.dy[r][k] /= peak;
      }
  }
}

double FreeValue(const Eigen::MatrixXd& modes, const std::vector<long>& full_to_free, long dof, int r) {
  if (dof < 0 || dof >= (long)full_to_free.size()) return 0.0;
  const long f = full_to_free[dof];
  return f < 0 ? 0.0 : modes(f, r);
}

// Grid lines to draw among n node lines 0 … n−1: all when n ≤ max, otherwise evenly spread ones
// that always include both ends (a divisor of n − 1 when one gives at least max/2 lines).
std::vector<bool> ChooseLines(int n, int max) {
  std::vector<bool> keep(n, false);
  if (n <= max) {
    keep.assign(n, true);
    return keep;
  }
  const int span = n - 1;
  const int min_step = (span + max - 2) / (max - 1);
  for (int s = min_step; s <= span; ++s)
    if (span % s == 0) {
      if (span / s + 1 >= max / 2) {
        for (int i = 0; i <= span; i += s) keep[i] = true;
        return keep;
      }
      break;
    }
  for (int k = 0; k < max; ++k) keep[(int)std::lround((double)k * span / (max - 1))] = true;
  return keep;
}

// Node indices sampled along a line: the crossing grid lines, every `step`-th node, both ends.
std::vector<bool> ChooseSamples(int n, const std::vector<bool>& lines, int max_points) {
  std::vector<bool> keep = lines;
  const int step = std::max(1, (n - 1 + max_points - 2) / (max_points - 1));
  for (int i = 0; i < n; i += step) keep[i] = true;
  keep[n - 1] = true;
  return keep;
}

// ---- block with a hole -----------------------------------------------------------------------

ModeShapeSet BlockShapes(const structure::BlockWithHoleSpec& spec, const model::StructuralAnalysis& a,
                         const ModeShapeOptions& o) {
  const int nx = spec.nx, ny = spec.ny, nxe = nx - 1, nye = ny - 1;
  if ((long)a.block_solid.size() != (long)nxe * nye || (long)a.full_to_free.size() != 2L * nx * ny)
    throw InputError("model.block",
                     "an analysis of this mesh (" + std::to_string(nx) + " x " + std::to_string(ny) + " nodes)",
                     "an analysis of another model");
  const Eigen::MatrixXd& phi = a.modes.modes;
  const int modes = (int)phi.cols();
  const double dx = spec.Lx / nxe, dy = spec.Ly / nye;
  auto solid = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nxe && j < nye && a.block_solid[(size_t)j * nxe + i];
  };
  auto node = [&](int i, int j) { return j * nx + i; };
  auto disp = [&](int n) {
    return [&, n](int r) {
      return std::make_pair(FreeValue(phi, a.full_to_free, 2L * n, r), FreeValue(phi, a.full_to_free, 2L * n + 1, r));
    };
  };
  // Edge (i, j)–(i+1, j) lies between elements (i, j−1) and (i, j); edge (i, j)–(i, j+1) between
  // (i−1, j) and (i, j). It exists when one of them is solid; it is on the boundary when one is.
  auto h_edge = [&](int i, int j) { return std::make_pair(solid(i, j - 1), solid(i, j)); };
  auto v_edge = [&](int i, int j) { return std::make_pair(solid(i - 1, j), solid(i, j)); };

  const std::vector<bool> cols = ChooseLines(nx, o.max_grid_lines), rows = ChooseLines(ny, o.max_grid_lines);
  const std::vector<bool> sx = ChooseSamples(nx, cols, o.max_points_per_line);
  const std::vector<bool> sy = ChooseSamples(ny, rows, o.max_points_per_line);

  ModeShapeSet s;
  s.model_kind = ModelKind::kBlockWithHole;
  // Interior element edges along the chosen grid lines, broken where the line leaves the solid.
  LayerBuilder mesh(ShapeLayer::Role::kMesh, "mesh", false, false, modes);
  for (int j = 0; j < ny; ++j) {
    if (!rows[j]) continue;
    bool open = false;
    for (int i = 0; i < nxe; ++i) {
      auto [below, above] = h_edge(i, j);
      const bool interior = below && above;
      if (!interior) {
        if (open) mesh.Break();
        open = false;
        continue;
      }
      if (!open) mesh.Add(i * dx, j * dy, disp(node(i, j)));
      open = true;
      if (sx[i + 1] || !(h_edge(i + 1, j).first && h_edge(i + 1, j).second))
        mesh.Add((i + 1) * dx, j * dy, disp(node(i + 1, j)));
    }
    mesh.Break();
  }
  for (int i = 0; i < nx; ++i) {
    if (!cols[i]) continue;
    bool open = false;
    for (int j = 0; j < nye; ++j) {
      auto [left, right] = v_edge(i, j);
      if (!(left && right)) {
        if (open) mesh.Break();
        open = false;
        continue;
      }
      if (!open) mesh.Add(i * dx, j * dy, disp(node(i, j)));
      open = true;
      if (sy[j + 1] || !(v_edge(i, j + 1).first && v_edge(i, j + 1).second))
        mesh.Add(i * dx, (j + 1) * dy, disp(node(i, j + 1)));
    }
    mesh.Break();
  }

  // Boundary edges chained into closed loops (outer boundary, hole boundary).
  std::map<int, std::vector<int>> adj;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nxe; ++i) {
      auto [b, t] = h_edge(i, j);
      if (b != t) {
        adj[node(i, j)].push_back(node(i + 1, j));
        adj[node(i + 1, j)].push_back(node(i, j));
      }
    }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nye; ++j) {
      auto [l, r] = v_edge(i, j);
      if (l != r) {
        adj[node(i, j)].push_back(node(i, j + 1));
        adj[node(i, j + 1)].push_back(node(i, j));
      }
    }
  LayerBuilder outline(ShapeLayer::Role::kOutline, "outline", false, true, modes);
  std::set<std::pair<int, int>> used;
  auto edge_key = [](int p, int q) { return std::make_pair(std::min(p, q), std::max(p, q)); };
  for (const auto& [start, nbrs] : adj) {
    for (int first : nbrs) {
      if (used.count(edge_key(start, first))) continue;
      // Walk the loop start -> first -> … back to start.
      std::vector<int> loop = {start};
      int cur = first;
      used.insert(edge_key(start, first));
      while (cur != start) {
        loop.push_back(cur);
        int next = -1;
        for (int c : adj[cur])
          if (!used.count(edge_key(cur, c))) {
            next = c;
            break;
          }
        if (next < 0) break;  // open chain (cannot happen on a closed boundary)
        used.insert(edge_key(cur, next));
        cur = next;
      }
      if (cur == start) loop.push_back(start);
      // Keep corners, the sampled nodes of each straight run and the ends.
      for (size_t k = 0; k < loop.size(); ++k) {
        const int n = loop[k], i = n % nx, j = n / nx;
        bool keep = k == 0 || k + 1 == loop.size();
        if (!keep) {
          const int a = loop[k - 1], b = loop[k + 1];
          const bool horizontal_in = a / nx == j, horizontal_out = b / nx == j;
          keep = horizontal_in != horizontal_out || (horizontal_in ? sx[i] : sy[j]);
        }
        if (keep) outline.Add(i * dx, j * dy, disp(n));
      }
      outline.Break();
    }
  }

  s.layers.push_back(mesh.Take());
  s.layers.push_back(outline.Take());
  auto point_layer = [&](ShapeLayer::Role role, const char* name, int n) {
    LayerBuilder p(role, name, true, false, modes);
    if (n >= 0) p.Add((n % nx) * dx, (n / nx) * dy, disp(n));
    s.layers.push_back(p.Take());
  };
  point_layer(ShapeLayer::Role::kActuator, "actuator", a.block_actuator_node);
  point_layer(ShapeLayer::Role::kSensor, "sensor", a.block_sensor_node);
  s.reference_length = std::max(spec.Lx, spec.Ly);
  s.default_amplitude = 0.08;
  s.x_label = "x [m]";
  s.y_label = "y [m]";
  return s;
}

// ---- beam ----------------------------------------------------------------------------------

ModeShapeSet BeamShapes(const structure::BeamModel& beam, const model::StructuralModel& model,
                        const model::StructuralAnalysis& a, const ModeShapeOptions& o) {
  const int nodes = beam.nodes();
  if ((long)a.full_to_free.size() != 2L * nodes)
    throw InputError("model.beam", "an analysis of this beam (" + std::to_string(nodes) + " nodes)",
                     "an analysis of another model");
  const Eigen::MatrixXd& phi = a.modes.modes;
  const int modes = (int)phi.cols();
  std::vector<double> xn(nodes, 0.0);
  for (int e = 0; e < nodes - 1; ++e) xn[e + 1] = xn[e] + beam.elements[e].length;
  auto w = [&](int n, int r) { return FreeValue(phi, a.full_to_free, 2L * n, r); };
  auto theta = [&](int n, int r) { return FreeValue(phi, a.full_to_free, 2L * n + 1, r); };
  auto at_node = [&](int n) { return [&, n](int r) { return std::make_pair(0.0, w(n, r)); }; };

  ModeShapeSet s;
  s.model_kind = ModelKind::kBeam;
  LayerBuilder axis(ShapeLayer::Role::kOutline, "beam", false, true, modes);
  const int per = std::max(2, o.beam_points_per_element);
  for (int e = 0; e < nodes - 1; ++e) {
    const double l = beam.elements[e].length;
    for (int k = e == 0 ? 0 : 1; k < per; ++k) {
      const double xi = (double)k / (per - 1);
      axis.Add(xn[e] + xi * l, 0.0, [&](int r) {
        return std::make_pair(0.0, HermiteDeflection(l, xi, w(e, r), theta(e, r), w(e + 1, r), theta(e + 1, r)));
      });
    }
  }
  s.layers.push_back(axis.Take());
  LayerBuilder pts(ShapeLayer::Role::kNodes, "nodes", true, false, modes);
  for (int n = 0; n < nodes; ++n) pts.Add(xn[n], 0.0, at_node(n));
  s.layers.push_back(pts.Take());
  LayerBuilder sup(ShapeLayer::Role::kSupports, "supports", true, true, modes);
  for (const auto& su : beam.supports)
    if (su.kind != structure::BeamSupport::kFree) sup.Add(xn[su.node], 0.0, at_node(su.node));
  s.layers.push_back(sup.Take());
  LayerBuilder ms(ShapeLayer::Role::kMasses, "lumped masses", true, false, modes);
  for (const auto& m : beam.masses) ms.Add(xn[m.node], 0.0, at_node(m.node));
  s.layers.push_back(ms.Take());
  LayerBuilder act(ShapeLayer::Role::kActuator, "actuator", true, false, modes);
  for (long d : model.modal.actuator_dofs) act.Add(xn[d / 2], 0.0, at_node((int)(d / 2)));
  s.layers.push_back(act.Take());
  LayerBuilder sen(ShapeLayer::Role::kSensor, "sensor", true, false, modes);
  for (const auto& m : model.modal.sensors) sen.Add(xn[m.dof / 2], 0.0, at_node((int)(m.dof / 2)));
  s.layers.push_back(sen.Take());
  s.reference_length = xn.back();
  s.default_amplitude = 0.15;
  s.x_label = "x [m]";
  s.y_label = "deflection (scaled)";
  return s;
}

// ---- lumped network ------------------------------------------------------------------------

// Masses sit at their drawing positions (by default 1 apart on a line); their one dof moves them
// in x. A spring is a zig-zag between its masses (between neighbours on the default line
// straight, between masses further apart an arc above it), a ground spring a zig-zag down to an
// anchor. The points of a spring move by linear interpolation between its ends, so it
// stretches and tilts with the masses.
ModeShapeSet LumpedShapes(const structure::LumpedNetwork& net, const model::StructuralModel& model,
                          const model::StructuralAnalysis& a) {
  const int n = (int)net.masses.size();
  const Eigen::MatrixXd& phi = a.modes.modes;
  if (phi.rows() != n)
    throw InputError("model.network", "an analysis of this network (" + std::to_string(n) + " masses)",
                     "an analysis of another model");
  const int modes = (int)phi.cols();
  constexpr double kGroundDepth = 0.6, kZig = 0.08, kArcStep = 0.25;
  auto mass_disp = [&](int i) { return [&, i](int r) { return std::make_pair(phi(i, r), 0.0); }; };
  std::vector<double> px(n), py(n);
  std::vector<bool> on_line(n);  // at the default position (i, 0)
  for (int i = 0; i < n; ++i) {
    const auto& m = net.masses[i];
    on_line[i] = std::isnan(m.draw_x) || std::isnan(m.draw_y);
    px[i] = on_line[i] ? i : m.draw_x;
    py[i] = on_line[i] ? 0.0 : m.draw_y;
  }

  ModeShapeSet s;
  s.model_kind = ModelKind::kLumped;
  LayerBuilder springs(ShapeLayer::Role::kSprings, "springs", false, false, modes);
  LayerBuilder anchors(ShapeLayer::Role::kSupports, "ground", true, true, modes);
  // A zig-zag from p to q whose ends move with displacement functions dp, dq.
  auto zigzag = [&](double px, double py, double qx, double qy, auto dp, auto dq, bool first) {
    constexpr int kTeeth = 8;
    const double len = std::hypot(qx - px, qy - py);
    const double nx = len > 1e-12 ? -(qy - py) / len : 0.0, ny = len > 1e-12 ? (qx - px) / len : 1.0;
    for (int k = first ? 0 : 1; k <= kTeeth + 1; ++k) {
      const double t = (double)k / (kTeeth + 1);
      const double off = (k == 0 || k == kTeeth + 1) ? 0.0 : (k % 2 ? kZig : -kZig);
      springs.Add(px + t * (qx - px) + off * nx, py + t * (qy - py) + off * ny, [&](int r) {
        auto [u0, v0] = dp(r);
        auto [u1, v1] = dq(r);
        return std::make_pair((1 - t) * u0 + t * u1, (1 - t) * v0 + t * v1);
      });
    }
  };
  auto zero = [](int) { return std::make_pair(0.0, 0.0); };
  std::map<int, int> ground_count;
  for (const auto& sp : net.springs) {
    const int i = sp.i, j = sp.j;
    if (j == structure::kGround) {
      const double offset = 0.15 * ground_count[i]++;  // several ground springs side by side
      const double gx = px[i] + offset, gy = py[i] - kGroundDepth;
      zigzag(px[i], py[i], gx, gy, mass_disp(i), zero, true);
      anchors.Add(gx, gy, zero);
    } else {
      const int lo = std::min(i, j), hi = std::max(i, j);
      if (hi - lo == 1 || !on_line[lo] || !on_line[hi]) {
        zigzag(px[lo], py[lo], px[hi], py[hi], mass_disp(lo), mass_disp(hi), true);
      } else {  // over the masses in between: up, across (the spring), down
        const double h = kArcStep * (hi - lo - 1) + 0.2;
        springs.Add(lo, 0.0, mass_disp(lo));
        zigzag(lo, h, hi, h, mass_disp(lo), mass_disp(hi), true);
        springs.Add(hi, 0.0, mass_disp(hi));
      }
    }
    springs.Break();
  }
  s.layers.push_back(springs.Take());
  s.layers.push_back(anchors.Take());
  LayerBuilder ms(ShapeLayer::Role::kMasses, "masses", true, true, modes);
  for (int i = 0; i < n; ++i) ms.Add(px[i], py[i], mass_disp(i));
  s.layers.push_back(ms.Take());
  LayerBuilder act(ShapeLayer::Role::kActuator, "actuator", true, false, modes);
  for (long d : model.modal.actuator_dofs) act.Add(px[d], py[d], mass_disp((int)d));
  s.layers.push_back(act.Take());
  LayerBuilder sen(ShapeLayer::Role::kSensor, "sensor", true, false, modes);
  for (const auto& m : model.modal.sensors) sen.Add(px[m.dof], py[m.dof], mass_disp((int)m.dof));
  s.layers.push_back(sen.Take());
  s.reference_length = 1.0;  // the default spacing of the masses
  s.default_amplitude = 0.3;
  s.x_label = "mass position (1 apart)";
  s.y_label = "";
  return s;
}

// ---- mechanism -----------------------------------------------------------------------------

// The linkage in its equilibrium configuration (the ERLS at q_e) and deformed by a mode z = [u; q]:
// a point at ξ along an element moves by the rigid motion of the ERLS (S δq, linear between the
// element's nodes, exact for an infinitesimal rigid motion of the link) plus the elastic field of
// the frame element (axial linear, transverse Hermite with the nodal elastic rotations).
ModeShapeSet MechanismShapes(const model::StructuralModel& model, const model::StructuralAnalysis& a,
                             const ModeShapeOptions& o) {
  if (!a.mechanism) throw InputError("model.mechanism", "an analysis of a mechanism", "an analysis of another model");
  const mechanism::LinearizedMechanism& m = *a.mechanism;
  const Eigen::MatrixXd& phi = a.modes.modes;
  if (phi.rows() != m.size()) throw InputError("model.mechanism", "an analysis of this mechanism", "an analysis of another model");
  const int modes = (int)phi.cols();
  const long nb = m.S.rows();
  auto dq = [&](int r) {
    Eigen::VectorXd v(m.n_q);
    for (long k = 0; k < m.n_q; ++k) v(k) = phi(m.n_elastic + k, r);
    return v;
  };
  auto u = [&](long dof, int r) { return FreeValue(phi, a.full_to_free, dof, r); };
  // Displacement of a nodal translation pair (x, y): elastic + S δq.
  auto node_disp = [&](const mechanism::Node& n, int r) {
    const Eigen::VectorXd q = dq(r);
    return Eigen::Vector2d(u(n.x, r) + m.S.row(n.x).dot(q), u(n.y, r) + m.S.row(n.y).dot(q));
  };
  ModeShapeSet s;
  s.model_kind = ModelKind::kMechanism;
  LayerBuilder links(ShapeLayer::Role::kOutline, "links", false, true, modes);
  const int per = std::max(2, o.beam_points_per_element);
  int last_link = -1;
  for (const mechanism::Element& e : m.elements) {
    const mechanism::Node &na = m.nodes[e.a], &nb_ = m.nodes[e.b];
    if (e.link != last_link) links.Break();
    const double c = std::cos(e.angle), sn = std::sin(e.angle);
    for (int k = e.link == last_link ? 1 : 0; k < per; ++k) {
      const double xi = (double)k / (per - 1);
      const Eigen::Vector2d p = (1 - xi) * na.r + xi * nb_.r;
      links.Add(p.x(), p.y(), [&, xi](int r) {
        const Eigen::VectorXd q = dq(r);
        const Eigen::Vector2d ra(m.S.row(na.x).dot(q), m.S.row(na.y).dot(q)), rb(m.S.row(nb_.x).dot(q), m.S.row(nb_.y).dot(q));
        const double uxa = u(na.x, r), uya = u(na.y, r), uxb = u(nb_.x, r), uyb = u(nb_.y, r);
        const double axa = c * uxa + sn * uya, axb = c * uxb + sn * uyb;
        const double va = -sn * uxa + c * uya, vb = -sn * uxb + c * uyb;
        const double ax = (1 - xi) * axa + xi * axb;
        const double v = HermiteDeflection(e.length, xi, va, u(na.th, r), vb, u(nb_.th, r));
        const Eigen::Vector2d d = (1 - xi) * ra + xi * rb + Eigen::Vector2d(c * ax - sn * v, sn * ax + c * v);
        return std::make_pair(d.x(), d.y());
      });
    }
    last_link = e.link;
  }
  s.layers.push_back(links.Take());
  const auto& spec = std::get<mechanism::MechanismSpec>(model.spec);
  LayerBuilder joints(ShapeLayer::Role::kNodes, "joints and nodes", true, false, modes);
  LayerBuilder ground(ShapeLayer::Role::kSupports, "ground pivots", true, true, modes);
  LayerBuilder masses(ShapeLayer::Role::kMasses, "joint masses", true, false, modes);
  std::vector<bool> seen(nb, false);
  for (const mechanism::Node& n : m.nodes) {
    if (seen[n.x]) continue;
    seen[n.x] = true;
    auto disp = [&, n](int r) {
      const Eigen::Vector2d d = node_disp(n, r);
      return std::make_pair(d.x(), d.y());
    };
    if (n.joint >= 0 && spec.joints[n.joint].ground) {
      ground.Add(n.r.x(), n.r.y(), disp);
      continue;
    }
    joints.Add(n.r.x(), n.r.y(), disp);
    if (n.joint >= 0 && spec.joints[n.joint].mass > 0) masses.Add(n.r.x(), n.r.y(), disp);
  }
  s.layers.push_back(joints.Take());
  s.layers.push_back(ground.Take());
  s.layers.push_back(masses.Take());
  LayerBuilder springs(ShapeLayer::Role::kSprings, "springs", false, false, modes);
  for (const mechanism::Spring& sp : spec.springs) {
    const Eigen::Vector2d p = m.config.P.row(sp.joint).transpose();
    const mechanism::Node* jn = nullptr;
    for (const mechanism::Node& n : m.nodes)
      if (n.joint == sp.joint) jn = &n;
    springs.Add(sp.anchor.x(), sp.anchor.y(), [](int) { return std::make_pair(0.0, 0.0); });
    springs.Add(p.x(), p.y(), [&, jn](int r) {
      const Eigen::Vector2d d = node_disp(*jn, r);
      return std::make_pair(d.x(), d.y());
    });
    springs.Break();
  }
  s.layers.push_back(springs.Take());
  LayerBuilder act(ShapeLayer::Role::kActuator, "actuated pivots", true, false, modes);
  for (const mechanism::Actuated& ac : spec.actuated) {
    const Eigen::Vector2d p = m.config.P.row(ac.joint).transpose();
    act.Add(p.x(), p.y(), [](int) { return std::make_pair(0.0, 0.0); });
  }
  s.layers.push_back(act.Take());
  double extent = 0.0;
  for (const mechanism::Node& n : m.nodes)
    for (const mechanism::Node& k : m.nodes) extent = std::max(extent, (n.r - k.r).norm());
  s.reference_length = extent > 0 ? extent : 1.0;
  s.default_amplitude = 0.08;
  s.x_label = "x [m]";
  s.y_label = "y [m]";
  return s;
}

}  // namespace

const ShapeLayer* ModeShapeSet::Find(ShapeLayer::Role role) const {
  for (const auto& l : layers)
    if (l.role == role) return &l;
  return nullptr;
}

double HermiteDeflection(double l, double xi, double w_a, double theta_a, double w_b, double theta_b) {
  const double x2 = xi * xi, x3 = x2 * xi;
  return (1 - 3 * x2 + 2 * x3) * w_a + l * (xi - 2 * x2 + x3) * theta_a + (3 * x2 - 2 * x3) * w_b +
         l * (x3 - x2) * theta_b;
}

ModeShapeSet ComputeModeShapes(const model::StructuralModel& model, const model::StructuralAnalysis& analysis,
                               const ModeShapeOptions& options) {
  if (options.max_grid_lines < 2 || options.max_points_per_line < 2 || options.beam_points_per_element < 2)
    throw InputError("mode shape options", "max_grid_lines, max_points_per_line, beam_points_per_element >= 2",
                     "a smaller value");
  if (!analysis.modes.ok())
    throw InputError("model.modal", "solved modes", "a failed modal analysis: " + analysis.modes.message);
  ModeShapeSet s;
  if (model.kind == ModelKind::kBlockWithHole)
    s = BlockShapes(std::get<structure::BlockWithHoleSpec>(model.spec), analysis, options);
  else if (model.kind == ModelKind::kMechanism)
    s = MechanismShapes(model, analysis, options);
  else if (model.kind == ModelKind::kBeam)
    s = BeamShapes(std::get<structure::BeamModel>(model.spec), model, analysis, options);
  else
    s = LumpedShapes(std::get<structure::LumpedNetwork>(model.spec), model, analysis);
  s.omega.assign(analysis.modes.omega.data(), analysis.modes.omega.data() + analysis.modes.omega.size());
  s.rigid_body_modes = analysis.modes.rigid_body_modes;
  NormalizeDisplacements(s);
  return s;
}

std::string ModeShapesLegend(const ModeShapeSet& shapes) {
  std::string s = "deformed in blue, undeformed in red";
  if (shapes.Find(ShapeLayer::Role::kSupports) && !shapes.Find(ShapeLayer::Role::kSupports)->x.empty())
    s += shapes.model_kind == ModelKind::kLumped ? ", ground grey" : ", supports grey";
  return s + ", actuator orange, sensor green";
}

std::string ModeTitle(const ModeShapeSet& shapes, int r) {
  const double omega = shapes.omega.at(r);
  std::string t = "mode " + std::to_string(r + 1) + ": ";
  if (omega == 0.0) return t + "rigid body";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.5g rad/s (%.4g Hz)", omega, omega / (2 * M_PI));
  return t + buf;
}

namespace {

// Axis limits of every panel: the undeformed drawing grown by the largest deformation.
struct Limits {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};
Limits DrawingLimits(const ModeShapeSet& shapes, double amplitude) {
  Limits b;
  for (const auto& l : shapes.layers)
    for (size_t k = 0; k < l.x.size(); ++k)
      if (!std::isnan(l.x[k])) {
        b.x0 = std::min(b.x0, l.x[k]);
        b.x1 = std::max(b.x1, l.x[k]);
        b.y0 = std::min(b.y0, l.y[k]);
        b.y1 = std::max(b.y1, l.y[k]);
      }
  if (b.x0 > b.x1) b = {0, 1, 0, 1};
  const double margin = 1.1 * std::fabs(amplitude * shapes.reference_length) + 0.02 * shapes.reference_length;
  return {b.x0 - margin, b.x1 + margin, b.y0 - margin, b.y1 + margin};
}

}  // namespace

int ModeShapeColumns(const ModeShapeSet& shapes, int panels, double amplitude, double width, double height) {
  if (panels <= 1) return 1;
  const Limits b = DrawingLimits(shapes, amplitude);
  const double dw = b.x1 - b.x0, dh = b.y1 - b.y0;
  int best = 1;
  double best_scale = -1;
  for (int c = 1; c <= panels; ++c) {
    const int rows = (panels + c - 1) / c;
    const double pw = width / c - 75.0, ph = height / rows - 70.0;
    if (pw <= 0 || ph <= 0) continue;
    const double scale = std::min(pw / dw, ph / dh);              // pixels per unit length
    if (scale > best_scale * 1.02) best = c, best_scale = scale;  // fewer columns on a near tie
  }
  return best;
}

Figure ModeShapesFigure(const ModeShapeSet& shapes, const std::string& title, const ModeShapeFigureOptions& o) {
  Figure fig;
  fig.name = "mode_shapes";
  fig.title = title;
  fig.link_x = false;
  std::vector<int> modes = o.modes;
  if (modes.empty())
    for (int r = 0; r < shapes.modes(); ++r) modes.push_back(r);
  const int n = (int)modes.size();
  fig.columns = o.columns > 0 ? o.columns : ModeShapeColumns(shapes, n, o.amplitude, 1000, 700);
  const double a = o.amplitude * shapes.reference_length;
  const Limits lim = DrawingLimits(shapes, o.amplitude);
  auto shown = [&](const ShapeLayer& l) {
    if (l.x.empty()) return false;
    if (l.role == ShapeLayer::Role::kMesh) return o.mesh;
    if (l.role == ShapeLayer::Role::kActuator || l.role == ShapeLayer::Role::kSensor) return o.io_points;
    return true;
  };
  for (int k = 0; k < n; ++k) {
    const int r = modes[k];
    if (r < 0 || r >= shapes.modes())
      throw InputError("mode shape figure", "mode numbers in [1, " + std::to_string(shapes.modes()) + "]",
                       std::to_string(r + 1));
    const double ar = a * (k < (int)o.factors.size() ? o.factors[k] : 1.0);
    Panel p;
    p.title = ModeTitle(shapes, r);
    p.x_label = shapes.x_label;
    p.y_label = shapes.y_label;
    p.equal_aspect = true;
    p.legend = false;  // a legend would hide part of the drawing; the figure title says it
    p.x_limits = std::make_pair(lim.x0, lim.x1);
    p.y_limits = std::make_pair(lim.y0, lim.y1);
    // Undeformed reference first (thesis A figure 6-5: red), then the deformed shape on top.
    for (const auto& l : shapes.layers) {
      if (!l.undeformed || !shown(l)) continue;
      if (!o.undeformed && l.role != ShapeLayer::Role::kSupports) continue;
      Series u;
      const bool named = l.role == ShapeLayer::Role::kOutline ||
                         (l.role == ShapeLayer::Role::kMasses && shapes.model_kind == ModelKind::kLumped);
      u.label = (named ? "undeformed" : "") + std::string("##u_") + l.name;
      u.x = l.x;
      u.y = l.y;
      u.color = 3;
      u.width = 1.0f;
      u.kind = l.points ? SeriesKind::kMarkers : SeriesKind::kLine;
      if (l.role == ShapeLayer::Role::kSupports) u.marker = MarkerShape::kSquare, u.color = 7;
      p.series.push_back(std::move(u));
    }
    for (const auto& l : shapes.layers) {
      if (!shown(l) || l.role == ShapeLayer::Role::kSupports) continue;
      Series d;
      d.x.resize(l.x.size());
      d.y.resize(l.x.size());
      for (size_t q = 0; q < l.x.size(); ++q) {
        d.x[q] = l.x[q] + ar * l.dx[r][q];
        d.y[q] = l.y[q] + ar * l.dy[r][q];
      }
      d.kind = l.points ? SeriesKind::kMarkers : SeriesKind::kLine;
      d.color = 0;
      d.width = l.role == ShapeLayer::Role::kMesh || l.role == ShapeLayer::Role::kSprings ? 1.0f : 2.0f;
      switch (l.role) {
        case ShapeLayer::Role::kOutline:
          d.label = "deformed";
          break;
        case ShapeLayer::Role::kSprings:
          d.label = "deformed";
          break;
        case ShapeLayer::Role::kActuator:
          d.label = "actuator";
          d.color = 1;
          d.marker = MarkerShape::kDiamond;
          break;
        case ShapeLayer::Role::kSensor:
          d.label = "sensor";
          d.color = 2;
          d.marker = MarkerShape::kDiamond;
          break;
        default:
          d.label = "";
      }
      d.label += "##d_" + l.name;
      p.series.push_back(std::move(d));
    }
    fig.panels.push_back(std::move(p));
  }
  return fig;
}

}  // namespace ew
