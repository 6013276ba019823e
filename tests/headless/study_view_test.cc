// The view registry: a view of a study type is one file that registers itself. This file is such
// a view (a panel and a result tab for bode studies); the workbench lists its window, opens it
// when a study it serves is selected, and draws it, with no list edited anywhere.
#include <gtest/gtest.h>

#include <imgui.h>

#include <algorithm>
#include <string>

#include "renderer.h"
#include "support/paths.h"
#include "views/study_view.h"

namespace ew {
namespace {

int g_panel_draws = 0;
std::string g_panel_study;

class TestBodePanel final : public ui::StudyView {
 public:
  bool Serves(const std::string& type) const override { return type == "bode"; }
  const char* panel_title() const override { return "Test bode panel"; }
  void DrawPanel(const StudySpec& spec, const StudyResult*, bool,
                 const ui::StudyViewHooks& hooks) override {
    ++g_panel_draws;
    g_panel_study = spec.name;
    ImGui::TextUnformatted("test panel");
    EXPECT_TRUE(hooks.apply && hooks.run && hooks.inspect);
  }
  const char* result_tab() const override { return "Test tab"; }
};
EW_REGISTER_STUDY_VIEW(TestBodePanel);

const std::string kExample = ew_test::SourcePath("/assets/examples/statespace_bode.json");

TEST(StudyViews, ARegisteredViewIsMadeForEveryWorkbench) {
  const auto views = ui::MakeStudyViews();
  const auto serves = [&](const char* type, const char* panel, const char* tab) {
    return std::any_of(views.begin(), views.end(), [&](const auto& v) {
      return v->Serves(type) && (!panel || (v->panel_title() && v->panel_title() == std::string(panel))) &&
             (!tab || (v->result_tab() && v->result_tab() == std::string(tab)));
    });
  };
  EXPECT_TRUE(serves("bode", "Test bode panel", "Test tab"));
  // The engine's CSO views, registered from ui/views/ the same way.
  EXPECT_TRUE(serves("cso", "CSO panel", nullptr));
  EXPECT_TRUE(serves("pareto", "CSO panel", nullptr));
  EXPECT_TRUE(serves("cso", nullptr, "CSO summary"));
  EXPECT_FALSE(serves("pareto", nullptr, "CSO summary"));
}

TEST(StudyViews, ItsPanelIsAWindowOfTheWorkbenchAndDrawsTheSelectedStudy) {
  g_panel_draws = 0;
  bool listed = false, open = false;
  headless::DriveWorkbench(kExample, 1200, 800, ew_test::SourcePath("/assets"),
                           {{"Test bode panel", true}}, 3, [&](int f, ui::App& app, ImGuiIO&) {
                             if (f != 2) return;
                             for (const auto& [title, shown] : app.Windows())
                               listed |= title == "Test bode panel";
                             const auto w = app.OpenWindows();
                             open = std::find(w.begin(), w.end(), "Test bode panel") != w.end();
                           });
  EXPECT_TRUE(listed);
  EXPECT_TRUE(open);
  EXPECT_GT(g_panel_draws, 0);
  EXPECT_EQ(g_panel_study, "bode");  // the example's first study is selected on opening
}

}  // namespace
}  // namespace ew
