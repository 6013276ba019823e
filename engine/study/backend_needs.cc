#include "study/backend_needs.h"

#include "optim/solver.h"

namespace ew {

namespace {
// Every study that names a backend solves a smooth NLP (the optimization reference problems, the
// CSO and Pareto studies), which SLSQP solves in every build.
constexpr char kNlpAlternative[] = "NLopt SLSQP";
}  // namespace

std::optional<MissingBackend> FindMissingBackend(const io::StudySpec& study) {
  const char* key = "solver";
  if (!study.settings.is_object() || !study.settings.contains(key) || !study.settings[key].is_string())
    return std::nullopt;
  const std::string name = study.settings[key].get<std::string>();
  const auto solver = optim::FindSolver(name);
  if (!solver || solver->available()) return std::nullopt;  // "auto", or compiled in
  const auto alt = optim::FindSolver(kNlpAlternative);
  return MissingBackend{key, name, solver->unavailable_reason(),
                        alt && alt->available() ? kNlpAlternative : "auto"};
}

io::Json WithAlternativeBackend(const io::Json& settings, const MissingBackend& missing) {
  io::Json out = settings;
  out[missing.setting] = missing.alternative;
  return out;
}

}  // namespace ew
