#include "layout.h"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

namespace ew::ui {

namespace {

// Stacks `windows` top to bottom in the column (x, y, w, h): a collapsed window gets `title_h`,
// the others equal shares of the rest (the last open one the remainder of the division).
void Stack(const std::vector<const TiledWindow*>& windows, float x, float y, float w, float h, float title_h,
           std::map<std::string, Tile>* out) {
  if (windows.empty()) return;
  const long n = (long)windows.size();
  const long open = std::count_if(windows.begin(), windows.end(), [](const TiledWindow* t) { return !t->collapsed; });
  const float rest = std::max(0.0f, h - title_h * (float)(n - open));
  const float share = open > 0 ? std::floor(rest / (float)open) : 0.0f;
  long seen = 0;
  for (const TiledWindow* t : windows) {
    float th = title_h;
    if (!t->collapsed) th = ++seen < open ? share : rest - share * (float)(open - 1);
    (*out)[t->title] = Tile{ImVec2(x, y), ImVec2(w, th)};
    y += th;
  }
}

}  // namespace

std::map<std::string, Tile> TileWindows(ImVec2 origin, ImVec2 size, float title_h, float scale,
                                        const std::vector<TiledWindow>& windows) {
  std::map<Slot, std::vector<const TiledWindow*>> in;
  for (const TiledWindow& w : windows) in[w.slot].push_back(&w);
  const float W = std::floor(size.x), H = std::floor(size.y), x0 = std::floor(origin.x), y0 = std::floor(origin.y);
  title_h = std::ceil(title_h);
  std::map<std::string, Tile> out;

  // The log across the bottom: a share of the height, or its title bar when collapsed.
  float bottom_h = 0;
  const auto& bottom = in[Slot::kBottom];
  if (!bottom.empty()) {
    const bool all_collapsed = std::all_of(bottom.begin(), bottom.end(), [](const TiledWindow* t) { return t->collapsed; });
    bottom_h = all_collapsed ? title_h : std::min(std::floor(H * 0.4f), std::max(std::floor(100 * scale), std::floor(H * 0.18f)));
    const float w = std::floor(W / (float)bottom.size());
    for (size_t k = 0; k < bottom.size(); ++k) {
      const float wk = k + 1 == bottom.size() ? W - w * (float)k : w;
      out[bottom[k]->title] = Tile{ImVec2(x0 + w * (float)k, y0 + H - bottom_h),
                                   ImVec2(wk, bottom[k]->collapsed ? title_h : bottom_h)};
    }
  }
  const float h = H - bottom_h;

  // Columns: the left one a share of the width within limits; figures and panels halve the rest
  // (one of them alone takes all of it).
  const auto &left = in[Slot::kLeft], &centre = in[Slot::kCentre], &right = in[Slot::kRight];
  const float left_w =
      left.empty() ? 0.0f : std::clamp(std::floor(W * 0.22f), std::floor(240 * scale), std::max(std::floor(240 * scale), std::floor(W * 0.4f)));
  const float rest = std::max(0.0f, W - left_w);
  const float right_w = right.empty() ? 0.0f : centre.empty() ? rest : std::floor(rest * 0.5f);
  const float centre_w = rest - right_w;
  Stack(left, x0, y0, left_w, h, title_h, &out);
  Stack(centre, x0 + left_w, y0, centre_w, h, title_h, &out);
  Stack(right, x0 + left_w + centre_w, y0, right_w, h, title_h, &out);
  return out;
}

void Layout::BeginFrame(ImVec2 origin, ImVec2 size, float scale, const std::vector<TiledWindow>& windows, bool always) {
  std::map<std::string, Tile> tiles = TileWindows(origin, size, ImGui::GetFrameHeight(), scale, windows);
  // A slot is tiled again when a tile of one of its windows differs from the last frame's: a
  // window opened, closed or collapsed in it, or a neighbouring column or the log changed its
  // size, or the work area did.
  retile_.clear();
  slot_of_.clear();
  for (const TiledWindow& w : windows) {
    slot_of_[w.title] = w.slot;
    auto before = tiles_.find(w.title);
    auto now = tiles.find(w.title);
    const bool moved = now != tiles.end() && (before == tiles_.end() || before->second.pos.x != now->second.pos.x ||
                                              before->second.pos.y != now->second.pos.y ||
                                              before->second.size.x != now->second.size.x ||
                                              before->second.size.y != now->second.size.y);
    retile_[w.slot] = retile_[w.slot] || always || reset_ || moved;
  }
  reset_ = false;
  tiles_ = std::move(tiles);
}

bool Layout::TileOf(const std::string& title, Tile* tile, ImGuiCond* cond) const {
  auto t = tiles_.find(title);
  auto s = slot_of_.find(title);
  if (t == tiles_.end() || s == slot_of_.end() || s->second == Slot::kFloating) return false;
  *tile = t->second;
  auto r = retile_.find(s->second);
  *cond = r != retile_.end() && r->second ? ImGuiCond_Always : ImGuiCond_Appearing;
  return true;
}

bool WindowRect(const std::string& title, Tile* rect) {
  const ImGuiWindow* w = ImGui::FindWindowByName(title.c_str());
  if (!w || !w->Active) return false;
  *rect = Tile{w->Pos, w->Size};
  return true;
}

bool WindowCollapsed(const std::string& title) {
  const ImGuiWindow* w = ImGui::FindWindowByName(title.c_str());
  return w && w->Collapsed;
}

std::string FocusedWindow() {
  const ImGuiWindow* w = ImGui::GetCurrentContext()->NavWindow;
  return w ? w->RootWindow->Name : "";
}

void Layout::Place(const std::string& title) {
  Tile tile;
  ImGuiCond cond = 0;
  if (TileOf(title, &tile, &cond)) {
    ImGui::SetNextWindowPos(tile.pos, cond);
    ImGui::SetNextWindowSize(tile.size, cond);
  }
  if (raise_ == title) {
    ImGui::SetNextWindowCollapsed(false);
    ImGui::SetNextWindowFocus();
    raise_.clear();
  }
}

}  // namespace ew::ui
