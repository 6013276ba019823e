// Where the tests and benchmarks find the repository's files and the headless binary.
//
// The absolute paths are compiled into paths.cc alone (and headless_bin.cc), not into every test
// file as a macro, so that the compiler cache serves the test files of one clone to another.
#pragma once

#include <string>
#include <string_view>

namespace ew_test {

// The source tree's root joined with `relative` ("/assets/examples/two_mass.json").
std::string SourcePath(std::string_view relative);

// The eigenwork-headless binary of this build (headless tests only).
std::string HeadlessBin();

}  // namespace ew_test
