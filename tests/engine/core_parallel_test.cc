// The engine's one parallel loop (engine/core/parallel.h), used by the PDSS sampling and
// validation, the modal sweep and the Pareto front.
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace ew::core {
namespace {

TEST(ParallelFor, RunsEveryItemOnceWhateverTheThreadCount) {
  for (int threads : {1, 2, 3, 16}) {
    for (size_t n : {size_t{0}, size_t{1}, size_t{7}, size_t{100}}) {
      std::vector<std::atomic<int>> hits(n);
      EXPECT_TRUE(ParallelFor(n, threads, [&](size_t i) { hits[i].fetch_add(1); }));
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << "item " << i << ", " << threads << " threads";
    }
  }
}

TEST(ParallelFor, ReportsProgressUpToTheEndOfItsRange) {
  std::vector<double> fractions;
  std::string last;
  Control control;
  control.progress = [&](double f, const std::string& what) {  // under the loop's lock
    fractions.push_back(f);
    last = what;
  };
  ASSERT_TRUE(ParallelFor(10, 2, [](size_t) {}, control, "sample", 0.2, 0.6));
  ASSERT_EQ(fractions.size(), 10u);
  for (size_t k = 1; k < fractions.size(); ++k) EXPECT_GE(fractions[k], fractions[k - 1]);
  EXPECT_NEAR(fractions.back(), 0.6, 1e-15);
  EXPECT_EQ(last, "sample 10/10");
}

TEST(ParallelFor, StopsHandingOutItemsOnceCancelled) {
  std::atomic<int> started{0};
  Control control;
  control.cancelled = [&] { return started.load() >= 3; };
  EXPECT_FALSE(ParallelFor(1000, 2, [&](size_t) { started.fetch_add(1); }, control));
  EXPECT_GE(started.load(), 3);
  EXPECT_LE(started.load(), 4);  // each thread may have taken one more before it looked
}

TEST(ParallelFor, RethrowsTheFirstExceptionOfABody) {
  try {
    ParallelFor(50, 2, [](size_t i) {
      if (i == 5) throw std::runtime_error("sample 5 failed");
    });
    FAIL() << "the exception of item 5 must reach the caller";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "sample 5 failed");
  }
  // A thread whose item throws takes no further item: when every item throws, each of the two
  // threads runs exactly one (which items the others ran before a throw depends on timing).
  std::atomic<int> ran{0};
  EXPECT_THROW(ParallelFor(50, 2,
                           [&](size_t) {
                             ran.fetch_add(1);
                             throw std::runtime_error("every sample fails");
                           }),
               std::runtime_error);
  EXPECT_GE(ran.load(), 1);
  EXPECT_LE(ran.load(), 2);
}

}  // namespace
}  // namespace ew::core
