// The settings of a study type, declared once: key, kind, default, range, unit, a one-line doc
// and the thesis reference. The declaration drives
//   * the validation at project load (SettingsSchema::Check: unknown keys in every block, kinds
//     and ranges, with io::JsonReader's path-named messages),
//   * the typed reading in the study (StudySettings: a value or the declared default, so no
//     default is written twice),
//   * the cache key (WithDefaults: the settings as they take effect),
//   * the settings reference of docs/schema.md (Markdown; a test compares it with the file),
//   * the workbench's settings form (ui/views/settings_form.cc), which takes its defaults from
//     here.
// What a schema cannot say (a value larger than another, a parameter of the model) stays in the
// study's own reader, after the schema's checks.
//
//   SettingsSchema s;
//   s.Add("points", SettingKind::kInteger).Range(16, 20000).Default(400)
//       .Doc("base points of the log grid");
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/json_reader.h"

namespace ew::io {
struct Model;
}

namespace ew {

enum class SettingKind {
  kNumber,       // finite number, within [lo, hi] when a range is given
  kPositive,     // finite and > 0
  kNonNegative,  // finite and >= 0
  kInteger,      // integral, within [lo, hi]
  kBoolean,
  kString,
  kChoice,       // one of `choices`
  kNumbers,      // array of finite numbers
  kInterval,     // [lower, upper] with lower < upper
  kChannel,      // an input or output of the model: index from 0 or its name
  kObject,       // a block whose members are the settings "key.member"
  kCustom,       // read and checked by the study itself (documented here)
};

struct Setting {
  std::string key;  // "points", "exchange.w_min"; "<parameter>" stands for a value of the settings
  SettingKind kind = SettingKind::kNumber;
  io::Json default_value;    // null: none (optional without default, or computed: default_text)
  std::string default_text;  // the default in words when it is computed ("from the poles")
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // kChoice; kNumbers: none
  bool outputs = false;              // kChannel: an output (else an input)
  bool required = false;
  std::string type_text;  // kCustom: what the value is; kObject: what a non-object is told it should be
  std::string unit, doc, reference;

  Setting& Default(io::Json v) { default_value = std::move(v); return *this; }
  Setting& DefaultText(std::string t) { default_text = std::move(t); return *this; }
  Setting& Range(double l, double h) { lo = l; hi = h; return *this; }
  Setting& Choices(std::vector<std::string> c) { choices = std::move(c); return *this; }
  Setting& Output() { outputs = true; return *this; }
  Setting& Required() { required = true; return *this; }
  Setting& Type(std::string t) { type_text = std::move(t); return *this; }
  Setting& Unit(std::string u) { unit = std::move(u); return *this; }
  Setting& Doc(std::string d) { doc = std::move(d); return *this; }
  Setting& Ref(std::string r) { reference = std::move(r); return *this; }

  /// The kind in words for documentation and forms ("integer 16 … 20000").
  std::string TypeText() const;
  /// The default in words ("400", "none", or default_text).
  std::string DefaultTextOrValue() const;
};

/// What a check needs beyond the settings: the model (channels) and the values of placeholders.
/// A placeholder "<name>" in a key stands for the string value of the top-level setting `name`
/// (or its default): "bounds.<parameter>" is "bounds.m" when "parameter" is "m".
struct SettingsContext {
  const io::Model* model = nullptr;
  std::vector<std::pair<std::string, std::string>> placeholders;
  std::string Resolve(const std::string& key) const;
};

class SettingsSchema {
 public:
  Setting& Add(std::string key, SettingKind kind);

  const std::vector<Setting>& settings() const { return settings_; }
  bool empty() const { return settings_.empty(); }
  const Setting* Find(const std::string& key) const;  // the declared key (placeholders unresolved)
  /// The members of block `block` ("" for the top level), resolved, in declaration order.
  std::vector<std::string> KeysOf(const std::string& block, const SettingsContext& c = {}) const;

  /// The context of `settings`: the model and the placeholders' values.
  SettingsContext Context(const io::Json& settings, const io::Model* model = nullptr) const;

  /// Throws InputError at the first unknown key (per block), missing required value, or value of
  /// the wrong kind or out of range, in declaration order.
  void Check(const io::JsonReader& settings, const SettingsContext& c) const;
  /// The settings with every declared default filled in (computed defaults stay absent), keys
  /// sorted.
  io::Json WithDefaults(const io::Json& settings) const;
  /// The settings reference: a Markdown table of every setting.
  std::string Markdown() const;

 private:
  std::vector<Setting> settings_;
};

/// A study's settings after SettingsSchema::Check, read by key with the declared defaults.
/// Asking for a key the schema does not declare, or for a value it has no default for and the
/// settings leave out, is a programming error (std::logic_error).
class StudySettings {
 public:
  StudySettings(const SettingsSchema& schema, const io::JsonReader& settings, const io::Model* model);

  bool Has(const std::string& key) const;  // given in the settings
  double Number(const std::string& key) const;
  long Integer(const std::string& key) const;
  bool Boolean(const std::string& key) const;
  std::string String(const std::string& key) const;
  std::vector<double> Numbers(const std::string& key) const;
  std::pair<double, double> Interval(const std::string& key) const;
  long Channel(const std::string& key) const;
  /// The value's reader (path-named) for what the study checks itself; requires Has(key).
  io::JsonReader Reader(const std::string& key) const;
  const io::JsonReader& root() const { return root_; }
  const SettingsContext& context() const { return context_; }

 private:
  io::Json Value(const std::string& key) const;  // given or default
  const Setting& Declared(const std::string& key) const;

  const SettingsSchema* schema_;
  io::JsonReader root_;
  SettingsContext context_;
};

}  // namespace ew
