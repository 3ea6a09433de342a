// Emitter files: JSON and binary encodings of one EmitterDesc and, beside it,
// its optional RenderDesc.

#include "mote/io/emitter_file.hpp"

#include "mote/validate.hpp"

#include "binary_fields.hpp"
#include "binary_header.hpp"
#include "file_access.hpp"
#include "json_header.hpp"
#include "json_writer.hpp"
#include "loading.hpp"
#include "look_mesh_io.hpp"
#include "look_ref.hpp"
#include "migrate.hpp"
#include "spawn_mesh_io.hpp"

namespace mote::io {

using namespace detail;

namespace {

// The EmitterDesc part of a loaded file, for the functions that ignore looks.
Loaded<EmitterDesc> emission_only(Loaded<EmitterFile> loaded) {
    Loaded<EmitterDesc> out;
    if (loaded.value) out.value = std::move(*loaded.value->emitter);
    out.diagnostics = std::move(loaded.diagnostics);
    out.generator = std::move(loaded.generator);
    return out;
}

}  // namespace

std::string write_emitter_json(const EmitterFile& file) {
    Json root = Json::object();
    write_header(root, "mote.emitter", kEmitterVersion);
    JsonWriter writer(root);
    const EmitterDesc none;
    describe(writer, file.emitter != nullptr ? *file.emitter : none);
    if (!file.look_path.empty())
        root["render"] = file.look_path;
    else if (file.render != nullptr)
        root["render"] = JsonWriter::to_json(*file.render);
    return to_text(root);
}

std::string write_emitter_json(const EmitterDesc& desc) {
    return write_emitter_json(EmitterFile{std::make_shared<EmitterDesc>(desc), nullptr});
}

Loaded<EmitterFile> read_emitter_file_json(std::string_view text, const std::string& file_name,
                                           const ReadOptions& options, const LookResolver& looks) {
    DiagnosticSink sink(file_name);
    std::optional<JsonDocument> doc = JsonDocument::parse(text, sink);
    if (!doc) return finish<EmitterFile>(sink, std::nullopt);
    JsonReader reader(*doc, sink, options);
    std::string generator;
    const std::optional<std::uint32_t> version =
        read_header(reader, doc->root(), "mote.emitter", kEmitterVersion, generator);
    if (!version) return finish<EmitterFile>(sink, std::nullopt);
    migrate(doc->mutable_root(), *version, emitter_migrations());

    EmitterFile file{std::make_shared<EmitterDesc>(), nullptr};
    LookMeshes meshes(folder_of(file_name));
    LookRefs refs(reader, looks, &meshes);
    reader.read_object(doc->root(), "", kHeaderKeys, [&] {
        describe(reader, *file.emitter);
        if (const Json* look = reader.take_member("render")) refs.read(*look, "render", file.render, file.look_path);
    });
    SpawnMeshes spawn_meshes(folder_of(file_name));
    spawn_meshes.resolve(reader, "", *file.emitter);
    if (options.validate) {
        reader.report(validate(*file.emitter));
        // A look file's problems were reported by its own reader, with its lines.
        if (file.render != nullptr && file.look_path.empty()) reader.report(render::validate(*file.render, "render"));
    }
    return finish<EmitterFile>(sink, std::move(file), generator);
}

Loaded<EmitterDesc> read_emitter_json(std::string_view text, const std::string& file_name, const ReadOptions& options) {
    return emission_only(read_emitter_file_json(text, file_name, options));
}

// The payload is the EmitterDesc; a file with a look goes on with a 1 byte,
// the RenderDesc and (version 6) the look file's path, empty for an inline
// look: binary files hold the look itself. Files without a look are version
// 1's bytes exactly.
std::string encode_emitter(const EmitterFile& file) {
    ByteWriter out;
    BinaryWriter writer(out);
    const EmitterDesc none;
    writer.put(file.emitter != nullptr ? *file.emitter : none);
    if (file.render != nullptr) {
        writer.put(true);
        writer.put(*file.render);
        writer.put(file.look_path);
        const render::RenderDesc* looks[] = {file.render.get()};
        put_look_meshes(writer, looks);  // version 6
    }
    return wrap_payload(emitter_kind(), out.bytes());
}

std::string encode_emitter(const EmitterDesc& desc) {
    return encode_emitter(EmitterFile{std::make_shared<EmitterDesc>(desc), nullptr});
}

Loaded<EmitterFile> decode_emitter_file(std::string_view bytes, const std::string& file_name,
                                        const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    const std::optional<Payload> payload = unwrap_payload(bytes, emitter_kind(), sink);
    if (!payload) return finish<EmitterFile>(sink, std::nullopt);
    ByteReader in(payload->bytes, kHeaderSize);
    BinaryReader reader(in, payload->version);
    EmitterFile file{std::make_shared<EmitterDesc>(), nullptr};
    reader.get(*file.emitter);
    // Writers put a 1 before a look and nothing else after the emitter: any
    // other byte starts bytes no writer wrote, reported as trailing bytes
    // rather than as a problem of a look the file does not have.
    if (in.peek() == std::uint8_t{1}) {
        bool has_render = false;
        reader.field("render", has_render);
        file.render = std::make_shared<render::RenderDesc>();
        reader.field("render", *file.render);
        if (reader.since(6)) reader.field("look_path", file.look_path);
        render::RenderDesc* looks[] = {file.render.get()};
        if (reader.since(6) && !in.failed()) get_look_meshes(reader, looks);
    }
    report_payload(in, sink);
    if (options.validate && !sink.has_errors()) {
        report_problems(validate(*file.emitter), sink);
        if (file.render != nullptr) report_problems(render::validate(*file.render, "render"), sink);
    }
    return finish<EmitterFile>(sink, std::move(file), payload->generator);
}

Loaded<EmitterDesc> decode_emitter(std::string_view bytes, const std::string& file_name, const ReadOptions& options) {
    return emission_only(decode_emitter_file(bytes, file_name, options));
}

Loaded<EmitterFile> load_emitter_file(const std::filesystem::path& path, const ReadOptions& options,
                                      const LookResolver& looks) {
    const std::string name = path.string();
    FileContents file = read_mote_file(path);
    if (!file.ok()) {
        DiagnosticSink sink(name);
        sink.error({}, "", "cannot read the file: " + file.error);
        return finish<EmitterFile>(sink, std::nullopt);
    }
    if (is_binary(file.bytes)) return decode_emitter_file(file.bytes, name, options);
    if (looks) return read_emitter_file_json(file.bytes, name, options, looks);
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    return read_emitter_file_json(file.bytes, name, options, look_files_in(folder, options));
}

Loaded<EmitterDesc> load_emitter(const std::filesystem::path& path, const ReadOptions& options) {
    return emission_only(load_emitter_file(path, options));
}

SaveResult save_emitter(const std::filesystem::path& path, const EmitterFile& file, Format format) {
    return save_file(path, format == Format::json ? write_emitter_json(file) : encode_emitter(file));
}

SaveResult save_emitter(const std::filesystem::path& path, const EmitterDesc& desc, Format format) {
    return save_file(path, format == Format::json ? write_emitter_json(desc) : encode_emitter(desc));
}

}  // namespace mote::io
