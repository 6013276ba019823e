// Study "modal_sweep": eigenfrequencies of the block with a hole along the hole height Hy, with
// the thesis's shape ordering of the lowest modes and the mode switches (thesis A §6-3,
// figure 6-3).
#include <algorithm>
#include <cmath>

#include "modal/block_sweep.h"
#include "study/registry.h"
#include "study/common_settings.h"

namespace ew {

namespace {

struct SweepSettings {
  double from = 0, to = 0, step = 0;
  int keep_modes = 0, track_modes = 0;
  int nx = 0, ny = 0;  // 0: the model's mesh
};

const SettingsSchema& Schema() {
  static const SettingsSchema schema = [] {
    SettingsSchema s;
    s.Add("hy_from", SettingKind::kNumber).Range(0, 100).Unit("% of Ly").Default(5.0).Doc("first hole height");
    s.Add("hy_to", SettingKind::kNumber).Range(0, 100).Unit("% of Ly").Default(85.0).Doc("last hole height, >= hy_from");
    s.Add("hy_step", SettingKind::kPositive).Unit("% of Ly").Default(1.0).Doc("step, at most 1000 samples");
    s.Add("keep_modes", SettingKind::kInteger).Range(1, 50).Default(4)
        .Doc("modes kept per sample and re-ordered by MAC on the outer boundary against the first sample")
        .Ref("thesis A §6-3");
    s.Add("track_modes", SettingKind::kInteger).Range(1, 60).Default(6)
        .Doc("modes computed, at least keep_modes, to see a mode enter from above");
    AddBlockMeshSetting(s);
    return s;
  }();
  return schema;
}

SweepSettings ReadSettings(const io::Project& p, const io::JsonReader& s) {
  if (p.model.kind != ModelKind::kBlockWithHole)
    throw InputError(s.path(), "a project whose model is a block_with_hole for a modal_sweep",
                     "model type \"" + std::string(ToString(p.model.kind)) + "\"");
  const StudySettings in(Schema(), s, &p.model);
  SweepSettings w;
  w.from = in.Number("hy_from");
  w.to = in.Number("hy_to");
  w.step = in.Number("hy_step");
  if (w.to < w.from) s.Required("hy_to").Fail("a value >= hy_from");
  if ((w.to - w.from) / w.step > 1000) s.Required("hy_step").Fail("a step giving at most 1000 samples");
  w.keep_modes = (int)in.Integer("keep_modes");
  w.track_modes = (int)in.Integer("track_modes");
  if (w.track_modes < w.keep_modes) s.Required("track_modes").Fail("at least keep_modes");
  ReadBlockMesh(p, s, &w.nx, &w.ny);
  return w;
}

StudyResult Run(const io::Project& p, const StudySpec& spec, const RunControl& control) {
  SweepSettings w = ReadSettings(p, io::JsonReader(spec.settings, spec.path + ".settings"));
  const io::StructuralModel& sm = *p.model.structure;
  modal::BlockSweepOptions o;
  o.base = std::get<structure::BlockWithHoleSpec>(sm.spec);
  if (w.nx) { o.base.nx = w.nx; o.base.ny = w.ny; }
  for (int i = 0;; ++i) {
    double hy = w.from + i * w.step;
    if (hy > w.to + 1e-9) break;
    o.hy_percent.push_back(std::round(hy * 1e6) / 1e6);
  }
  o.keep_modes = w.keep_modes;
  o.track_modes = w.track_modes;
  o.modal = sm.modal.solver;
  if (std::string why = o.Validate(); !why.empty()) throw InputError(spec.path + ".settings", why);
  control.Report(0.02, "sweep of " + std::to_string(o.hy_percent.size()) + " samples");
  o.on_sample = [&control](size_t done, size_t total) {
    control.Report(0.02 + 0.93 * static_cast<double>(done) / static_cast<double>(total),
                   "sample " + std::to_string(done) + " of " + std::to_string(total));
    return !control.Cancelled();
  };
  modal::BlockSweepResult s = modal::SweepBlockWithHole(o);
  StudyResult r;
  if (s.status == modal::ModalStatus::kCancelled) {
    r.status = StudyStatus::kCancelled;
    r.message = "modal sweep " + s.message;
    return r;
  }
  if (!s.ok()) {
    r.status = StudyStatus::kError;
    r.message = "modal sweep failed: " + s.message;
    return r;
  }
  int kept_switches = 0;
  Table sw;
  sw.columns = {"hy_before_percent", "hy_after_percent", "mode_a", "mode_b", "mac", "within_kept_modes"};
  // A switch counts when it involves a kept mode; one partner may come from above the kept set
  // (thesis A §6-3: modes 4 and 5 at 27 -> 28 % with 4 modes kept). Switches among the extra
  // tracked modes only are listed but not counted.
  auto involves_kept = [&](const modal::ModeSwitch& x) { return std::min(x.mode_a, x.mode_b) < w.keep_modes; };
  for (const auto& x : s.switches) {
    bool kept = involves_kept(x);
    kept_switches += kept;
    sw.rows.push_back({s.hy_percent[x.sample], s.hy_percent[x.sample + 1], x.mode_a + 1, x.mode_b + 1, x.mac,
                       kept ? 1 : 0});
  }
  r.Set("mode_switches", kept_switches);
  r.Set("mode_switches_tracked", (double)s.switches.size());
  r.Set("samples", (double)s.hy_percent.size());
  r.Set("residual_max", s.residual_max);
  r.Set("sweep_seconds", s.seconds);
  int k = 0;
  for (const auto& x : s.switches) {
    if (!involves_kept(x)) continue;
    ++k;
    r.Set("switch_" + std::to_string(k) + "_hy_after_percent", s.hy_percent[x.sample + 1]);
  }
  Table freq;
  freq.columns = {"hy_percent", "mass_kg"};
  for (int m = 0; m < w.track_modes; ++m) freq.columns.push_back("f" + std::to_string(m + 1) + "_hz");
  for (size_t i = 0; i < s.hy_percent.size(); ++i) {
    std::vector<io::Json> row = {s.hy_percent[i], s.mass[i]};
    for (long m = 0; m < s.modes[i].omega.size(); ++m) row.push_back(s.modes[i].omega(m) / (2 * M_PI));
    freq.rows.push_back(std::move(row));
  }
  r.tables.emplace_back("frequencies", std::move(freq));
  r.tables.emplace_back("mode_switches", std::move(sw));

  Figure fig;
  fig.name = "frequencies";
  fig.title = "Eigenfrequencies along the hole height (thesis A figure 6-3)";
  Panel panel;
  panel.x_label = "Hy [% of Ly]";
  panel.y_label = "Frequency [Hz]";
  for (int m = 1; m < w.track_modes; ++m) {  // mode 0 is the rigid-body mode
    Series ser;
    ser.label = "mode " + std::to_string(m + 1);
    ser.kind = SeriesKind::kLineMarkers;
    for (size_t i = 0; i < s.hy_percent.size(); ++i) {
      if (m >= s.modes[i].omega.size()) continue;
      ser.x.push_back(s.hy_percent[i]);
      ser.y.push_back(s.modes[i].omega(m) / (2 * M_PI));
    }
    if (m >= w.keep_modes) ser.style = LineStyle::kDashed;
    panel.series.push_back(std::move(ser));
  }
  // A dashed line halfway between the samples of each counted switch, noted with the modes
  // that exchange places (1-based, as in the table).
  for (const auto& x : s.switches)
    if (involves_kept(x))
      panel.marker_lines.push_back({0.5 * (s.hy_percent[x.sample] + s.hy_percent[x.sample + 1]),
                                    panel.marker_lines.empty() ? "mode switch" : "", 7,
                                    std::to_string(x.mode_a + 1) + "<->" + std::to_string(x.mode_b + 1)});
  fig.panels.push_back(std::move(panel));
  r.figures.push_back(std::move(fig));
  control.Report(1.0, "done");
  return r;
}

}  // namespace

StudyType ModalSweepStudyType() {
  StudyType t;
  t.type = "modal_sweep";
  t.description = "Eigenfrequencies of the block with a hole along Hy, shape ordering and mode switches";
  t.figures = {"frequencies"};
  t.settings = Schema();
  t.validate = [](const io::Project& p, const io::JsonReader& s) { ReadSettings(p, s); };
  t.run = Run;
  return t;
}
EW_REGISTER_STUDY_TYPE(ModalSweepStudyType);

}  // namespace ew
