// Whether the open project would take an edit before it is made: the structure editor's hover
// hints ask this of a candidate model (say, the sensor moved to the node under the mouse), so the
// hint can say which study would refuse the click and why, instead of the click finding out.
// The answer comes from the same parse that applying the model runs (ew::ParseProject: the
// model, then every study's settings against it), so the hint and the refusal say the same.
#pragma once

#include <string>

#include "io/project.h"

namespace ew::ui {

/// "" when `project` with `model` in place of its own is a valid project; else who refuses it
/// and why: `study "NAME" (TYPE) refuses it: <the parser's message with its JSON path>`, or
/// `the model: <message>` when the model itself is invalid.
std::string WhyRefused(const io::Project& project, const io::Json& model);

/// WhyRefused with the answer kept for one candidate: the parse runs when the candidate (its
/// key, the model or the project) changes, not every frame the mouse rests on it.
class CandidateCheck {
 public:
  const std::string& Refusal(const io::Project& project, const std::string& key, const io::Json& model);
  /// Forgets the answer (the project or the working copy changed).
  void Clear() { key_.clear(); }
  /// How many times the project was parsed (what the cache saves; for tests).
  long parses() const { return parses_; }

 private:
  std::string key_;  // candidate key + the model it was asked for
  io::Json document_;  // of the project asked
  std::string answer_;
  long parses_ = 0;
};

}  // namespace ew::ui
