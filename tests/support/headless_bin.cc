#include "support/paths.h"

namespace ew_test {

std::string HeadlessBin() { return EW_HEADLESS_BIN; }

}  // namespace ew_test
