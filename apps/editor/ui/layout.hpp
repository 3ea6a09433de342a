#pragma once
/// Where each window starts (Dear ImGui 1.86 has no docking): hierarchy,
/// playback and profiler on the left, the viewport and the timeline in the
/// middle, the emitter workspace on the right, computed from the window's
/// size. View > Reset layout, and resizing the window, put them back.

namespace mote::editor::ui {

enum class Pane { hierarchy, playback, profiler, viewport, timeline, workspace, physics_settings, status_bar };

/// Sets the next window's position and size: when it first appears, or
/// every frame `reset` is set.
void place_next_window(Pane pane, bool reset);

}  // namespace mote::editor::ui
