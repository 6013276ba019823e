// Internal helpers shared by the backends (not part of the public surface).
#pragma once

#include <exception>
#include <string>

#include "optim/solver.h"

namespace ew::optim::detail {

/// Text of the exception being handled (call inside a catch block): what() for std::exception.
inline std::string CurrentExceptionText() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception not derived from std::exception";
  }
}

/// Support rule shared by the smooth NLP backends (Ipopt, NLopt): everything except LMIs.
inline Support NlpSupport(const Problem& problem, const std::string& backend) {
  if (problem.Features().lmi)
    return {false, backend + " does not handle linear matrix inequalities (lmis[0] \"" +
                       problem.lmis()[0].name + "\"); use an SDP backend (CSDP)"};
  return {};
}

/// Calls the user's progress callback and remembers a stop request.
class ProgressGate {
 public:
  explicit ProgressGate(const ProgressCallback& callback) : callback_(callback) {}
  /// False when the callback has asked to stop (now or earlier).
  bool Report(int iteration, double cost, double infeasibility) {
    if (!stop_ && callback_ && !callback_({iteration, cost, infeasibility})) stop_ = true;
    return !stop_;
  }
  bool stopped() const { return stop_; }

 private:
  const ProgressCallback& callback_;
  bool stop_ = false;
};

}  // namespace ew::optim::detail
