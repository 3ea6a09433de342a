#pragma once
/// The File menu's commands. Those that would throw away unsaved changes
/// (new, open, quit) ask first: Save / Discard / Cancel.

#include <filesystem>

#include "context.hpp"

namespace mote::editor::ui {

void file_new(Context& context);
void file_open_dialog(Context& context);
/// Opens `path` (a recent file, the dialog's choice), asking first.
void file_open(Context& context, const std::filesystem::path& path);
/// Saves to the open file; a new document opens Save As.
void file_save(Context& context);
void file_save_as_dialog(Context& context);
/// The window's close button and File > Quit.
void file_quit(Context& context);

/// Draws the file dialog, the unsaved-changes question and the error box,
/// and carries out what they answer. Once a frame, outside any window.
void file_popups(Context& context);

}  // namespace mote::editor::ui
