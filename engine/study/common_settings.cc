#include "study/common_settings.h"

#include "optim/solver.h"
#include "structure/mesh_budget.h"

namespace ew {

const EnumNames<pdss::ModeOrder>& ModeOrderNames() {
  static const EnumNames<pdss::ModeOrder> t = {{pdss::ModeOrder::kFrequency, "frequency"},
                                               {pdss::ModeOrder::kShape, "shape"}};
  return t;
}

const EnumNames<pdss::ModeScaling>& ModeScalingNames() {
  static const EnumNames<pdss::ModeScaling> t = {{pdss::ModeScaling::kMass, "mass"},
                                                 {pdss::ModeScaling::kFirstEntry, "first_entry"}};
  return t;
}

const EnumNames<pdss::Underdetermined>& UnderdeterminedNames() {
  static const EnumNames<pdss::Underdetermined> t = {
      {pdss::Underdetermined::kMinimumNorm, "minimum_norm"},
      {pdss::Underdetermined::kMinimumNormScaled, "minimum_norm_scaled"},
      {pdss::Underdetermined::kBasic, "basic"}};
  return t;
}

std::vector<std::string> SolverChoices() {
  std::vector<std::string> n = {"auto"};
  for (const auto& b : optim::AllSolvers()) n.push_back(b->name());
  return n;
}

void AddBlockMeshSetting(SettingsSchema& s) {
  s.Add("mesh", SettingKind::kCustom).Type("[nx, ny], odd integers >= 3")
      .DefaultText("the model's mesh").Doc("block_with_hole only: the mesh of the study's structure");
}

void ReadBlockMesh(const io::Project& p, const io::JsonReader& s, int* nx, int* ny) {
  const auto v = s.Optional("mesh");
  if (!v) return;
  if (p.model.kind != ModelKind::kBlockWithHole) v->Fail("no mesh (the model is not a block_with_hole)");
  const Eigen::VectorXd m = v->Vector(2);
  const int x = (int)m[0], y = (int)m[1];
  if (m[0] != x || m[1] != y || x < 3 || y < 3 || x % 2 == 0 || y % 2 == 0)
    v->Fail("[nx, ny] with odd integers >= 3");
  structure::CheckMeshFitsMemory(x, y, v->path());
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

namespace {
io::Json Pair(const cso::Interval& i) { return io::Json::array({i.lower, i.upper}); }
}  // namespace

void AddCsoCommonSettings(SettingsSchema& s, const cso::CsoOptions& d) {
  s.Add("bounds", SettingKind::kObject).Doc("bounds of the optimization variables").Ref("thesis A eq. (2-16)");
  s.Add("bounds.<parameter>", SettingKind::kInterval).Default(Pair(d.p)).Doc("of the structural parameter");
  s.Add("bounds.Kp", SettingKind::kInterval).Default(Pair(d.kp)).Doc("of the controller gain");
  s.Add("bounds.omega_c", SettingKind::kInterval).Unit("rad/s").Default(Pair(d.omega_c)).Doc("of the lead frequency");
  s.Add("bounds.omega_b", SettingKind::kInterval).Unit("rad/s").Default(Pair(d.omega_b)).Doc("of the bandwidth");
  s.Add("weight", SettingKind::kObject).Doc("the performance weight Wp").Ref("thesis A eq. (2-8)");
  s.Add("weight.A", SettingKind::kPositive).Default(d.A).Doc("low-frequency bound of |S|");
  s.Add("weight.M", SettingKind::kPositive).Default(d.M).Doc("high-frequency bound of |S|");
  s.Add("exchange", SettingKind::kObject).Doc("frequency exchange of the semi-infinite H∞ constraint");
  s.Add("exchange.w_min", SettingKind::kPositive).Unit("rad/s").Default(d.w_min).Doc("low end of the frequency grid");
  s.Add("exchange.w_max", SettingKind::kPositive).Unit("rad/s").Default(d.w_max).Doc("high end of the frequency grid");
  s.Add("exchange.initial_frequencies", SettingKind::kInteger).Range(2, 10000).Default(d.initial_frequencies)
      .Doc("frequencies of the initial log grid");
  s.Add("exchange.max_exchange_rounds", SettingKind::kInteger).Range(1, 1000).Default(d.max_exchange_rounds)
      .Doc("rounds of adding the worst frequency");
  s.Add("exchange.hinf_tolerance", SettingKind::kPositive).Default(d.hinf_tolerance)
      .Doc("accepted excess of ‖Wp S‖∞ over 1");
  s.Add("solver", SettingKind::kChoice).Choices(SolverChoices()).Default(d.solver)
      .Doc("NLP backend (auto: the first available)");
  s.Add("seed", SettingKind::kInteger).Range(0, double(1LL << 53)).Default(d.seed).Doc("seed of the random starts");
}

void ReadCsoCommon(const StudySettings& in, cso::CsoOptions& o) {
  auto interval = [&](const char* key) {
    const auto [lo, hi] = in.Interval(key);
    return cso::Interval{lo, hi};
  };
  o.p = interval("bounds.<parameter>");
  o.kp = interval("bounds.Kp");
  o.omega_c = interval("bounds.omega_c");
  o.omega_b = interval("bounds.omega_b");
  o.A = in.Number("weight.A");
  o.M = in.Number("weight.M");
  o.w_min = in.Number("exchange.w_min");
  o.w_max = in.Number("exchange.w_max");
  o.initial_frequencies = (int)in.Integer("exchange.initial_frequencies");
  o.max_exchange_rounds = (int)in.Integer("exchange.max_exchange_rounds");
  o.hinf_tolerance = in.Number("exchange.hinf_tolerance");
  o.solver = in.String("solver");
  o.seed = (std::uint64_t)in.Integer("seed");
}

void AddPdssFamilySettings(SettingsSchema& s, const cso::PdssFamilyOptions& d, bool with_ordering,
                           const std::string& samples_text, const std::string& modes_text) {
  io::Json samples = io::Json::array();
  for (double x : d.samples) samples.push_back(x);
  s.Add("pdss", SettingKind::kObject).Doc("the PDSS model of the structure").Ref("thesis A ch. 4");
  auto& sam = s.Add("pdss.samples", SettingKind::kNumbers)
                  .Doc("parameter values of the local models, increasing, at least 2");
  if (samples_text.empty()) sam.Default(samples);
  else sam.DefaultText(samples_text);
  s.Add("pdss.order", SettingKind::kInteger).Range(0, 8).Default(d.order).Doc("polynomial order mo");
  s.Add("pdss.modes", SettingKind::kCustom).Type("integer 1 … the modes the model computes")
      .DefaultText(modes_text.empty() ? "all computed" : modes_text).Doc("modes per local model");
  s.Add("pdss.scaling", SettingKind::kChoice).Choices(NamesOf(ModeScalingNames()))
      .Default(NameOf(ModeScalingNames(), d.local.scaling)).Doc("mode scaling").Ref("thesis A §3-2, eq. (3-14)");
  s.Add("pdss.underdetermined", SettingKind::kChoice).Choices(NamesOf(UnderdeterminedNames()))
      .Default(NameOf(UnderdeterminedNames(), d.fit.underdetermined))
      .Doc("fit of an element with fewer samples than coefficients").Ref("thesis A eq. (4-13)");
  if (with_ordering)
    s.Add("pdss.ordering", SettingKind::kChoice).Choices(NamesOf(ModeOrderNames()))
        .Default(NameOf(ModeOrderNames(), d.local.order)).Doc("mode ordering of the local models")
        .Ref("thesis A §3-3");
}

void ReadPdssFamily(const StudySettings& in, const model::StructuralModel& model,
                    const std::string& parameter, bool with_ordering, cso::PdssFamilyOptions& o) {
  if (in.Has("pdss.samples")) {
    const std::vector<double> x = in.Numbers("pdss.samples");
    const io::JsonReader v = in.Reader("pdss.samples");
    if (x.size() < 2) v.Fail("at least 2 sample values");
    for (size_t k = 0; k < x.size(); ++k) {
      if (k > 0 && !(x[k] > x[k - 1])) v.At(k).Fail("a value larger than the previous one");
      pdss::CheckParameterPoint(model, {parameter}, Eigen::VectorXd::Constant(1, x[k]),
                                v.path() + "[" + std::to_string(k) + "]");
    }
    o.samples = x;
  }
  o.order = (int)in.Integer("pdss.order");
  if (in.Has("pdss.modes"))
    o.local.modes = (int)in.Reader("pdss.modes").IntegerInRange(1, model.modal.solver.num_modes);
  if (with_ordering) o.local.order = ValueOf(ModeOrderNames(), in.String("pdss.ordering"));
  o.local.scaling = ValueOf(ModeScalingNames(), in.String("pdss.scaling"));
  o.fit.underdetermined = ValueOf(UnderdeterminedNames(), in.String("pdss.underdetermined"));
}

}  // namespace ew
