// The structure editor: forms and drawings for the three structural model types (block with a
// hole: parameters, live mesh preview, actuator and sensor picked by clicking a node; lumped
// network: masses, springs, dampers, parameters, ground links, masses dragged in a drawing;
// beam: elements, material, nodal masses, springs and supports; mechanism: links, joints, the
// actuated angle on a slider, gravity and damping, the linkage drawn where the closure puts it).
//
// It edits a working copy of the project's "model" object. Every change validates the model at
// once (ew::ParseProject on the project's header with this model, no studies), and the
// parser's reason is shown beside the field it names; a valid edit is applied to the project,
// which validates the whole project (every study's settings against the new model), when the
// field is left (or with Apply, if auto-apply is off); what the whole project refuses is shown
// in the status line. An invalid edit is kept in the form for the user to fix, while the
// project keeps its last valid model, as the JSON editor does.
#pragma once

#include <imgui.h>

#include <functional>
#include <map>
#include <string>

#include "candidate_check.h"
#include "io/project.h"
#include "mode_shape_view.h"  // ViewPlacement
#include "structure/block_with_hole.h"

namespace ew::ui {

/// World (m, or drawing units; y up) to screen pixels of an editor drawing, equal scales.
struct DrawingMap {
  ImVec2 min, max;                   // the drawing's screen rectangle
  double x0 = 0, y0 = 0, scale = 0;  // world (x0, y0) at the bottom-left corner; pixels per unit
  ImVec2 ToScreen(double x, double y) const {
    return ImVec2((float)(min.x + (x - x0) * scale), (float)(max.y - (y - y0) * scale));
  }
  double X(float px) const { return x0 + (px - min.x) / scale; }
  double Y(float py) const { return y0 + (max.y - py) / scale; }
};

class StructureEditor {
 public:
  /// Replaces the open project by `project_text`; returns "" when applied, else the reason.
  using ApplyFn = std::function<std::string(const std::string& project_text)>;

  void Draw(const io::Project* project, bool* open, const ViewPlacement& placement, const ApplyFn& apply);
  /// The window was closed: a valid edit not applied yet is applied now (when auto-apply is on,
  /// as leaving its field would have; with it off the edit stays in the form for Apply).
  void ApplyPending(const io::Project* project, const ApplyFn& apply);

  /// The working copy and its validation (for tests and the headless screenshot).
  const io::Json& model() const { return model_; }
  const std::string& error() const { return error_; }
  const std::string& error_path() const { return error_path_; }
  /// Why the whole project refused the last applied model ("" after a successful apply).
  const std::string& apply_error() const { return apply_error_; }
  /// Where the last frame drew the model's picture (block preview, lumped or beam drawing), and
  /// the screen rectangle of the field bound to a JSON path (a lumped mass's force checkbox:
  /// the mass's path + ".force"): what scripted UI tests click.
  const DrawingMap& drawing() const { return drawing_; }
  bool FieldRect(const std::string& path, ImVec2* min, ImVec2* max) const;
  const std::map<std::string, std::pair<ImVec2, ImVec2>>& field_rects() const { return field_rects_; }
  /// The hover hint of the drawing in the last frame ("" when none), e.g. whether a study
  /// would refuse the node under the mouse; and where the last frame drew the message of the
  /// field in error (false when none was drawn).
  const std::string& hint() const { return hint_; }
  bool MessageRect(ImVec2* min, ImVec2* max) const;

 private:
  // Working copy and validation.
  void Sync(const io::Project& project);
  void Edited(bool finished);
  void Validate();
  void ApplyNow();
  void StatusBar();
  bool HasError(const std::string& path) const;
  void FieldError(const std::string& path);
  void EndTable();  // ImGui::EndTable, then the row message FieldError left for it

  // Widgets bound to the working copy; each validates on change and applies when finished.
  bool Number(const char* label, const std::string& path, io::Json& obj, const char* key, double fallback,
              const char* format = "%.6g", float width = 110.0f);
  bool Integer(const char* label, const std::string& path, io::Json& obj, const char* key, int fallback, int step);
  bool NumberOrName(const char* label, const std::string& path, io::Json& obj, const char* key);

  void BlockEditor();
  void BlockPreview(const structure::BlockWithHoleSpec& spec, ImVec2 size);
  void LumpedEditor();
  void LumpedLinks(const char* kind, const char* value_key, const char* unit);
  void ModalSection();
  void LumpedDrawing(ImVec2 size);
  void BeamEditor();
  void BeamDrawing(ImVec2 size);
  void MechanismEditor();
  void MechanismDrawing(ImVec2 size);

  const io::Project* project_ = nullptr;  // this frame's
  const ApplyFn* apply_ = nullptr;
  bool fixed_layout_ = false;
  io::Json model_;   // working copy (may be invalid)
  io::Json synced_;  // the project's model when model_ was taken from it or applied to it
  bool have_model_ = false;
  std::string error_, error_path_;  // validation of model_ (the model alone)
  std::string apply_error_;         // why the last apply failed (the whole project)
  bool pending_ = false;  // valid edits not applied yet
  bool auto_apply_ = true;

  // block
  int pick_role_ = 1;  // a click on the preview sets 0: the actuator, 1: the sensor
  structure::BlockWithHoleSpec last_block_;
  bool have_block_ = false;
  // lumped / beam drawings
  int selected_ = -1;  // mass or node highlighted in the table
  int dragging_ = -1;  // mass being dragged
  DrawingMap drawing_;
  std::map<std::string, std::pair<ImVec2, ImVec2>> field_rects_;
  CandidateCheck candidates_;  // the block's hover hint: would the project take the click?
  std::string hint_;
  // The field message of this frame: drawn once (under its row in a table) and where.
  bool message_shown_ = false;
  std::pair<ImVec2, ImVec2> message_rect_;
  struct RowMessage {
    std::string text;
    ImVec2 at;
    float wrap = 0;
  } row_message_;
};

}  // namespace ew::ui
