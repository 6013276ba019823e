// The Hy sweep of the block with a hole on a coarse mesh (the 101 × 201 switches are checked in
// modal_analysis_test.cc on the pairs around them; full sweeps: bench/modal_block_timing).
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "modal/block_sweep.h"

namespace ew::modal {
namespace {

TEST(BlockSweep, CoarseSweepIsConsistent) {
  BlockSweepOptions o;
  o.base.nx = 21;
  o.base.ny = 41;  // 40 elements in y: Hy in steps of 5 %
  for (double h = 5; h <= 85; h += 5) o.hy_percent.push_back(h);
  BlockSweepResult r = SweepBlockWithHole(o);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.modes.size(), 17u);
  EXPECT_LT(r.residual_max, 1e-10);
  EXPECT_EQ(r.shape_order[0], (std::vector<int>{0, 1, 2, 3}));  // the reference itself
  for (size_t s = 0; s < r.hy_percent.size(); ++s) {
    EXPECT_NEAR(r.mass[s], 756.0 * (1 - 0.5 * r.hy_percent[s] / 100), 1e-9);
    EXPECT_EQ(r.modes[s].rigid_body_modes, 1);
    EXPECT_EQ(r.shape_order[s][0], 0);  // the rigid-body mode never moves
  }
  // Wherever the shape ordering of the kept modes changes, a switch among them is reported.
  for (size_t s = 0; s + 1 < r.hy_percent.size(); ++s) {
    if (r.shape_order[s] == r.shape_order[s + 1]) continue;
    bool found = false;
    for (const auto& sw : r.switches) found = found || (sw.sample == int(s) && sw.mode_a < 4);
    EXPECT_TRUE(found) << "Hy " << r.hy_percent[s] << " -> " << r.hy_percent[s + 1];
  }
}

TEST(BlockSweep, RejectsUnrepresentableSamplesBeforeSolving) {
  BlockSweepOptions o;
  o.base.nx = 21;
  o.base.ny = 41;
  o.hy_percent = {5, 7.5};
  EXPECT_THROW(SweepBlockWithHole(o), InputError);
  o.hy_percent.clear();
  EXPECT_EQ(SweepBlockWithHole(o).status, ModalStatus::kInvalidOptions);
}

}  // namespace
}  // namespace ew::modal

// The sweep reports every finished sample and stops when asked: samples not yet started are
// skipped and the result says so (the studies' Cancel button relies on this).
TEST(BlockSweep, ReportsProgressAndStopsWhenAsked) {
  ew::modal::BlockSweepOptions o;
  o.base.nx = 21;
  o.base.ny = 41;
  for (double h = 5; h <= 85; h += 5) o.hy_percent.push_back(h);  // 17 samples
  o.threads = 2;
  std::vector<size_t> reported;
  o.on_sample = [&](size_t done, size_t total) {
    EXPECT_EQ(total, 17u);
    reported.push_back(done);
    return done < 3;
  };
  ew::modal::BlockSweepResult r = ew::modal::SweepBlockWithHole(o);
  EXPECT_EQ(r.status, ew::modal::ModalStatus::kCancelled);
  ASSERT_GE(reported.size(), 3u);
  EXPECT_LE(reported.size(), 4u);  // the other thread may finish the sample it had started
  for (size_t i = 0; i < reported.size(); ++i) EXPECT_EQ(reported[i], i + 1);
  EXPECT_NE(r.message.find("cancelled after"), std::string::npos) << r.message;

  // Without a stop request every sample is reported once, in order of completion.
  reported.clear();
  o.on_sample = [&](size_t done, size_t) { reported.push_back(done); return true; };
  r = ew::modal::SweepBlockWithHole(o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(reported.size(), 17u);
  EXPECT_EQ(reported.back(), 17u);
}
