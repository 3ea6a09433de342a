// The "Profiler" window: the last seconds of frames as graphs, from
// Editor::profiler(): per-phase milliseconds summed over the instances,
// the whole step, particles alive and inter-collision pairs; and the
// gameplay events of the last step per instance.

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "layout.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

template <typename Field>
void graph(const Profiler& profiler, const char* label, const char* unit, Field field) {
    const std::vector<float> values = profiler.series(field);
    const float latest = values.empty() ? 0.0f : values.back();
    const float peak = values.empty() ? 0.0f : *std::max_element(values.begin(), values.end());
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%s %.4g %s (max %.4g)", label, static_cast<double>(latest), unit,
                  static_cast<double>(peak));
    const ImVec2 size{ImGui::GetContentRegionAvail().x, ImGui::GetFontSize() * 2.6f};
    ImGui::PlotLines(("##" + std::string(label)).c_str(), values.data(), static_cast<int>(values.size()), 0, overlay,
                     0.0f, std::max(peak * 1.1f, 1e-3f), size);
}

// Hits, deaths and trigger events of the last step, one row per instance
// (in creation order, as the hierarchy lists them).
void event_table(const Profiler& p) {
    const std::vector<EventCounts>& counts = p.last_events();
    if (!ImGui::CollapsingHeader("Events (last step)")) return;
    if (counts.empty() || !ImGui::BeginTable("events", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TextDisabled("No instances.");
        return;
    }
    for (const char* title : {"#", "hits", "deaths", "triggers", "dropped"}) ImGui::TableSetupColumn(title);
    ImGui::TableHeadersRow();
    for (std::size_t k = 0; k < counts.size(); ++k) {
        const EventCounts& e = counts[k];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%zu", k);
        for (const std::uint32_t n : {e.hits, e.deaths, e.triggers, e.dropped}) {
            ImGui::TableNextColumn();
            ImGui::Text("%u", n);
        }
    }
    ImGui::EndTable();
}

}  // namespace

void profiler_window(Context& c) {
    if (!c.ui.windows.profiler) return;
    place_next_window(Pane::profiler, c.ui.reset_layout);
    if (ImGui::Begin("Profiler", &c.ui.windows.profiler)) {
        const Profiler& p = c.editor.profiler();
        ImGui::TextDisabled("last %zu frames (of %zu)", p.size(), p.capacity());
        if (p.size() == 0) {
            ImGui::TextDisabled("Play to record.");
        } else {
            graph(p, "step", "ms", [](const FrameSample& s) { return s.step_ms; });
            graph(p, "particles", "", [](const FrameSample& s) { return s.alive; });
            if (ImGui::CollapsingHeader("Phases (ms, all instances)", ImGuiTreeNodeFlags_DefaultOpen)) {
                graph(p, "spawn", "ms", [](const FrameSample& s) { return s.phases.spawn_ms; });
                graph(p, "integrate", "ms", [](const FrameSample& s) { return s.phases.integrate_ms; });
                graph(p, "collide", "ms", [](const FrameSample& s) { return s.phases.collide_ms; });
                graph(p, "boundary", "ms", [](const FrameSample& s) { return s.phases.boundary_ms; });
                graph(p, "compact", "ms", [](const FrameSample& s) { return s.phases.compact_ms; });
                graph(p, "stats", "ms", [](const FrameSample& s) { return s.phases.stats_ms; });
            }
            graph(p, "collision pairs", "", [](const FrameSample& s) { return s.collisions; });
            event_table(p);
        }
    }
    ImGui::End();
}

}  // namespace mote::editor::ui
