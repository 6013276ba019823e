// Measured modal data (engine/update/measurements.h): malformed files refused with the file, the
// row and the reason; beam translations expanded by the Hermite shape functions (§5.5.2), and
// the element stiffnesses of a cantilever recovered from expanded synthetic modes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "model/structural_analysis.h"
#include "update/measurements.h"
#include "update/model_updating.h"

namespace ew::update {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string ErrorOf(const std::string& text, const std::string& file) {
  try {
    ParseMeasurements(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UpdateMeasurements, MalformedFilesAreRefusedWithFileRowAndReason) {
  const std::string ok = "# chain\nfrequency_hz,m1,m2\n10.0,1,0.5\n20.0,1,-1\n";
  const MeasurementSet s = ParseMeasurements(ok, "chain.csv");
  ASSERT_EQ(s.modes.size(), 2u);
  EXPECT_EQ(s.dofs, (std::vector<std::string>{"m1", "m2"}));
  EXPECT_EQ(ErrorOf("frequency_hz,m1,m2\n10.0,1,0.5\n20.0,1\n", "a.csv"),
            "a.csv: row 3: expected 3 columns (as the header) or 1 (frequency only), got 2 columns");
  EXPECT_EQ(ErrorOf("frequency_hz,m1,m2\n10.0,1,nan\n", "b.csv"),
            "b.csv: row 2, column m2: expected a finite number, got \"nan\"");
  EXPECT_EQ(ErrorOf("frequency_hz,m1,m2\n10.0,1,0.5\n10.0,1,-1\n", "c.csv"),
            "c.csv: row 3: expected distinct modes, got the same frequency as c.csv: row 2 (duplicate mode)");
  EXPECT_EQ(ErrorOf("frequency_hz,m1,m2\n10.0,1,0.5\n12.0,-2,-1\n", "d.csv"),
            "d.csv: row 3: expected distinct modes, got the same shape as d.csv: row 2 (duplicate mode)");
  EXPECT_EQ(ErrorOf("frequency_hz,m1,m1\n10.0,1,0.5\n", "e.csv"), "e.csv: dofs: expected each dof once, got \"m1\" twice");
  EXPECT_EQ(ErrorOf("{\"dofs\": [\"m1\", \"m2\"], \"modes\": [{\"frequency_hz\": 5, \"shape\": [1, 2, 3]}]}", "f.json"),
            "f.json:.modes[0]: expected 2 shape values (one per dof), got 3");
  EXPECT_EQ(ErrorOf("m1,m2\n", "g.csv"), "g.csv: row 1: expected a header starting with frequency_hz, got \"m1,m2\"");
}

model::StructuralModel Lumped3() {
  model::StructuralModel s;
  s.kind = ModelKind::kLumped;
  structure::LumpedNetwork net;
  for (int i = 0; i < 3; ++i) net.AddMass("m" + std::to_string(i + 1), structure::LumpedValue::Of(1.0));
  net.AddSpring(0, structure::kGround, structure::LumpedValue::Of(100.0));
  net.AddSpring(0, 1, structure::LumpedValue::Of(100.0));
  net.AddSpring(1, 2, structure::LumpedValue::Of(100.0));
  s.spec = net;
  s.modal.solver.num_modes = 3;
  s.modal.damping = VectorXd::Constant(1, 0.01);
  s.modal.actuator_dofs = {2};
  s.modal.sensors = {modal::ModalSensor{2}};
  return s;
}

TEST(UpdateMeasurements, UnknownAndMissingDofsAreRefused) {
  const model::StructuralModel s = Lumped3();
  const model::StructuralAnalysis a = model::AnalyzeStructure(s);
  auto map_error = [&](const std::string& text) {
    try {
      MapToModel(ParseMeasurements(text, "m.csv"), s, a);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(map_error("frequency_hz,m1,m2,m9\n10,1,2,3\n"), "m.csv: dofs: expected a mass name of the model, got unknown dof \"m9\"");
  EXPECT_EQ(map_error("frequency_hz,m1,m2\n10,1,2\n"),
            "m.csv: dofs: expected every one of the model's 3 dofs (no expansion for this model kind), got 2 of them");
  const auto modes = MapToModel(ParseMeasurements("frequency_hz,m3,m1,m2\n10,3,1,2\n", "m.csv"), s, a);
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_EQ(modes[0].shape, (VectorXd(3) << 1, 2, 3).finished());  // columns in any order
}

// A cantilever of 6 unequal elements (clamped at node 6): each mode sampled at 3 points per
// element is expanded back to all 12 free dofs (the FE mode is a Hermite cubic on each element,
// so the fit is exact), then the 6 element stiffnesses and the density are updated from 7 modes.
TEST(UpdateBeam, ExpansionByShapeFunctionsAndRecovery) {
  model::StructuralModel s;
  s.kind = ModelKind::kBeam;
  structure::BeamModel beam;
  const double L[6] = {0.08, 0.1, 0.07, 0.09, 0.08, 0.075};
  for (double l : L) beam.elements.push_back({l, 0.384, 11.73});
  beam.supports.push_back({6, structure::BeamSupport::kClamped});
  beam.masses.push_back({0, 0.05, 1e-5});
  s.spec = beam;
  s.modal.solver.num_modes = 8;
  s.modal.damping = VectorXd::Constant(1, 0.01);
  s.modal.actuator_dofs = {2};
  s.modal.sensors = {modal::ModalSensor{2}};
  const model::StructuralAnalysis a = model::AnalyzeStructure(s);
  ASSERT_EQ(a.free_dofs, 12);
  UpdatingProblem p;
  p.M0 = MatrixXd(a.matrices.M);
  p.K0 = MatrixXd(a.matrices.K);
  for (int e = 0; e < 6; ++e) {
    UpdatingParameter q = ParameterFromBasis(s, a, "EJ" + std::to_string(e + 1), {"elements[" + std::to_string(e) + "].EJ"}, 0, "t");
    q.lower = 0.5 * q.nominal, q.upper = 1.5 * q.nominal;
    p.parameters.push_back(q);
  }
  UpdatingParameter rho = ParameterFromBasis(s, a, "rho", {"elements[*].rhoA"}, 2400.0, "t");
  EXPECT_NEAR(rho.dmass, 0.384 / 2400.0 * 0.495, 1e-15);  // kg per (kg/m³)
  rho.lower = 2000, rho.upper = 2800;
  p.parameters.push_back(rho);
  VectorXd chi_true(7);
  chi_true << 0.08, -0.05, 0.1, -0.09, 0.03, 0.06, 0.04;
  const std::vector<MeasuredMode> exact = SyntheticModes(p, chi_true, 7, 0.0, 0.0, 1);
  // Sample each mode at three points per element and write them as a measurement file.
  std::vector<double> x;
  double start = 0;
  for (double l : L) {
    for (double f : {0.2, 0.55, 0.9}) x.push_back(std::stod(std::to_string(start + f * l)));  // as written below
    start += l;
  }
  const MatrixXd Phi = BeamTranslationBasis(beam, a.full_to_free, a.free_dofs, x, "x");
  std::string csv = "frequency_hz";
  for (double xi : x) csv += ",x=" + std::to_string(xi);
  csv += "\n";
  for (const auto& m : exact) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", m.frequency_hz);
    csv += buf;
    const VectorXd w = Phi * m.shape * 123.0;  // arbitrary normalization
    for (long k = 0; k < w.size(); ++k) {
      std::snprintf(buf, sizeof buf, ",%.17g", w[k]);
      csv += buf;
    }
    csv += "\n";
  }
  const std::vector<MeasuredMode> measured = MapToModel(ParseMeasurements(csv, "beam.csv"), s, a);
  ASSERT_EQ(measured.size(), 7u);
  for (size_t i = 0; i < 7; ++i) EXPECT_GT(Mac(measured[i].shape, exact[i].shape), 1 - 1e-10) << "mode " << i + 1;
  p.modes = measured;
  const UpdatingResult r = SolveUpdating(p);
  ASSERT_TRUE(r.ok) << r.message;
  for (long j = 0; j < 7; ++j) EXPECT_NEAR(r.chi[j], chi_true[j], 1e-6) << p.parameters[j].name;
  // Too few points for the expansion: refused with the reason.
  try {
    MapToModel(ParseMeasurements("frequency_hz,x=0.1,x=0.2,x=0.3\n10,1,2,3\n", "few.csv"), s, a);
    ADD_FAILURE() << "accepted 3 points for 12 dofs";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 points determining 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ew::update
