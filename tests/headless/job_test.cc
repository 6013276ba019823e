// The workbench's one job mechanism (ui/job.h): a job's result and status, cooperative cancel,
// a destructor that cancels and joins (no thread outlives its job), monotone progress, the
// bounded iteration history, the error of a throwing work, the engine's study control bound to
// a job, and retired jobs dropped once they stop; in the workbench, a study's job reports its
// progress, and one abandoned by opening another project stops without holding up the frame. No
// test asserts a duration: the work and the test meet at flags (and a job's Wait()).
#include "job.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

#include "renderer.h"
#include "support/paths.h"

namespace ew::ui {
namespace {

// Spins until `done()` (the other side sets a flag); false after 20 s, so that a broken job fails
// the test instead of hanging it.
template <class Pred>
bool WaitFor(Pred done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::yield();
  }
  return true;
}

// Work that runs until cancel is requested, noting that it started and that it saw the request.
struct Cooperative {
  std::atomic<bool> started{false}, saw_cancel{false};
  int operator()(JobControl& control) {
    started.store(true);
    while (!control.Cancelled()) std::this_thread::yield();
    // Long enough that a destructor that did not join would return before the flag is set.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    saw_cancel.store(true);
    return 7;
  }
};

TEST(Job, DeliversTheResultWithStatusOk) {
  Job job([](JobControl&) { return std::string("modes"); });
  job.Wait();
  ASSERT_TRUE(job.Done());
  EXPECT_EQ(job.status(), JobStatus::kOk);
  ASSERT_NE(job.Result<std::string>(), nullptr);
  EXPECT_EQ(*job.Result<std::string>(), "modes");
  EXPECT_EQ(job.Result<int>(), nullptr);  // another type: no result
  EXPECT_EQ(job.Error(), "");
  EXPECT_EQ(job.Progress(), 1.0);
}

TEST(Job, RunsOnAnotherThreadOrInlineWhenAsked) {
  const std::thread::id caller = std::this_thread::get_id();
  Job threaded([&](JobControl&) { return std::this_thread::get_id() != caller; });
  threaded.Wait();
  EXPECT_TRUE(*threaded.Result<bool>());

  Job::Options options;
  options.run_inline = true;
  Job inline_job([&](JobControl&) { return std::this_thread::get_id() == caller; }, options);
  EXPECT_TRUE(inline_job.Done());  // done when constructed
  EXPECT_TRUE(*inline_job.Result<bool>());
}

TEST(Job, StatusIsRunningUntilTheWorkEnds) {
  std::atomic<bool> release{false};
  Job job([&](JobControl&) {
    while (!release.load()) std::this_thread::yield();
  });
  EXPECT_EQ(job.status(), JobStatus::kRunning);
  EXPECT_FALSE(job.Done());
  EXPECT_EQ(job.Result<int>(), nullptr);
  release.store(true);
  job.Wait();
  EXPECT_EQ(job.status(), JobStatus::kOk);
}

TEST(Job, CancelStopsACooperativeJobWithStatusCancelled) {
  Cooperative work;
  Job job([&](JobControl& c) { return work(c); });
  ASSERT_TRUE(WaitFor([&] { return work.started.load(); }));
  EXPECT_FALSE(job.Done());  // it runs until cancelled
  job.Cancel();
  EXPECT_TRUE(job.CancelRequested());
  ASSERT_TRUE(WaitFor([&] { return job.Done(); }));
  EXPECT_TRUE(work.saw_cancel.load());
  EXPECT_EQ(job.status(), JobStatus::kCancelled);
  ASSERT_NE(job.Result<int>(), nullptr);  // what the work returned when it stopped
  EXPECT_EQ(*job.Result<int>(), 7);
}

TEST(Job, DestroyingARunningJobCancelsAndJoins) {
  Cooperative work;
  auto job = std::make_unique<Job>([&](JobControl& c) { return work(c); });
  ASSERT_TRUE(WaitFor([&] { return work.started.load(); }));
  job.reset();
  // The work saw the cancel and finished before the destructor returned.
  EXPECT_TRUE(work.saw_cancel.load());
}

TEST(Job, ProgressNeverGoesBackAndStaysInRange) {
  // The work reports each value, then waits until the test has read the job's progress.
  const std::vector<double> reported = {0.1, 0.5, 0.3, 0.9, 1.7, -1.0};
  const std::vector<double> expected = {0.1, 0.5, 0.5, 0.9, 1.0, 1.0};
  std::mutex mu;
  std::condition_variable cv;
  size_t step_reported = 0, step_read = 0;  // guarded by mu
  Job job([&](JobControl& c) {
    for (size_t k = 0; k < reported.size(); ++k) {
      c.Report(reported[k], "step " + std::to_string(k));
      std::unique_lock<std::mutex> lock(mu);
      step_reported = k + 1;
      cv.notify_all();
      cv.wait(lock, [&] { return step_read == k + 1; });
    }
  });
  for (size_t k = 0; k < reported.size(); ++k) {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait(lock, [&] { return step_reported == k + 1; });
    EXPECT_EQ(job.Progress(), expected[k]) << "after reporting " << reported[k];
    EXPECT_EQ(job.Stage(), "step " + std::to_string(k));
    step_read = k + 1;
    cv.notify_all();
  }
  job.Wait();
  EXPECT_EQ(job.status(), JobStatus::kOk);
}

TEST(Job, HistoryKeepsTheLastPointsAndCountsTheDropped) {
  Job::Options options;
  options.history_capacity = 5;
  Job job(
      [](JobControl& c) {
        for (int it = 0; it < 12; ++it) c.ReportIteration(it, 100.0 - it, 1.0 / (it + 1));
      },
      options);
  job.Wait();
  const IterationSeries h = job.History();
  ASSERT_EQ(h.size(), 5u);
  EXPECT_EQ(h.dropped, 7u);
  EXPECT_EQ(h.total(), 12u);
  for (int k = 0; k < 5; ++k) {  // the oldest dropped: iterations 7..11 remain, in order
    EXPECT_EQ(h.iteration[k], 7 + k);
    EXPECT_EQ(h.cost[k], 100.0 - (7 + k));
    EXPECT_EQ(h.infeasibility[k], 1.0 / (8 + k));
  }
}

TEST(Job, HistoryHoldsTenThousandPointsByDefault) {
  Job job([](JobControl& c) {
    for (int it = 0; it < 10003; ++it) c.ReportIteration(it, it, 0.0);
  });
  job.Wait();
  const IterationSeries h = job.History();
  EXPECT_EQ(h.size(), 10000u);
  EXPECT_EQ(h.dropped, 3u);
  EXPECT_EQ(h.iteration.front(), 3);
  EXPECT_EQ(h.iteration.back(), 10002);
}

TEST(IterationRing, BelowCapacityNothingIsDropped) {
  IterationRing ring(4);
  ring.Push(1, 10, 0.1);
  ring.Push(2, 20, 0.2);
  const IterationSeries s = ring.Series();
  EXPECT_EQ(s.iteration, (std::vector<double>{1, 2}));
  EXPECT_EQ(s.cost, (std::vector<double>{10, 20}));
  EXPECT_EQ(s.dropped, 0u);
  for (int k = 3; k <= 9; ++k) ring.Push(k, 10 * k, 0.1 * k);
  EXPECT_EQ(ring.Series().iteration, (std::vector<double>{6, 7, 8, 9}));
  EXPECT_EQ(ring.dropped(), 5u);
}

TEST(Job, AnExceptionInTheWorkIsStatusErrorWithItsMessage) {
  Job job([](JobControl& c) -> int {
    c.Report(0.4, "assembling");
    throw std::runtime_error("model.block.ny: expected an odd number, got 10");
  });
  job.Wait();
  EXPECT_EQ(job.status(), JobStatus::kError);
  EXPECT_EQ(job.Error(), "model.block.ny: expected an odd number, got 10");
  EXPECT_EQ(job.Result<int>(), nullptr);
  EXPECT_EQ(job.Progress(), 0.4);  // where it stopped
}

TEST(Job, TheStudyControlReportsToTheJobAndSeesItsCancel) {
  std::atomic<bool> reported{false};
  Job job([&](JobControl& c) {
    const RunControl rc = c.Study();
    rc.Report(0.25, "front point 1/4");
    rc.ReportIteration(1, 3.5, 0.01);
    rc.ReportIteration(2, 3.25, 0.001);
    reported.store(true);
    while (!rc.Cancelled()) std::this_thread::yield();
  });
  ASSERT_TRUE(WaitFor([&] { return reported.load(); }));
  EXPECT_EQ(job.Progress(), 0.25);
  EXPECT_EQ(job.Stage(), "front point 1/4");
  EXPECT_EQ(job.History().cost, (std::vector<double>{3.5, 3.25}));
  job.Cancel();
  job.Wait();
  EXPECT_EQ(job.status(), JobStatus::kCancelled);
}

TEST(RetiredJobs, CancelsOnAddDropsEndedJobsAndJoinsTheRest) {
  Cooperative a, b;
  std::atomic<bool> release_b{false};
  RetiredJobs retired;
  {
    auto job_a = std::make_unique<Job>([&](JobControl& c) { return a(c); });
    // b ignores cancel until released: it stays retired while it runs.
    auto job_b = std::make_unique<Job>([&](JobControl&) {
      b.started.store(true);
      while (!release_b.load()) std::this_thread::yield();
      b.saw_cancel.store(true);
    });
    ASSERT_TRUE(WaitFor([&] { return a.started.load() && b.started.load(); }));
    retired.Add(std::move(job_a));
    retired.Add(std::move(job_b));
  }
  ASSERT_TRUE(WaitFor([&] { return a.saw_cancel.load(); }));  // cancelled by Add
  ASSERT_TRUE(WaitFor([&] {
    retired.Poll();
    return retired.size() == 1;  // a ended and was dropped; b still runs
  }));
  release_b.store(true);
  retired.JoinAll();
  EXPECT_EQ(retired.size(), 0u);
  EXPECT_TRUE(b.saw_cancel.load());
}

// The workbench run interactively (studies on their jobs): the block's modal sweep (81 finite-
// element samples) is started from the Project panel, reports its samples, is abandoned when
// another project is opened (the frame goes on: the job is retired, cancelled), and a second run
// is still going when the workbench is torn down (the App's destructor cancels and joins both).
TEST(Job, AStudyOfTheWorkbenchRunsOnAJobAndIsAbandonedAndJoined) {
  const std::string assets = ew_test::SourcePath("/assets");
  std::tuple<std::string, double, std::string> running;
  bool abandoned = false, restarted = false;
  auto click = [](const App& app, ImGuiIO& io, const std::string& item) {
    const auto it = app.automation_items().find(item);
    ASSERT_NE(it, app.automation_items().end()) << item;
    io.MousePos = ImVec2(0.5f * (it->second.first.x + it->second.second.x),
                         0.5f * (it->second.first.y + it->second.second.y));
  };
  headless::DriveWorkbench(
      assets + "/examples/block_with_hole.json", 1400, 900, assets, {{"Bode plot", false}}, 16,
      [&](int f, App& app, ImGuiIO& io) {
        io.MouseDown[0] = f == 3 || f == 11;
        if (f == 2) click(app, io, "Studies>modal_sweep>Run");
        if (f == 5) {
          ASSERT_TRUE(app.HasRunningJobs());
          ASSERT_TRUE(WaitFor([&] {  // the first sample done, on the job's thread
            const auto jobs = app.RunningJobs();
            return !jobs.empty() && std::get<1>(jobs[0]) > 0.0;
          }));
          running = app.RunningJobs().at(0);
          app.OpenProjectFile(assets + "/examples/block_with_hole.json");
          abandoned = !app.HasRunningJobs();
        }
        if (f == 10) click(app, io, "Studies>modal_sweep>Run");
        if (f == 14) restarted = app.HasRunningJobs();
      },
      /*fixed_layout=*/false);
  EXPECT_EQ(std::get<0>(running), "modal_sweep");
  EXPECT_GT(std::get<1>(running), 0.0);
  EXPECT_LT(std::get<1>(running), 1.0);
  EXPECT_NE(std::get<2>(running).find("of 81"), std::string::npos) << std::get<2>(running);
  EXPECT_TRUE(abandoned);
  EXPECT_TRUE(restarted);
}

}  // namespace
}  // namespace ew::ui
