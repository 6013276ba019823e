// Modal sweep of the block with a hole over Hy (thesis A §6-3, figure 6-3, Tables 6-3/6-6):
// every sample's modes in ascending frequency, the thesis's shape ordering of the lowest modes,
// and the mode switches along the sweep. Samples run in parallel threads.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "modal/modal_analysis.h"
#include "modal/mode_ordering.h"
#include "structure/block_with_hole.h"

namespace ew::modal {

struct BlockSweepOptions {
  structure::BlockWithHoleSpec base;  // Hy_percent is replaced by each sample
  std::vector<double> hy_percent;     // samples, e.g. 5, 6, …, 85
  int keep_modes = 4;   // modes kept per sample and re-ordered by shape (FINDINGS.md: 4)
  int track_modes = 6;  // modes computed for switch detection (> keep_modes, so a mode
                        // entering the kept set from above is seen as a switch)
  size_t reference_sample = 0;  // shapes of this sample are the reference (Hy = 5 %)
  int threads = 2;
  ModalOptions modal;   // num_modes is set to track_modes
  /// Called (from any worker thread, one call at a time) after each finished sample with the
  /// number of finished samples; returning false stops the sweep: samples not yet started are
  /// skipped and the result has status kCancelled.
  std::function<bool(size_t done, size_t total)> on_sample;

  /// Empty if valid, otherwise the option and the violated constraint.
  std::string Validate() const;
};

struct BlockSweepResult {
  ModalStatus status = ModalStatus::kOk;
  std::string message;
  std::vector<double> hy_percent;
  std::vector<double> mass;                 // kg per sample
  std::vector<ModalResult> modes;           // per sample, ascending frequency, track_modes
  /// Per sample: shape_order[s][r] = frequency position of the mode that matches reference
  /// mode r (MAC on the outer-boundary dofs), over the keep_modes lowest modes.
  std::vector<std::vector<int>> shape_order;
  std::vector<ModeSwitch> switches;         // between consecutive samples, over track_modes
  double residual_max = 0.0;
  double seconds = 0.0;
  bool ok() const { return status == ModalStatus::kOk; }
};

/// Throws ew::InputError if a sample's Hy cannot be represented on the grid (before any solve).
BlockSweepResult SweepBlockWithHole(const BlockSweepOptions& options);

}  // namespace ew::modal
