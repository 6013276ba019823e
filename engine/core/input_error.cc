#include "core/input_error.h"

namespace ew {

namespace {
std::string Join(const std::string& path, const std::string& text) {
  return path.empty() ? text : path + ": " + text;
}
}  // namespace

InputError::InputError(std::string path, std::string expected, std::string found)
    : std::runtime_error(Join(path, "expected " + expected + ", got " + found)),
      path_(std::move(path)) {}

InputError::InputError(std::string path, std::string message)
    : std::runtime_error(Join(path, message)), path_(std::move(path)) {}

}  // namespace ew
