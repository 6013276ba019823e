#include "structure/mesh_budget.h"

#include <cmath>
#include <cstdio>

#include "core/input_error.h"

namespace ew::structure {

double EstimatedModalBytes(int nx, int ny) {
  const double d = 2.0 * nx * ny;
  return d * (12.0 * 5.0 * std::log2(d) + 240.0 + 320.0);
}

void CheckMeshFitsMemory(int nx, int ny, const std::string& path) {
  const double bytes = EstimatedModalBytes(nx, ny);
  if (bytes <= kMeshMemoryLimitBytes) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "a mesh whose modal solve fits in %.0f GiB (the limit), got %d x %d nodes "
                "(%.3g dofs): about %.1f GiB estimated",
                kMeshMemoryLimitBytes / (1024.0 * 1024 * 1024), nx, ny, 2.0 * nx * ny,
                bytes / (1024.0 * 1024 * 1024));
  throw InputError(path, text);
}

}  // namespace ew::structure
