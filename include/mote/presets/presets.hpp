#pragma once
/// Ready-made emitter and scene files, compiled into the program: the
/// thesis's quick presets for continuous and burst emission, and one preset
/// per example scene. `mote new` writes them; the editor offers them in its
/// menu. The catalog is presets/catalog.json; each preset's text is its
/// file's bytes as they were when the program was configured.
///
/// This library only holds text: it depends on nothing, not even mote::core.
/// Parse a preset with mote::io (read_emitter_file_json, read_scene_file_json).

#include <span>
#include <string_view>

namespace mote::presets {

enum class Kind { emitter, scene };

struct Preset {
    std::string_view name;       ///< "fountain", "burst": unique, what `mote new --preset` takes
    Kind kind;                   ///< from the file's "format"
    std::string_view summary;    ///< one line for `mote new --list` and the editor's menu
    std::string_view file_name;  ///< "fountain.scene.json": what `mote new` writes by default
    std::string_view text;       ///< the file's JSON, byte for byte
};

/// Every preset, in catalog order.
std::span<const Preset> all();

/// The preset called `name`; null when there is none.
const Preset* find(std::string_view name);

/// "emitter" or "scene".
std::string_view to_string(Kind kind);

}  // namespace mote::presets
