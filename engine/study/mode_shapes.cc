#include "study/mode_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "core/input_error.h"
#include "study/mode_shapes_detail.h"

namespace ew {
namespace mode_shapes_detail {

double FreeValue(const Eigen::MatrixXd& modes, const std::vector<long>& full_to_free, long dof, int r) {
  if (dof < 0 || dof >= (long)full_to_free.size()) return 0.0;
  const long f = full_to_free[dof];
  return f < 0 ? 0.0 : modes(f, r);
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

}  // namespace mode_shapes_detail

namespace {

using namespace mode_shapes_detail;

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

}  // namespace ew
