// Project files (docs/schema.md): {"eigenwork": 1, "name", "description", "model", "studies"}.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "io/structural_model.h"
#include "lti/state_space.h"

namespace ew::io {

/// The model of a project. Every model type produces, among others, a state-space model.
/// Structural models are assembled and solved on first use (System() / Analysis()), not at
/// load, so opening a large finite-element project is instant; the result is cached and shared
/// by copies of the project.
struct Model {
  std::string type;               // "statespace", "lumped", "beam", "block_with_hole"
  lti::StateSpace state_space;    // type "statespace" only; use System()
  std::shared_ptr<const StructuralModel> structure;  // structural types
  std::vector<std::string> input_names, output_names, state_names;

  bool IsStructural() const { return structure != nullptr; }
  long inputs() const;
  long outputs() const;
  /// The state-space model (structural types: modal reduction, computed once). Throws
  /// ew::InputError when a structural model cannot be reduced (the solver's message).
  const lti::StateSpace& System() const;
  /// Structural types only (throws InputError otherwise).
  const StructuralAnalysis& Analysis() const;

 private:
  struct Cache {
    std::once_flag once;
    StructuralAnalysis analysis;
    std::string error;
  };
  std::shared_ptr<Cache> cache_ = std::make_shared<Cache>();
};

/// A published value a study quantity is checked against (docs/validation.md is built from them).
struct Reference {
  std::string quantity;
  double value = 0.0;
  double tolerance = 0.0;  // absolute, or relative to |value| when `relative`
  bool relative = false;
  std::string source;      // e.g. "thesis A, Table 5-1"
  std::string note;        // why a difference is expected, if it is
};

struct StudySpec {
  std::string name;
  std::string type;
  Json settings;                     // validated against the study type at load time
  std::vector<std::string> figures;  // names of the figures to produce (empty = all)
  std::vector<Reference> references;  // "validation" in the file
  std::string description;
  std::string path;                  // JSON path, e.g. "studies[0]", for messages
};

struct Project {
  std::string name;
  std::string description;
  Model model;
  std::vector<StudySpec> studies;
  Json document;  // the validated document as read; Save writes it back

  const StudySpec* FindStudy(const std::string& name) const;
};

constexpr int kProjectFormatVersion = 1;

/// Parses and validates a project. Throws ew::InputError naming the JSON path on any problem.
Project ParseProject(const std::string& text, const std::string& source_name);
/// Reads a file and parses it; an unreadable file is an InputError naming the file.
Project LoadProjectFile(const std::string& file);
/// 2-space indented JSON with arrays of numbers kept on one line (matrices read row by row).
std::string PrettyJson(const Json& j);
/// The project as text (PrettyJson of the document).
std::string SerializeProject(const Project& project);

/// Writes `text` to `file` atomically (temporary file in the same folder, flushed, renamed).
/// Throws ew::InputError (path = the file) if it cannot.
void WriteFileAtomic(const std::string& file, const std::string& text);
std::string ReadTextFile(const std::string& file);

}  // namespace ew::io
