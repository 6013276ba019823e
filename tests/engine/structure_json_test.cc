// Parsing of the structural model types: valid documents and errors that name the JSON path.
#include <gtest/gtest.h>

#include <functional>

#include "core/input_error.h"
#include "modal/modal_json.h"
#include "structure/structure_json.h"

namespace ew::structure {
namespace {

io::Json Parse(const std::string& text) { return io::ParseJsonText(text, "test"); }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StructureJson, TwoMassSystemWithKOfM) {
  io::Json j = Parse(R"({
    "parameters": [{"name": "m", "value": 0.894},
                   {"name": "k", "of": "m", "center": 1, "coefficients": [900, 700, -2000]}],
    "masses": [{"name": "left", "mass": "m"}, {"mass": "m"}],
    "springs": [{"i": 0, "j": 1, "k": "k"}],
    "dampers": [{"i": 0, "j": 1, "c": 0.1}]})");
  LumpedNetwork net = ParseLumped(io::JsonReader(j, "model"));
  LumpedMatrices a = AssembleLumped(net), b = AssembleLumped(TwoMassSystem(0.894, 0.1));
  EXPECT_TRUE(a.K.isApprox(b.K));
  EXPECT_TRUE(a.M.isApprox(b.M));
  EXPECT_TRUE(a.C.isApprox(b.C));
  EXPECT_EQ(net.masses[0].name, "left");
}

TEST(StructureJson, LumpedErrorsNameThePath) {
  auto parse = [](const std::string& text) {
    return ErrorOf([&] {
      io::Json j = Parse(text);
      ParseLumped(io::JsonReader(j, "model"));
    });
  };
  EXPECT_EQ(parse(R"({"masses": [{"mass": 1}, {"mass": 1}, {"mass": 1}, {"mass": -2}]})"),
            "model.masses[3].mass: expected a positive number, got -2");
  EXPECT_EQ(parse(R"({"masses": [{"mass": 1}], "springs": [{"i": 0, "j": 4, "k": 1}]})"),
            "model.springs[0].j: expected a mass index in [0, 0] or \"ground\", got 4");
  EXPECT_EQ(parse(R"({"masses": [{"mass": "mm"}]})"),
            "model.masses[0].mass: expected a number or the name of a parameter, got \"mm\"");
  EXPECT_EQ(parse(R"({"masses": [{"mass": 1}], "springs": [{"i": 0, "j": "ground", "k": 1, "x": 2}]})"),
            "model.springs[0].x: unknown field (allowed here: i, j, k)");
}

TEST(StructureJson, CantileverOfEq427) {
  io::Json j = Parse(R"({
    "elements": [{"length": 3, "rhoA": 1.4, "EJ": 27}, {"length": 3, "rhoA": 1.4, "EJ": 27},
                 {"length": 3, "rhoA": 1.4, "EJ": 27}],
    "supports": [{"node": 3, "kind": "clamped"}]})");
  AssembledModel a = AssembleBeam(ParseBeam(io::JsonReader(j, "model")));
  AssembledModel b = AssembleBeam(ThesisBCantilever());
  EXPECT_TRUE(Eigen::MatrixXd(a.K).isApprox(Eigen::MatrixXd(b.K)));
  EXPECT_TRUE(Eigen::MatrixXd(a.M).isApprox(Eigen::MatrixXd(b.M)));
  io::Json bad = Parse(R"({"elements": [{"length": 1, "rhoA": 1, "EJ": 1}],
                           "supports": [{"node": 2, "kind": "clamped"}]})");
  EXPECT_EQ(ErrorOf([&] { ParseBeam(io::JsonReader(bad, "model")); }),
            "model.supports[0].node: expected an integer in [0, 1], got 2");
}

TEST(StructureJson, BlockWithHole) {
  io::Json j = Parse(R"({"nx": 101, "ny": 201, "Hy_percent": 36, "sensor": "right_edge"})");
  BlockWithHoleSpec s = ParseBlockWithHole(io::JsonReader(j, "model"));
  EXPECT_EQ(s.nx, 101);
  EXPECT_EQ(s.Hy_percent, 36);
  EXPECT_EQ(s.sensor, BlockSensor::kRightEdgeHeight);
  EXPECT_EQ(s.depth, 0.6);
  io::Json even = Parse(R"({"nx": 100})");
  EXPECT_EQ(ErrorOf([&] { ParseBlockWithHole(io::JsonReader(even, "model")); }),
            "model.nx: expected an odd number of nodes >= 3 (thesis A §6-2: symmetric mesh), "
            "got 100");
  io::Json fine = Parse(R"({"nx": 101, "ny": 201, "Hy_percent": 35.5})");
  EXPECT_EQ(ErrorOf([&] { ParseBlockWithHole(io::JsonReader(fine, "model")); }),
            "model.Hy_percent: expected a hole size on the grid: with ny = 201 nodes (200 "
            "elements) a centred hole must be a multiple of 1 % (thesis A eq. (6-3)-(6-6)), got "
            "35.5 %");
}

TEST(StructureJson, ModalOptions) {
  io::Json j = Parse(R"({"num_modes": 4, "method": "shift_invert", "shift": -10})");
  modal::ModalOptions o = modal::ParseModalOptions(io::JsonReader(j, "settings"));
  EXPECT_EQ(o.num_modes, 4);
  EXPECT_EQ(o.method, modal::ModalMethod::kShiftInvert);
  EXPECT_EQ(o.shift, -10);
  io::Json bad = Parse(R"({"shift": 5})");
  EXPECT_EQ(ErrorOf([&] { modal::ParseModalOptions(io::JsonReader(bad, "settings")); }),
            "settings.shift: expected a negative shift (below the rigid-body eigenvalue 0), got 5");
  io::Json simplicial = Parse(R"({"linear_solver": "simplicial_ldlt"})");
  EXPECT_EQ(modal::ParseModalOptions(io::JsonReader(simplicial, "settings")).linear_solver,
            modal::LinearSolver::kSimplicialLdlt);
  io::Json cholmod = Parse(R"({"linear_solver": "cholmod_supernodal"})");
  if (modal::CholmodAvailable()) {
    EXPECT_EQ(modal::ParseModalOptions(io::JsonReader(cholmod, "settings")).linear_solver,
              modal::LinearSolver::kCholmodSupernodal);
  } else {
    EXPECT_EQ(ErrorOf([&] { modal::ParseModalOptions(io::JsonReader(cholmod, "settings")); }),
              "settings.linear_solver: expected a linear solver of this build: cholmod_supernodal "
              "is native-only (auto, supernodal_llt or simplicial_ldlt), got the string "
              "\"cholmod_supernodal\"");
  }
}

}  // namespace
}  // namespace ew::structure
