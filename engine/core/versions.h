// Versions of eigenwork and of every library compiled into the engine (Help > About, --version).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace ew {

const char* Version();
/// {library, version} for the engine's dependencies (Eigen, Spectra, nlohmann-json, NLopt, Ipopt
/// where compiled in, compiler, Emscripten where applicable).
std::vector<std::pair<std::string, std::string>> EngineDependencyVersions();

}  // namespace ew
