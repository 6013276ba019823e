#include "model/model_kind.h"

#include <utility>

namespace ew {

namespace {

constexpr std::pair<ModelKind, const char*> kNames[] = {
    {ModelKind::kStateSpace, "statespace"},
    {ModelKind::kLumped, "lumped"},
    {ModelKind::kBeam, "beam"},
    {ModelKind::kBlockWithHole, "block_with_hole"},
    {ModelKind::kMechanism, "mechanism"},
};

}  // namespace

const char* ToString(ModelKind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "?";
}

std::optional<ModelKind> ParseModelKind(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (name == n) return k;
  return std::nullopt;
}

const std::vector<std::string>& ModelKindNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [k, n] : kNames) out.push_back(n);
    return out;
  }();
  return names;
}

ModelKind ReadModelKind(const JsonReader& r) { return *ParseModelKind(r.OneOf(ModelKindNames())); }

}  // namespace ew
