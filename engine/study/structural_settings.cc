#include "study/structural_settings.h"

#include <algorithm>
#include <vector>

#include "core/input_error.h"
#include "optim/solver.h"
#include "pdss/sampling.h"

namespace ew {

void ReadBlockMesh(const io::Project& p, const io::JsonReader& s, int* nx, int* ny) {
  const auto v = s.Optional("mesh");
  if (!v) return;
  if (p.model.kind != ModelKind::kBlockWithHole) v->Fail("no mesh (the model is not a block_with_hole)");
  const Eigen::VectorXd m = v->Vector(2);
  const int x = (int)m[0], y = (int)m[1];
  if (m[0] != x || m[1] != y || x < 3 || y < 3 || x % 2 == 0 || y % 2 == 0)
    v->Fail("[nx, ny] with odd integers >= 3");
  *nx = x;
  *ny = y;
}

model::StructuralModel StructuralModelOnMesh(const io::Project& p, int nx, int ny) {
  model::StructuralModel m = *p.model.structure;
  if (nx) {
    auto& spec = std::get<structure::BlockWithHoleSpec>(m.spec);
    spec.nx = nx;
    spec.ny = ny;
  }
  return m;
}

cso::Interval ReadInterval(const io::JsonReader& r) {
  const Eigen::VectorXd v = r.Vector(2);
  if (!(v[1] > v[0])) r.Fail("[lower, upper] with lower < upper");
  return {v[0], v[1]};
}

void ReadCsoCommon(const io::JsonReader& s, const std::string& parameter, cso::CsoOptions& o) {
  if (auto b = s.Optional("bounds")) {
    b->RejectUnknownKeys({parameter, "Kp", "omega_c", "omega_b"});
    if (auto v = b->Optional(parameter)) o.p = ReadInterval(*v);
    if (auto v = b->Optional("Kp")) o.kp = ReadInterval(*v);
    if (auto v = b->Optional("omega_c")) o.omega_c = ReadInterval(*v);
    if (auto v = b->Optional("omega_b")) o.omega_b = ReadInterval(*v);
  }
  if (auto wt = s.Optional("weight")) {
    wt->RejectUnknownKeys({"A", "M"});
    if (auto v = wt->Optional("A")) o.A = v->PositiveNumber();
    if (auto v = wt->Optional("M")) o.M = v->PositiveNumber();
  }
  if (auto ex = s.Optional("exchange")) {
    ex->RejectUnknownKeys({"w_min", "w_max", "initial_frequencies", "max_exchange_rounds", "hinf_tolerance"});
    if (auto v = ex->Optional("w_min")) o.w_min = v->PositiveNumber();
    if (auto v = ex->Optional("w_max")) o.w_max = v->PositiveNumber();
    if (auto v = ex->Optional("initial_frequencies")) o.initial_frequencies = (int)v->IntegerInRange(2, 10000);
    if (auto v = ex->Optional("max_exchange_rounds")) o.max_exchange_rounds = (int)v->IntegerInRange(1, 1000);
    if (auto v = ex->Optional("hinf_tolerance")) o.hinf_tolerance = v->PositiveNumber();
  }
  if (auto v = s.Optional("solver")) {
    o.solver = v->String();
    std::vector<std::string> names = {"auto"};
    for (const auto& b : optim::AllSolvers()) names.push_back(b->name());
    if (std::find(names.begin(), names.end(), o.solver) == names.end()) {
      std::string l;
      for (const auto& n : names) l += (l.empty() ? "\"" : ", \"") + n + "\"";
      v->Fail("one of " + l);
    }
  }
  if (auto v = s.Optional("seed")) o.seed = (std::uint64_t)v->IntegerInRange(0, 1LL << 53);
}

void ReadPdssFamily(const io::JsonReader& q, const model::StructuralModel& model,
                    const std::string& parameter, bool with_ordering, cso::PdssFamilyOptions& o) {
  std::vector<std::string> keys = {"samples", "order", "modes", "scaling", "underdetermined"};
  if (with_ordering) keys.push_back("ordering");
  q.RejectUnknownKeys(keys);
  if (auto v = q.Optional("samples")) {
    const Eigen::VectorXd x = v->Vector();
    if (x.size() < 2) v->Fail("at least 2 sample values");
    for (long k = 0; k < x.size(); ++k) {
      if (k > 0 && !(x[k] > x[k - 1])) v->At(k).Fail("a value larger than the previous one");
      pdss::CheckParameterPoint(model, {parameter}, Eigen::VectorXd::Constant(1, x[k]),
                                v->path() + "[" + std::to_string(k) + "]");
    }
    o.samples.assign(x.data(), x.data() + x.size());
  }
  if (auto v = q.Optional("order")) o.order = (int)v->IntegerInRange(0, 8);
  if (auto v = q.Optional("modes")) o.local.modes = (int)v->IntegerInRange(1, model.modal.solver.num_modes);
  if (with_ordering)
    if (auto v = q.Optional("ordering"))
      o.local.order = v->OneOf({"frequency", "shape"}) == std::string("shape") ? pdss::ModeOrder::kShape
                                                                                 : pdss::ModeOrder::kFrequency;
  if (auto v = q.Optional("scaling"))
    o.local.scaling = v->OneOf({"mass", "first_entry"}) == std::string("mass") ? pdss::ModeScaling::kMass
                                                                                : pdss::ModeScaling::kFirstEntry;
  if (auto v = q.Optional("underdetermined")) {
    const std::string u = v->OneOf({"minimum_norm", "minimum_norm_scaled", "basic"});
    o.fit.underdetermined = u == "basic"          ? pdss::Underdetermined::kBasic
                            : u == "minimum_norm" ? pdss::Underdetermined::kMinimumNorm
                                                  : pdss::Underdetermined::kMinimumNormScaled;
  }
}

}  // namespace ew
