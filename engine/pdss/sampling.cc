#include "pdss/sampling.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/fault_injection.h"
#include "core/input_error.h"
#include "modal/mode_ordering.h"
#include "structure/block_with_hole.h"
#include "structure/lumped.h"

namespace ew::pdss {

namespace {

bool IsBlock(const model::StructuralModel& m) { return m.kind == ModelKind::kBlockWithHole; }
bool IsLumped(const model::StructuralModel& m) { return m.kind == ModelKind::kLumped; }

std::string List(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out;
}

// The model with the parameter values of p applied (lumped: plain parameters; block: hole size).
model::StructuralModel Apply(const model::StructuralModel& model, const std::vector<std::string>& names,
                          const Eigen::VectorXd& p, const std::string& path) {
  if ((long)names.size() != p.size())
    throw InputError(path, std::to_string(names.size()) + " parameter values",
                     std::to_string(p.size()));
  for (const auto& n : names)
    if (std::string why = CheckParameterName(model, n); !why.empty())
      throw InputError(path, "expected " + why);
  model::StructuralModel m = model;
  if (IsLumped(m)) {
    auto& net = std::get<structure::LumpedNetwork>(m.spec);
    for (size_t i = 0; i < names.size(); ++i)
      for (auto& q : net.parameters)
        if (q.name == names[i]) q.value = p(static_cast<long>(i));
  } else {
    auto& spec = std::get<structure::BlockWithHoleSpec>(m.spec);
    for (size_t i = 0; i < names.size(); ++i)
      (names[i] == "Hy_percent" ? spec.Hy_percent : spec.Hx_percent) = p(static_cast<long>(i));
  }
  return m;
}

std::string Key(const std::string& model_key, const std::vector<std::string>& names,
                const Eigen::VectorXd& p) {
  std::string k = model_key;
  char buf[64];
  for (size_t i = 0; i < names.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", p(static_cast<long>(i)));
    k += "|" + names[i] + "=" + buf;
  }
  return k;
}

}  // namespace

std::vector<std::string> SampleableParameters(const model::StructuralModel& model) {
  std::vector<std::string> out;
  if (IsLumped(model)) {
    for (const auto& p : std::get<structure::LumpedNetwork>(model.spec).parameters)
      if (p.of.empty()) out.push_back(p.name);
  } else if (IsBlock(model)) {
    out = {"Hy_percent", "Hx_percent"};
  }
  return out;
}

std::string CheckParameterName(const model::StructuralModel& model, const std::string& name) {
  const std::vector<std::string> ok = SampleableParameters(model);
  if (std::find(ok.begin(), ok.end(), name) != ok.end()) return {};
  if (!IsLumped(model) && !IsBlock(model))
    return "a lumped or block_with_hole model (they have parameters to sample), not model type \"" +
           std::string(ToString(model.kind)) + "\"";
  if (IsLumped(model))
    for (const auto& q : std::get<structure::LumpedNetwork>(model.spec).parameters)
      if (q.name == name && !q.of.empty())
        return "a plain parameter (\"" + name + "\" is derived from \"" + q.of +
               "\" and follows it)";
  return std::string("a parameter of the ") + (IsLumped(model) ? "network" : "block") + " (" +
         List(ok) + "), not \"" + name + "\"";
}

SampleIo SampleIoOf(const model::StructuralModel& model) {
  SampleIo io;
  if (IsBlock(model)) {  // io rows per sample: [actuator u, sensor u]
    io.L = Eigen::MatrixXd::Zero(2, 1);
    io.L(0, 0) = 1.0;
    io.sensors = {modal::ModalSensor{1, modal::SensorKind::kDisplacement}};
    return io;
  }
  if (!IsLumped(model))
    throw InputError("model.type",
                     "a lumped or block_with_hole model (they have parameters to sample)",
                     "\"" + std::string(ToString(model.kind)) + "\"");
  std::vector<long> dofs = model.modal.actuator_dofs;
  for (const auto& s : model.modal.sensors)
    if (std::find(dofs.begin(), dofs.end(), s.dof) == dofs.end()) dofs.push_back(s.dof);
  auto row = [&](long dof) {
    return static_cast<long>(std::find(dofs.begin(), dofs.end(), dof) - dofs.begin());
  };
  io.L = Eigen::MatrixXd::Zero(static_cast<long>(dofs.size()),
                               static_cast<long>(model.modal.actuator_dofs.size()));
  for (size_t j = 0; j < model.modal.actuator_dofs.size(); ++j)
    io.L(row(model.modal.actuator_dofs[j]), (long)j) += 1.0;
  for (const auto& s : model.modal.sensors) io.sensors.push_back({row(s.dof), s.kind});
  return io;
}

void CheckParameterPoint(const model::StructuralModel& model, const std::vector<std::string>& names,
                         const Eigen::VectorXd& p, const std::string& path) {
  model::StructuralModel m = Apply(model, names, p, path);
  if (IsLumped(m)) {
    try {
      std::get<structure::LumpedNetwork>(m.spec).Validate("model.network");
    } catch (const InputError& e) {
      throw InputError(path, "parameter values for which the network is valid", e.what());
    }
  } else {
    std::get<structure::BlockWithHoleSpec>(m.spec).Validate(path);
  }
}

std::shared_ptr<const StructuralSample> SolveSample(const model::StructuralModel& model,
                                                    const std::vector<std::string>& names,
                                                    const Eigen::VectorXd& p,
                                                    std::string* message) {
  const auto t0 = std::chrono::steady_clock::now();
  model::StructuralModel m = Apply(model, names, p, "parameters");
  auto out = std::make_shared<StructuralSample>();
  out->p = p;
  modal::ModalResult r;
  std::vector<long> io_dofs, ch_dofs;
  if (IsLumped(m)) {
    const structure::LumpedMatrices lm =
        structure::AssembleLumped(std::get<structure::LumpedNetwork>(m.spec));
    out->mass_kg = lm.total_mass;
    r = modal::ComputeModes(lm.K, lm.M, m.modal.solver);
    io_dofs = m.modal.actuator_dofs;
    for (const auto& s : m.modal.sensors)
      if (std::find(io_dofs.begin(), io_dofs.end(), s.dof) == io_dofs.end())
        io_dofs.push_back(s.dof);
    for (long i = 0; i < lm.M.rows(); ++i) ch_dofs.push_back(i);
  } else {
    const structure::BlockWithHoleModel b =
        structure::BuildBlockWithHole(std::get<structure::BlockWithHoleSpec>(m.spec));
    out->mass_kg = b.fe.mass;
    modal::ModalOptions o = m.modal.solver;
    if (o.ordering.empty()) o.ordering = b.NestedDissectionOrdering();
    r = modal::ComputeModes(b.fe.K, b.fe.M, o);
    io_dofs = {b.actuator_dof, b.sensor_dof};
    ch_dofs = b.outer_boundary_dofs;
  }
  if (!r.ok()) {
    if (message) *message = r.message;
    return nullptr;
  }
  const long k = r.modes.cols();
  out->omega = r.omega;
  out->zeta = m.modal.damping.size() == 1
                  ? Eigen::VectorXd(Eigen::VectorXd::Constant(k, m.modal.damping(0)))
                  : Eigen::VectorXd(m.modal.damping.head(k));
  out->io_modes = modal::RestrictToDofs(r.modes, io_dofs);
  out->shapes = modal::RestrictToDofs(r.modes, ch_dofs);
  out->first_entry.resize(k);
  for (long c = 0; c < k; ++c)
    out->first_entry(c) = r.modes(modal::FirstSignificantEntry(r.modes.col(c)), c);
  out->residual_max = r.residual_max;
  out->solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

SampleCache& SampleCache::Global() {
  static SampleCache cache;
  return cache;
}

std::shared_ptr<const StructuralSample> SampleCache::Find(const std::string& key) const {
  if (fault::Armed()) return nullptr;  // an armed fault (tests) must reach the eigen-solver
  std::lock_guard<std::mutex> lock(mu_);
  auto it = map_.find(key);
  return it == map_.end() ? nullptr : it->second;
}

void SampleCache::Insert(const std::string& key, std::shared_ptr<const StructuralSample> sample) {
  if (fault::Armed()) return;
  std::lock_guard<std::mutex> lock(mu_);
  // A bound on memory: a block sample holds about 150 kB (boundary shapes of 8 modes).
  if (map_.size() >= 20000) map_.clear();
  map_[key] = std::move(sample);
}

void SampleCache::Clear() {
  std::lock_guard<std::mutex> lock(mu_);
  map_.clear();
}

size_t SampleCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return map_.size();
}

SampleSet SampleStructure(const model::StructuralModel& model, const std::vector<std::string>& names,
                          const Eigen::MatrixXd& points, const SamplingOptions& options,
                          const core::Control& control, double progress_from, double progress_to) {
  const auto t0 = std::chrono::steady_clock::now();
  SampleSet set;
  set.names = names;
  set.points = points;
  set.io = SampleIoOf(model);
  const size_t n = static_cast<size_t>(points.rows());
  set.samples.assign(n, nullptr);
  std::vector<size_t> todo;
  std::vector<std::string> keys(n);
  for (size_t s = 0; s < n; ++s) {
    if (!options.cache_key.empty() && options.cache) {
      keys[s] = Key(options.cache_key, names, points.row((long)s).transpose());
      set.samples[s] = options.cache->Find(keys[s]);
    }
    if (!set.samples[s]) todo.push_back(s);
  }
  // Points that occur twice are solved once.
  std::vector<std::string> messages(n);
  const bool complete = core::ParallelFor(
      todo.size(), options.threads,
      [&](size_t t) {
        const size_t s = todo[t];
        set.samples[s] = SolveSample(model, names, points.row((long)s).transpose(), &messages[s]);
        if (set.samples[s] && !keys[s].empty()) options.cache->Insert(keys[s], set.samples[s]);
      },
      control, "structural samples", progress_from, progress_to);
  set.solved = static_cast<int>(todo.size());
  set.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!complete) {
    set.ok = false;
    set.cancelled = true;
    set.message = "cancelled";
    return set;
  }
  for (size_t s = 0; s < n; ++s)
    if (!set.samples[s]) {
      set.ok = false;
      std::string where;
      for (size_t i = 0; i < names.size(); ++i)
        where += (i ? ", " : "") + names[i] + " = " + std::to_string(points((long)s, (long)i));
      set.message = "modal analysis at " + where + " failed: " + messages[s];
      return set;
    }
  return set;
}

std::vector<std::vector<int>> SelectModes(const SampleSet& set, const LocalModelOptions& options) {
  std::vector<std::vector<int>> out;
  if (set.samples.empty()) return out;
  long computed = set.samples[0]->omega.size();
  for (const auto& s : set.samples) computed = std::min(computed, (long)s->omega.size());
  const int k = options.modes > 0 ? options.modes : static_cast<int>(computed);
  if (k > computed)
    throw InputError("modes", "at most the " + std::to_string(computed) + " computed modes",
                     std::to_string(k));
  const bool given = options.reference_shapes.size() > 0;
  if (options.order == ModeOrder::kShape && !given &&
      options.reference_sample >= set.samples.size())
    throw InputError("reference_sample", "an index below " + std::to_string(set.samples.size()),
                     std::to_string(options.reference_sample));
  if (options.order == ModeOrder::kShape && given &&
      (options.reference_shapes.cols() < k ||
       options.reference_shapes.rows() != set.samples[0]->shapes.rows()))
    throw InputError(
        "reference_shapes",
        std::to_string(set.samples[0]->shapes.rows()) + " x " + std::to_string(k) + " shapes",
        std::to_string(options.reference_shapes.rows()) + " x " +
            std::to_string(options.reference_shapes.cols()));
  std::vector<int> lowest(k);
  for (int r = 0; r < k; ++r) lowest[r] = r;
  Eigen::MatrixXd reference;
  if (options.order == ModeOrder::kShape)
    reference = given ? Eigen::MatrixXd(options.reference_shapes.leftCols(k))
                      : Eigen::MatrixXd(set.samples[options.reference_sample]->shapes.leftCols(k));
  for (const auto& s : set.samples)
    out.push_back(options.order == ModeOrder::kShape
                      ? modal::OrderByShape(s->shapes.leftCols(k), reference)
                      : lowest);
  return out;
}

lti::StateSpace LocalModel(const SampleSet& set, size_t s, const std::vector<int>& modes,
                           ModeScaling scaling) {
  const StructuralSample& x = *set.samples.at(s);
  const long k = static_cast<long>(modes.size());
  modal::ModalBasis basis;
  basis.modes.resize(x.io_modes.rows(), k);
  basis.omega.resize(k);
  basis.modal_mass = Eigen::VectorXd::Ones(k);
  Eigen::VectorXd zeta(k);
  for (long r = 0; r < k; ++r) {
    const int c = modes[r];
    basis.modes.col(r) = x.io_modes.col(c);
    basis.omega(r) = x.omega(c);
    zeta(r) = x.zeta(c);
    if (scaling == ModeScaling::kFirstEntry) {  // as modal::ScaleFirstEntryToOne, on the io rows
      const double f = x.first_entry(c);
      basis.modes.col(r) /= f;
      basis.modal_mass(r) /= f * f;
    }
  }
  return modal::BuildModalStateSpace(basis, zeta, set.io.L, set.io.sensors);
}

std::vector<lti::StateSpace> LocalModels(const SampleSet& set, const LocalModelOptions& options) {
  const auto sel = SelectModes(set, options);
  std::vector<lti::StateSpace> out;
  for (size_t s = 0; s < sel.size(); ++s)
    out.push_back(LocalModel(set, s, sel[s], options.scaling));
  return out;
}

lti::StateSpace TrueModel(const SampleSet& set, size_t s) {
  std::vector<int> all(set.samples.at(s)->omega.size());
  for (size_t r = 0; r < all.size(); ++r) all[r] = static_cast<int>(r);
  return LocalModel(set, s, all, ModeScaling::kMass);
}

Eigen::MatrixXd TensorGrid(const std::vector<std::vector<double>>& values) {
  long n = 1;
  for (const auto& v : values) n *= static_cast<long>(v.size());
  Eigen::MatrixXd out(n, static_cast<long>(values.size()));
  for (long r = 0; r < n; ++r) {
    long q = r;
    for (size_t i = 0; i < values.size(); ++i) {
      const long c = static_cast<long>(values[i].size());
      out(r, static_cast<long>(i)) = values[i][q % c];
      q /= c;
    }
  }
  return out;
}

Eigen::MatrixXd TensorGrid(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                           const std::vector<int>& counts) {
  std::vector<std::vector<double>> values(counts.size());
  for (size_t i = 0; i < counts.size(); ++i) {
    const long ii = static_cast<long>(i);
    for (int c = 0; c < counts[i]; ++c)
      values[i].push_back(counts[i] == 1 ? lo(ii)
                                         : lo(ii) + (hi(ii) - lo(ii)) * c / (counts[i] - 1.0));
  }
  return TensorGrid(values);
}

}  // namespace ew::pdss
