// The example projects reproduce their published references: every study of the small examples
// runs, and each "validation" entry of the project file (the thesis value with its tolerance)
// passes. The full-mesh block studies run in `make validate` (seconds to minutes); here their
// plumbing runs on a coarse mesh.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/project.h"
#include "model/structural_analysis.h"
#include "structure/block_with_hole.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

const std::string kExamples = ew_test::SourcePath("/assets/examples/");

void ExpectAllReferencesReproduced(const std::string& file) {
  io::Project p = ew::LoadProjectFile(kExamples + file);
  for (const auto& s : p.studies) {
    StudyResult r = RunStudy(p, s, {});
    // A backend compiled out of this build (Ipopt in WASM) is an honest error, not a pass.
    if (r.status == StudyStatus::kError && r.message.find("not available in this build") != std::string::npos) continue;
    ASSERT_EQ(r.status, StudyStatus::kOk) << file << " / " << s.name << ": " << r.message;
    ASSERT_EQ(r.checks.size(), s.references.size());
    for (const auto& c : r.checks)
      EXPECT_TRUE(c.pass) << file << " / " << s.name << " / " << c.reference.quantity << ": " << c.value
                          << " vs " << c.reference.value << " ± " << c.reference.tolerance << " ("
                          << c.reference.source << ")";
  }
}

TEST(ExampleStudies, TwoMassSystem) { ExpectAllReferencesReproduced("two_mass.json"); }
TEST(ExampleStudies, ThreeElementCantileverTable42) { ExpectAllReferencesReproduced("cantilever_3el.json"); }
TEST(ExampleStudies, FiveDofChainTable72) { ExpectAllReferencesReproduced("five_dof.json"); }
TEST(ExampleStudies, StateSpaceBode) { ExpectAllReferencesReproduced("statespace_bode.json"); }
TEST(ExampleStudies, OptimizationReferenceProblems) { ExpectAllReferencesReproduced("optimization_reference.json"); }
TEST(ExampleStudies, PartialAssignment5DofTables22And23) { ExpectAllReferencesReproduced("partial_5dof.json"); }
TEST(ExampleStudies, FeederTable24) { ExpectAllReferencesReproduced("feeder_39dof.json"); }
TEST(ExampleStudies, AuxiliaryExample1Tables32And33) { ExpectAllReferencesReproduced("auxiliary_ex1.json"); }
TEST(ExampleStudies, AuxiliaryExample2Tables35And36) { ExpectAllReferencesReproduced("auxiliary_ex2.json"); }

TEST(ExampleStudies, BlockStudiesRunOnACoarseMesh) {
  // The example's model on a 21 x 41 mesh: the same code path as the full mesh, in milliseconds.
  std::string text = io::ReadTextFile(kExamples + "block_with_hole.json");
  io::Json doc = io::Json::parse(text);
  doc["model"]["block"]["nx"] = 21;
  doc["model"]["block"]["ny"] = 41;
  doc["studies"][1]["settings"]["mesh"] = {21, 41};
  doc["studies"][1]["settings"]["hy_from"] = 10;
  doc["studies"][1]["settings"]["hy_to"] = 40;
  doc["studies"][1]["settings"]["hy_step"] = 10;
  io::Project p = ew::ParseProject(doc.dump(), "coarse block");
  StudyResult modal = RunStudy(p, *p.FindStudy("modal"), {});
  ASSERT_EQ(modal.status, StudyStatus::kOk) << modal.message;
  EXPECT_NEAR(*modal.Find("mass_kg"), 737.1, 0.5);  // the mass does not depend on the mesh
  EXPECT_NEAR(*modal.Find("omega_1"), 0.0, 1e-3);   // rigid-body mode in x
  EXPECT_GT(*modal.Find("omega_2"), 1e4);
  EXPECT_LT(*modal.Find("residual_max"), 1e-9);
  StudyResult sweep = RunStudy(p, *p.FindStudy("modal_sweep"), {});
  ASSERT_EQ(sweep.status, StudyStatus::kOk) << sweep.message;
  EXPECT_EQ(*sweep.Find("samples"), 4.0);
  ASSERT_EQ(sweep.tables.size(), 2u);
  EXPECT_EQ(sweep.tables[0].second.rows.size(), 4u);
  // The counted switches are the table rows flagged as involving a kept mode.
  int flagged = 0;
  for (const auto& row : sweep.tables[1].second.rows) flagged += row.back().get<int>();
  EXPECT_EQ(*sweep.Find("mode_switches"), flagged);
}

TEST(ExampleStudies, BottomSensorBlockOnACoarseMesh) {
  // 21 x 201 nodes: the coarsest grid on which both Hy = 5 % (a multiple of 200/200 %) and the
  // sensor row 0.051 m (34 x 0.0015 m) lie on grid lines; the validation block must pass here
  // too, since neither the mass nor the rigid-body mode depends on the mesh.
  std::string text = io::ReadTextFile(kExamples + "block_with_hole_bottom_sensor.json");
  io::Json doc = io::Json::parse(text);
  doc["model"]["block"]["nx"] = 21;
  doc["model"]["block"]["ny"] = 201;
  io::Project p = ew::ParseProject(doc.dump(), "coarse block, bottom sensor");
  // modal and pareto (which keeps the full mesh of its `mesh` setting, so it still reads here).
  ASSERT_EQ(p.studies.size(), 2u);
  EXPECT_EQ(p.studies[1].type, "pareto");
  const StudySpec& spec = *p.FindStudy("modal");
  StudyResult modal = RunStudy(p, spec, {});
  ASSERT_EQ(modal.status, StudyStatus::kOk) << modal.message;
  ASSERT_EQ(modal.checks.size(), spec.references.size());
  for (const auto& c : modal.checks) EXPECT_TRUE(c.pass) << c.reference.quantity << ": " << c.value;
  EXPECT_GT(*modal.Find("omega_2"), 1e4);
  EXPECT_LT(*modal.Find("residual_max"), 1e-9);
}

TEST(ExampleStudies, BottomSensorIsTheNodeAt51mmOnTheFullMesh) {
  // Figure 6-8: 17 % of Ly above the bottom. On 201 x 401 nodes that is node row 68 exactly
  // (68 x 0.3/400 m = 0.051 m), rightmost column: node 68 * 201 + 200.
  io::Project p = ew::LoadProjectFile(kExamples + "block_with_hole_bottom_sensor.json");
  const auto& spec = std::get<structure::BlockWithHoleSpec>(p.model.structure->spec);
  EXPECT_EQ(spec.sensor, structure::BlockSensor::kRightEdgeHeight);
  structure::BlockWithHoleModel m = structure::BuildBlockWithHole(spec);
  EXPECT_EQ(m.sensor_node, 68 * 201 + 200);
  EXPECT_TRUE(m.NodePosition(m.sensor_node).isApprox(Eigen::Vector2d(0.6, 0.051), 1e-12));
  EXPECT_EQ(m.fe.free_dofs[m.sensor_dof], 2L * m.sensor_node);  // u: displacement in x
  EXPECT_NEAR(m.fe.mass, 737.1, 1e-9);
}

TEST(ExampleStudies, ModalSweepRejectsAHoleOffTheGrid) {
  std::string text = io::ReadTextFile(kExamples + "block_with_hole.json");
  io::Json doc = io::Json::parse(text);
  doc["studies"][1]["settings"]["mesh"] = {21, 40};
  try {
    ew::ParseProject(doc.dump(), "bad mesh");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("studies[1].settings.mesh: expected [nx, ny] with odd integers"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ew
