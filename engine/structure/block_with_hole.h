// The parameterized block with a centred rectangular hole of thesis A chapter 6 (figure 6-1,
// Table 6-1), meshed with nx × ny nodes of plane-strain Q4 elements (appendix A/B).
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "structure/assembled_model.h"
#include "structure/plane_strain_q4.h"

namespace ew::structure {

enum class BlockSensor {
  kTopRight,         // figure 6-1: u at the top-right corner
  kRightEdgeHeight,  // figure 6-8: u on the right edge, `sensor_height` above the bottom
  kNode,             // u at the node at (sensor_x, sensor_y) (picked in the editor)
};

/// Defaults are Table 6-1 and the §6-2 mesh (nx = 201, ny = 401).
struct BlockWithHoleSpec {
  double Lx = 0.6, Ly = 0.3;  // m
  double depth = 0.6;         // m (L_z, the plane-strain thickness)
  ElasticMaterial material{210e9, 0.33, 7000};
  double Hx_percent = 50.0;   // hole width, % of Lx
  double Hy_percent = 5.0;    // hole height, % of Ly
  int nx = 201, ny = 401;     // nodes; both odd (§6-2, symmetry)
  BlockSensor sensor = BlockSensor::kTopRight;
  double sensor_height = 0.051;  // m above the bottom, for kRightEdgeHeight (17 % of Ly)
  double sensor_x = 0.0, sensor_y = 0.0;  // m, for kNode
  /// Where the force in x acts (m); NaN: the middle of the left edge (figure 6-1).
  double actuator_x = std::numeric_limits<double>::quiet_NaN();
  double actuator_y = std::numeric_limits<double>::quiet_NaN();

  /// Throws ew::InputError (path `prefix.ny`, `prefix.Hy_percent`, …) for even or too small nx,
  /// ny, non-positive sizes or material values, ν outside (−1, 0.5), a hole size outside
  /// [0, 100) %, a hole edge that does not fall on a grid line (eq. (6-3)–(6-6): with ny_el
  /// elements, Hy must be a multiple of 200/ny_el %), a sensor height that is not on a node, or
  /// an actuator / sensor position that is not a node of the solid (`prefix.actuator_at`,
  /// `prefix.sensor_at`).
  void Validate(const std::string& prefix) const;

  /// The hole-height resolution rs of eq. (6-6) on this grid: 100 / (n_h − 1) = 200 / ny_el (%).
  double HyResolution() const { return 200.0 / (ny - 1); }
};

/// The grid of a block without assembling anything (cheap, for editors and drawings).
struct BlockGrid {
  int nx = 0, ny = 0;     // nodes
  double dx = 0, dy = 0;  // element width and height (m)
  int hole_i0 = 0, hole_i1 = 0, hole_j0 = 0, hole_j1 = 0;  // hole: elements [i0, i1) × [j0, j1)
  int actuator_node = -1, sensor_node = -1;  // node n = j·nx + i

  /// Element (i, j) (from the bottom-left) exists and is not in the hole.
  bool Solid(int i, int j) const;
  /// Node (i, j) belongs to at least one solid element.
  bool NodeInSolid(int i, int j) const;
  Eigen::Vector2d NodePosition(int node) const { return {(node % nx) * dx, (node / nx) * dy}; }
  /// The node of the solid nearest to (x, y) m (a point inside the hole goes to its boundary).
  int NearestSolidNode(double x, double y) const;
};
/// Calls spec.Validate(prefix), then describes the grid.
BlockGrid BlockWithHoleGrid(const BlockWithHoleSpec& spec, const std::string& prefix = "block");

struct BlockWithHoleModel {
  BlockWithHoleSpec spec;
  AssembledModel fe;           // K, M on the free dofs; mass in kg
  std::vector<bool> solid;     // per element (row-major from the bottom-left): not in the hole
  long actuator_dof = -1;      // free index of u at the middle of the left edge
  long sensor_dof = -1;        // free index of u at the sensor node
  int actuator_node = -1, sensor_node = -1;
  /// Free indices of the u and v dofs of the outer-boundary nodes (the characteristic dofs
  /// φ_ch of thesis A §3-3 used for ordering by mode shape; FINDINGS.md).
  std::vector<long> outer_boundary_dofs;

  /// A nested-dissection elimination order of the free dofs, from the grid geometry: the node
  /// rectangle is split by a line of nodes across its longer side, both halves are ordered
  /// recursively and the separator last. For ModalOptions::ordering.
  std::vector<int> NestedDissectionOrdering() const;

  /// Node n = j·nx + i sits at (i·Lx/(nx−1), j·Ly/(ny−1)); full dofs u = 2n, v = 2n + 1.
  Eigen::Vector2d NodePosition(int node) const;
};

/// Meshes, assembles (Eigen sparse, triplets) and constrains the block: every element whose
/// centroid lies inside the hole is removed, nodes left without an element are dropped, and the
/// bottom nodes are on rollers (v = 0). Calls spec.Validate("block").
BlockWithHoleModel BuildBlockWithHole(const BlockWithHoleSpec& spec);

/// The reference model of thesis A appendix A (FINDINGS.md: 2 elements of 0.3 × 1 m, nx = 3,
/// ny = 2, depth 1 m, no hole, nothing constrained): full 12 × 12 K and M of eq., (A-5).
struct AppendixAModel {
  Eigen::MatrixXd K, M;
};
AppendixAModel BuildAppendixAReference();

}  // namespace ew::structure
