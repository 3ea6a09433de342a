#pragma once
// `mote run`: plays a scene headless and reports what happened.

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace mote::cli {

struct RunOptions {
    std::string scene;  // empty: the built-in default scene
    int frames = 600;
    float dt = 1.0f / 60.0f;
    std::optional<std::string> mode;
    std::optional<unsigned long long> seed;
    bool json = false;
};

/// Adds the `run` subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_run_command(CLI::App& app, int& exit_code);

int run_scene(const RunOptions& options);

}  // namespace mote::cli
