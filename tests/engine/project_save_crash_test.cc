// Crash-safe saving: a child process saves two different projects in turn, in a loop, through the
// one function every saver uses (io::WriteFileAtomic: the desktop and browser Save, the headless
// runner's results.json and figures, `eigenwork-headless ... --out`), and is SIGKILLed at a
// random moment; the file on disk must then always be exactly one of the two projects and parse,
// never a truncated or mixed file. Native only (fork and signals).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "io/project.h"
#include "study/study.h"
#include "support/paths.h"

#if !defined(__EMSCRIPTEN__)
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace ew {
namespace {

namespace fs = std::filesystem;

std::string Example(const std::string& stem) {
  const std::string name = stem + ".json";
  return io::SerializeProject(
      ew::ParseProject(io::ReadTextFile(ew_test::SourcePath("/assets/examples/" + name)), name));
}

TEST(ProjectSaveCrash, SigkillDuringSaveLeavesTheOldOrTheNewProject) {
#if defined(__EMSCRIPTEN__)
  GTEST_SKIP() << "fork and SIGKILL are native only";
#else
  const std::string old_text = Example("two_mass");
  const std::string new_text = Example("block_with_hole");
  ASSERT_NE(old_text.size(), new_text.size());
  const fs::path dir = fs::path(testing::TempDir()) / ("ew_save_crash_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "project.json").string();
  io::WriteFileAtomic(target, old_text);

  std::mt19937 rng(20);  // fixed seed: the same kill points on every run
  std::uniform_int_distribution<int> delay_us(0, 12000);
  const int iterations = 200;
  int corrupt = 0, saw_old = 0, saw_new = 0, killed_while_running = 0;
  for (int i = 0; i < iterations; ++i) {
    const pid_t child = fork();
    ASSERT_GE(child, 0) << "fork failed";
    if (child == 0) {
      for (unsigned n = 0;; ++n) {
        try {
          io::WriteFileAtomic(target, n % 2 ? old_text : new_text);  // new first
        } catch (...) {
          _exit(3);
        }
      }
    }
    usleep(static_cast<useconds_t>(delay_us(rng)));
    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    killed_while_running += WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    const std::string on_disk = io::ReadTextFile(target);
    const bool is_old = on_disk == old_text, is_new = on_disk == new_text;
    saw_old += is_old;
    saw_new += is_new;
    bool parses = true;
    try {
      ew::ParseProject(on_disk, "project.json");
    } catch (const std::exception&) {
      parses = false;
    }
    if (!(is_old || is_new) || !parses) {
      ++corrupt;
      ADD_FAILURE() << "iteration " << i << ": " << on_disk.size() << " bytes on disk, neither "
                    << old_text.size() << " (old) nor " << new_text.size() << " (new)";
    }
  }
  int strays = 0;
  for (const auto& e : fs::directory_iterator(dir)) strays += e.path().filename() != "project.json";
  std::cout << "kill-during-save: " << iterations << " iterations (" << killed_while_running
            << " killed by SIGKILL), " << corrupt << " corrupt files; on disk afterwards: old "
            << saw_old << ", new " << saw_new << " times; " << strays
            << " stray temporaries left by killed savers\n";
  EXPECT_EQ(corrupt, 0);
  EXPECT_EQ(killed_while_running, iterations);
  // The kills landed both inside a save (a temporary left behind, the target untouched) and
  // after saves had completed (the new project on disk; the old one again only after two saves,
  // which depends on the machine's speed and is not required).
  EXPECT_GT(strays, 0);
  EXPECT_GT(saw_new, 0);
  fs::remove_all(dir);
#endif
}

TEST(ProjectSaveCrash, AFailedSaveLeavesTheTargetAndNoTemporary) {
  const fs::path dir = fs::path(testing::TempDir()) / "ew_save_fail";
  fs::remove_all(dir);
  fs::create_directories(dir / "project.json");  // a folder where the file should go
  const std::string target = (dir / "project.json").string();
  try {
    io::WriteFileAtomic(target, "{}\n");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path() != fs::path(target);
  EXPECT_EQ(entries, 0) << "the temporary file was left behind";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ew
