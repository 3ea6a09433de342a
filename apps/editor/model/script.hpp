#pragma once
/// A sequence of editor commands given on the command line
/// (`mote-editor scene.json --script "play; frames 120; screenshot a.png; quit"`),
/// for smoke tests and for scripted captures. Parsing is here; the editor
/// runs the commands one per frame, waiting where a command says so.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mote::editor {

struct ScriptCommand {
    enum class Kind {
        play,  ///< the scene's play (saves the scene)
        pause,
        stop,        ///< the scene's stop (restores what play saved)
        frames,      ///< run `count` frames of one tick each, drawing each
        seek,        ///< the timeline to `seconds`
        select,      ///< the instance named `text`
        screenshot,  ///< the window as PNG to `text`
        save,        ///< the document to `text` (the current file when empty)
        open,        ///< the file `text`
        undo,
        redo,
        quit,          ///< exit with status 0 (1 if a command failed)
        add_collider,  ///< a world collider of shape `text` (plane, sphere, box, capsule, heightfield, mesh), selected
        select_collider,     ///< the collider named `text`
        edit_collider,       ///< one field of the selected collider: `text` is "FIELD VALUE" (set_collider_field)
        duplicate_collider,  ///< the selected collider, the copy selected
        delete_collider,     ///< the selected collider
    };
    Kind kind;
    std::uint64_t count = 0;
    double seconds = 0.0;
    std::string text;
};

struct ParsedScript {
    std::vector<ScriptCommand> commands;
    std::string error;  ///< empty when the whole script parsed, else e.g. "command 3 \"frames x\": expects a whole
                        ///< number of frames"
    bool ok() const { return error.empty(); }
};

/// Commands separated by ';' or new lines, arguments by spaces.
ParsedScript parse_script(std::string_view text);

/// How the command reads in the script (for messages).
std::string describe(const ScriptCommand& command);

}  // namespace mote::editor
