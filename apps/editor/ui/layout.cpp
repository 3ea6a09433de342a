// The default layout, in columns:
//   | hierarchy | viewport            | emitter   |
//   |           |                     | workspace |
//   |-----------|---------------------|           |
//   | profiler  | playback            |           |
//   |           | timeline            |           |
//   | status bar                                  |

#include "layout.hpp"

#include <algorithm>

#include <imgui.h>

namespace mote::editor::ui {
namespace {

struct Rect {
    float x, y, w, h;
};

Rect pane_rect(Pane pane) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float top = ImGui::GetFrameHeight();  // the main menu bar
    const float status = ImGui::GetTextLineHeight() + 8.0f;
    const float height = std::max(display.y - top - status, 100.0f);
    const float left = std::clamp(display.x * 0.2f, 230.0f, 330.0f);
    const float right = std::clamp(display.x * 0.3f, 330.0f, 460.0f);
    const float center = std::max(display.x - left - right, 200.0f);
    // Two rows of widgets under a title bar.
    const float strip =
        ImGui::GetFrameHeight() + 2.0f * ImGui::GetFrameHeightWithSpacing() + 2.0f * style.WindowPadding.y;
    const float split = height * 0.56f;
    switch (pane) {
        case Pane::hierarchy: return {0.0f, top, left, split};
        case Pane::profiler: return {0.0f, top + split, left, height - split};
        case Pane::viewport: return {left, top, center, height - 2.0f * strip};
        case Pane::playback: return {left, top + height - 2.0f * strip, center, strip};
        case Pane::timeline: return {left, top + height - strip, center, strip};
        case Pane::workspace: return {left + center, top, display.x - left - center, height};
        case Pane::physics_settings:
            return {left + center * 0.1f, top + height * 0.08f, std::min(center * 0.8f, 440.0f), height * 0.75f};
        case Pane::status_bar: return {0.0f, display.y - status, display.x, status};
    }
    return {0.0f, top, 300.0f, 300.0f};
}

}  // namespace

void place_next_window(Pane pane, bool reset) {
    const Rect r = pane_rect(pane);
    const bool fixed = pane == Pane::status_bar;  // not movable: follows the window every frame
    const ImGuiCond cond = reset || fixed ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
    ImGui::SetNextWindowPos(ImVec2{r.x, r.y}, cond);
    ImGui::SetNextWindowSize(ImVec2{r.w, r.h}, cond);
}

}  // namespace mote::editor::ui
