#include "study/settings_schema.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/project.h"
#include "study/registry.h"

namespace ew {

namespace {

std::vector<std::string> Split(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

std::string Parent(const std::string& key) {
  const size_t dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string Last(const std::string& key) {
  const size_t dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string Quoted(const std::vector<std::string>& xs) {
  std::string list;
  for (const auto& x : xs) list += (list.empty() ? "\"" : ", \"") + x + "\"";
  return list;
}

// The number as the documentation writes it: integers without a fraction, others in %g.
std::string Plain(double x) {
  if (std::isinf(x)) return x > 0 ? "∞" : "−∞";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

// The reader of `key` (resolved) below `root`, or nullopt when it or a block above it is absent.
std::optional<io::JsonReader> Locate(const io::JsonReader& root, const std::string& key) {
  std::optional<io::JsonReader> r = root;
  for (const auto& part : Split(key)) {
    if (!r->IsObject()) return std::nullopt;
    r = r->Optional(part);
    if (!r) return std::nullopt;
  }
  return r;
}

void CheckValue(const Setting& s, const io::JsonReader& r, const SettingsContext& c) {
  switch (s.kind) {
    case SettingKind::kNumber:
      if (std::isinf(s.lo) && std::isinf(s.hi)) r.Number();
      else r.NumberInRange(s.lo, s.hi);
      return;
    case SettingKind::kPositive: r.PositiveNumber(); return;
    case SettingKind::kNonNegative: r.NonNegativeNumber(); return;
    case SettingKind::kInteger: r.IntegerInRange((long long)s.lo, (long long)s.hi); return;
    case SettingKind::kBoolean: r.Boolean(); return;
    case SettingKind::kString: r.String(); return;
    case SettingKind::kChoice: {
      const std::string list = Quoted(s.choices);
      if (!r.value().is_string()) r.Fail("one of " + list);
      for (const auto& x : s.choices)
        if (r.value().get<std::string>() == x) return;
      r.Fail("one of " + list);
    }
    case SettingKind::kNumbers: r.Vector(); return;
    case SettingKind::kInterval: {
      const Eigen::VectorXd v = r.Vector(2);
      if (!(v[1] > v[0])) r.Fail("[lower, upper] with lower < upper");
      return;
    }
    case SettingKind::kChannel:
      if (!c.model) throw std::logic_error("settings schema: channel " + s.key + " checked without a model");
      if (s.outputs) ChannelIndex(r, c.model->outputs(), c.model->output_names, "outputs");
      else ChannelIndex(r, c.model->inputs(), c.model->input_names, "inputs");
      return;
    case SettingKind::kObject:
    case SettingKind::kCustom: return;  // members are settings of their own; custom: the study's
  }
}

}  // namespace

std::string Setting::TypeText() const {
  auto range = [&]() -> std::string {
    if (std::isinf(lo) && std::isinf(hi)) return "";
    return " " + Plain(lo) + " … " + Plain(hi);
  };
  std::string t;
  switch (kind) {
    case SettingKind::kNumber: t = "number" + range(); break;
    case SettingKind::kPositive: t = "positive number"; break;
    case SettingKind::kNonNegative: t = "non-negative number"; break;
    case SettingKind::kInteger: t = "integer" + range(); break;
    case SettingKind::kBoolean: t = "true or false"; break;
    case SettingKind::kString: t = "string"; break;
    case SettingKind::kChoice: t = "one of " + Quoted(choices); break;
    case SettingKind::kNumbers: t = "array of numbers"; break;
    case SettingKind::kInterval: t = "[lower, upper]"; break;
    case SettingKind::kChannel: t = "index (from 0) or name"; break;
    case SettingKind::kObject: t = "object"; break;
    case SettingKind::kCustom: t = type_text.empty() ? "see the meaning" : type_text; break;
  }
  if (!unit.empty()) t += " [" + unit + "]";
  if (required) t += ", required";
  return t;
}

std::string Setting::DefaultTextOrValue() const {
  if (!default_text.empty()) return default_text;
  if (default_value.is_null()) return kind == SettingKind::kObject ? "" : (required ? "—" : "none");
  if (default_value.is_number()) return Plain(default_value.get<double>());
  return default_value.dump();
}

std::string SettingsContext::Resolve(const std::string& key) const {
  std::string out = key;
  for (const auto& [name, value] : placeholders)
    for (size_t at = out.find(name); at != std::string::npos; at = out.find(name, at + value.size()))
      out.replace(at, name.size(), value);
  return out;
}

Setting& SettingsSchema::Add(std::string key, SettingKind kind) {
  Setting s;
  s.key = std::move(key);
  s.kind = kind;
  settings_.push_back(std::move(s));
  return settings_.back();
}

const Setting* SettingsSchema::Find(const std::string& key) const {
  for (const auto& s : settings_)
    if (s.key == key) return &s;
  return nullptr;
}

std::vector<std::string> SettingsSchema::KeysOf(const std::string& block, const SettingsContext& c) const {
  std::vector<std::string> keys;
  for (const auto& s : settings_)
    if (Parent(s.key) == block) keys.push_back(c.Resolve(Last(s.key)));
  return keys;
}

void SettingsSchema::Check(const io::JsonReader& settings, const SettingsContext& c) const {
  settings.RejectUnknownKeys(KeysOf("", c));
  for (const auto& s : settings_) {
    const std::string key = c.Resolve(s.key);
    const std::string parent = Parent(key);
    std::optional<io::JsonReader> block = parent.empty() ? std::optional(settings) : Locate(settings, parent);
    if (!block) continue;  // an absent block: its members take their defaults
    std::optional<io::JsonReader> r = block->Optional(Last(key));
    if (!r) {
      if (!s.required) continue;
      r = block->Required(Last(key));  // throws when missing; a null fails as the wrong kind
      if (s.kind == SettingKind::kCustom) r->Fail(s.type_text);
    }
    if (s.kind == SettingKind::kObject) {
      if (!r->IsObject()) r->Fail(s.type_text.empty() ? "an object" : s.type_text);
      std::vector<std::string> members;
      for (const auto& m : settings_)
        if (Parent(m.key) == s.key) members.push_back(c.Resolve(Last(m.key)));
      r->RejectUnknownKeys(members);
    }
    CheckValue(s, *r, c);
  }
}

SettingsContext SettingsSchema::Context(const io::Json& settings, const io::Model* model) const {
  SettingsContext c;
  c.model = model;
  for (const auto& s : settings_) {
    for (size_t open = s.key.find('<'); open != std::string::npos; open = s.key.find('<', open + 1)) {
      const size_t close = s.key.find('>', open);
      if (close == std::string::npos) break;
      const std::string name = s.key.substr(open + 1, close - open - 1);
      bool known = false;
      for (const auto& [n, v] : c.placeholders) known = known || n == "<" + name + ">";
      if (known) continue;
      std::string value;
      if (settings.is_object() && settings.contains(name) && settings[name].is_string())
        value = settings[name].get<std::string>();
      else if (const Setting* d = Find(name); d && d->default_value.is_string())
        value = d->default_value.get<std::string>();
      c.placeholders.emplace_back("<" + name + ">", value);
    }
  }
  return c;
}

io::Json SettingsSchema::WithDefaults(const io::Json& settings) const {
  const SettingsContext c = Context(settings);
  io::Json out = settings.is_object() ? settings : io::Json::object();
  for (const auto& s : settings_) {
    if (s.default_value.is_null()) continue;
    io::Json* at = &out;
    const std::vector<std::string> parts = Split(c.Resolve(s.key));
    for (size_t i = 0; i + 1 < parts.size() && at; ++i) {
      if (!at->contains(parts[i])) (*at)[parts[i]] = io::Json::object();
      at = (*at)[parts[i]].is_object() ? &(*at)[parts[i]] : nullptr;
    }
    if (at && !at->contains(parts.back())) (*at)[parts.back()] = s.default_value;
  }
  return io::Json::parse(nlohmann::json::parse(out.dump()).dump());  // keys sorted: one text per meaning
}

std::string SettingsSchema::Markdown() const {
  std::string md = "| setting | type | default | meaning |\n| --- | --- | --- | --- |\n";
  for (const auto& s : settings_) {
    std::string meaning = s.doc;
    if (!s.reference.empty()) meaning += meaning.empty() ? s.reference : " (" + s.reference + ")";
    md += "| `" + s.key + "` | " + s.TypeText() + " | " + s.DefaultTextOrValue() + " | " + meaning + " |\n";
  }
  return md;
}

StudySettings::StudySettings(const SettingsSchema& schema, const io::JsonReader& settings,
                             const io::Model* model)
    : schema_(&schema), root_(settings), context_(schema.Context(settings.value(), model)) {
  schema.Check(root_, context_);
}

const Setting& StudySettings::Declared(const std::string& key) const {
  for (const auto& s : schema_->settings())
    if (s.key == key || context_.Resolve(s.key) == key) return s;
  throw std::logic_error("settings schema: \"" + key + "\" is not declared");
}

bool StudySettings::Has(const std::string& key) const {
  Declared(key);
  return Locate(root_, context_.Resolve(key)).has_value();
}

io::Json StudySettings::Value(const std::string& key) const {
  const Setting& s = Declared(key);
  if (auto r = Locate(root_, context_.Resolve(key))) return r->value();
  if (s.default_value.is_null())
    throw std::logic_error("settings schema: \"" + key + "\" has no default and is not given");
  return s.default_value;
}

double StudySettings::Number(const std::string& key) const { return Value(key).get<double>(); }
long StudySettings::Integer(const std::string& key) const { return Value(key).get<long>(); }
bool StudySettings::Boolean(const std::string& key) const { return Value(key).get<bool>(); }
std::string StudySettings::String(const std::string& key) const { return Value(key).get<std::string>(); }

std::vector<double> StudySettings::Numbers(const std::string& key) const {
  return Value(key).get<std::vector<double>>();
}

std::pair<double, double> StudySettings::Interval(const std::string& key) const {
  const io::Json v = Value(key);
  return {v[0].get<double>(), v[1].get<double>()};
}

long StudySettings::Channel(const std::string& key) const {
  const Setting& s = Declared(key);
  if (auto r = Locate(root_, context_.Resolve(key))) {
    const io::Model& m = *context_.model;
    return s.outputs ? ChannelIndex(*r, m.outputs(), m.output_names, "outputs")
                     : ChannelIndex(*r, m.inputs(), m.input_names, "inputs");
  }
  return s.default_value.is_null() ? 0 : s.default_value.get<long>();
}

io::JsonReader StudySettings::Reader(const std::string& key) const {
  Declared(key);
  if (auto r = Locate(root_, context_.Resolve(key))) return *r;
  throw std::logic_error("settings schema: Reader(\"" + key + "\") of a value not given");
}

}  // namespace ew
