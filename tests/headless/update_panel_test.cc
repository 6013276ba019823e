// The model-updating panel (ui/views/update_panel.cc) driven like a user in the workbench, on the
// four-bar example: an upper bound typed and applied with Enter is one undo step; a bound below
// the lower one is refused with the reason while the form keeps it; a malformed measurement file
// is refused naming the file, the row and the reason, a good one replaces the synthetic data;
// after a run the panel draws the MAC heat map, the frequency-error bars and the shape overlay,
// which the headless figure path renders too.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "io/project.h"
#include "mechanism/measured_frame.h"
#include "pixels.h"
#include "renderer.h"
#include "study/study.h"
#include "support/paths.h"
#include "update/model_updating.h"
#include "views/readouts.h"

namespace ew {
namespace {

const std::string kAssets = ew_test::SourcePath("/assets");
const std::string kProject = kAssets + "/examples/updating_fourbar.json";
constexpr int kEnter = 13;  // GLFW key code, as the runners' backend
constexpr const char* kPanel = "Model updating";

ImVec2 Centre(const ui::App& app, const std::string& item) {
  const auto& items = app.automation_items();
  auto it = items.find(std::string(kPanel) + ">" + item);
  if (it == items.end()) return ImVec2(-1, -1);
  return ImVec2(0.5f * (it->second.first.x + it->second.second.x), 0.5f * (it->second.first.y + it->second.second.y));
}

std::string Readout(const std::string& key) {
  auto it = ui::Readouts().find(std::string(kPanel) + ">" + key);
  return it == ui::Readouts().end() ? "" : it->second;
}

void Keys(ImGuiIO& io) {
  io.KeyMap[ImGuiKey_Enter] = kEnter;
  io.KeyMap[ImGuiKey_A] = 'A';
  io.KeysDown[kEnter] = io.KeysDown['A'] = false;
  io.KeyCtrl = false;
  io.MouseDown[0] = false;
}

// Clicks `item` at frame `at`, selects its text (Ctrl+A), types `text`, presses Enter.
void TypeInto(int f, int at, ui::App& app, ImGuiIO& io, const std::string& item, const std::string& text) {
  if (f == at) io.MousePos = Centre(app, item);
  io.MouseDown[0] = io.MouseDown[0] || f == at + 1;
  if (f == at + 3) io.KeyCtrl = true, io.KeysDown['A'] = true;
  if (f == at + 4)
    for (char c : text) io.AddInputCharacter(c);
  if (f == at + 5) io.KeysDown[kEnter] = true;
}

void Click(int f, int at, ui::App& app, ImGuiIO& io, const std::string& item) {
  if (f == at) io.MousePos = Centre(app, item);
  io.MouseDown[0] = io.MouseDown[0] || f == at + 1;
}

double Upper(const ui::App& app) {
  return app.project()->FindStudy("exact")->settings["parameters"][0]["bounds"][1].get<double>();
}

TEST(HeadlessUpdatePanel, BoundEditIsAppliedUndoneAndABadBoundIsRefused) {
  std::vector<double> upper(40, -1);
  size_t steps = 0;
  bool undone = false;
  std::string message, form;
  headless::DriveWorkbench(kProject, 1500, 1200, kAssets, {{kPanel, true}, {"Bode plot", false}}, 34,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             Keys(io);
                             upper[f] = Upper(app);
                             TypeInto(f, 3, app, io, "parameters[0].bounds[1]", "0.3");
                             if (f == 11) steps = app.history().undo_steps();
                             if (f == 12) undone = app.Undo();
                             TypeInto(f, 16, app, io, "parameters[0].bounds[1]", "0.1");
                             if (f == 28) message = Readout("message"), form = Readout("parameters");
                           });
  EXPECT_NEAR(upper[2], 0.3128, 1e-12);  // +15 % of rhoA = 0.272 kg/m
  EXPECT_EQ(upper[11], 0.3);             // applied with Enter
  EXPECT_EQ(steps, 1u);
  EXPECT_TRUE(undone);
  EXPECT_NEAR(upper[14], 0.3128, 1e-12);
  EXPECT_NEAR(upper[30], 0.3128, 1e-12);  // 0.1 < lower bound 0.2312: refused, the project keeps its value
  EXPECT_NE(message.find("parameters[0].bounds"), std::string::npos) << message;
  EXPECT_NE(message.find("lower <= upper"), std::string::npos) << message;
  EXPECT_EQ(form.rfind("rhoA [0.2312, 0.1] omega 1", 0), 0u) << form;  // the form keeps the edit
}

TEST(HeadlessUpdatePanel, ImportRefusesAMalformedFileWithItsRowAndTakesAGoodOne) {
  const std::string bad = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/ew_update_bad.csv";
  const std::string good = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/ew_update_good.csv";
  {
    std::ofstream(bad) << "frequency_hz,crank:0.1:Y,coupler:0.2:Y\n10,1,2\n20,1\n";
    // Two modes of the nominal four-bar read by the example's sensors.
    const io::Project p = LoadProjectFile(kProject);
    const model::StructuralAnalysis& a = p.model.Analysis();
    const auto& spec = std::get<mechanism::MechanismSpec>(p.model.structure->spec);
    std::vector<mechanism::Channel> ch;
    std::string csv = "frequency_hz";
    for (const auto& n : p.studies[0].settings["synthetic"]["channels"]) {
      ch.push_back(mechanism::ParseChannel(spec, *a.mechanism, n.get<std::string>(), "test"));
      csv += "," + n.get<std::string>();
    }
    const Eigen::MatrixXd observe = mechanism::FitChannels(*a.mechanism, ch, "test").observe;
    const update::DenseModes m = update::SolveModes(Eigen::MatrixXd(a.matrices.M), Eigen::MatrixXd(a.matrices.K));
    for (int k = 0; k < 2; ++k) {
      const Eigen::VectorXd y = observe * m.shapes.col(k);
      csv += "\n" + std::to_string(m.hz[k] * 1.01);
      for (long i = 0; i < y.size(); ++i) csv += "," + std::to_string(y[i]);
    }
    std::ofstream(good) << csv << "\n";
  }
  std::string bad_error, measured;
  io::Json settings;
  headless::DriveWorkbench(kProject, 1500, 1200, kAssets, {{kPanel, true}, {"Bode plot", false}}, 30,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             Keys(io);
                             TypeInto(f, 3, app, io, "import_path", bad);
                             Click(f, 10, app, io, "import");
                             if (f == 13) bad_error = Readout("import_error");
                             TypeInto(f, 15, app, io, "import_path", good);
                             Click(f, 22, app, io, "import");
                             if (f == 27) measured = Readout("measured"), settings = app.project()->FindStudy("exact")->settings;
                           });
  EXPECT_NE(bad_error.find("ew_update_bad.csv: row 3"), std::string::npos) << bad_error;
  EXPECT_NE(bad_error.find("3 columns"), std::string::npos) << bad_error;
  EXPECT_TRUE(settings.contains("measured")) << settings.dump();
  EXPECT_FALSE(settings.contains("synthetic"));
  EXPECT_EQ(settings.value("measured_name", std::string()), "ew_update_good.csv");
  EXPECT_EQ(measured, "measured: ew_update_good.csv, 2 modes");
  std::remove(bad.c_str());
  std::remove(good.c_str());
}

TEST(HeadlessUpdatePanel, AfterARunThePanelDrawsTheMacErrorsAndShapes) {
  std::string figures, result;
  headless::DriveWorkbench(kProject, 1500, 1600, kAssets, {{kPanel, true}, {"Bode plot", false}}, 8,
                           [&](int f, ui::App& app, ImGuiIO& io) {
                             if (f == 1) ASSERT_NE(app.RunStudyNow("exact"), nullptr);
                             if (f == 6) figures = Readout("figures"), result = Readout("result");
                           });
  EXPECT_EQ(figures, "mac, frequency_errors, shape_overlay");
  EXPECT_NE(result.find("-> 0.0000 %"), std::string::npos) << result;   // exact data: the frequencies are met
  EXPECT_NE(result.find("-> 1.00000"), std::string::npos) << result;    // and the shapes
  // The same figures through the headless PNG path.
  const io::Project p = LoadProjectFile(kProject);
  const StudyResult r = RunStudy(p, *p.FindStudy("noisy"), {});
  ASSERT_EQ(r.status, StudyStatus::kOk) << r.message;
  for (const char* name : {"mac", "frequency_errors", "shape_overlay"}) {
    const Figure* fig = r.FindFigure(name);
    ASSERT_NE(fig, nullptr) << name;
    const headless::Image img = headless::RenderFigure(*fig, 900, 700, kAssets);
    ASSERT_FALSE(img.plots.empty()) << name;
    EXPECT_GT(test::ColouredPixels(img, img.plots[0]), 200) << name;
  }
  const Figure* shapes = r.FindFigure("shape_overlay");
  ASSERT_EQ(shapes->panels.size(), 7u);
  EXPECT_EQ(shapes->panels[0].series.size(), 3u);  // nominal, updated, measured
}

}  // namespace
}  // namespace ew
