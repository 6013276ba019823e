#include "candidate_check.h"

#include <cstdlib>

#include "core/input_error.h"
#include "study/study.h"

namespace ew::ui {

namespace {

// The index k of a path "studies[k]..." or -1.
long StudyIndex(const std::string& path) {
  const std::string prefix = "studies[";
  if (path.compare(0, prefix.size(), prefix) != 0) return -1;
  char* end = nullptr;
  const long k = std::strtol(path.c_str() + prefix.size(), &end, 10);
  return end && *end == ']' ? k : -1;
}

}  // namespace

std::string WhyRefused(const io::Project& project, const io::Json& model) {
  io::Json doc = project.document;
  doc["model"] = model;
  try {
    ew::ParseProject(doc.dump(), "candidate");
    return "";
  } catch (const InputError& e) {
    const long k = StudyIndex(e.path());
    if (k >= 0 && k < (long)project.studies.size()) {
      const StudySpec& s = project.studies[k];
      return "study \"" + s.name + "\" (" + s.type + ") refuses it: " + e.what();
    }
    return std::string("the model: ") + e.what();
  } catch (const std::exception& e) {
    return e.what();
  }
}

const std::string& CandidateCheck::Refusal(const io::Project& project, const std::string& key,
                                           const io::Json& model) {
  const std::string full = key + "\n" + model.dump();
  if (full == key_ && document_ == project.document) return answer_;
  answer_ = WhyRefused(project, model);
  ++parses_;
  key_ = full;
  document_ = project.document;
  return answer_;
}

}  // namespace ew::ui
