#include "validate_command.hpp"

#include <iostream>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/snapshot_file.hpp"

#include "file_kind.hpp"

namespace mote::cli {
namespace {

using Json = nlohmann::ordered_json;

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
        case FileKind::look: {
            io::Loaded<render::RenderDesc> loaded = io::load_look(path, options);
            c.ok = loaded.ok();
            c.diagnostics = std::move(loaded.diagnostics);
            break;
        }
    }
    return c;
}

// Unknown line, column or value are null rather than 0 or "".
Json problem_json(const io::Diagnostic& d) {
    Json j;
    j["file"] = d.file;
    j["line"] = d.line > 0 ? Json(d.line) : Json(nullptr);
    j["column"] = d.line > 0 ? Json(d.column) : Json(nullptr);
    j["path"] = d.path;
    j["rule"] = d.rule;
    j["value"] = d.value.empty() ? Json(nullptr) : Json(d.value);
    j["message"] = d.message();
    j["severity"] = d.severity == io::Severity::error ? "error" : "warning";
    return j;
}

Json file_json(const Checked& c) {
    Json problems = Json::array();
    for (const io::Diagnostic& d : c.diagnostics) problems.push_back(problem_json(d));
    Json j;
    j["file"] = c.file;
    j["kind"] = c.kind ? Json(std::string(to_string(*c.kind))) : Json(nullptr);
    j["ok"] = c.ok;
    j["problems"] = std::move(problems);
    return j;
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
    auto json = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "validate", "Check emitter, scene, snapshot and look files (JSON or binary) and print every problem");
    cmd->add_option("files", *files,
                    "Emitter, scene, snapshot or look files, JSON or binary (the kind is read from the contents)")
        ->required();
    cmd->add_flag("--strict", *strict, "Unknown fields are errors, not warnings");
    cmd->add_flag("--json", *json, "Print every file's verdict and problems as one JSON document on stdout");
    cmd->footer(
        "Without --json: 'FILE: ok' or 'FILE: invalid' on stdout, each problem on stderr\n"
        "(file:line:column: path: rule, got value). With --json, one document on stdout and nothing on stderr:\n"
        "{\"files\": [{\"file\", \"kind\", \"ok\", \"problems\": [{\"file\", \"line\", \"column\", \"path\", "
        "\"rule\",\n"
        "\"value\", \"message\", \"severity\"}]}], \"ok\"}; line, column and value are null when unknown.\n"
        "Exit status 1 when any file is invalid (warnings alone leave it valid), either way.");
    cmd->callback([files, strict, json, &exit_code] {
        io::ReadOptions options;
        options.strict = *strict;
        int failed = 0;
        Json list = Json::array();
        for (const std::string& path : *files) {
            const Checked c = check(path, options);
            if (!c.ok) ++failed;
            if (*json) {
                list.push_back(file_json(c));
            } else {
                print("validate", c.diagnostics);
                std::cout << path << (c.ok ? ": ok" : ": invalid") << "\n";
            }
        }
        if (*json) {
            Json j;
            j["files"] = std::move(list);
            j["ok"] = failed == 0;
            // A file's bytes may be quoted in a value: invalid UTF-8 is replaced, not thrown.
            std::cout << j.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
        }
        exit_code = failed == 0 ? 0 : 1;
    });
}

}  // namespace mote::cli
