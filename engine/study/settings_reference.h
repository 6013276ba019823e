// The settings reference of docs/schema.md, generated from the study types' schemas: every
// study type with settings has a block there between
//   <!-- settings:TYPE (generated from the engine's schema by `make docs`; do not edit) -->
//   <!-- /settings:TYPE -->
// that holds SettingsSchema::Markdown(). tests/engine/settings_schema_test.cc fails when the file
// is out of date; `make docs` rewrites the blocks.
#pragma once

#include <string>
#include <vector>

namespace ew {

struct SettingsReferenceUpdate {
  std::string text;                  // the document with every block regenerated
  std::vector<std::string> missing;  // study types with settings but no block in the document
  std::vector<std::string> unknown;  // blocks of study types that are not registered
};

SettingsReferenceUpdate UpdateSettingsReference(const std::string& document);

}  // namespace ew
