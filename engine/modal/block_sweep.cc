#include "modal/block_sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include "core/parallel.h"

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
  // Samples on the engine's parallel loop (core/parallel.h): handed out one at a time, so that
  // the costly ones (large holes, nearly equal modes) balance; on_sample runs under its lock.
  std::atomic<bool> stop{false};
  size_t finished = 0;
  core::Control control;
  control.cancelled = [&stop] { return stop.load(); };
  if (options.on_sample)
    control.progress = [&](double, const std::string&) {
      if (!options.on_sample(++finished, n)) stop.store(true);
    };
  core::ParallelFor(
      n, options.threads,
      [&](size_t s) {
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
      },
      control);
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
