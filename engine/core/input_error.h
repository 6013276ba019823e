// Bad input is reported where it entered: a JSON path, what was expected and what was found.
#pragma once

#include <stdexcept>
#include <string>

namespace ew {

/// Thrown for invalid user input (project files, settings, matrix shapes). Numerical outcomes
/// (a solver that did not converge) are never thrown: they are returned as a status.
/// what() reads `model.A[1][2]: expected a finite number, got "abc"`.
class InputError : public std::runtime_error {
 public:
  InputError(std::string path, std::string expected, std::string found);
  /// For errors that are not about one value (for example a parse error at a byte offset).
  InputError(std::string path, std::string message);

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace ew
