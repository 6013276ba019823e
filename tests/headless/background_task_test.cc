// BackgroundTask (ui/background_task.h), what the mode-shape viewer computes on: the value or the
// error of the work arrives when it is done, and dropping a running task does not block the frame.
#include "background_task.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace ew::ui {
namespace {

using Clock = std::chrono::steady_clock;

template <typename T>
bool WaitDone(const BackgroundTask<T>& t) {
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (!t.Done() && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return t.Done();
}

TEST(BackgroundTask, DeliversTheValueWhenDone) {
  BackgroundTask<int> t([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    return 42;
  });
  EXPECT_FALSE(t.Done());  // 30 ms of work: not done right after the start
  ASSERT_TRUE(WaitDone(t));
  ASSERT_TRUE(t.Value().has_value());
  EXPECT_EQ(*t.Value(), 42);
  EXPECT_EQ(t.Error(), "");
}

TEST(BackgroundTask, DeliversTheErrorOfTheWork) {
  BackgroundTask<int> t([]() -> int { throw std::runtime_error("model.block.ny: expected an odd number"); });
  ASSERT_TRUE(WaitDone(t));
  EXPECT_FALSE(t.Value().has_value());
  EXPECT_EQ(t.Error(), "model.block.ny: expected an odd number");
}

TEST(BackgroundTask, DroppingARunningTaskDoesNotWaitForIt) {
  const auto t0 = Clock::now();
  {
    BackgroundTask<int> t([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(400));
      return 1;
    });
  }
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 0.2);
}

}  // namespace
}  // namespace ew::ui
