// A computation off the UI thread whose result the frame picks up when it is ready: a
// std::thread natively and in a browser build with pthreads; inline (at construction) in a
// single-threaded browser build. The work must own what it reads (capture copies): a task that
// is dropped while running is detached and finishes on its own.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>

namespace ew::ui {

template <typename T>
class BackgroundTask {
 public:
  explicit BackgroundTask(std::function<T()> work) : state_(std::make_shared<State>()) {
    auto run = [state = state_, work = std::move(work)] {
      try {
        state->value = work();
      } catch (const std::exception& e) {
        state->error = e.what();
      } catch (...) {
        state->error = "unknown error";
      }
      state->done.store(true);
    };
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    run();
#else
    thread_ = std::thread(std::move(run));
#endif
  }
  ~BackgroundTask() {
    if (!thread_.joinable()) return;
    if (state_->done.load())
      thread_.join();
    else
      thread_.detach();  // the state is shared with the thread, which owns its inputs
  }
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  bool Done() const { return state_->done.load(); }
  /// After Done(): the value, or nothing and Error() says why.
  std::optional<T>& Value() { return state_->value; }
  const std::string& Error() const { return state_->error; }

 private:
  struct State {
    std::atomic<bool> done{false};
    std::optional<T> value;
    std::string error;
  };
  std::shared_ptr<State> state_;
  std::thread thread_;
};

}  // namespace ew::ui
