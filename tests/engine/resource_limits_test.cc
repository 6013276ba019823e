// Resource limits: a project that asks for more than the machine can do is refused when it is
// opened, with an InputError naming the field and giving the limit (and, where the cost is not a
// plain count, the estimate): a 2001 × 4001 block (engine/structure/mesh_budget.h), a Pareto
// front of 1e6 points, a 1e7-point Bode. The published meshes stay well inside the limit.
#include <gtest/gtest.h>

#include "io/project.h"
#include "structure/mesh_budget.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

io::Json Example(const std::string& stem) {
  return io::Json::parse(io::ReadTextFile(ew_test::SourcePath("/assets/examples/" + stem + ".json")));
}

std::string ErrorOf(const io::Json& doc) {
  try {
    ew::ParseProject(doc.dump(), "limits.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Only the first study of `doc` kept, so the message's path is studies[0].
io::Json FirstStudyOnly(io::Json doc, const std::string& name) {
  io::Json keep = io::Json::array();
  for (const auto& s : doc["studies"])
    if (s["name"] == name) keep.push_back(s);
  doc["studies"] = keep;
  return doc;
}

TEST(ResourceLimits, MeshEstimateIsCalibratedOnThePublishedMesh) {
  // 201 × 401 (thesis A §6-2): 161 202 dofs, a factor of 1.34e7 entries measured
  // (docs/validation_notes/block_with_hole.md); the estimate stays well under the limit.
  const double gib = 1024.0 * 1024 * 1024;
  EXPECT_NEAR(structure::EstimatedModalBytes(201, 401) / gib, 0.240, 0.001);
  EXPECT_NEAR(structure::EstimatedModalBytes(2001, 4001) / gib, 29.76, 0.01);
  EXPECT_LT(structure::EstimatedModalBytes(541, 1081), structure::kMeshMemoryLimitBytes);
  EXPECT_GT(structure::EstimatedModalBytes(551, 1101), structure::kMeshMemoryLimitBytes);
  EXPECT_EQ(ErrorOf(Example("block_with_hole")), "");
}

TEST(ResourceLimits, A2001By4001BlockIsRefusedWithTheEstimateAndTheLimit) {
  io::Json doc = Example("block_with_hole");
  doc["model"]["block"]["nx"] = 2001;
  doc["model"]["block"]["ny"] = 4001;
  EXPECT_EQ(ErrorOf(doc),
            "model.block: a mesh whose modal solve fits in 2 GiB (the limit), got 2001 x 4001 "
            "nodes (1.6e+07 dofs): about 29.8 GiB estimated");
}

TEST(ResourceLimits, AStudyMeshOf2001By4001IsRefusedAtItsSetting) {
  io::Json doc = FirstStudyOnly(Example("block_with_hole"), "pdss_frequency");
  doc["studies"][0]["settings"]["mesh"] = {2001, 4001};
  EXPECT_EQ(ErrorOf(doc),
            "studies[0].settings.mesh: a mesh whose modal solve fits in 2 GiB (the limit), got "
            "2001 x 4001 nodes (1.6e+07 dofs): about 29.8 GiB estimated");
}

TEST(ResourceLimits, AParetoFrontOfAMillionPointsIsRefused) {
  io::Json doc = FirstStudyOnly(Example("block_with_hole"), "pareto");
  doc["studies"][0]["settings"]["values"] = {{"from", 5}, {"to", 85}, {"step", 8e-5}};
  EXPECT_EQ(ErrorOf(doc), "studies[0].settings.values.step: expected a step giving at most 2000 values, got 8e-05");
}

TEST(ResourceLimits, ABodeOfTenMillionPointsIsRefused) {
  io::Json doc = Example("statespace_bode");
  doc["studies"][0]["settings"]["points"] = 10000000;
  EXPECT_EQ(ErrorOf(doc), "studies[0].settings.points: expected an integer in [16, 20000], got 10000000");
}

}  // namespace
}  // namespace ew
