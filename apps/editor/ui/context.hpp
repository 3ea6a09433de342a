#pragma once
/// What every window of mote-editor reads and acts on: the editor (the
/// model: document, selection, playback, files), the recent files, and the
/// little state that belongs to the window rather than to the document
/// (which windows are open, questions being asked).

#include <filesystem>

#include "editor.hpp"
#include "file_dialogs.hpp"
#include "recent_files.hpp"

namespace mote::editor::ui {

/// Which windows are shown (the View menu).
struct WindowToggles {
    bool hierarchy = true;
    bool workspace = true;
    bool playback = true;
    bool timeline = true;
    bool profiler = true;
    bool physics_settings = false;
    bool imgui_demo = false;
};

/// Where the viewport's image was last drawn, in window pixels (origin at
/// the top-left), for the scripts' screenshot messages.
struct ViewportRect {
    float x = 0.0f;
    float y = 0.0f;
    float width = 0.0f;
    float height = 0.0f;
};

/// An action that would throw away unsaved changes, waiting for the answer.
struct PendingAction {
    enum class Kind { none, new_scene, open, quit };
    Kind kind = Kind::none;
    std::filesystem::path path;  ///< open: the file
};

struct UiState {
    WindowToggles windows;
    bool reset_layout = true;  ///< put every window at its default place this frame
    /// The emitter workspace's tab to bring to the front (0 Spawning, 1
    /// Status, 2 Physics, 3 Render); -1 once done.
    int workspace_tab = -1;
    FileDialog dialog;
    PendingAction pending;
    /// The question's "Save" opened Save As for a new document: the pending
    /// action runs once that save succeeds, and is dropped if it is cancelled.
    bool save_then_pending = false;
    bool quit = false;      ///< leave the frame loop
    double frame_ms = 0.0;  ///< wall time of the last frame (unit: ms)
    ViewportRect viewport;
};

class LookPreviews;

struct Context {
    Editor& editor;
    RecentFiles& recent;
    UiState& ui;
    LookPreviews* previews = nullptr;  ///< the workspace's previews (look_previews.hpp); null: none drawn
};

}  // namespace mote::editor::ui
