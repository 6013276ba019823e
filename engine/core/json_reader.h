// A cursor over a parsed JSON document that knows its own path, so every complaint about the
// input names the place it came from (`studies[0].settings.w_min: expected a positive number,
// got -1`). All readers throw ew::InputError; none returns NaN or a default silently.
#pragma once

#include <Eigen/Dense>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace ew {

using Json = nlohmann::ordered_json;

/// A short description of a JSON value for error messages: its type and, for scalars, its text.
std::string Describe(const Json& value);

class JsonReader {
 public:
  JsonReader(const Json& value, std::string path) : value_(&value), path_(std::move(path)) {}

  const Json& value() const { return *value_; }
  const std::string& path() const { return path_; }

  bool IsObject() const { return value_->is_object(); }
  bool Has(const std::string& key) const;

  /// Member `key` of an object; throws if this is not an object or the key is missing.
  JsonReader Required(const std::string& key) const;
  /// Member `key` if present (and not null).
  std::optional<JsonReader> Optional(const std::string& key) const;
  /// Element i of an array.
  JsonReader At(size_t i) const;
  size_t ArraySize() const;  // throws if not an array

  /// Throws naming the first member that is not in `allowed`.
  void RejectUnknownKeys(std::initializer_list<const char*> allowed) const;
  void RejectUnknownKeys(const std::vector<std::string>& allowed) const;

  double Number() const;            // finite number
  double PositiveNumber() const;    // finite and > 0
  double NonNegativeNumber() const; // finite and >= 0
  double NumberInRange(double lo, double hi) const;  // finite, lo <= x <= hi
  long long Integer() const;        // integral number
  long long IntegerInRange(long long lo, long long hi) const;
  bool Boolean() const;
  std::string String() const;
  std::string OneOf(std::initializer_list<const char*> choices) const;
  /// The same for a list built at run time (a string↔enum table, e.g. model/model_kind.h).
  std::string OneOf(const std::vector<std::string>& choices) const;
  std::vector<std::string> StringArray() const;

  /// A vector of finite numbers, optionally of a required length (-1: any).
  Eigen::VectorXd Vector(long expected_size = -1) const;
  /// A row-major array of rows, all rows the same length; `[]` is a 0x0 matrix. rows/cols = -1:
  /// any. A matrix with zero columns can be written as `[[], []]` (rows of length 0).
  Eigen::MatrixXd Matrix(long rows = -1, long cols = -1) const;

  [[noreturn]] void Fail(const std::string& expected) const;
  [[noreturn]] void FailMessage(const std::string& message) const;

 private:
  const Json* value_;
  std::string path_;
};

/// Parses text as JSON; a syntax error becomes an InputError naming line and column.
Json ParseJsonText(const std::string& text, const std::string& source_name);

/// The readers' names from when they lived in io/ (project files): the studies and the UI write
/// io::Json and io::JsonReader throughout.
namespace io {
using ::ew::Describe;
using ::ew::Json;
using ::ew::JsonReader;
using ::ew::ParseJsonText;
}  // namespace io

}  // namespace ew
