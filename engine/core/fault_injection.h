// Fault injection into the numerics, for tests only (issue 20; docs/reliability.md). Compiled
// into every build but inert until a test arms it: each hook is one relaxed atomic load of a
// global flag, so its cost when off is a predictable branch.
//
// A test arms one fault at one site, from a chosen call of that site on (call numbers count the
// site's hooks reached since Arm, from 0):
//   ew::fault::Arm(ew::fault::Site::kOptimSolve, ew::fault::Kind::kIterationLimit, /*from_call=*/0);
//   ... run a study: every solve from the first one on reports an iteration limit ...
//   ew::fault::Disarm();
// The hooks sit where each backend reports its outcome, so the fault takes the path a real
// failure of that kind takes:
//   kOptimSolve   optim::Solver::Solve (Ipopt, NLopt, CSDP): kIterationLimit, kNoConvergence
//   kOptimEval    optim::Problem's cost/constraint/gradient callbacks: kNaN (the value is NaN)
//   kEigen        modal::ComputeModes: kSingular (factorization of K − σM or the dense solver
//                 fails), kNoConvergence (Lanczos or the dense QR does not converge)
//   kHinf         lti::HinfNorm's Hamiltonian iteration: kIterationLimit, kNoConvergence
#pragma once

#include <atomic>

namespace ew::fault {

enum class Site { kOptimSolve, kOptimEval, kEigen, kHinf, kCount };
enum class Kind { kNone, kIterationLimit, kNaN, kSingular, kNoConvergence };

namespace detail {
extern std::atomic<bool> g_armed;
Kind Hit(Site site);
}  // namespace detail

/// The fault to inject at this call of `site` (kNone almost always). The hot path of every hook.
inline Kind At(Site site) {
  if (!detail::g_armed.load(std::memory_order_relaxed)) return Kind::kNone;
  return detail::Hit(site);
}
inline bool Armed() { return detail::g_armed.load(std::memory_order_relaxed); }

/// Arms `kind` at `site` for calls from_call, from_call + 1, … (count = -1) or for `count` calls.
void Arm(Site site, Kind kind, long from_call = 0, long count = -1);
void Disarm();
/// Calls of `site` seen since Arm and faults injected (for the test's report).
long Calls(Site site);
long Injected();

const char* ToString(Site site);
const char* ToString(Kind kind);

}  // namespace ew::fault
