// Study "modal": mass, eigenfrequencies and residuals of a structural model (thesis A ch. 3, 6;
// thesis B §4.3, §7.4), with the modal state-space model it implies.
#include <cmath>
#include <complex>

#include "study/mode_shapes.h"
#include "study/registry.h"

namespace ew {

namespace {

StudyResult Run(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  StudyResult r;
  if (!p.model.IsStructural()) {
    r.status = StudyStatus::kError;
    r.message = "study type \"modal\" needs a structural model (lumped, beam, block_with_hole or mechanism), got \"" +
                std::string(ToString(p.model.kind)) + "\"";
    return r;
  }
  control.Report(0.05, "assembly and eigen-solve");
  const io::StructuralAnalysis& a = p.model.Analysis();  // throws InputError on solver failure
  const modal::ModalResult& m = a.modes;
  r.Set("mass_kg", a.mass_kg);
  r.Set("free_dofs", (double)a.free_dofs);
  for (long i = 0; i < m.omega.size(); ++i) r.Set("omega_" + std::to_string(i + 1), m.omega(i));
  r.Set("residual_max", m.residual_max);
  r.Set("rigid_body_modes", (double)m.rigid_body_modes);
  r.log.push_back("modal analysis (" + m.method + "): " + std::to_string(m.omega.size()) + " modes of " +
                  std::to_string(a.free_dofs) + " dofs, factorization " + std::to_string(m.factorization_seconds) +
                  " s, eigen-solve " + std::to_string(m.solve_seconds) + " s");

  Table t;
  t.columns = {"mode", "omega_rad_s", "frequency_hz", "relative_residual"};
  for (long i = 0; i < m.omega.size(); ++i)
    t.rows.push_back({i + 1, m.omega(i), m.omega(i) / (2 * M_PI), m.relative_residuals(i)});
  r.tables.emplace_back("modes", std::move(t));
  if (a.poles.size() > 0) {  // models with a physical damping matrix that keep their poles (mechanisms)
    Table pt;
    pt.columns = {"pole", "real_1_s", "imag_rad_s", "magnitude_rad_s", "damping_ratio"};
    int k = 0;
    for (long i = 0; i < a.poles.size(); ++i) {
      const std::complex<double> z = a.poles(i);
      if (z.imag() < 0) continue;
      ++k;
      r.Set("pole_" + std::to_string(k) + "_re", z.real());
      r.Set("pole_" + std::to_string(k) + "_im", z.imag());
      const double mag = std::abs(z);
      pt.rows.push_back({(double)k, z.real(), z.imag(), mag, mag > 0 ? -z.real() / mag : 0.0});
    }
    r.tables.emplace_back("poles", std::move(pt));
  }
  if (a.mechanism) {
    r.Set("closure_residual", a.mechanism->closure_residual);
    for (long k = 0; k < a.mechanism->static_torque.size(); ++k)
      r.Set("static_torque_" + std::to_string(k + 1), a.mechanism->static_torque(k));
  }

  Figure fig;
  fig.name = "frequencies";
  fig.title = "Eigenfrequencies: " + p.name;
  Panel panel;
  panel.x_label = "Mode";
  panel.x_unit = AxisUnit::kInteger;
  panel.y_label = "Frequency [Hz]";
  panel.legend = false;
  Series s;
  s.label = "f";
  s.kind = SeriesKind::kLineMarkers;
  for (long i = 0; i < m.omega.size(); ++i) {
    s.x.push_back((double)(i + 1));
    s.y.push_back(m.omega(i) / (2 * M_PI));
  }
  panel.x_limits = std::make_pair(0.5, m.omega.size() + 0.5);
  panel.series.push_back(std::move(s));
  fig.panels.push_back(std::move(panel));
  r.figures.push_back(std::move(fig));

  control.Report(0.9, "mode shapes");
  ModeShapeSet shapes = ComputeModeShapes(*p.model.structure, a);
  ModeShapeFigureOptions fo;
  fo.amplitude = shapes.default_amplitude;
  r.figures.push_back(ModeShapesFigure(shapes, "Mode shapes: " + p.name + " (" + ModeShapesLegend(shapes) + ")", fo));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType ModalStudyType() {
  StudyType t;
  t.type = "modal";
  t.description = "Mass, lowest eigenfrequencies and residuals of a structural model";
  t.figures = {"frequencies", "mode_shapes"};
  t.settings_keys = {};
  t.validate = [](const io::Project& p, const io::JsonReader& s) {
    if (!p.model.IsStructural())
      throw InputError(s.path(), "a project whose model is structural (lumped, beam, block_with_hole, mechanism) for a modal study",
                       "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(ModalStudyType);

}  // namespace ew
