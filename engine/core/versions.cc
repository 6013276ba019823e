#include "core/versions.h"

#include <Eigen/Core>
#include <Spectra/Util/Version.h>
#include <nlohmann/json.hpp>
#include <nlopt.h>

#ifdef EIGENWORK_HAVE_IPOPT
#include <coin/IpoptConfig.h>
#endif
#ifdef __EMSCRIPTEN__
#include <emscripten/version.h>
#endif

namespace ew {

namespace {
std::string Dotted(int a, int b, int c) {
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}
}  // namespace

const char* Version() { return EIGENWORK_VERSION; }

std::vector<std::pair<std::string, std::string>> EngineDependencyVersions() {
  std::vector<std::pair<std::string, std::string>> v;
  v.emplace_back("eigenwork", Version());
  v.emplace_back("Eigen", Dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION));
  v.emplace_back("Spectra", Dotted(SPECTRA_MAJOR_VERSION, SPECTRA_MINOR_VERSION, SPECTRA_PATCH_VERSION));
  v.emplace_back("nlohmann-json", Dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                         NLOHMANN_JSON_VERSION_PATCH));
  int a = 0, b = 0, c = 0;
  nlopt_version(&a, &b, &c);
  v.emplace_back("NLopt", Dotted(a, b, c));
#ifdef EIGENWORK_HAVE_IPOPT
  v.emplace_back("Ipopt", IPOPT_VERSION);
#else
  v.emplace_back("Ipopt", "not in this build (native only)");
#endif
#ifdef __EMSCRIPTEN__
  v.emplace_back("Emscripten",
                 Dotted(__EMSCRIPTEN_major__, __EMSCRIPTEN_minor__, __EMSCRIPTEN_tiny__));
#endif
#if defined(__clang__)
  v.emplace_back("compiler", std::string("clang ") + __clang_version__);
#elif defined(__GNUC__)
  v.emplace_back("compiler", std::string("g++ ") + __VERSION__);
#endif
  return v;
}

}  // namespace ew
