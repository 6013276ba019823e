#include "structure/block_with_hole.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <sstream>

#include "core/input_error.h"
#include "structure/mesh_budget.h"

namespace ew::structure {

namespace {

std::string Num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// Number of elements a hole of `percent` % spans on a side of `n_el` elements, or −1 if its
/// edges do not fall on grid lines when centred (an integer with the parity of n_el).
long HoleElements(double percent, long n_el) {
  const double exact = percent / 100.0 * n_el;
  const long count = std::lround(exact);
  if (std::fabs(exact - count) > 1e-6 * std::max(1.0, exact)) return -1;
  if ((n_el - count) % 2 != 0) return -1;
  return count;
}

// Sizes and hole of a spec whose sizes and hole were validated.
BlockGrid MakeGrid(const BlockWithHoleSpec& s) {
  BlockGrid g;
  g.nx = s.nx;
  g.ny = s.ny;
  g.dx = s.Lx / (s.nx - 1);
  g.dy = s.Ly / (s.ny - 1);
  const long nxe = s.nx - 1, nye = s.ny - 1;
  const long hx = HoleElements(s.Hx_percent, nxe), hy = HoleElements(s.Hy_percent, nye);
  g.hole_i0 = (int)((nxe - hx) / 2);
  g.hole_i1 = g.hole_i0 + (int)hx;
  g.hole_j0 = (int)((nye - hy) / 2);
  g.hole_j1 = g.hole_j0 + (int)hy;
  return g;
}

// The node at (x, y), or -1 if the point is not on a node of the grid (to 1e-6 of a spacing).
int NodeAt(const BlockGrid& g, double x, double y) {
  const double fi = x / g.dx, fj = y / g.dy;
  const long i = std::lround(fi), j = std::lround(fj);
  if (!std::isfinite(fi) || !std::isfinite(fj) || std::fabs(fi - i) > 1e-6 || std::fabs(fj - j) > 1e-6) return -1;
  if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) return -1;
  return (int)(j * g.nx + i);
}

// The node of a picked position, or an InputError naming `path` and saying why not.
int PickedNode(const BlockGrid& g, double x, double y, const std::string& path) {
  const std::string at = "[" + Num(x) + ", " + Num(y) + "]";
  const int n = NodeAt(g, x, y);
  if (n < 0)
    throw InputError(path, "a node position [x, y] in m on the grid (multiples of dx = " + Num(g.dx) +
                               " m, dy = " + Num(g.dy) + " m, inside the block)",
                     at);
  if (!g.NodeInSolid(n % g.nx, n / g.nx))
    throw InputError(path, "a node of the solid, not inside the hole", at);
  return n;
}

}  // namespace

void BlockWithHoleSpec::Validate(const std::string& prefix) const {
  auto positive = [&](double x, const char* name) {
    if (!(x > 0) || !std::isfinite(x))
      throw InputError(prefix + "." + name, "a positive number", Num(x));
  };
  positive(Lx, "Lx");
  positive(Ly, "Ly");
  positive(depth, "depth");
  positive(material.E, "E");
  positive(material.rho, "rho");
  if (!(material.nu > -1 && material.nu < 0.5))
    throw InputError(prefix + ".nu", "a Poisson's ratio in (-1, 0.5)", Num(material.nu));
  auto odd = [&](int n, const char* name) {
    if (n < 3 || n % 2 == 0)
      throw InputError(prefix + "." + name,
                       "an odd number of nodes >= 3 (thesis A §6-2: symmetric mesh)",
                       std::to_string(n));
  };
  odd(nx, "nx");
  odd(ny, "ny");
  CheckMeshFitsMemory(nx, ny, prefix);
  auto hole = [&](double percent, int n, const char* name, const char* side) {
    if (!(percent >= 0 && percent < 100))
      throw InputError(prefix + "." + name, "a percentage in [0, 100)", Num(percent));
    if (HoleElements(percent, n - 1) < 0) {
      const double rs = 200.0 / (n - 1);
      throw InputError(prefix + "." + name,
                       std::string("a hole size on the grid: with ") + side + " = " +
                           std::to_string(n) + " nodes (" + std::to_string(n - 1) +
                           " elements) a centred hole must be a multiple of " + Num(rs) +
                           " % (thesis A eq. (6-3)-(6-6))",
                       Num(percent) + " %");
    }
  };
  hole(Hx_percent, nx, "Hx_percent", "nx");
  hole(Hy_percent, ny, "Hy_percent", "ny");
  const BlockGrid g = MakeGrid(*this);
  if (std::isnan(actuator_x) != std::isnan(actuator_y))
    throw InputError(prefix + ".actuator_at", "both coordinates [x, y] or none", "one");
  if (!std::isnan(actuator_x)) PickedNode(g, actuator_x, actuator_y, prefix + ".actuator_at");
  if (sensor == BlockSensor::kNode) PickedNode(g, sensor_x, sensor_y, prefix + ".sensor_at");
  if (sensor == BlockSensor::kRightEdgeHeight) {
    const double dy = Ly / (ny - 1);
    const double j = sensor_height / dy;
    if (!(sensor_height >= 0 && sensor_height <= Ly) ||
        std::fabs(j - std::round(j)) > 1e-6 * std::max(1.0, j))
      throw InputError(prefix + ".sensor_height",
                       "a height in [0, Ly] on a node row (multiple of " + Num(dy) + " m)",
                       Num(sensor_height));
  }
}

bool BlockGrid::Solid(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx - 1 || j >= ny - 1) return false;
  return !(i >= hole_i0 && i < hole_i1 && j >= hole_j0 && j < hole_j1);
}

bool BlockGrid::NodeInSolid(int i, int j) const {
  return Solid(i - 1, j - 1) || Solid(i, j - 1) || Solid(i - 1, j) || Solid(i, j);
}

int BlockGrid::NearestSolidNode(double x, double y) const {
  const int i = std::clamp((int)std::lround(x / dx), 0, nx - 1);
  const int j = std::clamp((int)std::lround(y / dy), 0, ny - 1);
  if (NodeInSolid(i, j)) return j * nx + i;
  // Inside the hole: the nearest of the hole's four sides.
  int best = -1;
  double best_d = 1e300;
  for (auto [ci, cj] : {std::pair{hole_i0, j}, std::pair{hole_i1, j}, std::pair{i, hole_j0}, std::pair{i, hole_j1}}) {
    const double d = std::hypot(ci * dx - x, cj * dy - y);
    if (NodeInSolid(ci, cj) && d < best_d) best_d = d, best = cj * nx + ci;
  }
  return best;
}

BlockGrid BlockWithHoleGrid(const BlockWithHoleSpec& spec, const std::string& prefix) {
  spec.Validate(prefix);
  BlockGrid g = MakeGrid(spec);
  g.actuator_node = std::isnan(spec.actuator_x) ? (g.ny / 2) * g.nx  // middle of the left edge (ny odd)
                                                : NodeAt(g, spec.actuator_x, spec.actuator_y);
  switch (spec.sensor) {
    case BlockSensor::kTopRight: g.sensor_node = (g.ny - 1) * g.nx + (g.nx - 1); break;
    case BlockSensor::kRightEdgeHeight:
      g.sensor_node = (int)std::lround(spec.sensor_height / g.dy) * g.nx + (g.nx - 1);
      break;
    case BlockSensor::kNode: g.sensor_node = NodeAt(g, spec.sensor_x, spec.sensor_y); break;
  }
  return g;
}

Eigen::Vector2d BlockWithHoleModel::NodePosition(int node) const {
  const int i = node % spec.nx, j = node / spec.nx;
  return {i * spec.Lx / (spec.nx - 1), j * spec.Ly / (spec.ny - 1)};
}

BlockWithHoleModel BuildBlockWithHole(const BlockWithHoleSpec& spec) {
  const BlockGrid g = BlockWithHoleGrid(spec, "block");
  const Q4Matrices el = PlaneStrainQ4(g.dx, g.dy, spec.depth, spec.material);
  const int nxe = g.nx - 1, nye = g.ny - 1;
  const long n_full = 2L * g.nx * g.ny;

  BlockWithHoleModel out;
  out.spec = spec;
  out.solid.assign(static_cast<size_t>(nxe) * nye, true);
  // First pass: which elements are solid and which dofs they touch. The centroid (i + ½, j + ½)
  // lies inside the hole exactly when the element index does.
  std::vector<bool> used(n_full, false), fixed(n_full, false);
  long solid_count = 0;
  for (int j = 0; j < nye; ++j)
    for (int i = 0; i < nxe; ++i) {
      if (i >= g.hole_i0 && i < g.hole_i1 && j >= g.hole_j0 && j < g.hole_j1) {
        out.solid[static_cast<size_t>(j) * nxe + i] = false;
        continue;
      }
      ++solid_count;
      for (int node : {j * g.nx + i, j * g.nx + i + 1, (j + 1) * g.nx + i, (j + 1) * g.nx + i + 1})
        used[2 * node] = used[2 * node + 1] = true;
    }
  for (int i = 0; i < g.nx; ++i) fixed[2 * i + 1] = true;  // rollers: v = 0 on the bottom row
  out.fe.mass = spec.material.rho * spec.depth * g.dx * g.dy * solid_count;
  NumberFreeDofs(used, fixed, out.fe);
  // Second pass: the free dofs of every solid element (−1 where fixed), then K and M straight
  // into compressed storage (M: the consistent mass couples u with u and v with v only).
  std::vector<long> element_dofs;
  element_dofs.reserve(static_cast<size_t>(solid_count) * 8);
  for (int j = 0; j < nye; ++j)
    for (int i = 0; i < nxe; ++i) {
      if (!out.solid[static_cast<size_t>(j) * nxe + i]) continue;
      for (int node : {j * g.nx + i, j * g.nx + i + 1, (j + 1) * g.nx + i, (j + 1) * g.nx + i + 1}) {
        element_dofs.push_back(out.fe.full_to_free[2 * node]);
        element_dofs.push_back(out.fe.full_to_free[2 * node + 1]);
      }
    }
  const long n_free = static_cast<long>(out.fe.free_dofs.size());
  // swap, not assignment: Eigen 3.4's SparseMatrix would copy the temporary.
  AssembleIdenticalElements(n_free, element_dofs, el.K, false).swap(out.fe.K);
  AssembleIdenticalElements(n_free, element_dofs, el.M, true).swap(out.fe.M);

  out.actuator_node = g.actuator_node;
  out.sensor_node = g.sensor_node;
  out.actuator_dof = out.fe.FreeIndex(2L * out.actuator_node);
  out.sensor_dof = out.fe.FreeIndex(2L * out.sensor_node);

  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (!(i == 0 || j == 0 || i == g.nx - 1 || j == g.ny - 1)) continue;
      const long node = static_cast<long>(j) * g.nx + i;
      for (long d : {2 * node, 2 * node + 1})
        if (out.fe.FreeIndex(d) >= 0) out.outer_boundary_dofs.push_back(out.fe.FreeIndex(d));
    }
  return out;
}

namespace {

void Dissect(int i0, int i1, int j0, int j1, int nx, std::vector<int>& nodes) {
  const int w = i1 - i0 + 1, h = j1 - j0 + 1;
  if (w <= 0 || h <= 0) return;
  // Blocks of at most 8 nodes are ordered row by row. Smaller leaves mean less fill: on the
  // 201 × 401 block the supernodal factor has 1.47e7 stored entries with this limit against
  // 1.69e7 with 64 nodes (solve 24 instead of 26 ms), 1.98e7 with 256.
  if (w * h <= 8) {
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) nodes.push_back(j * nx + i);
    return;
  }
  if (w >= h) {
    const int m = (i0 + i1) / 2;
    Dissect(i0, m - 1, j0, j1, nx, nodes);
    Dissect(m + 1, i1, j0, j1, nx, nodes);
    for (int j = j0; j <= j1; ++j) nodes.push_back(j * nx + m);
  } else {
    const int m = (j0 + j1) / 2;
    Dissect(i0, i1, j0, m - 1, nx, nodes);
    Dissect(i0, i1, m + 1, j1, nx, nodes);
    for (int i = i0; i <= i1; ++i) nodes.push_back(m * nx + i);
  }
}

}  // namespace

std::vector<int> BlockWithHoleModel::NestedDissectionOrdering() const {
  std::vector<int> nodes;
  nodes.reserve(static_cast<size_t>(spec.nx) * spec.ny);
  Dissect(0, spec.nx - 1, 0, spec.ny - 1, spec.nx, nodes);
  std::vector<int> order;
  order.reserve(fe.free_dofs.size());
  for (int n : nodes)
    for (long d : {2L * n, 2L * n + 1})
      if (fe.full_to_free[d] >= 0) order.push_back(static_cast<int>(fe.full_to_free[d]));
  return order;
}

AppendixAModel BuildAppendixAReference() {
  const ElasticMaterial mat{210e9, 0.33, 7000};
  const Q4Matrices el = PlaneStrainQ4(0.3, 1.0, 1.0, mat);
  AppendixAModel out;
  out.K = Eigen::MatrixXd::Zero(12, 12);
  out.M = Eigen::MatrixXd::Zero(12, 12);
  // Table A-2 localization vectors (1-based in the thesis).
  const int loc[2][8] = {{0, 1, 2, 3, 6, 7, 8, 9}, {2, 3, 4, 5, 8, 9, 10, 11}};
  for (const auto& l : loc)
    for (int r = 0; r < 8; ++r)
      for (int c = 0; c < 8; ++c) {
        out.K(l[r], l[c]) += el.K(r, c);
        out.M(l[r], l[c]) += el.M(r, c);
      }
  return out;
}

}  // namespace ew::structure
