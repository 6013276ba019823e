// Mode shapes of the block with a hole: the mesh's grid lines (a subset on fine meshes) and the
// hole's outline, deformed by the nodal displacements.
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "core/input_error.h"
#include "study/mode_shapes_detail.h"

namespace ew::mode_shapes_detail {

namespace {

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

}  // namespace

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

}  // namespace ew::mode_shapes_detail
