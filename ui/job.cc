#include "job.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <system_error>

namespace ew::ui {

const char* ToString(JobStatus s) {
  switch (s) {
    case JobStatus::kRunning: return "running";
    case JobStatus::kOk: return "ok";
    case JobStatus::kError: return "error";
    case JobStatus::kCancelled: return "cancelled";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// IterationRing

IterationRing::IterationRing(size_t capacity) : capacity_(std::max<size_t>(capacity, 1)) {}

void IterationRing::Push(double iteration, double cost, double infeasibility) {
  const Point p{iteration, cost, infeasibility};
  if (points_.size() < capacity_) {
    points_.push_back(p);
    return;
  }
  points_[oldest_] = p;
  oldest_ = (oldest_ + 1) % capacity_;
  ++dropped_;
}

IterationSeries IterationRing::Series() const {
  IterationSeries s;
  s.dropped = dropped_;
  s.iteration.reserve(points_.size());
  s.cost.reserve(points_.size());
  s.infeasibility.reserve(points_.size());
  for (size_t k = 0; k < points_.size(); ++k) {
    const Point& p = points_[(oldest_ + k) % points_.size()];
    s.iteration.push_back(p.iteration);
    s.cost.push_back(p.cost);
    s.infeasibility.push_back(p.infeasibility);
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// JobControl

bool JobControl::Cancelled() const { return job_->cancel_.load(); }

void JobControl::Report(double fraction, const std::string& stage) const { job_->Report(fraction, stage); }

void JobControl::ReportIteration(double iteration, double cost, double infeasibility) const {
  job_->ReportIteration(iteration, cost, infeasibility);
}

RunControl JobControl::Study() const {
  Job* job = job_;
  RunControl c;
  c.progress = [job](double f, const std::string& what) { job->Report(f, what); };
  c.iteration = [job](int it, double cost, double infeas) { job->ReportIteration(it, cost, infeas); };
  c.cancel = &job->cancel_;
  return c;
}

// ---------------------------------------------------------------------------------------------
// Job

Job::Job(Options options) : options_(options), history_(options.history_capacity) {}

Job::~Job() {
  Cancel();
  Wait();
}

void Job::Start(Work work) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  const bool run_inline = true;  // no threads without shared memory: the work runs in the frame
#else
  const bool run_inline = options_.run_inline;
#endif
  if (run_inline) {
    Run(work);
    return;
  }
  try {
    thread_ = std::thread([this, work = std::move(work)] { Run(work); });
  } catch (const std::system_error& e) {
    Finish(JobStatus::kError, {}, std::string("could not start a thread: ") + e.what());
  }
}

void Job::Run(const Work& work) {
  JobControl control(*this);
  try {
    std::any value = work(control);
    Finish(cancel_.load() ? JobStatus::kCancelled : JobStatus::kOk, std::move(value), "");
  } catch (const std::exception& e) {
    Finish(JobStatus::kError, {}, e.what());
  } catch (...) {
    Finish(JobStatus::kError, {}, "unknown error");
  }
}

void Job::Finish(JobStatus status, std::any value, std::string error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(value);
    error_ = std::move(error);
    if (status == JobStatus::kOk) progress_.store(1.0);
  }
  status_.store(status);
  done_.store(true);  // last: a reader that sees it sees the result
}

void Job::Wait() {
  if (thread_.joinable()) thread_.join();
}

void Job::Report(double fraction, const std::string& stage) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::isfinite(fraction)) progress_.store(std::max(progress_.load(), std::clamp(fraction, 0.0, 1.0)));
  stage_ = stage;
}

void Job::ReportIteration(double iteration, double cost, double infeasibility) {
  std::lock_guard<std::mutex> lock(mutex_);
  history_.Push(iteration, cost, infeasibility);
}

std::string Job::Stage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

std::string Job::Error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

IterationSeries Job::History() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_.Series();
}

// ---------------------------------------------------------------------------------------------
// RetiredJobs

void RetiredJobs::Add(std::unique_ptr<Job> job) {
  if (!job) return;
  job->Cancel();
  jobs_.push_back(std::move(job));
}

void RetiredJobs::Poll() {
  std::erase_if(jobs_, [](const std::unique_ptr<Job>& j) { return j->Done(); });
}

void RetiredJobs::JoinAll() {
  for (auto& j : jobs_) j->Cancel();  // all of them first, so that they stop together
  jobs_.clear();                      // each destructor joins
}

}  // namespace ew::ui
