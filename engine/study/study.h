// Studies: named computations on a project's model with settings, producing quantities, tables
// and figures. Each study type registers a settings validator (run at project load, so bad
// settings fail when the file is opened) and a runner.
#pragma once

#include <Eigen/Dense>

#include <atomic>
#include <functional>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/project.h"
#include "study/figure.h"
#include "study/settings_schema.h"

namespace ew {

using io::StudySpec;

enum class StudyStatus { kOk, kError, kCancelled };
const char* ToString(StudyStatus s);

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<io::Json>> rows;  // cells: numbers or strings
};

/// A full matrix as a table (columns c0, c1, ...; one row per matrix row), the layout of the
/// `M`, `K`, ... tables that let a user check a result with another tool.
Table MatrixTable(const Eigen::MatrixXd& A);

/// One comparison of a computed quantity with its published reference.
struct Check {
  io::Reference reference;
  double value = 0.0;  // ours (NaN when the study did not produce the quantity)
  bool pass = false;
};

struct StudyResult {
  std::string study_name;
  std::string study_type;
  StudyStatus status = StudyStatus::kOk;
  std::string message;
  std::vector<std::pair<std::string, double>> quantities;  // in insertion order
  std::vector<std::pair<std::string, Table>> tables;
  std::vector<Figure> figures;
  std::vector<Check> checks;      // against the study's "validation" references
  std::vector<std::string> log;  // solver messages and notes, shown in the UI's log panel
  /// What the run reported as it went (RunControl): progress stages and solver iterations, so a
  /// stored result and results.json carry the history the workbench showed live. Bounded: the
  /// first kMaxHistory entries of each are kept, later ones counted.
  struct Iteration {
    int iteration = 0;
    double cost = 0.0, infeasibility = 0.0;
  };
  struct History {
    static constexpr size_t kMaxHistory = 20000;
    std::vector<std::pair<double, std::string>> progress;  // fraction, stage
    std::vector<Iteration> iterations;
    long dropped_progress = 0, dropped_iterations = 0;
  } history;
  double wall_seconds = 0.0;

  void Set(const std::string& name, double value);
  const double* Find(const std::string& name) const;
  /// The table called `name`, or null.
  const Table* FindTable(const std::string& name) const;
  const Figure* FindFigure(const std::string& name) const;
  /// The documented results.json object; `figure_files` are the PNGs written beside it.
  io::Json ToJson(const std::vector<std::string>& figure_files) const;
};

/// Progress reporting and cooperative cancellation for long studies.
struct RunControl {
  std::function<void(double fraction, const std::string& what)> progress;  // may be empty
  /// Per solver iteration (cost, infeasibility), for the UI's live solver panel; may be empty.
  std::function<void(int iteration, double cost, double infeasibility)> iteration;
  const std::atomic<bool>* cancel = nullptr;
  bool Cancelled() const { return cancel && cancel->load(); }
  void Report(double fraction, const std::string& what) const {
    if (progress) progress(fraction, what);
  }
  void ReportIteration(int it, double cost, double infeasibility) const {
    if (iteration) iteration(it, cost, infeasibility);
  }
};

/// The last results by key (model and settings): a study is deterministic, so running it again
/// with the same model and settings (the UI's re-run, a project whose references changed)
/// returns the stored result instead of repeating the computation. Thread-safe; keeps 8.
/// RunStudy owns the one cache of the engine (StudyType::cache_model_key).
class StudyResultMemo {
 public:
  std::optional<StudyResult> Find(const std::string& key);
  void Insert(const std::string& key, const StudyResult& r);

 private:
  std::mutex mu_;
  std::list<std::pair<std::string, StudyResult>> entries_;
};

struct StudyType {
  std::string type;
  std::string description;
  std::vector<std::string> figures;  // figure names it can produce
  /// The settings it reads (study/settings_schema.h): validation, defaults, docs/schema.md and the
  /// workbench's form. Its top-level keys are `settings_keys` when those are not given.
  SettingsSchema settings;
  std::vector<std::string> settings_keys;
  /// Throws InputError for invalid settings (paths start at `settings`).
  std::function<void(const io::Project&, const io::JsonReader& settings)> validate;
  std::function<StudyResult(const io::Project&, const StudySpec&, const RunControl&)> run;
  /// Set for studies worth keeping (seconds to minutes): RunStudy then keeps their results for
  /// the session, keyed by the study type, the engine version, this function's value and the
  /// settings with the schema's defaults filled in. It returns what identifies the model for this study: the model's JSON
  /// without what the result does not depend on (descriptions, channel names, the value of a
  /// parameter the study sets itself), "" for a model it does not key (then nothing is kept).
  /// A hit carries the first run's log and history (iterations, progress) and says it was stored.
  std::function<std::string(const io::Project&, const StudySpec&)> cache_model_key;
  /// Runs after `run` or a cache hit, on an ok result: what depends on the rest of the study's
  /// spec rather than on its model and settings (a figure of its validation references). May be
  /// empty.
  std::function<void(const io::Project&, const StudySpec&, StudyResult&)> present;
};

/// Every registered study type, sorted by type name.
const std::vector<StudyType>& StudyTypes();
const StudyType* FindStudyType(const std::string& type);

/// Adds the study type made by `factory` (study/registry.h's EW_REGISTER_STUDY_TYPE calls it at
/// static initialization; `where` is the registering file). A type name registered twice is a
/// programming error: it aborts with both files named. Registration ends when main starts;
/// pointers from FindStudyType stay valid from then on.
bool RegisterStudyType(StudyType (*factory)(), const char* where);

/// Runs one study. Never throws: input problems and failures come back as status kError with the
/// message; a cancel request as kCancelled.
StudyResult RunStudy(const io::Project& project, const StudySpec& study, const RunControl& control);

/// Parses and validates a project (io::ParseProject) with the registered study types checking
/// each study's type, settings and figures as they are read. Throws ew::InputError naming the
/// JSON path on any problem. The entry point for every runner, the UI and the tests.
io::Project ParseProject(const std::string& text, const std::string& source_name);
/// Reads a file and parses it; an unreadable file is an InputError naming the file.
io::Project LoadProjectFile(const std::string& file);

}  // namespace ew
