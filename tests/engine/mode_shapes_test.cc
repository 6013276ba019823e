// Mode shapes as drawings (study/mode_shapes.h): every drawn point moves by its node's modal
// displacement, scaled so the largest is 1; the Hermite interpolation of beams; the boundary
// loops of the block with a hole; the figure of the modal study (one panel per mode).
#include "study/mode_shapes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/project.h"
#include "structure/block_with_hole.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

// Polylines of a layer (NaN-separated) as index ranges [begin, end).
std::vector<std::pair<size_t, size_t>> Polylines(const ShapeLayer& l) {
  std::vector<std::pair<size_t, size_t>> out;
  size_t b = 0;
  for (size_t k = 0; k <= l.x.size(); ++k)
    if (k == l.x.size() || std::isnan(l.x[k])) {
      if (k > b) out.push_back({b, k});
      b = k + 1;
    }
  return out;
}

double PeakDisplacement(const ModeShapeSet& s, int r) {
  double peak = 0;
  for (const auto& l : s.layers)
    for (size_t k = 0; k < l.x.size(); ++k)
      if (!std::isnan(l.x[k])) peak = std::max(peak, std::hypot(l.dx[r][k], l.dy[r][k]));
  return peak;
}

TEST(ModeShapes, HermiteInterpolationIsExactForCubics) {
  // w(x) = 2 + x − 0.5 x² + 0.25 x³ on an element of length 1.7: end values and slopes give it back.
  const double l = 1.7;
  auto w = [](double x) { return 2 + x - 0.5 * x * x + 0.25 * x * x * x; };
  auto dw = [](double x) { return 1 - x + 0.75 * x * x; };
  for (double xi : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0})
    EXPECT_NEAR(HermiteDeflection(l, xi, w(0), dw(0), w(l), dw(l)), w(xi * l), 1e-12) << xi;
}

TEST(ModeShapes, LumpedMassesMoveByTheirModeEntries) {
  io::Project p = ew::LoadProjectFile(kExamples + "five_dof.json");
  const auto& a = p.model.Analysis();
  ModeShapeSet s = ComputeModeShapes(*p.model.structure, a);
  ASSERT_EQ(s.modes(), 5);
  EXPECT_NEAR(s.omega[0], 139.99, 0.05);  // thesis B Table 7.2: 22.28 Hz
  const ShapeLayer* m = s.Find(ShapeLayer::Role::kMasses);
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->x.size(), 5u);
  for (int r = 0; r < 5; ++r) {
    const Eigen::VectorXd phi = a.modes.modes.col(r);
    const double scale = phi.cwiseAbs().maxCoeff();
    for (int i = 0; i < 5; ++i) {
      EXPECT_DOUBLE_EQ(m->x[i], i);
      EXPECT_NEAR(m->dx[r][i], phi(i) / scale, 1e-12);  // along the line, largest = ±1
      EXPECT_EQ(m->dy[r][i], 0.0);
    }
    EXPECT_NEAR(PeakDisplacement(s, r), 1.0, 1e-12);
  }
  // Every spring's end points move with the masses they join; a ground spring's anchor stays.
  const ShapeLayer* sp = s.Find(ShapeLayer::Role::kSprings);
  auto lines = Polylines(*sp);
  ASSERT_EQ(lines.size(), 9u);  // 4 between neighbours, 5 to the ground
  for (int r = 0; r < 5; ++r) {
    const auto [b0, e0] = lines[0];  // spring 0 joins masses 0 and 1
    EXPECT_NEAR(sp->dx[r][b0], m->dx[r][0], 1e-12);
    EXPECT_NEAR(sp->dx[r][e0 - 1], m->dx[r][1], 1e-12);
    const auto [b4, e4] = lines[4];  // spring 4: mass 0 to the ground
    EXPECT_NEAR(sp->dx[r][b4], m->dx[r][0], 1e-12);
    EXPECT_EQ(sp->dx[r][e4 - 1], 0.0);
    EXPECT_LT(sp->y[e4 - 1], -0.5);
  }
  // Actuators on masses 0 and 1, sensors on masses 0 and 1 (thesis B §7.4.1).
  EXPECT_EQ(s.Find(ShapeLayer::Role::kActuator)->x, (std::vector<double>{0, 1}));
  EXPECT_EQ(s.Find(ShapeLayer::Role::kSensor)->x, (std::vector<double>{0, 1}));
}

TEST(ModeShapes, TwoMassRigidBodyModeMovesBothMassesEqually) {
  io::Project p = ew::LoadProjectFile(kExamples + "two_mass.json");
  ModeShapeSet s = ComputeModeShapes(*p.model.structure, p.model.Analysis());
  ASSERT_EQ(s.modes(), 2);
  EXPECT_EQ(s.rigid_body_modes, 1);
  const ShapeLayer* m = s.Find(ShapeLayer::Role::kMasses);
  EXPECT_NEAR(m->dx[0][0], 1.0, 1e-12);
  EXPECT_NEAR(m->dx[0][1], 1.0, 1e-12);
  EXPECT_NEAR(m->dx[1][0], -m->dx[1][1], 1e-12);  // flexible mode: opposite, equal masses
  EXPECT_NEAR(std::fabs(m->dx[1][0]), 1.0, 1e-12);
}

TEST(ModeShapes, CantileverDeflectionFollowsNodesAndIsZeroAtTheClamp) {
  io::Project p = ew::LoadProjectFile(kExamples + "cantilever_3el.json");
  const auto& a = p.model.Analysis();
  ModeShapeSet s = ComputeModeShapes(*p.model.structure, a);
  ASSERT_EQ(s.modes(), 6);
  EXPECT_DOUBLE_EQ(s.reference_length, 9.0);
  const ShapeLayer* beam = s.Find(ShapeLayer::Role::kOutline);
  const ShapeLayer* nodes = s.Find(ShapeLayer::Role::kNodes);
  ASSERT_EQ(nodes->x, (std::vector<double>{0, 3, 6, 9}));
  ASSERT_EQ(Polylines(*beam).size(), 1u);
  EXPECT_EQ(beam->x.front(), 0.0);
  EXPECT_EQ(beam->x.back(), 9.0);
  for (int r = 0; r < 6; ++r) {
    // Drawn nodes carry w of the mode (free dofs 0, 2, 4: node 3 is clamped), all scaled alike.
    const double scale = nodes->dy[r][0] / a.modes.modes(0, r);
    EXPECT_NEAR(nodes->dy[r][1], scale * a.modes.modes(a.full_to_free[2], r), 1e-12);
    EXPECT_NEAR(nodes->dy[r][2], scale * a.modes.modes(a.full_to_free[4], r), 1e-12);
    EXPECT_EQ(nodes->dy[r][3], 0.0);
    EXPECT_EQ(beam->dy[r].back(), 0.0);
    EXPECT_NEAR(PeakDisplacement(s, r), 1.0, 1e-12);
    for (size_t k = 0; k < beam->x.size(); ++k) {
      EXPECT_EQ(beam->dx[r][k], 0.0);
      for (int n = 0; n < 4; ++n)
        if (beam->x[k] == nodes->x[n]) EXPECT_NEAR(beam->dy[r][k], nodes->dy[r][n], 1e-12);
    }
  }
  // Mode 1 of a cantilever: the free end deflects most, the clamp's slope is zero (flat start).
  EXPECT_NEAR(std::fabs(beam->dy[0].front()), 1.0, 1e-12);
  EXPECT_NEAR(beam->dy[0][beam->x.size() - 2], 0.0, 5e-3);
  ASSERT_EQ(s.Find(ShapeLayer::Role::kSupports)->x, (std::vector<double>{9}));
}

io::Project CoarseBlock(int nx, int ny, double hy) {
  io::Json doc = io::Json::parse(io::ReadTextFile(kExamples + "block_with_hole.json"));
  doc["model"]["block"]["nx"] = nx;
  doc["model"]["block"]["ny"] = ny;
  doc["model"]["block"]["Hy_percent"] = hy;
  doc["studies"].erase(1);  // the sweep
  return ew::ParseProject(doc.dump(), "coarse block");
}

TEST(ModeShapes, BlockOutlineIsTheOuterAndTheHoleBoundaryMovingWithTheNodes) {
  // 13 x 11 nodes: 12 x 10 elements of 0.05 x 0.03 m; hole 6 x 2 elements (50 %, 20 %).
  io::Project p = CoarseBlock(13, 11, 20);
  const auto& a = p.model.Analysis();
  ModeShapeSet s = ComputeModeShapes(*p.model.structure, a);
  ASSERT_EQ(s.modes(), 8);
  const ShapeLayer* out = s.Find(ShapeLayer::Role::kOutline);
  ASSERT_TRUE(out->undeformed);
  auto loops = Polylines(*out);
  ASSERT_EQ(loops.size(), 2u);
  double perimeter = 0;
  for (auto [b, e] : loops) {
    EXPECT_EQ(out->x[b], out->x[e - 1]);  // closed
    EXPECT_EQ(out->y[b], out->y[e - 1]);
    for (size_t k = b + 1; k < e; ++k) perimeter += std::hypot(out->x[k] - out->x[k - 1], out->y[k] - out->y[k - 1]);
  }
  EXPECT_NEAR(perimeter, 2 * (0.6 + 0.3) + 2 * (0.3 + 0.06), 1e-12);
  const double dx = 0.05, dy = 0.03;
  for (int r = 0; r < 8; ++r) EXPECT_NEAR(PeakDisplacement(s, r), 1.0, 1e-12);
  // Displacements are the nodal (u, v) of each mode with one scale per mode; rollers: v = 0 on
  // the bottom row.
  const Eigen::MatrixXd& phi = a.modes.modes;
  for (int r = 0; r < 8; ++r) {
    double scale = 0;
    for (size_t k = 0; k < out->x.size(); ++k) {
      if (std::isnan(out->x[k])) continue;
      const int i = (int)std::lround(out->x[k] / dx), j = (int)std::lround(out->y[k] / dy);
      const long n = (long)j * 13 + i;
      const long fu = a.full_to_free[2 * n], fv = a.full_to_free[2 * n + 1];
      ASSERT_GE(fu, 0);
      if (j == 0) {
        EXPECT_EQ(fv, -1);
        EXPECT_EQ(out->dy[r][k], 0.0);
      }
      if (scale == 0 && std::fabs(phi(fu, r)) > 1e-3 * phi.col(r).cwiseAbs().maxCoeff())
        scale = out->dx[r][k] / phi(fu, r);
      if (scale != 0) {
        EXPECT_NEAR(out->dx[r][k], scale * phi(fu, r), 1e-9);
        if (fv >= 0) EXPECT_NEAR(out->dy[r][k], scale * phi(fv, r), 1e-9);
      }
    }
    EXPECT_NE(scale, 0.0);
  }
  // No interior mesh line passes through the hole (x in (0.15, 0.45), y in (0.12, 0.18)).
  const ShapeLayer* mesh = s.Find(ShapeLayer::Role::kMesh);
  for (auto [b, e] : Polylines(*mesh))
    for (size_t k = b + 1; k < e; ++k) {
      const double mx = 0.5 * (mesh->x[k] + mesh->x[k - 1]), my = 0.5 * (mesh->y[k] + mesh->y[k - 1]);
      EXPECT_FALSE(mx > 0.15 + 1e-9 && mx < 0.45 - 1e-9 && my > 0.12 + 1e-9 && my < 0.18 - 1e-9)
          << "mesh edge through the hole at " << mx << ", " << my;
    }
  // A small mesh draws every interior grid line: 9 rows (3 of them split by the hole) and 11
  // columns (7 split).
  EXPECT_EQ(Polylines(*mesh).size(), (size_t)(9 + 3 + 11 + 7));
  // Actuator at the middle of the left edge, sensor at the top-right corner (figure 6-1).
  EXPECT_EQ(s.Find(ShapeLayer::Role::kActuator)->x, (std::vector<double>{0.0}));
  EXPECT_NEAR(s.Find(ShapeLayer::Role::kActuator)->y[0], 0.15, 1e-12);
  EXPECT_NEAR(s.Find(ShapeLayer::Role::kSensor)->x[0], 0.6, 1e-12);
  EXPECT_NEAR(s.Find(ShapeLayer::Role::kSensor)->y[0], 0.3, 1e-12);
}

TEST(ModeShapes, FullThesisMeshIsDrawnWithinThePointBudget) {
  // The 201 x 401 mesh without solving: any displacement field will do for the drawing's size.
  structure::BlockWithHoleSpec spec;  // Table 6-1, Hy = 5 %
  structure::BlockWithHoleModel b = structure::BuildBlockWithHole(spec);
  io::StructuralModel model;
  model.kind = ModelKind::kBlockWithHole;
  model.spec = spec;
  io::StructuralAnalysis a;
  a.modes.modes = Eigen::MatrixXd::Ones(b.fe.size(), 2);
  a.modes.omega = Eigen::Vector2d(0.0, 1e4);
  a.full_to_free = b.fe.full_to_free;
  a.block_solid = b.solid;
  a.block_actuator_node = b.actuator_node;
  a.block_sensor_node = b.sensor_node;
  ModeShapeSet s = ComputeModeShapes(model, a);
  size_t points = 0;
  for (const auto& l : s.layers) points += l.x.size();
  EXPECT_LT(points, 3000u);  // per mode; keeps 8 panels well inside a 16-bit ImGui draw list
  EXPECT_GT(points, 800u);
  // The hole (0.3 x 0.015 m) is still a loop of the outline, with its 4 corners.
  const ShapeLayer* out = s.Find(ShapeLayer::Role::kOutline);
  ASSERT_EQ(Polylines(*out).size(), 2u);
  int hole_corners = 0;
  for (size_t k = 0; k < out->x.size(); ++k)
    for (double cx : {0.15, 0.45})
      for (double cy : {0.1425, 0.1575})
        hole_corners += std::fabs(out->x[k] - cx) < 1e-12 && std::fabs(out->y[k] - cy) < 1e-12;
  EXPECT_EQ(hole_corners, 5);  // 4 corners, the loop's start repeated at its end
}

TEST(ModeShapes, ModalStudyDrawsOnePanelPerModeSideBySide) {
  io::Project p = ew::LoadProjectFile(kExamples + "cantilever_3el.json");
  StudyResult r = RunStudy(p, *p.FindStudy("modal"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  const Figure* f = r.FindFigure("mode_shapes");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->panels.size(), 6u);
  // 6 long, flat drawings (12.3 x 3.3 m with margins) are largest on 1000 x 700 px in 2 columns.
  EXPECT_EQ(f->columns, 2);
  EXPECT_FALSE(f->link_x);
  EXPECT_EQ(f->panels[0].title, "mode 1: 0.19065 rad/s (0.03034 Hz)");
  for (const Panel& panel : f->panels) {
    EXPECT_TRUE(panel.equal_aspect);
    ASSERT_GE(panel.series.size(), 2u);
    EXPECT_EQ(panel.series[0].color, 3);  // undeformed in red first
    EXPECT_EQ(panel.series[0].y, std::vector<double>(panel.series[0].x.size(), 0.0));
  }
  // The deformed beam of mode 1: free-end deflection = amplitude × length = 0.15 × 9 m.
  const Series& d = f->panels[0].series[2];
  EXPECT_EQ(d.label, "deformed##d_beam");
  EXPECT_NEAR(std::fabs(d.y.front()), 1.35, 1e-9);
}

}  // namespace
}  // namespace ew
