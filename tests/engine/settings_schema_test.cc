// The declarative settings of study types (engine/study/settings_schema.h): what the schema checks
// and fills in, and the generated settings reference of docs/schema.md.
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/project.h"
#include "study/settings_reference.h"
#include "study/settings_schema.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

SettingsSchema Example() {
  SettingsSchema s;
  s.Add("parameter", SettingKind::kString).Default("m");
  s.Add("points", SettingKind::kInteger).Range(16, 20000).Default(400).Doc("grid points");
  s.Add("method", SettingKind::kChoice).Choices({"nested", "integrated"}).Default("nested");
  s.Add("bounds", SettingKind::kObject);
  s.Add("bounds.<parameter>", SettingKind::kInterval).Default(io::Json::array({0.35, 1.4}));
  s.Add("bounds.Kp", SettingKind::kInterval).Default(io::Json::array({1e-2, 1e4}));
  s.Add("grid", SettingKind::kObject).Type("an object {from, to}");
  s.Add("grid.from", SettingKind::kNonNegative).Required();
  s.Add("grid.to", SettingKind::kPositive).Unit("rad/s");
  return s;
}

// The message of the InputError that checking `text` throws ("" when it passes).
std::string CheckMessage(const SettingsSchema& schema, const std::string& text) {
  const io::Json j = io::Json::parse(text);
  try {
    const io::JsonReader r(j, "settings");
    schema.Check(r, schema.Context(j));
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(SettingsSchema, ChecksKindsRangesAndKeysWithPathNamedMessages) {
  const SettingsSchema s = Example();
  EXPECT_EQ(CheckMessage(s, R"({})"), "");
  EXPECT_EQ(CheckMessage(s, R"({"points": 16, "method": "integrated", "bounds": {"m": [1, 2]}})"), "");
  EXPECT_EQ(CheckMessage(s, R"({"points": 3})"), "settings.points: expected an integer in [16, 20000], got 3");
  EXPECT_EQ(CheckMessage(s, R"({"points": 20.5})"), "settings.points: expected an integer in [16, 20000], got 20.5");
  EXPECT_EQ(CheckMessage(s, R"({"method": "golden"})"),
            "settings.method: expected one of \"nested\", \"integrated\", got the string \"golden\"");
  EXPECT_EQ(CheckMessage(s, R"({"colour": 1})"),
            "settings.colour: unknown field (allowed here: parameter, points, method, bounds, grid)");
  // The placeholder takes the parameter's value, written or default.
  EXPECT_EQ(CheckMessage(s, R"({"bounds": {"k": [1, 2]}})"),
            "settings.bounds.k: unknown field (allowed here: m, Kp)");
  EXPECT_EQ(CheckMessage(s, R"({"parameter": "k", "bounds": {"k": [1, 2]}})"), "");
  EXPECT_EQ(CheckMessage(s, R"({"bounds": {"Kp": [2, 1]}})"),
            "settings.bounds.Kp: expected [lower, upper] with lower < upper, got an array of 2 elements");
  // A block's own message for a non-object, and its required member only when it is given.
  EXPECT_EQ(CheckMessage(s, R"({"grid": 3})"), "settings.grid: expected an object {from, to}, got 3");
  EXPECT_EQ(CheckMessage(s, R"({"grid": {"to": 2}})"),
            "settings.grid.from: expected a value (required field is missing), got nothing");
  EXPECT_EQ(CheckMessage(s, R"({"grid": {"from": null}})"),
            "settings.grid.from: expected a non-negative number, got null");
  EXPECT_EQ(CheckMessage(s, R"({"grid": {"from": -1}})"),
            "settings.grid.from: expected a non-negative number, got -1");
}

TEST(SettingsSchema, ReadsValuesOrTheirDeclaredDefaults) {
  const SettingsSchema schema = Example();
  const io::Json j = io::Json::parse(R"({"parameter": "k", "bounds": {"k": [1, 2]}, "grid": {"from": 0}})");
  const StudySettings in(schema, io::JsonReader(j, "settings"), nullptr);
  EXPECT_EQ(in.Integer("points"), 400);
  EXPECT_FALSE(in.Has("points"));
  EXPECT_EQ(in.String("method"), "nested");
  EXPECT_EQ(in.Interval("bounds.<parameter>"), std::make_pair(1.0, 2.0));
  EXPECT_EQ(in.Interval("bounds.k"), std::make_pair(1.0, 2.0));
  EXPECT_EQ(in.Interval("bounds.Kp"), std::make_pair(1e-2, 1e4));
  EXPECT_TRUE(in.Has("grid.from"));
  EXPECT_THROW(in.Number("grid.to"), std::logic_error);  // no default, not given
  EXPECT_THROW(in.Number("colour"), std::logic_error);   // not declared
  EXPECT_EQ(in.Reader("grid.from").path(), "settings.grid.from");
}

TEST(SettingsSchema, FillsDefaultsForTheCacheKey) {
  const SettingsSchema s = Example();
  const io::Json filled = s.WithDefaults(io::Json::parse(R"({"parameter": "k", "points": 20})"));
  EXPECT_EQ(filled.dump(),
            R"({"bounds":{"Kp":[0.01,10000.0],"k":[0.35,1.4]},"method":"nested","parameter":"k","points":20})");
  // A required member is not made up, nor a block without defaults.
  EXPECT_FALSE(filled.contains("grid"));
  // Written and default-filled settings of the same meaning give one key.
  EXPECT_EQ(s.WithDefaults(io::Json::parse(R"({"method": "nested"})")), s.WithDefaults(io::Json::object()));
}

TEST(SettingsSchema, DocumentsEverySetting) {
  const std::string md = Example().Markdown();
  EXPECT_NE(md.find("| `points` | integer 16 … 20000 | 400 | grid points |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `grid.to` | positive number [rad/s] | none |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `grid.from` | non-negative number, required | — |"), std::string::npos) << md;
}

TEST(SettingsSchema, EveryStudyTypesDefaultsPassItsOwnChecks) {
  for (const StudyType& t : StudyTypes()) {
    for (const Setting& s : t.settings.settings()) {
      if (s.default_value.is_null() || s.kind == SettingKind::kCustom || s.kind == SettingKind::kChannel) continue;
      SettingsSchema one;
      Setting copy = s;
      copy.key = "x";
      one.Add("x", copy.kind) = copy;
      const io::Json j = {{"x", s.default_value}};
      EXPECT_NO_THROW(one.Check(io::JsonReader(j, "settings"), one.Context(j))) << t.type << "." << s.key;
    }
    EXPECT_EQ(t.settings_keys.size() >= t.settings.KeysOf("").size(), true) << t.type;
  }
}

TEST(SettingsReference, DocsSchemaMdIsUpToDate) {
  const std::string path = ew_test::SourcePath("/docs/schema.md");
  const std::string doc = io::ReadTextFile(path);
  SettingsReferenceUpdate u = UpdateSettingsReference(doc);
  // The test binary's own fixture type (study_registry_test.cc) is not an engine type.
  std::erase(u.missing, "static_gain");
  EXPECT_TRUE(u.missing.empty()) << "study types without a settings block in docs/schema.md: " << u.missing.front();
  EXPECT_TRUE(u.unknown.empty()) << "blocks of unknown study types in docs/schema.md: " << u.unknown.front();
  EXPECT_TRUE(u.text == doc) << "docs/schema.md's settings reference is out of date: run `make docs`";
}

}  // namespace
}  // namespace ew
