#pragma once
// `mote convert IN OUT`: rewrites an emitter or scene file as JSON or binary,
// chosen by OUT's extension (.json or .bin), render settings included.

namespace CLI {
class App;
}

namespace mote::cli {

/// Adds the `convert` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_convert_command(CLI::App& app, int& exit_code);

}  // namespace mote::cli
