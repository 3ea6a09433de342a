#pragma once
/// The windows of mote-editor, one file each. Each draws the model's state
/// and calls its commands; none keeps a copy of the document.

#include "context.hpp"

namespace mote::editor::ui {

void menu_bar(Context& context);                 // menu_bar.cpp
void shortcuts(Context& context);                // menu_bar.cpp: Ctrl+Z, Ctrl+S, F...
void status_bar(Context& context);               // status_bar.cpp: Editor::status() and the play state
void reload_bar(Context& context);               // status_bar.cpp: "X changed on disk: Reload / Keep mine"
void hierarchy_window(Context& context);         // hierarchy_window.cpp
void collider_section(Context& context);         // collider_list.cpp: the Hierarchy's world colliders
void force_field_section(Context& context);      // force_field_list.cpp: the Hierarchy's world force fields
void workspace_window(Context& context);         // workspace_window.cpp: the tabs below
void playback_window(Context& context);          // playback_window.cpp
void timeline_window(Context& context);          // timeline_window.cpp
void physics_settings_window(Context& context);  // physics_settings_window.cpp
void profiler_window(Context& context);          // profiler_window.cpp

// The emitter workspace's tabs (thesis 5.3.3), each on the selected instance.
void workspace_spawning(Context& context, InstanceUid uid);      // workspace_spawning.cpp
void workspace_status(Context& context, InstanceUid uid);        // workspace_status.cpp
void workspace_physics(Context& context, InstanceUid uid);       // workspace_physics.cpp
void workspace_render(Context& context, InstanceUid uid);        // workspace_render.cpp
void workspace_sub_emitters(Context& context, InstanceUid uid);  // workspace_sub_emitters.cpp: its own section

}  // namespace mote::editor::ui
