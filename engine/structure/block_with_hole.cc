#include "structure/block_with_hole.h"

#include <cmath>
#include <sstream>

#include "core/input_error.h"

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

struct Grid {
  int nx, ny;
  double dx, dy;
  long hole_i0, hole_i1, hole_j0, hole_j1;  // element index range [i0, i1) × [j0, j1) of the hole
};

Grid MakeGrid(const BlockWithHoleSpec& s) {
  Grid g{s.nx, s.ny, s.Lx / (s.nx - 1), s.Ly / (s.ny - 1), 0, 0, 0, 0};
  const long nxe = s.nx - 1, nye = s.ny - 1;
  const long hx = HoleElements(s.Hx_percent, nxe), hy = HoleElements(s.Hy_percent, nye);
  g.hole_i0 = (nxe - hx) / 2;
  g.hole_i1 = g.hole_i0 + hx;
  g.hole_j0 = (nye - hy) / 2;
  g.hole_j1 = g.hole_j0 + hy;
  return g;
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

Eigen::Vector2d BlockWithHoleModel::NodePosition(int node) const {
  const int i = node % spec.nx, j = node / spec.nx;
  return {i * spec.Lx / (spec.nx - 1), j * spec.Ly / (spec.ny - 1)};
}

BlockWithHoleModel BuildBlockWithHole(const BlockWithHoleSpec& spec) {
  spec.Validate("block");
  const Grid g = MakeGrid(spec);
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

  out.actuator_node = (g.ny / 2) * g.nx;  // middle of the left edge (ny odd)
  const int sensor_row = spec.sensor == BlockSensor::kTopRight
                             ? g.ny - 1
                             : static_cast<int>(std::lround(spec.sensor_height / g.dy));
  out.sensor_node = sensor_row * g.nx + (g.nx - 1);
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
