#include "convert_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "mote/io/emitter_file.hpp"
#include "mote/io/look_file.hpp"
#include "mote/io/resource_cache.hpp"
#include "mote/io/scene_file.hpp"

#include "file_kind.hpp"
#include "input_files.hpp"

namespace mote::cli {
namespace {

struct ConvertOptions {
    std::string in;
    std::string out;
};

int convert(const ConvertOptions& o) {
    const std::string extension = std::filesystem::path(o.out).extension().string();
    if (extension != ".json" && extension != ".bin") {
        std::cerr << "mote convert: OUT must end in .json or .bin, got '" << o.out << "'\n";
        return 2;
    }
    const io::Format format = extension == ".json" ? io::Format::json : io::Format::binary;
    InputFiles inputs;
    inputs.add(o.in, "the file read");
    if (const std::optional<std::string> clash = inputs.overwritten_by("OUT", o.out)) {
        std::cerr << "mote convert: " << *clash << "\n";
        return 2;
    }
    std::string error;
    const std::optional<FileHeader> header = sniff_file(o.in, error);
    if (!header) {
        std::cerr << "mote convert: " << o.in << ": " << error << "\n";
        return 1;
    }
    if (header->kind == FileKind::snapshot) {
        std::cerr << "mote convert: " << o.in
                  << ": a snapshot is binary only; convert reads emitter, scene and look files\n";
        return 1;
    }
    io::SaveResult saved;
    if (header->kind == FileKind::scene) {
        io::ResourceCache cache;
        io::Loaded<io::SceneFile> loaded = io::load_scene_file(o.in, cache);
        for (const io::Diagnostic& d : loaded.diagnostics) std::cerr << "mote convert: " << d.message() << "\n";
        if (!loaded.ok()) return 1;
        inputs.add_emitter_files(o.in, loaded.value->scene);
        inputs.add_look_files(o.in, loaded.value->scene, loaded.value->look_paths);
        if (const std::optional<std::string> clash = inputs.overwritten_by("OUT", o.out)) {
            std::cerr << "mote convert: " << *clash << "\n";
            return 2;
        }
        // A JSON scene keeps its emitter and look paths; they are relative
        // to the scene, so a scene written elsewhere would lose them: write
        // them inline. A binary one holds the resources with their paths.
        if (format == io::Format::json) {
            for (SceneEmitter& e : loaded.value->scene.emitters) e.emitter_path.clear();
            loaded.value->look_paths.clear();
        }
        saved = io::save_scene(o.out, *loaded.value, format);
    } else if (header->kind == FileKind::look) {
        io::Loaded<render::RenderDesc> loaded = io::load_look(o.in);
        for (const io::Diagnostic& d : loaded.diagnostics) std::cerr << "mote convert: " << d.message() << "\n";
        if (!loaded.ok()) return 1;
        saved = io::save_look(o.out, *loaded.value, format);
    } else {
        io::Loaded<io::EmitterFile> loaded = io::load_emitter_file(o.in);
        for (const io::Diagnostic& d : loaded.diagnostics) std::cerr << "mote convert: " << d.message() << "\n";
        if (!loaded.ok()) return 1;
        if (!loaded.value->look_path.empty()) {
            inputs.add(std::filesystem::path(o.in).parent_path() / loaded.value->look_path, "the look file it names");
            if (const std::optional<std::string> clash = inputs.overwritten_by("OUT", o.out)) {
                std::cerr << "mote convert: " << *clash << "\n";
                return 2;
            }
        }
        if (format == io::Format::json) loaded.value->look_path.clear();  // as a scene's: inline
        saved = io::save_emitter(o.out, *loaded.value, format);
    }
    if (!saved.ok()) {
        std::cerr << "mote convert: " << saved.error << "\n";
        return 1;
    }
    std::cout << "wrote " << o.out << "\n";
    return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<ConvertOptions>();
    CLI::App* cmd =
        app.add_subcommand("convert", "Rewrite an emitter, scene or look file as JSON or binary (by OUT's extension)");
    cmd->add_option("in", o->in, "An emitter, scene or look file, JSON or binary (the kind is read from the contents)")
        ->required();
    cmd->add_option("out", o->out, "the file to write: .json or .bin")->required();
    cmd->callback([o, &exit_code] { exit_code = convert(*o); });
}

}  // namespace mote::cli
