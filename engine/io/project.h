// Project files (docs/schema.md): {"eigenwork": 1, "name", "description", "model", "studies"}.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "lti/state_space.h"
#include "model/model_kind.h"
#include "model/structural_analysis.h"
#include "model/structural_model.h"

namespace ew::io {

// The structural model and its analysis live in model/; these names keep the files that still
// write io::StructuralModel (studies, UI) compiling until they say model::.
using model::AnalyzeStructure;
using model::StructuralAnalysis;
using model::StructuralInputs;
using model::StructuralModel;
using model::StructuralOutputs;

/// The model of a project. Every model kind produces, among others, a state-space model.
/// Structural models are assembled and solved on first use (System() / Analysis()), not at
/// load, so opening a large finite-element project is instant; the result is cached and shared
/// by copies of the project.
struct Model {
  ModelKind kind = ModelKind::kStateSpace;  // "type" in the file
  lti::StateSpace state_space;    // kind kStateSpace only; use System()
  std::shared_ptr<const model::StructuralModel> structure;  // structural kinds
  std::vector<std::string> input_names, output_names, state_names;

  bool IsStructural() const { return structure != nullptr; }
  long inputs() const;
  long outputs() const;
  /// The state-space model (structural types: modal reduction, computed once). Throws
  /// ew::InputError when a structural model cannot be reduced (the solver's message).
  const lti::StateSpace& System() const;
  /// Structural kinds only (throws InputError otherwise): matrices, parameter bases, modes.
  const model::StructuralAnalysis& Analysis() const;

 private:
  struct Cache {
    std::once_flag once;
    model::StructuralAnalysis analysis;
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
  Json settings;                     // validated against the study type at load time (StudyChecker)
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

/// What the project parser asks of the layer that knows the study types (study/study.h), so that
/// io/ does not depend on it. Called for each study in file order, at the place of the check in
/// the parse: type, then settings (after they were found to be an object), then figures.
class StudyChecker {
 public:
  virtual ~StudyChecker() = default;
  /// The registered name of the type at `type`; throws InputError naming it when there is none.
  virtual std::string Type(const JsonReader& type) const = 0;
  /// Checks the settings of a study of type `type`: unknown keys, then values. `project` holds the
  /// model and the studies read before this one.
  virtual void CheckSettings(const Project& project, const std::string& type,
                             const JsonReader& settings) const = 0;
  /// The figures a study of type `type` can produce.
  virtual std::vector<std::string> Figures(const std::string& type) const = 0;
};

/// Parses and validates a project; `studies` checks each study's type, settings and figures.
/// Throws ew::InputError naming the JSON path on any problem. Callers outside the engine use
/// ew::ParseProject (study/study.h), which passes the registered study types.
Project ParseProject(const std::string& text, const std::string& source_name,
                     const StudyChecker& studies);
/// 2-space indented JSON with arrays of numbers kept on one line (matrices read row by row).
std::string PrettyJson(const Json& j);
/// The project as text (PrettyJson of the document).
std::string SerializeProject(const Project& project);

/// Writes `text` to `file` atomically (temporary file in the same folder, flushed, renamed).
/// Throws ew::InputError (path = the file) if it cannot.
void WriteFileAtomic(const std::string& file, const std::string& text);
std::string ReadTextFile(const std::string& file);

}  // namespace ew::io
