#pragma once
// `mote new --preset NAME [-o FILE]`: writes a ready emitter or scene file
// from the presets compiled into the tool (mote::presets): the quick presets
// for continuous and burst emission and one per example scene. `--list`
// names them.

namespace CLI {
class App;
}

namespace mote::cli {

/// Adds the `new` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_new_command(CLI::App& app, int& exit_code);

}  // namespace mote::cli
