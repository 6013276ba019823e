#include "io/model_edits.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ew::io {

namespace {

Json& ArrayAt(Json& obj, const char* key) {
  if (!obj.contains(key) || !obj[key].is_array()) obj[key] = Json::array();
  return obj[key];
}

// 12 significant digits: a grid position i·dx prints as 0.3, not 0.30000000000000004.
double Tidy(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}

bool IsIndex(const Json& v) { return v.is_number_integer() || v.is_number_unsigned(); }

// Entry k of a list of channels (actuators or sensors) and its name in `names_key` go.
void EraseChannel(Json& model, Json& list, size_t k, const char* names_key) {
  list.erase(k);
  if (model.contains(names_key) && model[names_key].is_array() && k < model[names_key].size())
    model[names_key].erase(k);
}

void AppendName(Json& model, const char* names_key, const std::string& name) {
  if (model.contains(names_key) && model[names_key].is_array()) model[names_key].push_back(name);
}

// Actuators are dof numbers, sensors objects {"dof": d, ...}.
long DofOf(const Json& entry) {
  const Json& d = entry.is_object() ? entry.value("dof", Json()) : entry;
  return IsIndex(d) ? d.get<long>() : -1;
}
void SetDof(Json& entry, long dof) {
  if (entry.is_object())
    entry["dof"] = dof;
  else
    entry = dof;
}

// Drops the channels whose dof `drop(dof)` says, and renumbers the rest by `map(dof)`.
template <typename Drop, typename Map>
void RemapChannels(Json& model, const char* list_key, const char* names_key, Drop drop, Map map) {
  if (!model.contains("modal") || !model["modal"].contains(list_key)) return;
  Json& list = model["modal"][list_key];
  if (!list.is_array()) return;
  for (size_t k = list.size(); k-- > 0;) {
    const long d = DofOf(list[k]);
    if (d < 0) continue;
    if (drop(d))
      EraseChannel(model, list, k, names_key);
    else
      SetDof(list[k], map(d));
  }
}

void SetChannel(Json& model, const char* list_key, const char* names_key, long dof, bool on, bool sensor,
                const std::string& name) {
  Json& list = ArrayAt(model["modal"], list_key);
  for (size_t k = 0; k < list.size(); ++k)
    if (DofOf(list[k]) == dof) {
      if (!on) EraseChannel(model, list, k, names_key);
      return;  // already there
    }
  if (!on) return;
  if (sensor)
    list.push_back(Json{{"dof", dof}});
  else
    list.push_back(dof);
  AppendName(model, names_key, name);
}

std::string MassName(const Json& model, int i) {
  const Json& m = model["network"]["masses"][i];
  return m.contains("name") && m["name"].is_string() ? m["name"].get<std::string>() : "m" + std::to_string(i + 1);
}

// The entry of `list` for `node`, or list.end().
Json::iterator NodeEntry(Json& list, int node) {
  for (auto it = list.begin(); it != list.end(); ++it)
    if (it->is_object() && IsIndex(it->value("node", Json())) && (*it)["node"].get<int>() == node) return it;
  return list.end();
}

}  // namespace

// ---- lumped ----

void AddLumpedMass(Json& model, const std::string& name, double mass, double x, double y) {
  Json m = {{"name", name}, {"mass", mass}};
  if (std::isfinite(x) && std::isfinite(y)) m["position"] = {Tidy(x), Tidy(y)};
  ArrayAt(model["network"], "masses").push_back(std::move(m));
}

void RemoveLumpedMass(Json& model, int i) {
  Json& masses = ArrayAt(model["network"], "masses");
  if (i < 0 || i >= (int)masses.size()) return;
  masses.erase((size_t)i);
  for (const char* kind : {"springs", "dampers"}) {
    if (!model["network"].contains(kind)) continue;
    Json& links = model["network"][kind];
    if (!links.is_array()) continue;
    for (size_t k = links.size(); k-- > 0;) {
      Json& l = links[k];
      bool touches = false;
      for (const char* end : {"i", "j"}) {
        if (!l.contains(end) || !IsIndex(l[end])) continue;
        const int v = l[end].get<int>();
        if (v == i)
          touches = true;
        else if (v > i)
          l[end] = v - 1;
      }
      if (touches) links.erase(k);
    }
  }
  auto drop = [i](long d) { return d == i; };
  auto map = [i](long d) { return d > i ? d - 1 : d; };
  RemapChannels(model, "actuators", "input_names", drop, map);
  RemapChannels(model, "sensors", "output_names", drop, map);
}

void AddLumpedLink(Json& model, const std::string& kind, int i, int j, double value) {
  Json l = {{"i", i}};
  l["j"] = j < 0 ? Json("ground") : Json(j);
  l[kind == "dampers" ? "c" : "k"] = value;
  ArrayAt(model["network"], kind.c_str()).push_back(std::move(l));
}

void RemoveLumpedLink(Json& model, const std::string& kind, int index) {
  Json& links = ArrayAt(model["network"], kind.c_str());
  if (index >= 0 && index < (int)links.size()) links.erase((size_t)index);
}

void SetLumpedActuator(Json& model, int i, bool on) {
  SetChannel(model, "actuators", "input_names", i, on, false, "force on " + MassName(model, i));
}

void SetLumpedSensor(Json& model, int i, bool on) {
  SetChannel(model, "sensors", "output_names", i, on, true, "position of " + MassName(model, i));
}

// ---- beam ----

void AddBeamElement(Json& model) {
  Json& els = ArrayAt(model["beam"], "elements");
  els.push_back(els.empty() ? Json{{"length", 1.0}, {"rhoA", 1.0}, {"EJ", 1.0}} : els.back());
}

void RemoveBeamElement(Json& model, int e) {
  Json& els = ArrayAt(model["beam"], "elements");
  if (e < 0 || e >= (int)els.size()) return;
  els.erase((size_t)e);
  const int gone = e + 1;  // the element's far node
  for (const char* key : {"supports", "masses", "springs"}) {
    if (!model["beam"].contains(key) || !model["beam"][key].is_array()) continue;
    Json& list = model["beam"][key];
    for (size_t k = list.size(); k-- > 0;) {
      if (!list[k].is_object() || !IsIndex(list[k].value("node", Json()))) continue;
      const int n = list[k]["node"].get<int>();
      if (n == gone)
        list.erase(k);
      else if (n > gone)
        list[k]["node"] = n - 1;
    }
  }
  auto drop = [gone](long d) { return d / 2 == gone; };
  auto map = [gone](long d) { return d / 2 > gone ? d - 2 : d; };
  RemapChannels(model, "actuators", "input_names", drop, map);
  RemapChannels(model, "sensors", "output_names", drop, map);
}

void SetBeamSupport(Json& model, int node, const std::string& kind) {
  Json& list = ArrayAt(model["beam"], "supports");
  auto it = NodeEntry(list, node);
  if (kind == "free") {
    if (it != list.end()) list.erase(it);
    return;
  }
  if (it != list.end())
    (*it)["kind"] = kind;
  else
    list.push_back(Json{{"node", node}, {"kind", kind}});
}

void SetBeamNodeMass(Json& model, int node, double mass, double rotational_inertia) {
  Json& list = ArrayAt(model["beam"], "masses");
  auto it = NodeEntry(list, node);
  if (mass == 0.0 && rotational_inertia == 0.0) {
    if (it != list.end()) list.erase(it);
    return;
  }
  Json m = {{"node", node}, {"mass", mass}, {"rotational_inertia", rotational_inertia}};
  if (it != list.end())
    *it = m;
  else
    list.push_back(m);
}

void SetBeamNodeSpring(Json& model, int node, double translational, double rotational) {
  Json& list = ArrayAt(model["beam"], "springs");
  auto it = NodeEntry(list, node);
  if (translational == 0.0 && rotational == 0.0) {
    if (it != list.end()) list.erase(it);
    return;
  }
  Json s = {{"node", node}, {"translational", translational}, {"rotational", rotational}};
  if (it != list.end())
    *it = s;
  else
    list.push_back(s);
}

void SetBeamActuator(Json& model, int node, bool on) {
  SetChannel(model, "actuators", "input_names", 2L * node, on, false, "force at node " + std::to_string(node));
}

void SetBeamSensor(Json& model, int node, bool on) {
  SetChannel(model, "sensors", "output_names", 2L * node, on, true, "deflection at node " + std::to_string(node));
}

// ---- block ----

void SetBlockActuatorAt(Json& model, double x, double y) { model["block"]["actuator_at"] = {Tidy(x), Tidy(y)}; }

void SetBlockSensorAt(Json& model, double x, double y) {
  Json& b = model["block"];
  b["sensor"] = "node";
  b["sensor_at"] = {Tidy(x), Tidy(y)};
  b.erase("sensor_height");
}

}  // namespace ew::io
