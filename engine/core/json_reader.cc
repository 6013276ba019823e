#include "core/json_reader.h"

#include <cmath>
#include <sstream>

namespace ew {

std::string Describe(const Json& v) {
  auto shorten = [](std::string s) {
    constexpr size_t kMax = 40;
    if (s.size() > kMax) s = s.substr(0, kMax - 3) + "...";
    return s;
  };
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case Json::value_t::string: return "the string " + shorten(v.dump());
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: {
      double x = v.get<double>();
      if (!std::isfinite(x)) return "a non-finite number";
      return shorten(v.dump());
    }
    case Json::value_t::array: return "an array of " + std::to_string(v.size()) + " elements";
    case Json::value_t::object: return "an object";
    default: return "an unsupported value";
  }
}

bool JsonReader::Has(const std::string& key) const {
  return value_->is_object() && value_->contains(key) && !(*value_)[key].is_null();
}

JsonReader JsonReader::Required(const std::string& key) const {
  if (!value_->is_object()) Fail("an object");
  auto it = value_->find(key);
  std::string child = path_.empty() ? key : path_ + "." + key;
  if (it == value_->end()) throw InputError(child, "a value (required field is missing)", "nothing");
  return JsonReader(*it, child);
}

std::optional<JsonReader> JsonReader::Optional(const std::string& key) const {
  if (!value_->is_object()) Fail("an object");
  auto it = value_->find(key);
  if (it == value_->end() || it->is_null()) return std::nullopt;
  return JsonReader(*it, path_.empty() ? key : path_ + "." + key);
}

size_t JsonReader::ArraySize() const {
  if (!value_->is_array()) Fail("an array");
  return value_->size();
}

JsonReader JsonReader::At(size_t i) const {
  if (!value_->is_array()) Fail("an array");
  if (i >= value_->size()) Fail("at least " + std::to_string(i + 1) + " elements");
  return JsonReader((*value_)[i], path_ + "[" + std::to_string(i) + "]");
}

void JsonReader::RejectUnknownKeys(std::initializer_list<const char*> allowed) const {
  RejectUnknownKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void JsonReader::RejectUnknownKeys(const std::vector<std::string>& allowed) const {
  if (!value_->is_object()) Fail("an object");
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (const auto& a : allowed) known = known || it.key() == a;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      std::string child = path_.empty() ? it.key() : path_ + "." + it.key();
      throw InputError(child, "unknown field (allowed here: " + list + ")");
    }
  }
}

double JsonReader::Number() const {
  if (!value_->is_number()) Fail("a number");
  double x = value_->get<double>();
  if (!std::isfinite(x)) Fail("a finite number");
  return x;
}

double JsonReader::PositiveNumber() const {
  if (!value_->is_number()) Fail("a positive number");
  double x = value_->get<double>();
  if (!std::isfinite(x) || x <= 0) Fail("a positive number");
  return x;
}

double JsonReader::NonNegativeNumber() const {
  if (!value_->is_number()) Fail("a non-negative number");
  double x = value_->get<double>();
  if (!std::isfinite(x) || x < 0) Fail("a non-negative number");
  return x;
}

double JsonReader::NumberInRange(double lo, double hi) const {
  std::ostringstream want;
  want << "a number in [" << lo << ", " << hi << "]";
  if (!value_->is_number()) Fail(want.str());
  double x = value_->get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) Fail(want.str());
  return x;
}

long long JsonReader::Integer() const {
  if (value_->is_number_integer() || value_->is_number_unsigned()) {
    if (value_->is_number_unsigned() && value_->get<unsigned long long>() > (1ull << 62))
      Fail("an integer of reasonable size");
    return value_->get<long long>();
  }
  if (value_->is_number_float()) {
    double x = value_->get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 4e18) return (long long)x;
  }
  Fail("an integer");
}

long long JsonReader::IntegerInRange(long long lo, long long hi) const {
  std::string want = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  bool integral = value_->is_number_integer() || value_->is_number_unsigned() ||
                  (value_->is_number_float() && std::isfinite(value_->get<double>()) &&
                   value_->get<double>() == std::floor(value_->get<double>()));
  if (!integral) Fail(want);
  double x = value_->get<double>();
  if (x < (double)lo || x > (double)hi) Fail(want);
  return (long long)x;
}

bool JsonReader::Boolean() const {
  if (!value_->is_boolean()) Fail("true or false");
  return value_->get<bool>();
}

std::string JsonReader::String() const {
  if (!value_->is_string()) Fail("a string");
  return value_->get<std::string>();
}

std::string JsonReader::OneOf(std::initializer_list<const char*> choices) const {
  return OneOf(std::vector<std::string>(choices.begin(), choices.end()));
}

std::string JsonReader::OneOf(const std::vector<std::string>& choices) const {
  std::string list;
  for (const std::string& c : choices) list += std::string(list.empty() ? "" : ", ") + "\"" + c + "\"";
  if (!value_->is_string()) Fail("one of " + list);
  std::string s = value_->get<std::string>();
  for (const std::string& c : choices)
    if (s == c) return s;
  Fail("one of " + list);
}

std::vector<std::string> JsonReader::StringArray() const {
  size_t n = ArraySize();
  std::vector<std::string> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back(At(i).String());
  return out;
}

Eigen::VectorXd JsonReader::Vector(long expected_size) const {
  size_t n = ArraySize();
  if (expected_size >= 0 && (long)n != expected_size)
    throw InputError(path_, "an array of " + std::to_string(expected_size) + " numbers",
                     "an array of " + std::to_string(n) + " elements");
  Eigen::VectorXd v(n);
  for (size_t i = 0; i < n; ++i) v[i] = At(i).Number();
  return v;
}

Eigen::MatrixXd JsonReader::Matrix(long rows, long cols) const {
  auto shape = [](long r, long c) {
    return (r < 0 ? std::string("any number of") : std::to_string(r)) + " rows of " +
           (c < 0 ? std::string("equal length") : std::to_string(c) + " numbers");
  };
  if (!value_->is_array()) Fail("a matrix (an array of rows)");
  long n_rows = (long)value_->size();
  if (rows >= 0 && n_rows != rows)
    throw InputError(path_, "a matrix with " + shape(rows, cols),
                     "a matrix with " + std::to_string(n_rows) + " rows");
  long n_cols = -1;
  for (long i = 0; i < n_rows; ++i) {
    JsonReader row = At(i);
    if (!row.value().is_array()) row.Fail("a row (an array of numbers)");
    long len = (long)row.value().size();
    if (n_cols < 0) n_cols = len;
    if (len != n_cols)
      throw InputError(row.path(), "a row of " + std::to_string(n_cols) + " numbers like row 0",
                       "a row of " + std::to_string(len) + " elements");
  }
  if (n_cols < 0) n_cols = 0;
  if (cols >= 0 && n_rows > 0 && n_cols != cols)
    throw InputError(path_, "a matrix with " + shape(rows, cols),
                     "rows of " + std::to_string(n_cols) + " numbers");
  if (cols >= 0 && n_rows == 0) n_cols = cols;
  Eigen::MatrixXd m(n_rows, n_cols);
  for (long i = 0; i < n_rows; ++i) {
    JsonReader row = At(i);
    for (long j = 0; j < n_cols; ++j) m(i, j) = row.At(j).Number();
  }
  return m;
}

void JsonReader::Fail(const std::string& expected) const {
  throw InputError(path_, expected, Describe(*value_));
}

void JsonReader::FailMessage(const std::string& message) const {
  throw InputError(path_, message);
}

Json ParseJsonText(const std::string& text, const std::string& source_name) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // Locate the byte offset as line:column for a readable message.
    size_t line = 1, col = 1;
    for (size_t i = 0; i < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    std::string what = e.what();
    auto pos = what.find("syntax error");
    if (pos == std::string::npos) pos = what.find("parse error");
    std::string detail = pos == std::string::npos ? what : what.substr(pos);
    throw InputError(source_name, "malformed JSON at line " + std::to_string(line) + ", column " +
                                      std::to_string(col) + " (" + detail + ")");
  } catch (const Json::out_of_range& e) {
    // nlohmann reports 1e999 and the like as out_of_range, without a position.
    std::string what = e.what();
    auto pos = what.find("number overflow");
    throw InputError(source_name, "a number is out of the range of double precision (" +
                                      (pos == std::string::npos ? what : what.substr(pos)) + ")");
  } catch (const Json::exception& e) {
    throw InputError(source_name, std::string("unreadable JSON (") + e.what() + ")");
  }
}

}  // namespace ew
