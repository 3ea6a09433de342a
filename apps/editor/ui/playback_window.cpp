// The "Playback" window: the scene's play / pause / stop and speed (play
// remembers the scene, stop restores it), and the selected instance's own
// play, pause, stop, restart, simulation speed and total time, which also
// preview an emitter while editing.

#include <string>

#include <imgui.h>

#include "field_widgets.hpp"
#include "layout.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

void scene_row(Editor& editor) {
    const ScenePlay play = editor.scene_play();
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Scene");
    ImGui::SameLine(ImGui::GetFontSize() * 5.0f);
    ImGui::BeginDisabled(play == ScenePlay::playing);
    if (ImGui::Button(play == ScenePlay::paused ? "Resume" : "Play")) editor.play();
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip("plays every instance set to start on play; Stop puts the scene back as it is now");
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(play != ScenePlay::playing);
    if (ImGui::Button("Pause")) editor.pause();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(play == ScenePlay::editing);
    if (ImGui::Button("Stop")) editor.stop();
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip("back to editing: edits made while playing are dropped");
    }
    ImGui::SameLine();
    if (ImGui::Button("Restart##scene")) editor.restart();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("play again from the start, with the scene as it is now");
    ImGui::SameLine();
    float speed = static_cast<float>(editor.speed());
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    if (ImGui::SliderFloat("Speed", &speed, 0.0f, 4.0f, "%.2fx")) editor.set_speed(speed);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("wall time multiplier (0 .. 16; Ctrl+click to type)");
    ImGui::SameLine();
    const std::string_view state = to_string(play);
    ImGui::TextDisabled("%.*s, %.2f s", static_cast<int>(state.size()), state.data(), editor.simulation().time());
}

void instance_row(Editor& editor) {
    const InstanceUid uid = editor.selected();
    const SceneEmitter* instance = editor.document().instance(uid);
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Emitter");
    ImGui::SameLine(ImGui::GetFontSize() * 5.0f);
    if (instance == nullptr || instance->emitter == nullptr) {
        ImGui::TextDisabled("select an instance");
        return;
    }
    const PlaybackState state = editor.simulation().state(uid);
    ImGui::PushID("instance");
    ImGui::BeginDisabled(state == PlaybackState::playing);
    if (ImGui::Button("Play")) editor.play(uid);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(state != PlaybackState::playing);
    if (ImGui::Button("Pause")) editor.pause(uid);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(state == PlaybackState::stopped);
    if (ImGui::Button("Stop")) editor.stop(uid);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Restart")) editor.restart(uid);
    ImGui::SameLine();
    EmitterDesc draft = *instance->emitter;
    Form form(editor.problems(uid));
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    form.drag("Sim speed", "playback.time_multiplier", draft.playback.time_multiplier,
              {"", "0 .. 1000", "the emitter's time multiplier (Spawning tab)"}, 0.01f, 0.0f, kMaxTimeMultiplier,
              "%.2fx");
    apply(editor, form, [&](const std::string& key) { editor.edit_emitter(uid, draft, key); });
    ImGui::PopID();
    const EmitterId id = editor.simulation().id(uid);
    const double total = id.is_null() ? 0.0 : editor.simulation().world().stats(id).total_time;
    ImGui::SameLine();
    const std::string_view name = to_string(state);
    ImGui::TextDisabled("%.*s, %.2f s", static_cast<int>(name.size()), name.data(), total);
}

}  // namespace

void playback_window(Context& c) {
    if (!c.ui.windows.playback) return;
    place_next_window(Pane::playback, c.ui.reset_layout);
    if (ImGui::Begin("Playback", &c.ui.windows.playback, ImGuiWindowFlags_NoScrollbar)) {
        scene_row(c.editor);
        instance_row(c.editor);
    }
    ImGui::End();
}

}  // namespace mote::editor::ui
