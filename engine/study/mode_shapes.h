// Mode shapes as drawings: the undeformed structure as polylines and points in its plane, and
// the displacement of every drawn point in every mode (thesis A figure 6-5 for the block with a
// hole; thesis B §4.3 for beams; masses and springs for lumped networks). The UI animates them
// (point + a·sin(ωt)·displacement) and the modal study draws them as the figure `mode_shapes`.
#pragma once

#include <string>
#include <vector>

#include "model/structural_analysis.h"
#include "study/figure.h"

namespace ew {

/// One drawable part of a structure: polylines (NaN in x, y and the displacements separates
/// them) or points. Deformed point k of mode r: (x[k] + a·dx[r][k], y[k] + a·dy[r][k]).
struct ShapeLayer {
  enum class Role {
    kMesh,      // block: interior element edges (a coarser set of grid lines on large meshes)
    kOutline,   // block: outer boundary and hole boundary; beam: its axis
    kSprings,   // lumped: springs, between masses or to a ground anchor
    kMasses,    // lumped: masses; beam: lumped masses at nodes
    kNodes,     // beam: element nodes
    kSupports,  // beam: pinned or clamped nodes; lumped: ground anchors (never move)
    kActuator,  // where the force acts
    kSensor,    // where the output is measured
  };
  Role role = Role::kMesh;
  std::string name;
  bool points = false;                      // markers, not polylines
  bool undeformed = false;                  // drawn also in the undeformed reference shape
  std::vector<double> x, y;                 // undeformed, in the model's length unit
  std::vector<std::vector<double>> dx, dy;  // [mode][point]
};

/// The modes of one structure as drawings. Displacements are scaled per mode so that the
/// largest displacement of any node is 1 (the sign rule of thesis A §3-2 is kept).
struct ModeShapeSet {
  ModelKind model_kind = ModelKind::kLumped;
  std::vector<ShapeLayer> layers;
  std::vector<double> omega;  // rad/s per mode, ascending
  int rigid_body_modes = 0;
  /// Length the deformation amplitude is measured in: the larger side of the block, the beam's
  /// length, the mean spacing of the masses.
  double reference_length = 1.0;
  /// Suggested deformation amplitude as a fraction of reference_length.
  double default_amplitude = 0.1;
  std::string x_label, y_label;

  int modes() const { return (int)omega.size(); }
  const ShapeLayer* Find(ShapeLayer::Role role) const;
};

struct ModeShapeOptions {
  /// Block: at most this many grid lines per direction in the interior mesh layer, and at most
  /// this many points along each drawn line (the drawing stays light on the 201 × 401 mesh;
  /// boundary corners are always kept). Both ≥ 2.
  int max_grid_lines = 17;
  int max_points_per_line = 41;
  /// Beam: points per element of the Hermite interpolation (≥ 2).
  int beam_points_per_element = 17;
};

/// The drawing of `model` and its modes from `analysis` (which must hold solved modes). Throws
/// ew::InputError if the analysis does not belong to the model (sizes differ).
ModeShapeSet ComputeModeShapes(const model::StructuralModel& model, const model::StructuralAnalysis& analysis,
                               const ModeShapeOptions& options = {});

/// What the figure of a mode-shape set shows.
struct ModeShapeFigureOptions {
  double amplitude = 0.1;  // largest deformation, as a fraction of the reference length
  std::vector<int> modes;  // 0-based mode numbers, one panel each; empty: every mode
  /// Per listed mode, a factor on the amplitude (an animation passes sin(ω t)); empty: 1.
  /// The axis limits do not depend on it, so an animated drawing does not rescale.
  std::vector<double> factors;
  bool undeformed = true;  // the undeformed shape in red (thesis A figure 6-5)
  bool mesh = true;        // the interior element edges of the block
  bool io_points = true;   // actuator and sensor markers
  int columns = 0;         // panels per row; 0: ModeShapeColumns for a 1000 × 700 px figure
};

/// The number of panels per row that draws `panels` modes largest in a region of width × height
/// pixels (each panel loses about 75 px to its y axis and 70 px to its title and x axis).
int ModeShapeColumns(const ModeShapeSet& shapes, int panels, double amplitude, double width, double height);

/// The figure `mode_shapes`: one panel per mode side by side, each titled with its mode number
/// and frequency (ModeTitle), the deformed shape in blue over the undeformed one in red, equal
/// axis scales and the same limits in every panel, no legend (ModeShapesLegend says it in
/// words). `title` is the figure's title.
Figure ModeShapesFigure(const ModeShapeSet& shapes, const std::string& title,
                        const ModeShapeFigureOptions& options = {});

/// "undeformed in red, actuator orange, sensor green" (what the colours of the figure mean).
std::string ModeShapesLegend(const ModeShapeSet& shapes);

/// "mode 3: 1.2346e+04 rad/s (1965 Hz)", or "mode 1: rigid body" (ω = 0); r is 0-based.
std::string ModeTitle(const ModeShapeSet& shapes, int r);

/// Cubic Hermite interpolation of the deflection of a beam element of length l at ξ ∈ [0, 1]
/// from its end values (w_a, θ_a, w_b, θ_b), θ = dw/dx (the shape functions behind the element
/// matrices of structure/beam.h).
double HermiteDeflection(double l, double xi, double w_a, double theta_a, double w_b, double theta_b);

}  // namespace ew
