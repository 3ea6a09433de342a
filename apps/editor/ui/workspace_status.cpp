// The Status tab (thesis 5.3.3, Figure 31): what the instance did in the
// last step, read-only, from World::stats.

#include <cstdarg>

#include <imgui.h>

#include "field_widgets.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

void row(const char* label, const char* tooltip, const char* format, ...) IM_FMTARGS(3);
void row(const char* label, const char* tooltip, const char* format, ...) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(label);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
    ImGui::TableNextColumn();
    va_list args;
    va_start(args, format);
    ImGui::TextV(format, args);
    va_end(args);
}

double d(float v) { return static_cast<double>(v); }

}  // namespace

void workspace_status(Context& c, InstanceUid uid) {
    const Simulation& simulation = c.editor.simulation();
    const EmitterId id = simulation.id(uid);
    if (id.is_null()) {
        hint("This instance is not in the world yet.");
        return;
    }
    if (!simulation.world().emitter_problems(id).empty()) {
        hint(
            "Its emitter has problems (see the other tabs): it simulates the last valid settings, or nothing "
            "if it never had any.");
    }
    const EmitterStats& s = simulation.world().stats(id);
    if (!ImGui::BeginTable("status", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 11.0f);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    const std::string_view state = to_string(s.state);
    row("State", "the instance's playback", "%.*s%s", static_cast<int>(state.size()), state.data(),
        s.emitting ? ", emitting" : "");
    row("Particles", "alive now", "%u", s.alive);
    row("Max distance", "furthest particle from the emitter (m)", "%.3f m", d(s.max_distance));
    row("Max speed", "fastest particle (m/s)", "%.3f m/s", d(s.max_speed));
    row("Total time", "emitter time since play, time multiplier applied (s)", "%.3f s", s.total_time);
    row("Parent position", "the instance transform's position (m)", "%.2f, %.2f, %.2f", d(s.parent_position.x),
        d(s.parent_position.y), d(s.parent_position.z));
    row("Parent speed", "the parent's velocity (m/s), what inherited velocity adds", "%.2f, %.2f, %.2f (|v| %.2f)",
        d(s.parent_velocity.x), d(s.parent_velocity.y), d(s.parent_velocity.z), d(glm::length(s.parent_velocity)));
    row("Inter-collisions", "touching pairs resolved in the last update", "%u", s.inter_collisions);
    row("Boundary hits", "bounces and kills in the last update", "%u", s.boundary_collisions);
    row("Spawned", "in the last step / since play", "%u / %llu", s.spawned,
        static_cast<unsigned long long>(s.total_spawned));
    row("Killed", "in the last step (lifetime, kill boundary, max particles)", "%u", s.killed);
    row("Updates", "physics updates the last step ran", "%u", s.updates);
    if (s.alive > 0) {
        row("Bounds min", "world-space box around the live particles (m)", "%.2f, %.2f, %.2f", d(s.bounds.min.x),
            d(s.bounds.min.y), d(s.bounds.min.z));
        row("Bounds max", "world-space box around the live particles (m)", "%.2f, %.2f, %.2f", d(s.bounds.max.x),
            d(s.bounds.max.y), d(s.bounds.max.z));
    } else {
        row("Bounds", "world-space box around the live particles (m)", "none (no particles)");
    }
    row("Step", "phases of the last step (ms)", "%.3f ms", s.phases.total_ms());
    ImGui::EndTable();
}

}  // namespace mote::editor::ui
