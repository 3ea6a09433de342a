#pragma once
/// The window and its frame loop: GLFW, an OpenGL 3.3 core context that
/// both the renderer (through libepoxy) and Dear ImGui's OpenGL3 backend
/// draw with, and one frame of every window per loop.

#include <filesystem>
#include <optional>
#include <vector>

#include "script.hpp"

namespace mote::editor::ui {

struct AppOptions {
    std::filesystem::path file;  ///< opened at start; empty: a new scene
    /// Run one per frame, ignoring the wall clock; nullopt: interactive.
    std::optional<std::vector<ScriptCommand>> script;
    int width = 1280;
    int height = 800;
    /// The emitter workspace's tab shown first: 0 Spawning, 1 Status, 2 Physics, 3 Render.
    int workspace_tab = 0;
};

/// Runs the editor until it is closed. Returns the exit status: 0, or 1
/// when the window cannot be made, FILE cannot be opened for a script, or
/// a script command failed.
int run_app(const AppOptions& options);

}  // namespace mote::editor::ui
