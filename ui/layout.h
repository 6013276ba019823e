// The workbench's tiled layout (issue 14). The work area below the menu bar is cut into slots
// that follow the window size: the project and its studies on the left, figures in the middle
// (Bode plot, mode shapes, study results), editors and panels on the right (structure editor,
// study panels, solver progress) and the log across the bottom. The open windows of a slot are
// stacked top to bottom with equal heights; a collapsed window keeps its title bar and gives
// the rest to the others (a collapsed log gives its height to every slot above it).
//
// A slot is tiled again when the tile of one of its windows changes: a window opened, closed or
// collapsed in it (so a window opens into its tile and its neighbours make room), a neighbouring
// column or the log changed size, or the work area did; every slot after Reset (View > Reset
// layout). In between, windows can be moved and resized freely. Windows of the floating slot (About, dialogs) are never placed.
#pragma once

#include <imgui.h>

#include <map>
#include <string>
#include <vector>

namespace ew::ui {

enum class Slot { kLeft, kCentre, kRight, kBottom, kFloating };

/// A screen rectangle in pixels.
struct Tile {
  ImVec2 pos, size;
  ImVec2 max() const { return ImVec2(pos.x + size.x, pos.y + size.y); }
};

/// An open window as the layout sees it.
struct TiledWindow {
  std::string title;
  Slot slot = Slot::kFloating;
  bool collapsed = false;
};

/// The tiles of `windows` (in the View menu's order) in the work area at `origin` of `size`:
/// whole pixels, no two overlapping, all inside the work area. `title_h` is the height of a
/// collapsed window (its title bar), `scale` the UI scale (minimum sizes scale with it).
std::map<std::string, Tile> TileWindows(ImVec2 origin, ImVec2 size, float title_h, float scale,
                                        const std::vector<TiledWindow>& windows);

/// The rectangle of window `title` in this frame (call after the windows were drawn; false if
/// it was not drawn), and whether it is collapsed: what the workbench and its tests read.
bool WindowRect(const std::string& title, Tile* rect);
bool WindowCollapsed(const std::string& title);
/// The title of the window that has the keyboard focus ("" for none).
std::string FocusedWindow();

class Layout {
 public:
  /// Starts a frame: the work area and the windows open in it this frame. `always` places every
  /// window every frame (the headless screenshot's fixed layout).
  void BeginFrame(ImVec2 origin, ImVec2 size, float scale, const std::vector<TiledWindow>& windows, bool always);
  /// Call right before the window's Begin: sets its tile when its slot is tiled this frame, and
  /// focus (uncollapsed) when Raise asked for it.
  void Place(const std::string& title);
  /// The window's tile and the condition to set it with (ImGuiCond_Always when its slot is
  /// tiled this frame, else ImGuiCond_Appearing), for windows that place themselves; false for
  /// a window the layout does not tile.
  bool TileOf(const std::string& title, Tile* tile, ImGuiCond* cond) const;
  /// Brings an open window to the front and focuses it on its next Begin.
  void Raise(const std::string& title) { raise_ = title; }
  /// Tiles every window again on the next frame.
  void Reset() { reset_ = true; }

 private:
  std::map<std::string, Tile> tiles_;  // of this frame (before BeginFrame: of the last one)
  std::map<Slot, bool> retile_;         // this frame
  std::map<std::string, Slot> slot_of_;
  bool reset_ = true;
  std::string raise_;
};

}  // namespace ew::ui
