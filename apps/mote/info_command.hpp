#pragma once
// `mote info FILE`: what an emitter, scene or snapshot file holds, JSON or
// binary, in a few lines: its kind, encoding and version, the world
// settings, and per emitter its name, spawning, capacity, collider and
// boundary. --json gives the same as JSON.

namespace CLI {
class App;
}

namespace mote::cli {

/// Adds the `info` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_info_command(CLI::App& app, int& exit_code);

}  // namespace mote::cli
