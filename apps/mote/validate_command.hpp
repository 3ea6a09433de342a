#pragma once
// `mote validate FILE...`: loads emitter and scene files and prints every
// problem. Also the loading every command shares: a scene file through
// mote::io, its diagnostics printed one a line on stderr.

#include <optional>
#include <string>

#include "mote/io/scene_file.hpp"

namespace CLI {
class App;
}

namespace mote::cli {

/// Loads the scene file at `path` (JSON or binary, emitter paths relative
/// to it); prints its diagnostics, each prefixed "mote COMMAND: ", on stderr.
/// Empty when it has errors.
std::optional<io::SceneFile> load_scene_for(const std::string& command, const std::string& path);

/// Adds the `validate` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_validate_command(CLI::App& app, int& exit_code);

}  // namespace mote::cli
