// Bad input: every file of the broken-file corpus (tests/corpus) fails with the message its
// expectation names (JSON path, what was expected, what was found), and systematically damaged
// variants of every example (truncations at every length step, type swaps and extreme values at
// every leaf) never crash or hang: they either parse or throw ew::InputError, and a parsed
// project's studies return a status.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

namespace fs = std::filesystem;
const std::string kCorpus = ew_test::SourcePath("/tests/corpus");

std::string ErrorOf(const std::string& text, const std::string& name) {
  try {
    ew::ParseProject(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProjectInput, CorpusFilesFailWithTheExpectedMessage) {
  io::Json expect = io::Json::parse(io::ReadTextFile(kCorpus + "/expectations.json"));
  int checked = 0;
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    std::string name = e.path().filename().string();
    if (name == "expectations.json") continue;
    ASSERT_TRUE(expect.contains(name)) << "corpus file without expectation: " << name;
    std::string msg = ErrorOf(io::ReadTextFile(e.path().string()), name);
    EXPECT_NE(msg.find(expect[name].get<std::string>()), std::string::npos)
        << name << ": got \"" << msg << "\"";
    ++checked;
  }
  EXPECT_EQ(checked, (int)expect.size());
}

TEST(ProjectInput, ValidMinimalProjectParses) {
  io::Project p = ew::ParseProject(
      R"({"eigenwork": 1, "name": "first order", "model": {"type": "statespace",
          "A": [[-2]], "B": [[1]], "C": [[2]]}, "studies": [{"name": "b", "type": "bode"}]})",
      "inline");
  EXPECT_EQ(p.model.state_space.D.rows(), 1);
  EXPECT_EQ(p.model.state_space.D(0, 0), 0.0);
  StudyResult r = RunStudy(p, p.studies[0], {});
  EXPECT_EQ(r.status, StudyStatus::kOk) << r.message;
}

TEST(ProjectInput, OpenOfAMissingFileNamesTheFile) {
  try {
    ew::LoadProjectFile("/nonexistent/dir/p.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/p.json: cannot open the file"), std::string::npos);
  }
}

// Applies `visit` to every leaf of a JSON document (with a setter to replace it).
void ForEachLeaf(io::Json& j, const std::function<void(io::Json&)>& visit) {
  if (j.is_object() || j.is_array()) {
    for (auto& child : j) ForEachLeaf(child, visit);
  } else {
    visit(j);
  }
}

void ExpectParsesOrReports(const std::string& text, const std::string& what) {
  try {
    io::Project p = ew::ParseProject(text, what);
    // The full finite-element mesh takes seconds per solve: its damaged variants are only parsed
    // (the parse is where bad input must be caught); all other models also run every study.
    if (p.model.kind == ModelKind::kBlockWithHole) return;
    for (const auto& s : p.studies) {
      // Studies that solve an optimization or a flow per run (assign_passive: a homotopy path,
      // 0.1 to 3 s; frequency_assignment: the isospectral flow, about 1 s; pole_placement: an
      // SDP, up to 0.5 s on the four-bar): thousands of damaged variants would take most of an
      // hour, so they are parsed (and validated) only; their solver outcomes and refusals are
      // tested in assign_*_test.cc, spillover_test.cc and poles_*_test.cc. hybrid_sweep: 60
      // rank minimizations (about 75 s; hybrid_*_test.cc). piezo_beam: a design grid, an SDP and
      // five simulated closed loops per run; refusals in piezo_model_test.cc.
      if (s.type == "assign_passive" || s.type == "frequency_assignment" || s.type == "pole_placement" ||
          s.type == "hybrid_sweep" || s.type == "piezo_beam")
        continue;
      StudyResult r = RunStudy(p, s, {});
      EXPECT_TRUE(r.status == StudyStatus::kOk || !r.message.empty()) << what;
    }
  } catch (const InputError& e) {
    EXPECT_FALSE(std::string(e.what()).empty()) << what;
  }
}

TEST(ProjectInput, DamagedExamplesNeverCrash) {
  for (const auto& e : fs::directory_iterator(ew_test::SourcePath("/assets/examples"))) {
    if (e.path().extension() != ".json") continue;
    const std::string text = io::ReadTextFile(e.path().string());
    const std::string name = e.path().filename().string();
    for (size_t n = 0; n < text.size(); n += std::max<size_t>(1, text.size() / 150))
      ExpectParsesOrReports(text.substr(0, n), name + " truncated at " + std::to_string(n));
    const io::Json doc = io::Json::parse(text);
    size_t leaves = 0;
    { io::Json copy = doc; ForEachLeaf(copy, [&](io::Json&) { ++leaves; }); }
    const std::vector<io::Json> replacements = {io::Json("text"), io::Json(nullptr), io::Json(-1),
                                                io::Json(1e308), io::Json(-1e308), io::Json(0),
                                                io::Json::array(), io::Json::object(), io::Json(true)};
    for (size_t leaf = 0; leaf < leaves; ++leaf) {
      for (const auto& rep : replacements) {
        io::Json copy = doc;
        size_t k = 0;
        ForEachLeaf(copy, [&](io::Json& v) { if (k++ == leaf) v = rep; });
        ExpectParsesOrReports(copy.dump(), name + " leaf " + std::to_string(leaf) + " = " + rep.dump());
      }
    }
  }
}

}  // namespace
}  // namespace ew
