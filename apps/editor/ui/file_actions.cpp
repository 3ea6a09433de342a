// An action that loses unsaved changes waits in UiState::pending while the
// question is asked; "Save" on a document without a file goes through Save
// As first, and the action runs only once that save worked.

#include "file_actions.hpp"

#include <iostream>
#include <system_error>

namespace mote::editor::ui {
namespace {

void remember(Context& c, const std::filesystem::path& path) {
    const std::string error = c.recent.add(path);
    if (!error.empty()) std::cerr << "mote-editor: recent files: " << error << "\n";
}

std::filesystem::path dialog_folder(const Context& c) {
    if (!c.editor.file().path.empty()) return c.editor.file().path.parent_path();
    std::error_code ec;
    return std::filesystem::current_path(ec);
}

void open_now(Context& c, const std::filesystem::path& path) {
    std::string error;
    if (c.editor.open(path, &error)) {
        remember(c, path);
        return;
    }
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) c.recent.remove(path);
    show_error("Cannot open " + path.filename().string(), error.empty() ? c.editor.status() : error);
}

void perform(Context& c, const PendingAction& action) {
    switch (action.kind) {
        case PendingAction::Kind::none: break;
        case PendingAction::Kind::new_scene: c.editor.new_scene(); break;
        case PendingAction::Kind::open: open_now(c, action.path); break;
        case PendingAction::Kind::quit: c.ui.quit = true; break;
    }
}

/// Runs `action` now, or asks first when there are unsaved changes.
void request(Context& c, PendingAction action) {
    if (!c.editor.dirty()) {
        perform(c, action);
        return;
    }
    c.ui.pending = std::move(action);
    ask_unsaved_changes();
}

std::string document_name(const Context& c) {
    return c.editor.file().path.empty() ? std::string("The new scene") : c.editor.file().path.filename().string();
}

void run_pending(Context& c) {
    const PendingAction action = c.ui.pending;
    c.ui.pending = {};
    c.ui.save_then_pending = false;
    perform(c, action);
}

}  // namespace

void file_new(Context& c) { request(c, {PendingAction::Kind::new_scene, {}}); }

void file_open_dialog(Context& c) { c.ui.dialog.show(FileDialog::Mode::open, dialog_folder(c)); }

void file_open(Context& c, const std::filesystem::path& path) { request(c, {PendingAction::Kind::open, path}); }

void file_save(Context& c) {
    if (c.editor.file().path.empty()) {
        file_save_as_dialog(c);
        return;
    }
    std::string error;
    if (!c.editor.save(&error)) show_error("Not saved", error);
}

void file_save_as_dialog(Context& c) {
    const std::filesystem::path& current = c.editor.file().path;
    c.ui.dialog.show(FileDialog::Mode::save, dialog_folder(c),
                     current.empty() ? std::string("untitled.scene.json") : current.filename().string());
}

void file_quit(Context& c) { request(c, {PendingAction::Kind::quit, {}}); }

void file_popups(Context& c) {
    if (std::optional<std::filesystem::path> path = c.ui.dialog.draw()) {
        if (c.ui.dialog.mode() == FileDialog::Mode::open) {
            file_open(c, *path);
        } else {
            std::string error;
            if (c.editor.save_as(*path, &error)) {
                remember(c, *path);
                if (c.ui.save_then_pending) run_pending(c);
            } else {
                show_error("Not saved", error);
                c.ui.pending = {};
                c.ui.save_then_pending = false;
            }
        }
    } else if (c.ui.save_then_pending && !c.ui.dialog.visible()) {
        c.ui.pending = {};  // Save As was cancelled: so is what waited on it
        c.ui.save_then_pending = false;
    }

    switch (unsaved_changes_modal(document_name(c))) {
        case UnsavedChoice::none: break;
        case UnsavedChoice::save:
            if (c.editor.file().path.empty()) {
                c.ui.save_then_pending = true;
                file_save_as_dialog(c);
            } else {
                std::string error;
                if (c.editor.save(&error)) {
                    run_pending(c);
                } else {
                    show_error("Not saved", error);
                    c.ui.pending = {};
                }
            }
            break;
        case UnsavedChoice::discard: run_pending(c); break;
        case UnsavedChoice::cancel: c.ui.pending = {}; break;
    }
    error_modal();
}

}  // namespace mote::editor::ui
