#include "validate_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <vector>

#include "file_kind.hpp"
#include "mote/io/emitter_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/snapshot_file.hpp"

namespace mote::cli {
namespace {

void print(const std::string& command, const std::vector<io::Diagnostic>& diagnostics) {
    for (const io::Diagnostic& d : diagnostics) std::cerr << "mote " << command << ": " << d.message() << "\n";
}

/// One file's verdict: its kind (empty when it could not be told) and every problem.
struct Checked {
    std::string file;
    std::optional<FileKind> kind;
    bool ok = false;
    std::vector<io::Diagnostic> diagnostics;
};

// The kind comes from the contents (sniff_file), not the name; each loader
// then reports what is wrong inside.
Checked check(const std::string& path, const io::ReadOptions& options) {
    Checked c{path, std::nullopt, false, {}};
    std::string error;
    const std::optional<FileHeader> header = sniff_file(path, error);
    if (!header) {
        c.diagnostics.push_back({io::Severity::error, path, 0, 0, "", error, ""});
        return c;
    }
    c.kind = header->kind;
    switch (header->kind) {
        case FileKind::snapshot: {
            io::Loaded<io::Snapshot> loaded = io::load_snapshot(path, options);
            c.ok = loaded.ok();
            c.diagnostics = std::move(loaded.diagnostics);
            break;
        }
        case FileKind::scene: {
            io::ResourceCache cache;
            io::Loaded<io::SceneFile> loaded = io::load_scene_file(path, cache, options);
            c.ok = loaded.ok();
            c.diagnostics = std::move(loaded.diagnostics);
            break;
        }
        case FileKind::emitter: {
            io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(path, options);
            c.ok = loaded.ok();
            c.diagnostics = std::move(loaded.diagnostics);
            break;
        }
    }
    return c;
}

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
    cmd->add_option("files", *files,
                    "Emitter, scene or snapshot files, JSON or binary (the kind is read from the contents)")
        ->required();
    cmd->add_flag("--strict", *strict, "Unknown fields are errors, not warnings");
    cmd->callback([files, strict, &exit_code] {
        io::ReadOptions options;
        options.strict = *strict;
        int failed = 0;
        for (const std::string& path : *files) {
            const Checked c = check(path, options);
            if (!c.ok) ++failed;
            print("validate", c.diagnostics);
            std::cout << path << (c.ok ? ": ok" : ": invalid") << "\n";
        }
        exit_code = failed == 0 ? 0 : 1;
    });
}

}  // namespace mote::cli
