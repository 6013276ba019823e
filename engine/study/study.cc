#include "study/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>

#include "core/fault_injection.h"
#include "core/versions.h"
#include "study/registry.h"

namespace ew {

const char* ToString(StudyStatus s) {
  switch (s) {
    case StudyStatus::kOk: return "ok";
    case StudyStatus::kError: return "error";
    case StudyStatus::kCancelled: return "cancelled";
  }
  return "error";
}

void StudyResult::Set(const std::string& name, double value) {
  for (auto& q : quantities)
    if (q.first == name) { q.second = value; return; }
  quantities.emplace_back(name, value);
}

const double* StudyResult::Find(const std::string& name) const {
  for (const auto& q : quantities)
    if (q.first == name) return &q.second;
  return nullptr;
}

const Table* StudyResult::FindTable(const std::string& name) const {
  for (const auto& [n, t] : tables)
    if (n == name) return &t;
  return nullptr;
}

const Figure* StudyResult::FindFigure(const std::string& name) const {
  for (const auto& f : figures)
    if (f.name == name) return &f;
  return nullptr;
}

io::Json StudyResult::ToJson(const std::vector<std::string>& figure_files) const {
  io::Json j;
  j["study"] = study_type;
  j["name"] = study_name;
  j["status"] = ToString(status);
  j["message"] = message;
  io::Json q = io::Json::object();
  // JSON has no NaN/inf: a non-finite quantity would be a defect, so it is reported as null and
  // the study's status says why.
  for (const auto& [k, v] : quantities) q[k] = std::isfinite(v) ? io::Json(v) : io::Json(nullptr);
  j["quantities"] = q;
  io::Json t = io::Json::object();
  for (const auto& [name, table] : tables) {
    io::Json tj;
    tj["columns"] = table.columns;
    tj["rows"] = io::Json::array();
    for (const auto& row : table.rows) tj["rows"].push_back(row);
    t[name] = tj;
  }
  j["tables"] = t;
  j["figures"] = figure_files;
  io::Json checks = io::Json::array();
  for (const auto& c : this->checks) {
    io::Json cj;
    cj["quantity"] = c.reference.quantity;
    cj["value"] = std::isfinite(c.value) ? io::Json(c.value) : io::Json(nullptr);
    cj["reference"] = c.reference.value;
    cj["tolerance"] = c.reference.tolerance;
    cj["relative"] = c.reference.relative;
    cj["source"] = c.reference.source;
    if (!c.reference.note.empty()) cj["note"] = c.reference.note;
    cj["pass"] = c.pass;
    checks.push_back(cj);
  }
  j["checks"] = checks;
  j["log"] = log;
  io::Json progress = io::Json::array(), iterations = io::Json::array();
  for (const auto& [f, what] : history.progress) progress.push_back({f, what});
  for (const auto& it : history.iterations) {
    auto finite = [](double v) { return std::isfinite(v) ? io::Json(v) : io::Json(nullptr); };
    iterations.push_back({it.iteration, finite(it.cost), finite(it.infeasibility)});
  }
  j["history"] = {{"progress", progress},
                  {"iterations", iterations},
                  {"dropped_progress", history.dropped_progress},
                  {"dropped_iterations", history.dropped_iterations}};
  j["wall_seconds"] = wall_seconds;
  return j;
}

void ReadFrequencyRange(const io::JsonReader& s, double* w_min, double* w_max) {
  auto lo = s.Optional("w_min"), hi = s.Optional("w_max");
  if (lo.has_value() != hi.has_value())
    (lo ? *lo : *hi).FailMessage("give both w_min and w_max, or neither (automatic range)");
  if (!lo) return;
  *w_min = lo->PositiveNumber();
  *w_max = hi->PositiveNumber();
  if (*w_max <= *w_min) hi->Fail("a number larger than w_min = " + std::to_string(*w_min));
  if (*w_max / *w_min > 1e12) hi->Fail("a range of at most 12 decades above w_min");
}

long ChannelIndex(const io::JsonReader& r, long count, const std::vector<std::string>& names, const char* what) {
  if (r.value().is_string()) {
    std::string s = r.String();
    for (long i = 0; i < (long)names.size(); ++i)
      if (names[i] == s) return i;
    r.Fail(std::string("the name of one of the model's ") + what);
  }
  return (long)r.IntegerInRange(0, count - 1);
}

namespace {
struct Registered {
  std::vector<StudyType> types;  // sorted by type
  std::vector<std::string> files;
};
Registered& Registry() {
  static Registered r;  // function-local: safe to reach from other files' static initializers
  return r;
}
}  // namespace

bool RegisterStudyType(StudyType (*factory)(), const char* where) {
  Registered& r = Registry();
  StudyType t = factory();
  if (t.settings_keys.empty()) t.settings_keys = t.settings.KeysOf("");
  auto pos = std::lower_bound(r.types.begin(), r.types.end(), t.type,
                              [](const StudyType& a, const std::string& b) { return a.type < b; });
  const size_t at = static_cast<size_t>(pos - r.types.begin());
  if (pos != r.types.end() && pos->type == t.type) {
    std::fprintf(stderr, "eigenwork: study type \"%s\" is registered twice (%s and %s)\n",
                 t.type.c_str(), r.files[at].c_str(), where);
    std::abort();
  }
  r.types.insert(pos, std::move(t));
  r.files.insert(r.files.begin() + static_cast<long>(at), where);
  return true;
}

const std::vector<StudyType>& StudyTypes() { return Registry().types; }

std::optional<StudyResult> StudyResultMemo::Find(const std::string& key) {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [k, v] : entries_)
    if (k == key) return v;
  return std::nullopt;
}

void StudyResultMemo::Insert(const std::string& key, const StudyResult& r) {
  std::lock_guard<std::mutex> lock(mu_);
  entries_.emplace_front(key, r);
  if (entries_.size() > 8) entries_.pop_back();  // a few MB each (figures, tables)
}

const StudyType* FindStudyType(const std::string& type) {
  for (const auto& t : StudyTypes())
    if (t.type == type) return &t;
  return nullptr;
}

namespace {

StudyResultMemo& Cache() {
  static StudyResultMemo cache;
  return cache;
}

// "" when the type keeps nothing or cannot key this model.
std::string CacheKey(const StudyType& type, const io::Project& project, const StudySpec& study) {
  if (!type.cache_model_key) return {};
  const std::string model = type.cache_model_key(project, study);
  if (model.empty()) return {};
  return type.type + "|" + Version() + "|" + model + "|settings=" + type.settings.WithDefaults(study.settings).dump();
}

}  // namespace

// The caller's control, with every report also kept in `history` (reports may come from worker
// threads).
class RecordingControl {
 public:
  RecordingControl(const RunControl& outer, StudyResult::History& history) : outer_(outer), history_(history) {
    control_.cancel = outer.cancel;
    control_.progress = [this](double f, const std::string& what) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (history_.progress.size() < StudyResult::History::kMaxHistory) history_.progress.emplace_back(f, what);
        else ++history_.dropped_progress;
      }
      outer_.Report(f, what);
    };
    control_.iteration = [this](int it, double cost, double infeasibility) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (history_.iterations.size() < StudyResult::History::kMaxHistory)
          history_.iterations.push_back({it, cost, infeasibility});
        else ++history_.dropped_iterations;
      }
      outer_.ReportIteration(it, cost, infeasibility);
    };
  }
  const RunControl& control() const { return control_; }

 private:
  const RunControl& outer_;
  StudyResult::History& history_;
  RunControl control_;
  std::mutex mu_;
};

StudyResult RunStudy(const io::Project& project, const StudySpec& study, const RunControl& outer) {
  auto t0 = std::chrono::steady_clock::now();
  StudyResult r;
  StudyResult::History history;
  RecordingControl recording(outer, history);
  const RunControl& control = recording.control();
  const StudyType* type = FindStudyType(study.type);
  try {
    if (!type) throw InputError(study.path + ".type", "a known study type", study.type);
    // An armed fault (tests, core/fault_injection.h) must reach the solvers: no stored result.
    const std::string key = fault::Armed() ? std::string() : CacheKey(*type, project, study);
    if (auto hit = key.empty() ? std::nullopt : Cache().Find(key)) {
      r = std::move(*hit);
      r.log.push_back("the same model and settings ran before in this session: stored result");
    } else {
      r = type->run(project, study, control);
      r.history = std::move(history);
      if (!key.empty() && r.status == StudyStatus::kOk && !control.Cancelled())
        Cache().Insert(key, r);
    }
    if (type->present && r.status == StudyStatus::kOk && !control.Cancelled())
      type->present(project, study, r);
    if (control.Cancelled()) {  // keep a study's own account of where it stopped
      if (r.status != StudyStatus::kCancelled || r.message.empty()) r.message = "cancelled by the user";
      r.status = StudyStatus::kCancelled;
    }
  } catch (const std::exception& e) {
    r = StudyResult();
    r.status = StudyStatus::kError;
    r.message = e.what();
  }
  r.study_name = study.name;
  r.study_type = study.type;
  for (const auto& [k, v] : r.quantities) {
    if (!std::isfinite(v) && r.status == StudyStatus::kOk) {
      r.status = StudyStatus::kError;
      r.message = "quantity " + k + " is not finite";
    }
  }
  for (const auto& ref : study.references) {
    Check c;
    c.reference = ref;
    const double* v = r.Find(ref.quantity);
    c.value = v ? *v : std::numeric_limits<double>::quiet_NaN();
    const double tol = ref.relative ? ref.tolerance * std::fabs(ref.value) : ref.tolerance;
    c.pass = v && std::isfinite(*v) && std::fabs(*v - ref.value) <= tol;
    r.checks.push_back(c);
  }
  if (!study.figures.empty()) {
    std::vector<Figure> keep;
    for (auto& f : r.figures)
      for (const auto& want : study.figures)
        if (f.name == want) keep.push_back(f);
    r.figures = std::move(keep);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// ---- loading projects: io/ parses the document, the registered study types check the studies --

namespace {

class RegisteredStudyTypes final : public io::StudyChecker {
 public:
  std::string Type(const io::JsonReader& type) const override { return Find(type).type; }
  void CheckSettings(const io::Project& project, const std::string& type,
                     const io::JsonReader& settings) const override {
    const StudyType* st = FindStudyType(type);
    settings.RejectUnknownKeys(st->settings_keys);
    st->validate(project, settings);
  }
  std::vector<std::string> Figures(const std::string& type) const override {
    return FindStudyType(type)->figures;
  }

 private:
  static const StudyType& Find(const io::JsonReader& type) {
    const StudyType* st = FindStudyType(type.String());
    if (!st) {
      std::string list;
      for (const auto& t : StudyTypes()) list += (list.empty() ? "\"" : ", \"") + t.type + "\"";
      type.Fail("a study type (one of " + list + ")");
    }
    return *st;
  }
};

}  // namespace

io::Project ParseProject(const std::string& text, const std::string& source_name) {
  return io::ParseProject(text, source_name, RegisteredStudyTypes());
}

io::Project LoadProjectFile(const std::string& file) { return ParseProject(io::ReadTextFile(file), file); }

Table MatrixTable(const Eigen::MatrixXd& A) {
  Table t;
  for (long j = 0; j < A.cols(); ++j) t.columns.push_back("c" + std::to_string(j));
  for (long i = 0; i < A.rows(); ++i) {
    std::vector<io::Json> row;
    for (long j = 0; j < A.cols(); ++j) row.push_back(A(i, j));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace ew
