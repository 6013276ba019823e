// Which optimization backend a study asks for by name (its "solver" setting) that this build
// lacks, found before it runs: the workbench marks such a study and offers the alternative in one
// click (the WASM build has no Ipopt; docs/optim.md says why).
#pragma once

#include <optional>
#include <string>

#include "io/project.h"

namespace ew {

struct MissingBackend {
  std::string setting;      // the settings key naming it: "solver"
  std::string backend;      // e.g. "Ipopt"
  std::string reason;       // why this build lacks it (optim::Solver::unavailable_reason)
  std::string alternative;  // a backend of this build to use instead: "NLopt SLSQP" or "auto"
};

/// The backend `study` names and this build lacks; nullopt when the study names none ("auto",
/// no solver setting) or one that is compiled in.
std::optional<MissingBackend> FindMissingBackend(const io::StudySpec& study);

/// `settings` with the missing backend replaced by its alternative.
io::Json WithAlternativeBackend(const io::Json& settings, const MissingBackend& missing);

}  // namespace ew
