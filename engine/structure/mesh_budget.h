// What a plane-strain block mesh costs before anything is assembled: an estimate of the memory
// of its modal solve, checked against one limit, so that a project asking for more than the
// machine can do (a 2001 × 4001 block) is refused at load with the estimate and the limit instead
// of running out of memory minutes later (issue 20, resource limits).
#pragma once

#include <string>

namespace ew::structure {

/// The limit of a modal solve's memory: 2 GiB, the most a page of the browser build can grow to
/// (Emscripten's default MAXIMUM_MEMORY with ALLOW_MEMORY_GROWTH); the native build keeps the same
/// limit so that a project that loads runs in both.
inline constexpr double kMeshMemoryLimitBytes = 2.0 * 1024 * 1024 * 1024;

/// Estimated peak memory (bytes) of the shift-invert modal solve of an nx × ny node block with
/// d = 2·nx·ny dofs: the factor of K − σM in the grid's nested-dissection order with
/// 5·d·log2(d) stored entries of 12 bytes (value + index; calibrated on the 201 × 401 block, whose
/// factor holds 1.34e7 entries: docs/validation_notes/block_with_hole.md), K and M (240 bytes per
/// dof) and 40 Lanczos vectors (320 bytes per dof). 201 × 401: 0.2 GiB; 2001 × 4001: 30 GiB;
/// the largest block of the §6-2 aspect within the limit is about 541 × 1081.
double EstimatedModalBytes(int nx, int ny);

/// Throws ew::InputError at `path` when EstimatedModalBytes(nx, ny) exceeds
/// kMeshMemoryLimitBytes; the message gives the mesh, the estimate and the limit.
void CheckMeshFitsMemory(int nx, int ny, const std::string& path);

}  // namespace ew::structure
