// The "Timeline" window: scene time from 0 to the furthest tick simulated.
// Dragging seeks (re-simulated from the nearest keyframe, so going back and
// forth gives the very state that playing gave).

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "layout.hpp"
#include "windows.hpp"

namespace mote::editor::ui {

void timeline_window(Context& c) {
    if (!c.ui.windows.timeline) return;
    place_next_window(Pane::timeline, c.ui.reset_layout);
    if (ImGui::Begin("Timeline", &c.ui.windows.timeline, ImGuiWindowFlags_NoScrollbar)) {
        Editor& editor = c.editor;
        const Simulation& simulation = editor.simulation();
        const double dt = static_cast<double>(simulation.tick_dt());
        const double start = static_cast<double>(simulation.origin_tick()) * dt;  // edits move the origin
        const double end = static_cast<double>(simulation.furthest_tick()) * dt;
        float time = static_cast<float>(simulation.time());
        char format[64];
        std::snprintf(format, sizeof format, "%%.2f s of %.2f s", end);
        ImGui::SetNextItemWidth(-1.0f);
        ImGui::BeginDisabled(end <= start);
        if (ImGui::SliderFloat("##time", &time, static_cast<float>(start),
                               static_cast<float>(std::max(end, start + dt)), format)) {
            editor.seek(static_cast<double>(time));
        }
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
            ImGui::SetTooltip("scene time: drag to go back and forth over what was simulated");
        }
        ImGui::TextDisabled("tick %llu of %llu, %zu keyframes, %.4f s a tick",
                            static_cast<unsigned long long>(simulation.tick()),
                            static_cast<unsigned long long>(simulation.furthest_tick()), simulation.keyframes(), dt);
    }
    ImGui::End();
}

}  // namespace mote::editor::ui
