#include "io/project.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

namespace ew::io {

namespace {

Model ParseModel(const JsonReader& m) {
  Model model;
  model.kind = ReadModelKind(m.Required("type"));
  if (IsStructural(model.kind)) {
    model.structure = std::make_shared<const model::StructuralModel>(model::ParseStructuralModel(m));
    auto names = [&](const char* key, long count, std::vector<std::string>& out) {
      if (auto r = m.Optional(key)) {
        out = r->StringArray();
        if ((long)out.size() != count)
          throw InputError(r->path(), std::to_string(count) + " names", std::to_string(out.size()) + " names");
      }
    };
    names("input_names", model::StructuralInputs(*model.structure), model.input_names);
    names("output_names", model::StructuralOutputs(*model.structure), model.output_names);
    return model;
  }
  m.RejectUnknownKeys({"type", "A", "B", "C", "D", "input_names", "output_names", "state_names",
                       "description"});
  lti::StateSpace& ss = model.state_space;
  ss.A = m.Required("A").Matrix();
  if (ss.A.rows() != ss.A.cols())
    throw InputError(m.path() + ".A", "a square matrix",
                     "a " + std::to_string(ss.A.rows()) + "x" + std::to_string(ss.A.cols()) +
                         " matrix");
  const long n = ss.A.rows();
  ss.B = m.Required("B").Matrix(n, -1);
  ss.C = m.Required("C").Matrix(-1, n);
  if (auto d = m.Optional("D")) {
    ss.D = d->Matrix(ss.C.rows(), ss.B.cols());
  } else {
    ss.D = Eigen::MatrixXd::Zero(ss.C.rows(), ss.B.cols());
  }
  ss.Validate(m.path());
  auto names = [&](const char* key, long count, std::vector<std::string>& out) {
    if (auto r = m.Optional(key)) {
      out = r->StringArray();
      if ((long)out.size() != count)
        throw InputError(r->path(), std::to_string(count) + " names",
                         std::to_string(out.size()) + " names");
    }
  };
  names("input_names", ss.inputs(), model.input_names);
  names("output_names", ss.outputs(), model.output_names);
  names("state_names", ss.states(), model.state_names);
  return model;
}

}  // namespace

long Model::inputs() const { return structure ? model::StructuralInputs(*structure) : state_space.inputs(); }
long Model::outputs() const { return structure ? model::StructuralOutputs(*structure) : state_space.outputs(); }

const model::StructuralAnalysis& Model::Analysis() const {
  if (!structure) throw InputError("model.type", "a structural model (lumped, beam, block_with_hole)", ToString(kind));
  std::call_once(cache_->once, [this] {
    try {
      cache_->analysis = model::AnalyzeStructure(*structure);
      if (!cache_->analysis.modes.ok()) cache_->error = "modal analysis failed: " + cache_->analysis.modes.message;
    } catch (const std::exception& e) {
      cache_->error = e.what();
    }
  });
  if (!cache_->error.empty()) throw InputError("model", cache_->error);
  return cache_->analysis;
}

const lti::StateSpace& Model::System() const { return structure ? Analysis().state_space : state_space; }

const StudySpec* Project::FindStudy(const std::string& n) const {
  for (const auto& s : studies)
    if (s.name == n) return &s;
  return nullptr;
}

Project ParseProject(const std::string& text, const std::string& source_name,
                     const StudyChecker& checker) {
  Project p;
  p.document = ParseJsonText(text, source_name);
  JsonReader root(p.document, "");
  if (!root.IsObject()) root.Fail("a project object {\"eigenwork\": 1, ...}");
  root.RejectUnknownKeys({"eigenwork", "name", "description", "model", "studies"});
  long long version = root.Required("eigenwork").Integer();
  if (version != kProjectFormatVersion)
    throw InputError("eigenwork", "format version " + std::to_string(kProjectFormatVersion),
                     std::to_string(version));
  p.name = root.Required("name").String();
  if (auto d = root.Optional("description")) p.description = d->String();
  p.model = ParseModel(root.Required("model"));

  if (auto studies = root.Optional("studies")) {
    size_t n = studies->ArraySize();
    static const std::regex kName("[A-Za-z0-9_][A-Za-z0-9_.-]*");
    for (size_t i = 0; i < n; ++i) {
      JsonReader s = studies->At(i);
      s.RejectUnknownKeys({"name", "type", "settings", "figures", "description", "validation"});
      StudySpec spec;
      spec.path = s.path();
      JsonReader name = s.Required("name");
      spec.name = name.String();
      if (!std::regex_match(spec.name, kName) || spec.name.size() > 64)
        name.Fail("a study name of letters, digits, '_', '-', '.' (at most 64, used as a folder)");
      if (p.FindStudy(spec.name)) name.Fail("a study name not used before");
      spec.type = checker.Type(s.Required("type"));
      static const Json kEmpty = Json::object();
      if (auto settings = s.Optional("settings")) {
        if (!settings->IsObject()) settings->Fail("an object of settings");
        spec.settings = settings->value();
      } else {
        spec.settings = Json::object();
      }
      checker.CheckSettings(p, spec.type, JsonReader(spec.settings, s.path() + ".settings"));
      if (auto figs = s.Optional("figures")) {
        spec.figures = figs->StringArray();
        const std::vector<std::string> figures = checker.Figures(spec.type);
        for (size_t k = 0; k < spec.figures.size(); ++k) {
          bool known = false;
          for (const auto& f : figures) known = known || f == spec.figures[k];
          if (!known) {
            std::string list;
            for (const auto& f : figures) list += (list.empty() ? "\"" : ", \"") + f + "\"";
            figs->At(k).Fail("a figure of study type \"" + spec.type + "\" (" + list + ")");
          }
        }
      }
      if (auto d = s.Optional("description")) spec.description = d->String();
      if (auto v = s.Optional("validation")) {
        if (!v->IsObject()) v->Fail("an object {quantity: {value, tolerance, source}}");
        for (auto it = v->value().begin(); it != v->value().end(); ++it) {
          JsonReader ref(it.value(), v->path() + "." + it.key());
          ref.RejectUnknownKeys({"value", "tolerance", "relative", "source", "note"});
          Reference r;
          r.quantity = it.key();
          r.value = ref.Required("value").Number();
          r.tolerance = ref.Required("tolerance").NonNegativeNumber();
          if (auto rel = ref.Optional("relative")) r.relative = rel->Boolean();
          r.source = ref.Required("source").String();
          if (auto n = ref.Optional("note")) r.note = n->String();
          spec.references.push_back(std::move(r));
        }
      }
      p.studies.push_back(std::move(spec));
    }
  }
  return p;
}

std::string ReadTextFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, std::string("cannot open the file (") + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
bool IsScalar(const Json& j) { return !j.is_array() && !j.is_object(); }
bool IsScalarArray(const Json& j) {
  if (!j.is_array()) return false;
  for (const auto& e : j)
    if (!IsScalar(e)) return false;
  return true;
}
// 2-space indented JSON that keeps arrays of numbers on one line, so a matrix reads row by row.
void Pretty(const Json& j, int indent, std::string& out) {
  const std::string pad(indent, ' '), inner(indent + 2, ' ');
  if (IsScalar(j) || IsScalarArray(j) || j.empty()) {
    if (IsScalarArray(j) && !j.empty()) {
      out += "[";
      for (size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
      out += "]";
    } else {
      out += j.dump();
    }
    return;
  }
  const bool obj = j.is_object();
  out += obj ? "{\n" : "[\n";
  size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += inner;
    if (obj) out += Json(it.key()).dump() + ": ";
    Pretty(*it, indent + 2, out);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += pad + (obj ? "}" : "]");
}
}  // namespace

std::string PrettyJson(const Json& j) {
  std::string out;
  Pretty(j, 0, out);
  return out + "\n";
}

std::string SerializeProject(const Project& project) { return PrettyJson(project.document); }

void WriteFileAtomic(const std::string& file, const std::string& text) {
  // A temporary file of our own next to the target (same file system, so the rename is atomic;
  // the pid and a counter keep two savers of one file apart), its bytes forced to the disk before
  // the rename replaces the target, and the folder synced after it: a crash or SIGKILL at any
  // point leaves either the old file or the new one, plus at worst a stray temporary.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = file + ".tmp-eigenwork-" + std::to_string(static_cast<long>(getpid())) +
                          "-" + std::to_string(counter++);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError(file, std::string("cannot write (") + std::strerror(errno) + ")");
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = (std::fflush(f) == 0) && ok;
  ok = (fsync(fileno(f)) == 0) && ok;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok || std::rename(tmp.c_str(), file.c_str()) != 0) {
    std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(file, "cannot write (" + why + ")");
  }
  std::string dir = file.substr(0, file.find_last_of('/') + 1);
  if (dir.empty()) dir = ".";
  const int d = open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (d >= 0) {
    fsync(d);  // the rename itself made durable; failure here loses nothing already visible
    close(d);
  }
}

}  // namespace ew::io
