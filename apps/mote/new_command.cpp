#include "new_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/save.hpp"
#include "mote/io/scene_file.hpp"
#include "mote/presets/presets.hpp"

namespace mote::cli {
namespace {

namespace fs = std::filesystem;

struct NewOptions {
    std::string preset;
    std::string output;  // empty: the preset's file name, here
    bool force = false;
    bool list = false;
    bool json = false;
};

std::string preset_names() {
    std::string names;
    for (const presets::Preset& p : presets::all()) names += (names.empty() ? "" : ", ") + std::string(p.name);
    return names;
}

int list(bool json) {
    if (json) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const presets::Preset& p : presets::all()) {
            list.push_back({{"name", p.name},
                            {"kind", presets::to_string(p.kind)},
                            {"file", p.file_name},
                            {"summary", p.summary}});
        }
        std::cout << list.dump(2) << "\n";
        return 0;
    }
    std::size_t width = 4;
    for (const presets::Preset& p : presets::all()) width = std::max(width, p.name.size());
    for (const presets::Preset& p : presets::all()) {
        std::printf("%-*.*s  %-7.*s  %.*s\n", int(width), int(p.name.size()), p.name.data(),
                    int(presets::to_string(p.kind).size()), presets::to_string(p.kind).data(), int(p.summary.size()),
                    p.summary.data());
    }
    return 0;
}

// The binary encoding of a preset, read through mote::io as any file is.
std::optional<std::string> binary_of(const presets::Preset& p, std::string& error) {
    const std::string label = "preset " + std::string(p.name);
    std::vector<io::Diagnostic> diagnostics;
    std::optional<std::string> bytes;
    if (p.kind == presets::Kind::emitter) {
        io::Loaded<io::EmitterFile> loaded = io::read_emitter_file_json(p.text, label);
        diagnostics = loaded.diagnostics;
        if (loaded.ok()) bytes = io::encode_emitter(*loaded.value);
    } else {
        const io::EmitterResolver none = [](const std::string& path) {
            return io::ResolvedEmitter{nullptr, {}, "a preset cannot name " + path};
        };
        io::Loaded<io::SceneFile> loaded = io::read_scene_file_json(p.text, label, none);
        diagnostics = loaded.diagnostics;
        if (loaded.ok()) bytes = io::encode_scene(*loaded.value);
    }
    if (!bytes) error = diagnostics.empty() ? "cannot read " + label : diagnostics.front().message();
    return bytes;
}

int create(const NewOptions& o) {
    const presets::Preset* p = presets::find(o.preset);
    if (p == nullptr) {
        std::cerr << "mote new: unknown preset '" << o.preset << "'; the presets are: " << preset_names() << "\n";
        return 2;
    }
    const fs::path out = o.output.empty() ? fs::path(std::string(p->file_name)) : fs::path(o.output);
    const std::string file = out.filename().string();
    const std::string extension = out.extension().string();
    if (extension != ".json" && extension != ".bin") {
        std::cerr << "mote new: FILE must end in .json or .bin, got '" << out.string() << "'\n";
        return 2;
    }
    const bool named_scene = file.find(".scene.") != std::string::npos;
    const bool named_emitter = file.find(".emitter.") != std::string::npos;
    if ((p->kind == presets::Kind::emitter && named_scene) || (p->kind == presets::Kind::scene && named_emitter)) {
        std::cerr << "mote new: '" << p->name << "' is "
                  << (p->kind == presets::Kind::emitter ? "an emitter" : "a scene") << " preset: name the file *."
                  << presets::to_string(p->kind) << extension << ", not '" << file << "'\n";
        return 2;
    }
    std::error_code ec;
    if (fs::exists(fs::symlink_status(out, ec)) && !o.force) {
        std::cerr << "mote new: " << out.string() << " exists; --force replaces it\n";
        return 1;
    }
    std::string bytes(p->text);
    if (extension == ".bin") {
        std::string error;
        std::optional<std::string> binary = binary_of(*p, error);
        if (!binary) {
            std::cerr << "mote new: " << error << "\n";
            return 1;
        }
        bytes = std::move(*binary);
    }
    const io::SaveResult saved = io::save_file(out, bytes);
    if (!saved.ok()) {
        std::cerr << "mote new: " << saved.error << "\n";
        return 1;
    }
    std::cout << "wrote " << out.string() << " (" << presets::to_string(p->kind) << " preset " << p->name << ": "
              << p->summary << ")\n";
    return 0;
}

}  // namespace

void add_new_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<NewOptions>();
    CLI::App* cmd = app.add_subcommand("new", "Write a ready emitter or scene file from a preset");
    auto* preset = cmd->add_option("-p,--preset", o->preset, "The preset (see --list)");
    auto* list_flag = cmd->add_flag("-l,--list", o->list, "List the presets with a line on each");
    preset->excludes(list_flag);
    cmd->add_option("-o,--output", o->output,
                    "The file to write: .json, or .bin for binary (default: the preset's file name, here)")
        ->needs(preset);
    cmd->add_flag("-f,--force", o->force, "Replace FILE if it exists")->needs(preset);
    cmd->add_flag("--json", o->json, "With --list: print the list as JSON")->needs(list_flag);
    cmd->footer(
        "Examples:\n"
        "  mote new --list\n"
        "  mote new --preset burst -o sparks.emitter.json\n"
        "  mote new --preset fountain && mote run fountain.scene.json");
    cmd->callback([o, &exit_code] {
        if (o->list) {
            exit_code = list(o->json);
        } else if (o->preset.empty()) {
            std::cerr << "mote new: say which preset with --preset NAME (" << preset_names() << "), or --list them\n";
            exit_code = 2;
        } else {
            exit_code = create(*o);
        }
    });
}

}  // namespace mote::cli
