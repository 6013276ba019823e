// The kinds of a project's model ("type" in the file, docs/schema.md): one table of names, so
// that code compares enums and only files and messages carry the strings.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_reader.h"

namespace ew {

enum class ModelKind {
  kStateSpace,     // "statespace": A, B, C, D given
  kLumped,         // "lumped": mass–spring–damper network (structure/lumped.h)
  kBeam,           // "beam": Euler–Bernoulli beam (structure/beam.h)
  kBlockWithHole,  // "block_with_hole": plane-strain block (structure/block_with_hole.h)
  kMechanism,      // "mechanism": flexible-link planar linkage, ERLS linearized (mechanism/mechanism.h)
};

/// The name in project files: "statespace", "lumped", "beam", "block_with_hole", "mechanism".
const char* ToString(ModelKind kind);
/// The kind of a name of ToString; nullopt for any other string.
std::optional<ModelKind> ParseModelKind(std::string_view name);
/// Every kind's name, in the order of the enum (for "one of …" messages).
const std::vector<std::string>& ModelKindNames();
/// Reads a kind at `r` ("model.type"); anything else is an InputError listing the names.
ModelKind ReadModelKind(const JsonReader& r);

/// Structural kinds are assembled into M, K (C) and reduced to modes (model/structural_model.h).
inline bool IsStructural(ModelKind kind) { return kind != ModelKind::kStateSpace; }

}  // namespace ew
