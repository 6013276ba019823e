// eigenwork-headless: runs studies of a project and renders their figures offscreen (OSMesa).
//   eigenwork-headless run PROJECT.json [--study NAME] --out DIR
//   eigenwork-headless render PROJECT.json --study NAME --figure FIG --out FILE.png [--size WxH]
//   eigenwork-headless screenshot PROJECT.json --out FILE.png [--size WxH] [--show TITLE] [--hide TITLE]
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/versions.h"
#include "io/project.h"
#include "renderer.h"
#include "study/study.h"

namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: eigenwork-headless COMMAND [options]\n"
    "\n"
    "commands:\n"
    "  run PROJECT.json [--study NAME] --out DIR [--size WxH]\n"
    "      Runs one study (or all) and writes DIR/results.json and one PNG per figure;\n"
    "      without --study every study runs into DIR/NAME/.\n"
    "  render PROJECT.json --study NAME --figure FIG --out FILE.png [--size WxH]\n"
    "      Runs the study and renders one of its figures.\n"
    "  screenshot PROJECT.json --out FILE.png [--size WxH] [--show TITLE]... [--hide TITLE]...\n"
    "      Renders the whole workbench with the project open and its studies run;\n"
    "      --show / --hide open or close windows by title (e.g. --show \"Mode shapes\").\n"
    "  studies PROJECT.json\n"
    "      Lists the project's studies and the figures each produces.\n"
    "  check PROJECT.json [--out FILE.json]\n"
    "      Validates the project; writes it back normalized (matrices row by row) with --out.\n"
    "  --version   versions of eigenwork and its libraries\n"
    "  COMMAND --help   help of one command\n"
    "\n"
    "Exit status: 0 when every study ran with status ok, 1 on a study error, 2 on bad input.\n";

struct Args {
  std::string command, project, study, figure, out;
  int width = 1000, height = 700;
  bool help = false;
  std::vector<std::pair<std::string, bool>> windows;  // screenshot: --show / --hide
};

[[noreturn]] void Usage(const std::string& message) {
  std::fprintf(stderr, "eigenwork-headless: %s\n\n%s", message.c_str(), kUsage);
  std::exit(2);
}

Args Parse(int argc, char** argv) {
  Args a;
  if (argc < 2) Usage("missing command");
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) Usage("option " + s + " needs a value");
      return argv[++i];
    };
    if (s == "--help" || s == "-h") a.help = true;
    else if (s == "--study") a.study = value();
    else if (s == "--figure") a.figure = value();
    else if (s == "--out") a.out = value();
    else if (s == "--show") a.windows.emplace_back(value(), true);
    else if (s == "--hide") a.windows.emplace_back(value(), false);
    else if (s == "--size") {
      std::string v = value();
      int w = 0, h = 0;
      if (std::sscanf(v.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192)
        Usage("--size: expected WxH with 64 <= W, H <= 8192, got " + v);
      a.width = w;
      a.height = h;
    } else if (!s.empty() && s[0] == '-') Usage("unknown option " + s);
    else if (a.project.empty()) a.project = s;
    else Usage("unexpected argument " + s);
  }
  return a;
}

std::string AssetsDir() {
  if (const char* env = std::getenv("EIGENWORK_ASSETS")) return env;
  return EW_ASSETS_DIR;
}

// Runs one study into `dir`; returns true when its status is ok.
bool RunInto(const ew::io::Project& project, const ew::StudySpec& spec, const fs::path& dir, int w, int h) {
  fs::create_directories(dir);
  ew::StudyResult r = ew::RunStudy(project, spec, {});
  std::vector<std::string> files;
  for (const ew::Figure& f : r.figures) {
    std::string file = f.name + ".png";
    try {
      ew::headless::WritePng(ew::headless::RenderFigure(f, w, h, AssetsDir()), (dir / file).string());
      files.push_back(file);
    } catch (const std::exception& e) {
      r.status = ew::StudyStatus::kError;
      r.message += std::string(r.message.empty() ? "" : "; ") + "figure " + f.name + ": " + e.what();
    }
  }
  ew::io::WriteFileAtomic((dir / "results.json").string(), r.ToJson(files).dump(2) + "\n");
  std::printf("%s: %s%s%s (%.3f s) -> %s\n", spec.name.c_str(), ToString(r.status), r.message.empty() ? "" : ": ",
              r.message.c_str(), r.wall_seconds, (dir / "results.json").string().c_str());
  return r.status == ew::StudyStatus::kOk;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help"))) {
    std::printf("%s", kUsage);
    return 0;
  }
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    for (const auto& [k, v] : ew::EngineDependencyVersions()) std::printf("%-14s %s\n", k.c_str(), v.c_str());
    return 0;
  }
  Args a = Parse(argc, argv);
  const std::map<std::string, std::string> help = {
      {"run", "usage: eigenwork-headless run PROJECT.json [--study NAME] --out DIR [--size WxH]\n"
              "  Writes DIR/results.json {study, status, message, quantities, tables, figures, checks, log} and\n"
              "  DIR/FIG.png per figure; without --study, DIR/NAME/ for every study.\n"},
      {"render", "usage: eigenwork-headless render PROJECT.json --study NAME --figure FIG --out FILE.png [--size WxH]\n"},
      {"screenshot", "usage: eigenwork-headless screenshot PROJECT.json --out FILE.png [--size WxH] [--show TITLE]... [--hide TITLE]...\n"},
      {"studies", "usage: eigenwork-headless studies PROJECT.json\n"},
      {"check", "usage: eigenwork-headless check PROJECT.json [--out FILE.json]\n"
                "  Exit 0 and 'ok' when the project is valid; 2 and the reason (JSON path) otherwise.\n"}};
  auto it = help.find(a.command);
  if (it == help.end()) Usage("unknown command " + a.command);
  if (a.help) {
    std::printf("%s", it->second.c_str());
    return 0;
  }
  if (a.project.empty()) Usage("missing PROJECT.json");
  try {
    if (a.command == "screenshot") {
      if (a.out.empty()) Usage("screenshot needs --out FILE.png");
      ew::headless::WritePng(ew::headless::RenderWorkbench(a.project, a.width, a.height, AssetsDir(), a.windows), a.out);
      return 0;
    }
    ew::io::Project project = ew::LoadProjectFile(a.project);
    if (a.command == "check") {
      if (!a.out.empty()) ew::io::WriteFileAtomic(a.out, ew::io::SerializeProject(project));
      std::printf("ok: %s (%zu studies)\n", project.name.c_str(), project.studies.size());
      return 0;
    }
    if (a.command == "studies") {
      for (const auto& s : project.studies) {
        const ew::StudyType* t = ew::FindStudyType(s.type);
        std::printf("%s (%s): figures", s.name.c_str(), s.type.c_str());
        for (const auto& f : s.figures.empty() ? t->figures : s.figures) std::printf(" %s", f.c_str());
        std::printf("\n");
      }
      return 0;
    }
    if (a.command == "run") {
      if (a.out.empty()) Usage("run needs --out DIR");
      if (!a.study.empty()) {
        const ew::StudySpec* spec = project.FindStudy(a.study);
        if (!spec) throw ew::InputError("--study", "the name of a study in " + a.project, a.study);
        return RunInto(project, *spec, a.out, a.width, a.height) ? 0 : 1;
      }
      bool ok = true;
      for (const auto& s : project.studies) ok = RunInto(project, s, fs::path(a.out) / s.name, a.width, a.height) && ok;
      return ok ? 0 : 1;
    }
    // render
    if (a.study.empty() || a.figure.empty() || a.out.empty()) Usage("render needs --study, --figure and --out");
    const ew::StudySpec* spec = project.FindStudy(a.study);
    if (!spec) throw ew::InputError("--study", "the name of a study in " + a.project, a.study);
    ew::StudyResult r = ew::RunStudy(project, *spec, {});
    if (r.status != ew::StudyStatus::kOk) {
      std::fprintf(stderr, "eigenwork-headless: study %s: %s\n", a.study.c_str(), r.message.c_str());
      return 1;
    }
    const ew::Figure* f = r.FindFigure(a.figure);
    if (!f) throw ew::InputError("--figure", "a figure of study " + a.study, a.figure);
    ew::headless::WritePng(ew::headless::RenderFigure(*f, a.width, a.height, AssetsDir()), a.out);
    return 0;
  } catch (const ew::InputError& e) {
    std::fprintf(stderr, "eigenwork-headless: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eigenwork-headless: %s\n", e.what());
    return 1;
  }
}
