#include "structure/structure_json.h"

namespace ew::structure {

namespace {

LumpedValue ReadValue(const io::JsonReader& v, bool positive) {
  if (v.value().is_string()) return LumpedValue::Param(v.String());
  if (!v.value().is_number())
    v.Fail(positive ? "a positive number or the name of a parameter"
                    : "a number or the name of a parameter");
  return LumpedValue::Of(positive ? v.PositiveNumber() : v.NonNegativeNumber());
}

int ReadMassIndex(const io::JsonReader& v, long n, bool allow_ground) {
  const std::string want = "a mass index in [0, " + std::to_string(n - 1) + "]" +
                           (allow_ground ? " or \"ground\"" : "");
  if (allow_ground && v.value().is_string()) {
    if (v.String() != "ground") v.Fail(want);
    return kGround;
  }
  if (!v.value().is_number_integer() && !v.value().is_number_unsigned()) v.Fail(want);
  const long long i = v.Integer();
  if (i < 0 || i >= n) v.Fail(want);
  return static_cast<int>(i);
}

std::vector<LumpedLink> ReadLinks(const io::JsonReader& in, const char* key, const char* value_key,
                                  long n) {
  std::vector<LumpedLink> out;
  auto list = in.Optional(key);
  if (!list) return out;
  for (size_t l = 0; l < list->ArraySize(); ++l) {
    io::JsonReader e = list->At(l);
    e.RejectUnknownKeys({"i", "j", value_key});
    LumpedLink link;
    link.i = ReadMassIndex(e.Required("i"), n, false);
    link.j = ReadMassIndex(e.Required("j"), n, true);
    if (link.i == link.j) e.Required("j").Fail("a mass other than i, or \"ground\"");
    link.value = ReadValue(e.Required(value_key), false);
    out.push_back(link);
  }
  return out;
}

double OptionalNumber(const io::JsonReader& in, const char* key, double fallback,
                      bool positive) {
  auto v = in.Optional(key);
  if (!v) return fallback;
  return positive ? v->PositiveNumber() : v->NonNegativeNumber();
}

}  // namespace

LumpedNetwork ParseLumped(const io::JsonReader& in) {
  in.RejectUnknownKeys({"parameters", "masses", "springs", "dampers"});
  LumpedNetwork net;
  if (auto params = in.Optional("parameters")) {
    for (size_t i = 0; i < params->ArraySize(); ++i) {
      io::JsonReader p = params->At(i);
      p.RejectUnknownKeys({"name", "value", "of", "center", "coefficients"});
      LumpedParameter par;
      par.name = p.Required("name").String();
      if (auto of = p.Optional("of")) {
        par.of = of->String();
        if (auto c = p.Optional("center")) par.center = c->Number();
        Eigen::VectorXd coef = p.Required("coefficients").Vector();
        if (coef.size() == 0) p.Required("coefficients").Fail("at least one coefficient");
        par.coefficients.assign(coef.data(), coef.data() + coef.size());
        if (p.Has("value")) p.Required("value").Fail("no value (the parameter is derived)");
      } else {
        par.value = p.Required("value").Number();
      }
      net.parameters.push_back(par);
    }
  }
  io::JsonReader masses = in.Required("masses");
  const size_t n = masses.ArraySize();
  for (size_t i = 0; i < n; ++i) {
    io::JsonReader m = masses.At(i);
    m.RejectUnknownKeys({"name", "mass", "position"});
    std::string name = m.Has("name") ? m.Required("name").String() : "m" + std::to_string(i + 1);
    net.AddMass(name, ReadValue(m.Required("mass"), true));
    if (auto pos = m.Optional("position")) {  // drawing only
      Eigen::VectorXd xy = pos->Vector(2);
      net.masses.back().draw_x = xy[0];
      net.masses.back().draw_y = xy[1];
    }
  }
  net.springs = ReadLinks(in, "springs", "k", static_cast<long>(n));
  net.dampers = ReadLinks(in, "dampers", "c", static_cast<long>(n));
  net.Validate(in.path());  // parameter names, masses given by parameters
  return net;
}

BeamModel ParseBeam(const io::JsonReader& in) {
  in.RejectUnknownKeys({"elements", "supports", "masses", "springs"});
  BeamModel beam;
  io::JsonReader els = in.Required("elements");
  for (size_t i = 0; i < els.ArraySize(); ++i) {
    io::JsonReader e = els.At(i);
    e.RejectUnknownKeys({"length", "rhoA", "EJ"});
    beam.elements.push_back({e.Required("length").PositiveNumber(),
                             e.Required("rhoA").PositiveNumber(),
                             e.Required("EJ").PositiveNumber()});
  }
  if (beam.elements.empty()) els.Fail("at least one element");
  const long last = beam.nodes() - 1;
  if (auto sup = in.Optional("supports"))
    for (size_t i = 0; i < sup->ArraySize(); ++i) {
      io::JsonReader s = sup->At(i);
      s.RejectUnknownKeys({"node", "kind"});
      const int node = static_cast<int>(s.Required("node").IntegerInRange(0, last));
      const std::string kind = s.Required("kind").OneOf({"free", "pinned", "clamped"});
      beam.supports.push_back({node, kind == "free"     ? BeamSupport::kFree
                                     : kind == "pinned" ? BeamSupport::kPinned
                                                        : BeamSupport::kClamped});
    }
  if (auto ms = in.Optional("masses"))
    for (size_t i = 0; i < ms->ArraySize(); ++i) {
      io::JsonReader m = ms->At(i);
      m.RejectUnknownKeys({"node", "mass", "rotational_inertia"});
      beam.masses.push_back({static_cast<int>(m.Required("node").IntegerInRange(0, last)),
                             OptionalNumber(m, "mass", 0.0, false),
                             OptionalNumber(m, "rotational_inertia", 0.0, false)});
    }
  if (auto ss = in.Optional("springs"))
    for (size_t i = 0; i < ss->ArraySize(); ++i) {
      io::JsonReader s = ss->At(i);
      s.RejectUnknownKeys({"node", "translational", "rotational"});
      beam.springs.push_back({static_cast<int>(s.Required("node").IntegerInRange(0, last)),
                              OptionalNumber(s, "translational", 0.0, false),
                              OptionalNumber(s, "rotational", 0.0, false)});
    }
  beam.Validate(in.path());
  return beam;
}

BlockWithHoleSpec ParseBlockWithHole(const io::JsonReader& in) {
  in.RejectUnknownKeys({"Lx", "Ly", "depth", "rho", "E", "nu", "Hx_percent", "Hy_percent", "nx",
                        "ny", "sensor", "sensor_height", "sensor_at", "actuator_at"});
  BlockWithHoleSpec s;
  s.Lx = OptionalNumber(in, "Lx", s.Lx, true);
  s.Ly = OptionalNumber(in, "Ly", s.Ly, true);
  s.depth = OptionalNumber(in, "depth", s.depth, true);
  s.material.rho = OptionalNumber(in, "rho", s.material.rho, true);
  s.material.E = OptionalNumber(in, "E", s.material.E, true);
  if (auto nu = in.Optional("nu")) s.material.nu = nu->Number();
  if (auto v = in.Optional("Hx_percent")) s.Hx_percent = v->Number();
  if (auto v = in.Optional("Hy_percent")) s.Hy_percent = v->Number();
  if (auto v = in.Optional("nx")) s.nx = static_cast<int>(v->IntegerInRange(3, 100001));
  if (auto v = in.Optional("ny")) s.ny = static_cast<int>(v->IntegerInRange(3, 100001));
  if (auto v = in.Optional("sensor")) {
    const std::string kind = v->OneOf({"top_right", "right_edge", "node"});
    s.sensor = kind == "top_right"    ? BlockSensor::kTopRight
               : kind == "right_edge" ? BlockSensor::kRightEdgeHeight
                                      : BlockSensor::kNode;
  }
  s.sensor_height = OptionalNumber(in, "sensor_height", s.sensor_height, false);
  if (s.sensor == BlockSensor::kNode) {
    Eigen::VectorXd at = in.Required("sensor_at").Vector(2);
    s.sensor_x = at[0];
    s.sensor_y = at[1];
  } else if (in.Has("sensor_at")) {
    in.Required("sensor_at").FailMessage("a sensor position is only used with \"sensor\": \"node\"");
  }
  if (auto v = in.Optional("actuator_at")) {
    Eigen::VectorXd at = v->Vector(2);
    s.actuator_x = at[0];
    s.actuator_y = at[1];
  }
  s.Validate(in.path());
  return s;
}

}  // namespace ew::structure
