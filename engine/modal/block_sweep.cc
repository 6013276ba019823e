#include "modal/block_sweep.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <chrono>
#include <thread>

namespace ew::modal {

std::string BlockSweepOptions::Validate() const {
  if (hy_percent.empty()) return "hy_percent: expected at least one sample";
  if (keep_modes < 1) return "keep_modes: expected at least 1";
  if (track_modes < keep_modes) return "track_modes: expected at least keep_modes";
  if (reference_sample >= hy_percent.size())
    return "reference_sample: expected an index below the number of samples";
  if (threads < 1) return "threads: expected at least 1";
  return {};
}

BlockSweepResult SweepBlockWithHole(const BlockSweepOptions& options) {
  BlockSweepResult out;
  if (auto msg = options.Validate(); !msg.empty()) {
    out.status = ModalStatus::kInvalidOptions;
    out.message = msg;
    return out;
  }
  const size_t n = options.hy_percent.size();
  for (size_t s = 0; s < n; ++s) {  // reject bad samples before spending time on solves
    structure::BlockWithHoleSpec spec = options.base;
    spec.Hy_percent = options.hy_percent[s];
    spec.Validate("hy_percent[" + std::to_string(s) + "]");
  }
  const auto t0 = std::chrono::steady_clock::now();
  out.hy_percent = options.hy_percent;
  out.mass.assign(n, 0.0);
  out.modes.assign(n, {});
  std::vector<Eigen::MatrixXd> shapes(n);
  ModalOptions modal = options.modal;
  modal.num_modes = options.track_modes;
  modal.ordering.clear();  // per sample: the grid changes with Hy
  std::atomic<bool> stop{false};
  std::mutex report_mutex;
  size_t finished = 0;
  auto work = [&](size_t first, size_t stride) {
    for (size_t s = first; s < n && !stop.load(); s += stride) {
      structure::BlockWithHoleSpec spec = options.base;
      spec.Hy_percent = options.hy_percent[s];
      structure::BlockWithHoleModel m = structure::BuildBlockWithHole(spec);
      out.mass[s] = m.fe.mass;
      ModalOptions sample = modal;
      if (sample.ordering.empty()) sample.ordering = m.NestedDissectionOrdering();
      out.modes[s] = ComputeModes(m.fe.K, m.fe.M, sample);
      // The outer-boundary dofs are numbered alike for every Hy (the hole is interior), so the
      // restricted shapes of different samples are comparable entry by entry.
      if (out.modes[s].ok()) shapes[s] = RestrictToDofs(out.modes[s].modes, m.outer_boundary_dofs);
      if (options.on_sample) {
        std::lock_guard<std::mutex> lock(report_mutex);
        if (!options.on_sample(++finished, n)) stop.store(true);
      }
    }
  };
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  const size_t threads = 1;  // no std::thread without pthreads; the browser uses workers instead
#else
  const size_t threads = std::min<size_t>(static_cast<size_t>(options.threads), n);
#endif
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  work(0, threads);
  for (auto& t : pool) t.join();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stop.load()) {
    out.status = ModalStatus::kCancelled;
    out.message = "cancelled after " + std::to_string(finished) + " of " + std::to_string(n) +
                  " samples";
    return out;
  }
  for (size_t s = 0; s < n; ++s)
    if (!out.modes[s].ok()) {
      out.status = out.modes[s].status;
      out.message = "Hy = " + std::to_string(options.hy_percent[s]) + " %: " +
                    out.modes[s].message;
      return out;
    }
  const Eigen::MatrixXd reference = shapes[options.reference_sample].leftCols(options.keep_modes);
  for (size_t s = 0; s < n; ++s) {
    out.residual_max = std::max(out.residual_max, out.modes[s].residual_max);
    out.shape_order.push_back(OrderByShape(shapes[s].leftCols(options.keep_modes), reference));
  }
  out.switches = DetectModeSwitches(shapes);
  return out;
}

}  // namespace ew::modal
