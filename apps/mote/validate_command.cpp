#include "validate_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <vector>

#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/snapshot_file.hpp"

namespace mote::cli {
namespace {

void print(const std::string& command, const std::vector<io::Diagnostic>& diagnostics) {
    for (const io::Diagnostic& d : diagnostics) std::cerr << "mote " << command << ": " << d.message() << "\n";
}

// Scenes and emitters are told apart by name: their contents differ in
// "format" (JSON) or kind (binary), and each loader says so when wrong.
bool is_scene(const std::string& path) { return path.find(".scene.") != std::string::npos; }
bool is_snapshot(const std::string& path) { return path.find(".snapshot.") != std::string::npos; }

}  // namespace

std::optional<io::SceneFile> load_scene_for(const std::string& command, const std::string& path) {
    io::ResourceCache cache;
    io::Loaded<io::SceneFile> loaded = io::load_scene_file(path, cache);
    print(command, loaded.diagnostics);
    return std::move(loaded.value);
}

void add_validate_command(CLI::App& app, int& exit_code) {
    auto files = std::make_shared<std::vector<std::string>>();
    auto strict = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("validate", "Check emitter, scene and snapshot files (JSON or binary) and print every problem");
    cmd->add_option("files", *files, "*.emitter.json/.bin, *.scene.json/.bin or *.snapshot.bin files")->required();
    cmd->add_flag("--strict", *strict, "Unknown fields are errors, not warnings");
    cmd->callback([files, strict, &exit_code] {
        io::ReadOptions options;
        options.strict = *strict;
        int failed = 0;
        for (const std::string& path : *files) {
            bool ok = false;
            if (is_snapshot(path)) {
                io::Loaded<io::Snapshot> loaded = io::load_snapshot(path, options);
                print("validate", loaded.diagnostics);
                ok = loaded.ok();
            } else if (is_scene(path)) {
                io::ResourceCache cache;
                io::Loaded<io::SceneFile> loaded = io::load_scene_file(path, cache, options);
                print("validate", loaded.diagnostics);
                ok = loaded.ok();
            } else {
                io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(path, options);
                print("validate", loaded.diagnostics);
                ok = loaded.ok();
            }
            if (!ok) ++failed;
            std::cout << path << (ok ? ": ok" : ": invalid") << "\n";
        }
        exit_code = failed == 0 ? 0 : 1;
    });
}

}  // namespace mote::cli
