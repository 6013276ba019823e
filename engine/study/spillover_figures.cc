// Figures of the frequency_assignment study (thesis B ch. 4): F(P(t)) along the flow, the
// projected system's eigenvalue errors along the flow, and the comparison of Tables 4.2/4.4/4.6.
#include <algorithm>
#include <cmath>

#include "study/spillover_study.h"

namespace ew::spillover_study {

using Eigen::VectorXd;

Figure FlowDistanceFigure(const std::vector<assign::FlowSample>& history, size_t stride) {
  Figure fig;
  fig.name = "flow_distance";
  fig.title = "Distance F(P(t)) to the feasible space along the isospectral flow (thesis B eq. (4.16))";
  Panel panel;
  panel.x_label = "t";
  panel.y_label = "F(P(t))";
  panel.y_scale = AxisScale::kLog10;
  Series sF;
  sF.label = "F";
  for (size_t k = 0; k < history.size(); k += std::max<size_t>(stride, 1)) {
    sF.x.push_back(history[k].t);
    sF.y.push_back(std::max(history[k].F, 1e-300));
  }
  panel.series.push_back(std::move(sF));
  fig.panels.push_back(std::move(panel));
  return fig;
}

Figure FlowEigenvaluesFigure(const std::vector<assign::FlowSample>& history, const VectorXd& wanted,
                             const std::vector<bool>& assigned, size_t stride) {
  Figure fig;
  fig.name = "flow_eigenvalues";
  fig.title = "Eigenvalues of the projected system (4.20) along the flow: error to the wanted spectrum";
  Panel panel;
  panel.x_label = "t";
  panel.y_label = "relative error [%]";
  panel.y_scale = AxisScale::kLog10;
  const long n = wanted.size();
  for (long i = 0; i < n; ++i) {
    const bool a = i < static_cast<long>(assigned.size()) && assigned[i];
    Series se;
    se.label = "lambda_" + std::to_string(i + 1) + (a ? " (assigned)" : "");
    se.style = a ? LineStyle::kSolid : LineStyle::kDashed;
    for (size_t k = 0; k < history.size(); k += std::max<size_t>(stride, 1)) {
      const VectorXd& l = history[k].lambda_projected;
      if (l.size() != n) continue;
      se.x.push_back(history[k].t);
      se.y.push_back(std::max(100.0 * std::abs(l[i] - wanted[i]) / wanted[i], 1e-8));
    }
    panel.series.push_back(std::move(se));
  }
  fig.panels.push_back(std::move(panel));
  return fig;
}

Figure EigenvalueComparisonFigure(const VectorXd& e0, const VectorXd& es, const VectorXd& ef) {
  Figure fig;
  fig.name = "eigenvalue_comparison";
  fig.title = "Relative eigenvalue errors of (M0, K0), (Ms, Ks) and (M, K) (thesis B Tables 4.2, 4.4, 4.6)";
  Panel panel;
  panel.x_label = "mode";
  panel.y_label = "relative error [%]";
  panel.x_unit = AxisUnit::kInteger;
  panel.y_scale = AxisScale::kLog10;
  const char* labels[] = {"(M0, K0)", "(Ms, Ks)", "(M, K)"};
  const VectorXd* errs[] = {&e0, &es, &ef};
  for (int c = 0; c < 3; ++c) {
    Series se;
    se.label = labels[c];
    se.kind = SeriesKind::kMarkers;
    se.marker = c == 0 ? MarkerShape::kCircle : c == 1 ? MarkerShape::kSquare : MarkerShape::kDiamond;
    for (long i = 0; i < errs[c]->size(); ++i) {
      se.x.push_back(static_cast<double>(i + 1));
      se.y.push_back(std::max((*errs[c])[i], 1e-8));  // log axis: an exact value is drawn at 1e-8 %
    }
    panel.series.push_back(std::move(se));
  }
  fig.panels.push_back(std::move(panel));
  return fig;
}

}  // namespace ew::spillover_study
