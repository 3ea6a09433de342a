#pragma once
/// The editor's own file dialog (no native dialog library): a path typed in,
/// or picked from the folder's sub-folders and its Mote files (*.json,
/// *.bin); and the question asked before unsaved changes are thrown away.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mote::editor::ui {

class FileDialog {
public:
    enum class Mode { open, save };

    /// Opens the dialog in `folder`, the name field holding `name`.
    void show(Mode mode, const std::filesystem::path& folder, const std::string& name = {});
    bool visible() const { return visible_ || request_; }
    Mode mode() const { return mode_; }

    /// Draws the dialog while it is open; the chosen path on the frame the
    /// user confirms, nullopt otherwise (also when cancelled).
    std::optional<std::filesystem::path> draw();

private:
    struct Entry {
        std::string name;
        bool folder = false;
    };
    void list_folder();
    std::optional<std::filesystem::path> chosen() const;

    Mode mode_ = Mode::open;
    bool request_ = false;  ///< open the popup on the next draw
    bool visible_ = false;
    std::filesystem::path folder_;
    std::string folder_text_;
    std::string name_;
    std::vector<Entry> entries_;
    std::string list_error_;
    std::filesystem::path replace_;  ///< an existing file the user was asked about
};

enum class UnsavedChoice { none, save, discard, cancel };

/// Asks to open the "Unsaved changes" question on the next draw.
void ask_unsaved_changes();
/// Draws the question while it is open: "Save", "Discard" or "Cancel" on
/// the frame the user answers, none otherwise. `document` names what would
/// be lost ("fountain.scene.json").
UnsavedChoice unsaved_changes_modal(const std::string& document);

/// Asks to show `message` in the error box on the next draw.
void show_error(const std::string& title, const std::string& message);
void error_modal();

}  // namespace mote::editor::ui
