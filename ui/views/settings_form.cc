// The settings form of every study type, generated from its schema (engine/study/
// settings_schema.h): one field per setting, grouped by block, its default from the engine shown
// as the field's hint (an empty field takes the default), its kind, unit, range, one-line doc and
// thesis reference as the tooltip. Apply hands the edited settings to the workbench, which checks
// them as a project load does; a rejected edit keeps the fields and shows the engine's message.
// Registered as the "Study settings" panel of every study type that has settings.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <map>
#include <string>

#include "views/study_view.h"

namespace ew::ui {

namespace {

std::string Parent(const std::string& key) {
  const size_t dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

int Depth(const std::string& key) {
  int d = 0;
  for (char c : key) d += c == '.';
  return d;
}

bool IsText(SettingKind k) { return k == SettingKind::kString || k == SettingKind::kChoice; }

// The value at a dotted key of `settings`, or null.
const io::Json* At(const io::Json& settings, const std::string& key) {
  const io::Json* at = &settings;
  size_t from = 0;
  while (true) {
    const size_t dot = key.find('.', from);
    const std::string part = key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
    if (dot == std::string::npos) return at;
    from = dot + 1;
  }
}

void Put(io::Json& settings, const std::string& key, io::Json value) {
  io::Json* at = &settings;
  size_t from = 0;
  for (size_t dot = key.find('.'); dot != std::string::npos; from = dot + 1, dot = key.find('.', from)) {
    io::Json& next = (*at)[key.substr(from, dot - from)];
    if (!next.is_object()) next = io::Json::object();
    at = &next;
  }
  (*at)[key.substr(from)] = std::move(value);
}

class SettingsForm final : public StudyView {
 public:
  bool Serves(const std::string& type) const override {
    const StudyType* t = FindStudyType(type);
    return t && !t->settings.empty();
  }
  const char* panel_title() const override { return "Study settings"; }

  void DrawPanel(const StudySpec& spec, const StudyResult* last, bool running,
                 const StudyViewHooks& hooks) override {
    const StudyType* type = FindStudyType(spec.type);
    if (!type) return;
    if (spec.name != study_ || spec.settings.dump() != loaded_) Load(spec, *type);
    ImGui::Text("%s (%s): %s", spec.name.c_str(), spec.type.c_str(), type->description.c_str());
    ImGui::TextDisabled("An empty field takes the engine's default (shown greyed). Hover a name for its meaning.");
    const SettingsContext context = type->settings.Context(Edited(*type, nullptr));
    if (ImGui::BeginTable("settings", 2, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
      ImGui::TableSetupColumn("setting", ImGuiTableColumnFlags_WidthFixed, 230);
      ImGui::TableSetupColumn("value");
      for (const Setting& s : type->settings.settings()) Row(s, context.Resolve(s.key));
      ImGui::EndTable();
    }
    ImGui::BeginDisabled(running);
    if (ImGui::Button("Apply")) Apply(*type, hooks, false);
    ImGui::SameLine();
    if (ImGui::Button("Apply and run")) Apply(*type, hooks, true);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Revert")) Load(spec, *type);
    if (!error_.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", error_.c_str());
  }

 private:
  void Load(const StudySpec& spec, const StudyType& type) {
    study_ = spec.name;
    loaded_ = spec.settings.dump();
    fields_.clear();
    const SettingsContext c = type.settings.Context(spec.settings);
    for (const Setting& s : type.settings.settings()) {
      if (s.kind == SettingKind::kObject) continue;
      const std::string key = c.Resolve(s.key);
      const io::Json* v = At(spec.settings, key);
      if (!v) continue;
      fields_[s.key] = IsText(s.kind) && v->is_string() ? v->get<std::string>() : v->dump();
    }
    error_.clear();
  }

  void Row(const Setting& s, const std::string& key) {
    ImGui::PushID(s.key.c_str());
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Indent(14.0f * Depth(s.key));
    const std::string name = s.key.substr(Parent(s.key).empty() ? 0 : Parent(s.key).size() + 1);
    const std::string label = name == "<parameter>" ? key.substr(key.rfind('.') + 1) : name;
    if (s.kind == SettingKind::kObject) ImGui::TextDisabled("%s", label.c_str());
    else ImGui::TextUnformatted(label.c_str());
    if (ImGui::IsItemHovered()) {
      std::string tip = s.TypeText();
      if (!s.doc.empty()) tip += "\n" + s.doc;
      if (!s.reference.empty()) tip += "\n" + s.reference;
      ImGui::SetTooltip("%s", tip.c_str());
    }
    ImGui::Unindent(14.0f * Depth(s.key));
    ImGui::TableNextColumn();
    if (s.kind != SettingKind::kObject) Field(s);
    ImGui::PopID();
  }

  void Field(const Setting& s) {
    std::string& text = fields_[s.key];
    ImGui::SetNextItemWidth(-1);
    if (s.kind == SettingKind::kChoice || s.kind == SettingKind::kBoolean) {
      const std::vector<std::string> options =
          s.kind == SettingKind::kBoolean ? std::vector<std::string>{"true", "false"} : s.choices;
      const std::string preview = text.empty() ? "default: " + s.DefaultTextOrValue() : text;
      if (ImGui::BeginCombo("##v", preview.c_str())) {
        if (ImGui::Selectable(("default: " + s.DefaultTextOrValue()).c_str(), text.empty())) text.clear();
        for (const auto& o : options)
          if (ImGui::Selectable(o.c_str(), text == o)) text = o;
        ImGui::EndCombo();
      }
      return;
    }
    ImGui::InputTextWithHint("##v", s.DefaultTextOrValue().c_str(), &text);
  }

  // The settings the fields give: the given ones; an empty field is left out (its default holds).
  // `error` (may be null) receives the first field that is not a JSON value.
  io::Json Edited(const StudyType& type, std::string* error) const {
    io::Json out = io::Json::object();
    // Placeholders first resolve with the written parameter (a top-level string field).
    io::Json top = io::Json::object();
    for (const auto& [k, v] : fields_)
      if (!v.empty() && Parent(k).empty()) top[k] = v;
    const SettingsContext c = type.settings.Context(top);
    for (const Setting& s : type.settings.settings()) {
      auto it = fields_.find(s.key);
      if (s.kind == SettingKind::kObject || it == fields_.end() || it->second.empty()) continue;
      io::Json value;
      if (IsText(s.kind)) {
        value = it->second;
      } else {
        value = io::Json::parse(it->second, nullptr, false);
        if (value.is_discarded()) {
          if (error && error->empty()) *error = c.Resolve(s.key) + ": not a JSON value: " + it->second;
          continue;
        }
      }
      Put(out, c.Resolve(s.key), std::move(value));
    }
    return out;
  }

  void Apply(const StudyType& type, const StudyViewHooks& hooks, bool run) {
    error_.clear();
    const io::Json settings = Edited(type, &error_);
    if (!error_.empty()) return;
    error_ = hooks.apply ? hooks.apply(settings) : "";
    if (error_.empty() && run && hooks.run) hooks.run();
  }

  std::string study_, loaded_;
  std::map<std::string, std::string> fields_;  // by declared key: the JSON text (text kinds: raw)
  std::string error_;
};
EW_REGISTER_STUDY_VIEW(SettingsForm);

}  // namespace

}  // namespace ew::ui
