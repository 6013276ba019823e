// Edits of a structural model's JSON (io/model_edits.h, what the structure editors do) keep the
// document consistent, and what cannot be valid is reported by the project parser with the path
// of the field; the block's actuator and sensor picked at nodes (block.actuator_at, sensor_at).
#include "io/model_edits.h"

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "io/project.h"
#include "structure/block_with_hole.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew::io {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

Json Example(const std::string& file) { return Json::parse(ReadTextFile(kExamples + file)); }

// "" when the document is a valid project, else the parser's message.
std::string ErrorOf(const Json& doc) {
  try {
    ew::ParseProject(doc.dump(), "edited");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelEdits, RemovingAMassRenumbersLinksAndChannels) {
  Json doc = Example("five_dof.json");
  Json& model = doc["model"];
  RemoveLumpedMass(model, 2);  // m3 (8.21 kg)
  const Json& net = model["network"];
  ASSERT_EQ(net["masses"].size(), 4u);
  EXPECT_EQ(net["masses"][2]["name"], "m4");
  // Springs 1-2 and 2-3 went with m3; 3-4 became 2-3; ground springs 5 -> 4, renumbered.
  std::vector<std::pair<Json, Json>> links;
  for (const auto& l : net["springs"]) links.emplace_back(l["i"], l["j"]);
  std::vector<std::pair<Json, Json>> want = {{0, 1},        {2, 3},        {0, "ground"},
                                             {1, "ground"}, {2, "ground"}, {3, "ground"}};
  EXPECT_EQ(links, want);
  EXPECT_EQ(model["modal"]["actuators"], Json::array({0, 1}));
  model["modal"]["solver"]["num_modes"] = 4;
  EXPECT_EQ(ErrorOf(doc), "");
  // Removing m1 drops its actuator and sensor; the ones on m2 become index 0.
  RemoveLumpedMass(model, 0);
  EXPECT_EQ(model["modal"]["actuators"], Json::array({0}));
  EXPECT_EQ(model["modal"]["sensors"], Json::array({Json{{"dof", 0}}}));
}

TEST(ModelEdits, RemovingTheOnlyActuatedMassIsReportedAtTheActuators) {
  Json doc = Example("two_mass.json");
  RemoveLumpedMass(doc["model"], 0);
  EXPECT_EQ(doc["model"]["input_names"], Json::array());  // the name went with the actuator
  EXPECT_EQ(doc["model"]["modal"]["sensors"], Json::array({Json{{"dof", 0}, {"kind", "displacement"}}}));
  EXPECT_EQ(ErrorOf(doc).rfind("model.modal.actuators: expected at least one actuator dof", 0), 0u) << ErrorOf(doc);
}

TEST(ModelEdits, ActuatorsAndSensorsCarryTheirNames) {
  Json doc = Example("two_mass.json");
  Json& model = doc["model"];
  SetLumpedActuator(model, 1, true);
  SetLumpedActuator(model, 1, true);  // already there: no duplicate
  EXPECT_EQ(model["modal"]["actuators"], Json::array({0, 1}));
  EXPECT_EQ(model["input_names"], Json::array({"force on m1", "force on m2"}));
  SetLumpedSensor(model, 0, true);
  EXPECT_EQ(model["output_names"], Json::array({"position of m2", "position of m1"}));
  EXPECT_EQ(ErrorOf(doc), "");
  Project p = ew::ParseProject(doc.dump(), "edited");
  EXPECT_EQ(p.model.inputs(), 2);
  EXPECT_EQ(p.model.outputs(), 2);
  SetLumpedActuator(model, 0, false);
  EXPECT_EQ(model["modal"]["actuators"], Json::array({1}));
  EXPECT_EQ(model["input_names"], Json::array({"force on m2"}));
}

TEST(ModelEdits, LinksAndMassesAddedAreParsed) {
  Json doc = Example("two_mass.json");
  Json& model = doc["model"];
  AddLumpedMass(model, "m3", 0.5, 2.0, 0.30000000000000004);
  AddLumpedLink(model, "springs", 1, 2, 400.0);
  AddLumpedLink(model, "dampers", 2, -1, 0.2);
  EXPECT_EQ(model["network"]["masses"][2]["position"], Json::array({2.0, 0.3}));
  EXPECT_EQ(model["network"]["dampers"][0]["j"], "ground");
  ASSERT_EQ(ErrorOf(doc), "");
  Project p = ew::ParseProject(doc.dump(), "edited");
  const auto& net = std::get<structure::LumpedNetwork>(p.model.structure->spec);
  EXPECT_EQ(net.masses.size(), 3u);
  EXPECT_DOUBLE_EQ(net.masses[2].draw_y, 0.3);
  EXPECT_TRUE(std::isnan(net.masses[0].draw_x));  // not placed: on the default line
  RemoveLumpedLink(model, "springs", 0);
  EXPECT_EQ(model["network"]["springs"].size(), 1u);
  // A bad value typed in the editor: the parser names the field.
  model["network"]["springs"][0]["k"] = "kk";
  EXPECT_EQ(ErrorOf(doc).rfind("model.network.springs[0].k:", 0), 0u) << ErrorOf(doc);
}

TEST(ModelEdits, RemovingABeamElementRenumbersNodesAndDofs) {
  Json doc = Example("cantilever_3el.json");
  Json& model = doc["model"];
  SetBeamSupport(model, 1, "pinned");
  SetBeamNodeMass(model, 2, 0.5, 0.0);
  SetBeamSensor(model, 2, true);  // dof 4
  ASSERT_EQ(ErrorOf(doc), "");
  RemoveBeamElement(model, 1);  // node 2 goes; node 3 (clamped) becomes node 2
  const Json& beam = model["beam"];
  EXPECT_EQ(beam["elements"].size(), 2u);
  EXPECT_EQ(beam["supports"], Json::parse(R"([{"node": 2, "kind": "clamped"}, {"node": 1, "kind": "pinned"}])"));
  EXPECT_EQ(beam["masses"], Json::array());
  EXPECT_EQ(model["modal"]["sensors"], Json::array({Json{{"dof", 0}}}));
  EXPECT_EQ(model["output_names"], Json::array({"deflection at the free end"}));
  ASSERT_EQ(ErrorOf(doc), "");
  SetBeamSupport(model, 1, "free");
  EXPECT_EQ(model["beam"]["supports"].size(), 1u);
  SetBeamNodeSpring(model, 0, 100.0, 0.0);
  EXPECT_EQ(model["beam"]["springs"], Json::parse(R"([{"node": 0, "translational": 100.0, "rotational": 0.0}])"));
  SetBeamNodeSpring(model, 0, 0.0, 0.0);
  EXPECT_EQ(model["beam"]["springs"], Json::array());
  AddBeamElement(model);
  EXPECT_EQ(model["beam"]["elements"].back(), model["beam"]["elements"][0]);
}

Json CoarseBlock() {
  Json doc = Example("block_with_hole.json");
  doc["model"]["block"]["nx"] = 13;  // 12 x 10 elements of 0.05 x 0.03 m, hole 6 x 2 elements
  doc["model"]["block"]["ny"] = 11;
  doc["model"]["block"]["Hy_percent"] = 20;
  // Only the `modal` study: the sweep and pdss studies run on their own (full) mesh, on whose grid
  // the coarse picks below are not nodes.
  while (doc["studies"].size() > 1) doc["studies"].erase(doc["studies"].size() - 1);
  return doc;
}

TEST(ModelEdits, BlockActuatorAndSensorPickedAtNodes) {
  Json doc = CoarseBlock();
  SetBlockActuatorAt(doc["model"], 0.05 * 3, 0.03 * 3);  // bottom-left corner of the hole
  SetBlockSensorAt(doc["model"], 0.6, 0.03 * 5);         // right edge, mid height
  EXPECT_EQ(doc["model"]["block"]["actuator_at"], Json::array({0.15, 0.09}));
  ASSERT_EQ(ErrorOf(doc), "");
  Project p = ew::ParseProject(doc.dump(), "picked");
  const auto& spec = std::get<structure::BlockWithHoleSpec>(p.model.structure->spec);
  const structure::BlockGrid g = structure::BlockWithHoleGrid(spec);
  EXPECT_EQ(g.actuator_node, 3 * 13 + 3);
  EXPECT_EQ(g.sensor_node, 5 * 13 + 12);
  // The modal model uses them: B and C of the state space are the picked dofs' mode entries.
  const auto& a = p.model.Analysis();
  ASSERT_TRUE(a.modes.ok());
  EXPECT_EQ(a.block_actuator_node, g.actuator_node);
  EXPECT_EQ(a.block_sensor_node, g.sensor_node);
  const long fu = a.full_to_free[2L * g.sensor_node];
  const long n = a.modes.modes.cols();
  for (long r = 0; r < n; ++r) EXPECT_NEAR(a.state_space.C(0, r), a.modes.modes(fu, r), 1e-12);
}

TEST(ModelEdits, BlockPicksOffTheGridOrInTheHoleAreRejectedByName) {
  Json doc = CoarseBlock();
  SetBlockSensorAt(doc["model"], 0.61, 0.15);
  EXPECT_EQ(ErrorOf(doc),
            "model.block.sensor_at: expected a node position [x, y] in m on the grid (multiples of dx = 0.05 m, "
            "dy = 0.03 m, inside the block), got [0.61, 0.15]");
  SetBlockSensorAt(doc["model"], 0.3, 0.15);  // the centre of the hole
  EXPECT_EQ(ErrorOf(doc), "model.block.sensor_at: expected a node of the solid, not inside the hole, got [0.3, 0.15]");
  doc["model"]["block"]["sensor"] = "top_right";
  EXPECT_EQ(ErrorOf(doc).rfind("model.block.sensor_at: a sensor position is only used with \"sensor\": \"node\"", 0),
            0u)
      << ErrorOf(doc);
  // A finer mesh keeps a pick on the grid when the position is a node of both.
  doc = CoarseBlock();
  SetBlockActuatorAt(doc["model"], 0.1, 0.27);
  doc["model"]["block"]["nx"] = 25;
  doc["model"]["block"]["ny"] = 21;
  EXPECT_EQ(ErrorOf(doc), "");
}

TEST(ModelEdits, NearestSolidNodeOfAPointInTheHoleIsOnItsBoundary) {
  structure::BlockWithHoleSpec spec;
  spec.nx = 13;
  spec.ny = 11;
  spec.Hy_percent = 20;  // hole: elements i 3..8, j 4..5 -> x 0.15..0.45, y 0.12..0.18
  const structure::BlockGrid g = structure::BlockWithHoleGrid(spec);
  EXPECT_EQ(g.NearestSolidNode(0.3, 0.125), 4 * 13 + 6);   // bottom edge of the hole
  EXPECT_EQ(g.NearestSolidNode(0.44, 0.15), 5 * 13 + 9);   // right edge
  EXPECT_EQ(g.NearestSolidNode(0.02, 0.29), 10 * 13 + 0);  // top-left corner of the block
  EXPECT_EQ(g.NearestSolidNode(-1.0, -1.0), 0);            // outside: clamped to the block
}

}  // namespace
}  // namespace ew::io
