#include "core/fault_injection.h"

#include <mutex>

namespace ew::fault {

namespace detail {
std::atomic<bool> g_armed{false};
}  // namespace detail

namespace {
struct State {
  std::mutex mu;
  Site site = Site::kCount;
  Kind kind = Kind::kNone;
  long from = 0, count = -1;
  long calls[static_cast<int>(Site::kCount)] = {};
  long injected = 0;
};
State& S() {
  static State s;
  return s;
}
}  // namespace

Kind detail::Hit(Site site) {
  State& s = S();
  std::lock_guard<std::mutex> lock(s.mu);
  const long call = s.calls[static_cast<int>(site)]++;
  if (site != s.site || call < s.from || (s.count >= 0 && call >= s.from + s.count)) return Kind::kNone;
  ++s.injected;
  return s.kind;
}

void Arm(Site site, Kind kind, long from_call, long count) {
  State& s = S();
  {
    std::lock_guard<std::mutex> lock(s.mu);
    s.site = site;
    s.kind = kind;
    s.from = from_call;
    s.count = count;
    for (long& c : s.calls) c = 0;
    s.injected = 0;
  }
  detail::g_armed.store(true);
}

void Disarm() { detail::g_armed.store(false); }

long Calls(Site site) {
  std::lock_guard<std::mutex> lock(S().mu);
  return S().calls[static_cast<int>(site)];
}

long Injected() {
  std::lock_guard<std::mutex> lock(S().mu);
  return S().injected;
}

const char* ToString(Site site) {
  switch (site) {
    case Site::kOptimSolve: return "optimization solve";
    case Site::kOptimEval: return "optimization callback";
    case Site::kEigen: return "eigen-solver";
    case Site::kHinf: return "H-infinity iteration";
    case Site::kCount: break;
  }
  return "?";
}

const char* ToString(Kind kind) {
  switch (kind) {
    case Kind::kNone: return "none";
    case Kind::kIterationLimit: return "iteration limit";
    case Kind::kNaN: return "NaN in a callback";
    case Kind::kSingular: return "singular factorization";
    case Kind::kNoConvergence: return "non-convergence";
  }
  return "?";
}

}  // namespace ew::fault
