#include "support/paths.h"

namespace ew_test {

std::string SourcePath(std::string_view relative) {
  std::string path = EW_SOURCE_DIR;
  path += relative;
  return path;
}

}  // namespace ew_test
