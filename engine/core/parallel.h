// The engine's one parallel loop: independent evaluations (structural samples of a PDSS fit or a
// modal sweep, validation models, Pareto points) spread over a few threads, with progress and
// cooperative cancellation. Every domain uses it (no thread pools of their own). The WASM build
// has pthreads (shared memory); without them everything runs on the calling thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace ew::core {

/// Progress and cancel hooks of a long computation (a study adapts its RunControl). Both may be
/// empty. `progress` is called under a lock, possibly from a worker thread.
struct Control {
  std::function<bool()> cancelled;
  std::function<void(double fraction, const std::string& what)> progress;
  bool Cancelled() const { return cancelled && cancelled(); }
};

/// Runs body(i) for i in [0, n) on up to `threads` threads (the calling thread is one of them).
/// Items are handed out one at a time, so uneven costs balance. Stops handing out items once
/// control.Cancelled(); returns false then. Reports progress as `what` with the fraction done,
/// mapped into [from, to]. An exception thrown by body stops the loop and is rethrown here.
/// In WASM, at most EW_WASM_THREAD_POOL threads in all (the workers started with the module;
/// one more would wait for the main thread's event loop, which a joining main thread never
/// reaches: seen as a hang of 16 threads under node).
inline bool ParallelFor(size_t n, int threads, const std::function<void(size_t)>& body,
                        const Control& control = {}, const std::string& what = "",
                        double from = 0.0, double to = 1.0) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  threads = 1;
#elif defined(__EMSCRIPTEN_PTHREADS__) && defined(EW_WASM_THREAD_POOL)
  threads = std::min(threads, EW_WASM_THREAD_POOL);
#endif
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex mu;
  size_t reported = 0;  // guarded by mu
  auto work = [&] {
    for (;;) {
      if (stop.load() || control.Cancelled()) {
        stop.store(true);
        return;
      }
      const size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        stop.store(true);
        return;
      }
      done.fetch_add(1);
      if (control.progress) {
        std::lock_guard<std::mutex> lock(mu);
        // Counted under the lock, so that reports arrive in order (a count taken before the lock
        // let a thread report 2/10 after another had reported 10/10).
        const size_t d = ++reported;
        control.progress(from + (to - from) * double(d) / double(n),
                         what + " " + std::to_string(d) + "/" + std::to_string(n));
      }
    }
  };
  const size_t t =
      std::max<size_t>(1, std::min<size_t>(static_cast<size_t>(std::max(threads, 1)), n));
  std::vector<std::thread> pool;
  for (size_t k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  return done.load() == n;
}

}  // namespace ew::core
