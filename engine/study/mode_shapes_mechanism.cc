#include <algorithm>
#include <cmath>
#include <vector>

#include "core/input_error.h"
#include "study/mode_shapes_detail.h"

namespace ew::mode_shapes_detail {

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

}  // namespace ew::mode_shapes_detail
