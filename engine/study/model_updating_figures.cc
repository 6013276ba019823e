#include "study/model_updating_figures.h"

#include <cmath>
#include <string>

namespace ew {

using Eigen::MatrixXd;
using Eigen::VectorXd;

Panel MacPanel(const MatrixXd& mac, const std::string& title) {
  Panel panel;
  panel.title = title;
  panel.x_label = "model mode";
  panel.y_label = "measured mode";
  HeatMap h;
  h.rows = mac.rows();
  h.cols = mac.cols();
  for (long i = 0; i < mac.rows(); ++i)
    for (long j = 0; j < mac.cols(); ++j) h.values.push_back(mac(i, j));
  panel.heat_map = h;
  for (long j = 0; j < mac.cols(); ++j) panel.x_ticks.push_back({static_cast<double>(j + 1), std::to_string(j + 1)});
  for (long i = 0; i < mac.rows(); ++i)
    panel.y_ticks.push_back({static_cast<double>(mac.rows() - i), std::to_string(i + 1)});
  panel.x_limits = std::make_pair(0.5, mac.cols() + 0.5);
  panel.y_limits = std::make_pair(0.5, mac.rows() + 0.5);
  panel.legend = false;
  return panel;
}

Figure MacFigure(const update::UpdatingResult& r) {
  Figure f;
  f.name = "mac";
  f.title = "MAC between measured and model modes (thesis B figure 5.8, eq. (5.27))";
  f.columns = 2;
  f.link_x = false;
  f.panels.push_back(MacPanel(r.before.mac, "nominal model"));
  f.panels.push_back(MacPanel(r.after.mac, "updated model"));
  return f;
}

Figure FrequencyErrorFigure(const update::UpdatingResult& r) {
  Figure f;
  f.name = "frequency_errors";
  f.title = "Frequency errors (5.26) before and after updating";
  Panel panel;
  panel.x_label = "measured mode";
  panel.y_label = "error [%]";
  Series before, after;
  before.label = "nominal model";
  after.label = "updated model";
  before.kind = after.kind = SeriesKind::kBars;
  // Bars are 0.8 x-units wide: mode i's pair is centred at 2.2 i, labelled by a tick.
  for (size_t i = 0; i < r.after.modes.size(); ++i) {
    const double c = 2.2 * (i + 1);
    before.x.push_back(c - 0.45);
    before.y.push_back(r.before.modes[i].error_percent);
    after.x.push_back(c + 0.45);
    after.y.push_back(r.after.modes[i].error_percent);
    panel.x_ticks.push_back({c, std::to_string(i + 1)});
  }
  panel.series = {before, after};
  f.panels.push_back(std::move(panel));
  return f;
}

Figure CostFigure(const update::UpdatingResult& r) {
  Figure f;
  f.name = "cost";
  f.title = "Cost of (5.24) along the iterations";
  Panel panel;
  panel.x_label = "iteration";
  panel.y_label = "||chi - t||^2 + ||lambda Omega chi||^2";
  panel.x_unit = AxisUnit::kInteger;
  Series c;
  c.label = "cost";
  c.kind = SeriesKind::kLineMarkers;
  for (const auto& h : r.history) c.x.push_back(h.iteration), c.y.push_back(h.cost);
  panel.series.push_back(c);
  f.panels.push_back(std::move(panel));
  return f;
}

Figure ModeShapeOverlayFigure(const update::UpdatingProblem& p, const update::UpdatingResult& r, int max_modes) {
  Figure f;
  f.name = "shape_overlay";
  f.title = "Measured mode shapes and the paired model modes before and after updating";
  f.columns = 2;
  f.link_x = true;
  const update::DenseModes before = update::SolveModes(p.M0, p.K0), after = update::SolveModes(r.M, r.K);
  // The model mode scaled onto the measured shape by least squares (sign and normalization free).
  auto fitted = [](const VectorXd& model, const VectorXd& measured) {
    const double d = model.squaredNorm();
    return VectorXd(d > 0 ? VectorXd(model * (model.dot(measured) / d)) : model);
  };
  int shown = 0;
  for (size_t i = 0; i < p.modes.size() && shown < max_modes; ++i) {
    const VectorXd& y = p.modes[i].shape;
    if (!y.size()) continue;
    ++shown;
    Panel panel;
    panel.title = p.modes[i].label + " (" + std::to_string(p.modes[i].frequency_hz).substr(0, 7) + " Hz)";
    panel.x_label = "model coordinate";
    panel.y_label = "amplitude";
    panel.x_unit = AxisUnit::kInteger;
    panel.legend = shown == 1;
    Series meas, nom, upd;
    meas.label = "measured";
    meas.kind = SeriesKind::kMarkers;
    nom.label = "nominal model";
    nom.style = LineStyle::kDashed;
    upd.label = "updated model";
    const int kb = r.before.modes[i].model_mode, ka = r.after.modes[i].model_mode;
    const VectorXd vb = kb >= 0 && kb < before.shapes.cols() ? fitted(before.shapes.col(kb), y) : VectorXd::Zero(y.size());
    const VectorXd va = ka >= 0 && ka < after.shapes.cols() ? fitted(after.shapes.col(ka), y) : VectorXd::Zero(y.size());
    for (long k = 0; k < y.size(); ++k) {
      const double x = static_cast<double>(k + 1);
      meas.x.push_back(x), meas.y.push_back(y[k]);
      nom.x.push_back(x), nom.y.push_back(vb[k]);
      upd.x.push_back(x), upd.y.push_back(va[k]);
    }
    panel.series = {nom, upd, meas};
    f.panels.push_back(std::move(panel));
  }
  return f;
}

std::vector<Figure> UpdatingFigures(const update::UpdatingProblem& p, const update::UpdatingResult& r) {
  std::vector<Figure> out;
  if (r.after.mac.rows() > 0) out.push_back(MacFigure(r));
  out.push_back(FrequencyErrorFigure(r));
  out.push_back(CostFigure(r));
  Figure shapes = ModeShapeOverlayFigure(p, r);
  if (!shapes.panels.empty()) out.push_back(std::move(shapes));
  return out;
}

}  // namespace ew
