// Work off the UI thread, one mechanism for the whole workbench (a study run, the modes of the
// mode-shape viewer). A Job runs a function on a thread of its own: natively a std::thread, in
// the browser a pthread, which Emscripten runs on a web worker of the module's pool (the WASM
// build has shared memory; a build without it runs the work inline). The work sees a JobControl
// (cancel, progress, solver iterations; `Study()` adapts it to the engine's RunControl); the
// frame polls the job's status, progress fraction, stage text and iteration history (the last
// `history_capacity` points, older ones counted as dropped). Polling never blocks.
//
// No thread outlives its job: the destructor requests cancel and joins. Joining an unfinished
// job would block the frame (in the browser: the page) until the work reaches its next
// cancellation point, so a job abandoned while it runs goes to RetiredJobs, which drops it once
// it has stopped; the application's teardown joins what is left.
#pragma once

#include <any>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "study/study.h"

namespace ew::ui {

enum class JobStatus { kRunning, kOk, kError, kCancelled };
const char* ToString(JobStatus s);

/// Solver iterations in plotting order (oldest first), as three columns.
struct IterationSeries {
  std::vector<double> iteration, cost, infeasibility;
  size_t dropped = 0;  // older points that were reported but are no longer kept
  bool empty() const { return iteration.empty(); }
  size_t size() const { return iteration.size(); }
  size_t total() const { return size() + dropped; }  // points reported in all
};

/// The last `capacity` solver iterations of a job; a point beyond them replaces the oldest.
class IterationRing {
 public:
  explicit IterationRing(size_t capacity);
  void Push(double iteration, double cost, double infeasibility);
  size_t size() const { return points_.size(); }
  size_t capacity() const { return capacity_; }
  size_t dropped() const { return dropped_; }
  IterationSeries Series() const;

 private:
  struct Point {
    double iteration, cost, infeasibility;
  };
  size_t capacity_;
  std::vector<Point> points_;  // a ring once full: points_[oldest_] is the oldest
  size_t oldest_ = 0, dropped_ = 0;
};

class Job;

/// What the work of a job sees: whether cancel was requested, and where it reports progress
/// and solver iterations. Callable from any thread the work starts (ParallelFor's workers).
class JobControl {
 public:
  bool Cancelled() const;
  /// `fraction` in [0, 1]; the job's progress never goes back (a lower value keeps the stage).
  void Report(double fraction, const std::string& stage) const;
  void ReportIteration(double iteration, double cost, double infeasibility) const;
  /// The engine's run control of a study (study/study.h) bound to this job.
  RunControl Study() const;

 private:
  friend class Job;
  explicit JobControl(Job& job) : job_(&job) {}
  Job* job_;
};

// At namespace scope: a nested struct with default member initializers cannot be the default
// argument of its enclosing class's constructor (clang, hence the WASM build, refuses it).
struct JobOptions {
  size_t history_capacity = 10000;  // iterations kept for the solver panel
  bool run_inline = false;          // run in the constructor (headless screenshots)
};

class Job {
 public:
  using Options = JobOptions;

  /// Starts `work(JobControl&)`; its return value (if any) is the job's result. An exception
  /// thrown by the work ends the job with status kError and the exception's message.
  template <class F>
  explicit Job(F work, Options options = {}) : Job(options) {
    using R = std::invoke_result_t<F&, JobControl&>;
    Start([work = std::move(work)](JobControl& control) mutable -> std::any {
      if constexpr (std::is_void_v<R>) {
        work(control);
        return {};
      } else {
        return std::any(work(control));
      }
    });
  }
  /// Requests cancel and joins: returns once the work has ended.
  ~Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  /// Requests cooperative cancellation (the work polls JobControl::Cancelled). A job whose work
  /// returns after the request ends as kCancelled, keeping what the work returned.
  void Cancel() { cancel_.store(true); }
  bool CancelRequested() const { return cancel_.load(); }
  bool Done() const { return done_.load(); }
  /// kRunning until Done().
  JobStatus status() const { return status_.load(); }
  /// In [0, 1], never decreasing; 1 once the job ended ok.
  double Progress() const { return progress_.load(); }
  std::string Stage() const;
  /// The message of a kError job, else "".
  std::string Error() const;
  /// A copy of the iteration history (taken under the job's lock).
  IterationSeries History() const;
  /// After Done(): what the work returned (kOk, or kCancelled if it returned), else null.
  template <class T>
  T* Result() {
    return Done() ? std::any_cast<T>(&result_) : nullptr;
  }
  /// Blocks until the work has ended (tests, teardown); at once when Done().
  void Wait();

 private:
  friend class JobControl;
  using Work = std::function<std::any(JobControl&)>;
  explicit Job(Options options);
  void Start(Work work);
  void Run(const Work& work);
  void Finish(JobStatus status, std::any value, std::string error);
  void Report(double fraction, const std::string& stage);
  void ReportIteration(double iteration, double cost, double infeasibility);

  Options options_;
  std::atomic<bool> cancel_{false}, done_{false};
  std::atomic<JobStatus> status_{JobStatus::kRunning};
  std::atomic<double> progress_{0.0};  // written under mutex_, so that it only grows
  mutable std::mutex mutex_;           // guards stage_, history_ and error_
  std::string stage_;
  IterationRing history_;
  std::string error_;
  std::any result_;  // written once, before done_
  std::thread thread_;
};

/// Jobs abandoned while running (the project changed): each is cancelled when added and dropped
/// by Poll once it has stopped, so that abandoning never blocks the frame. JoinAll (and the
/// destructor) waits for the rest.
class RetiredJobs {
 public:
  ~RetiredJobs() { JoinAll(); }
  void Add(std::unique_ptr<Job> job);
  /// Drops the jobs that have ended (each frame).
  void Poll();
  /// Cancels every job, then joins them all.
  void JoinAll();
  size_t size() const { return jobs_.size(); }

 private:
  std::vector<std::unique_ptr<Job>> jobs_;
};

}  // namespace ew::ui
