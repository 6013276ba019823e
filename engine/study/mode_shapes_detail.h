// Internal to the mode-shape drawings (mode_shapes*.cc): the layer builder and one function per
// model kind that draws its undeformed shape and the displacement of each mode.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "study/mode_shapes.h"

namespace ew::mode_shapes_detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

double FreeValue(const Eigen::MatrixXd& modes, const std::vector<long>& full_to_free, long dof, int r);

ModeShapeSet BlockShapes(const structure::BlockWithHoleSpec& spec, const model::StructuralAnalysis& a,
                         const ModeShapeOptions& o);
ModeShapeSet BeamShapes(const structure::BeamModel& beam, const model::StructuralModel& model,
                        const model::StructuralAnalysis& a, const ModeShapeOptions& o);
ModeShapeSet LumpedShapes(const structure::LumpedNetwork& net, const model::StructuralModel& model,
                          const model::StructuralAnalysis& a);
ModeShapeSet MechanismShapes(const model::StructuralModel& model, const model::StructuralAnalysis& a,
                             const ModeShapeOptions& o);

}  // namespace ew::mode_shapes_detail
