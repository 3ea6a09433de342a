// Look files: JSON and binary encodings of one RenderDesc.

#include "mote/io/look_file.hpp"

#include "mote/io/emitter_file.hpp"

#include "binary_fields.hpp"
#include "binary_header.hpp"
#include "file_access.hpp"
#include "json_header.hpp"
#include "json_writer.hpp"
#include "loading.hpp"
#include "look_mesh_io.hpp"

namespace mote::io {

using namespace detail;

static_assert(kLookVersion == kEmitterVersion, "a look's fields are an emitter's \"render\" fields");

namespace {

const std::string kTooOld =
    "must be at least " + std::to_string(kFirstLookVersion) + ", the first version of look files";

}  // namespace

std::string write_look_json(const render::RenderDesc& look) {
    Json root = Json::object();
    write_header(root, "mote.look", kLookVersion);
    JsonWriter writer(root);
    describe(writer, look);
    return to_text(root);
}

Loaded<render::RenderDesc> read_look_json(std::string_view text, const std::string& file_name,
                                          const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    std::optional<JsonDocument> doc = JsonDocument::parse(text, sink);
    if (!doc) return finish<render::RenderDesc>(sink, std::nullopt);
    JsonReader reader(*doc, sink, options);
    std::string generator;
    const std::optional<std::uint32_t> version = read_header(reader, doc->root(), "mote.look", kLookVersion, generator);
    if (!version) return finish<render::RenderDesc>(sink, std::nullopt);
    if (*version < kFirstLookVersion) {
        reader.type_error(doc->root().at("version"), "version", kTooOld);
        return finish<render::RenderDesc>(sink, std::nullopt);
    }
    // No migrations yet: a later version that changes an emitter's "render"
    // fields migrates look files by the same step.
    render::RenderDesc look;
    reader.read_object(doc->root(), "", kHeaderKeys, [&] { describe(reader, look); });
    LookMeshes(folder_of(file_name)).resolve(reader, "", look);  // against the look file's own folder
    if (options.validate) reader.report(render::validate(look));
    return finish<render::RenderDesc>(sink, std::move(look), generator);
}

std::string encode_look(const render::RenderDesc& look) {
    ByteWriter out;
    BinaryWriter writer(out);
    writer.put(look);
    const render::RenderDesc* looks[] = {&look};
    put_look_meshes(writer, looks);  // binary files are self-contained
    return wrap_payload(look_kind(), out.bytes());
}

Loaded<render::RenderDesc> decode_look(std::string_view bytes, const std::string& file_name,
                                       const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    const std::optional<Payload> payload = unwrap_payload(bytes, look_kind(), sink);
    if (!payload) return finish<render::RenderDesc>(sink, std::nullopt);
    if (payload->version < kFirstLookVersion) {
        sink.error({}, "", "version: " + kTooOld, std::to_string(payload->version));
        return finish<render::RenderDesc>(sink, std::nullopt);
    }
    ByteReader in(payload->bytes, kHeaderSize);
    BinaryReader reader(in, payload->version);
    render::RenderDesc look;
    reader.get(look);
    render::RenderDesc* looks[] = {&look};
    if (!in.failed()) get_look_meshes(reader, looks);
    report_payload(in, sink);
    if (options.validate && !sink.has_errors()) report_problems(render::validate(look), sink);
    return finish<render::RenderDesc>(sink, std::move(look), payload->generator);
}

Loaded<render::RenderDesc> load_look(const std::filesystem::path& path, const ReadOptions& options) {
    const std::string name = path.string();
    FileContents file = read_mote_file(path);
    if (!file.ok()) {
        DiagnosticSink sink(name);
        sink.error({}, "", "cannot read the file: " + file.error);
        return finish<render::RenderDesc>(sink, std::nullopt);
    }
    return is_binary(file.bytes) ? decode_look(file.bytes, name, options) : read_look_json(file.bytes, name, options);
}

SaveResult save_look(const std::filesystem::path& path, const render::RenderDesc& look, Format format) {
    return save_file(path, format == Format::json ? write_look_json(look) : encode_look(look));
}

ResolvedLook load_look_file(const std::filesystem::path& path, const ReadOptions& options) {
    // The system's own reason when the file cannot even be looked at, as
    // for emitter files (ResourceCache::emitter).
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found) return {nullptr, {}, "No such file or directory"};
    if (error) return {nullptr, {}, error.message()};
    if (status.type() != std::filesystem::file_type::regular) return {nullptr, {}, "not a regular file"};
    Loaded<render::RenderDesc> loaded = load_look(path, options);
    ResolvedLook result{nullptr, std::move(loaded.diagnostics), {}};
    if (loaded.ok()) result.look = std::make_shared<render::RenderDesc>(std::move(*loaded.value));
    return result;
}

LookResolver look_files_in(std::filesystem::path folder, ReadOptions options) {
    return [folder = std::move(folder), options](const std::string& path) {
        return load_look_file(folder / std::filesystem::path(path), options);
    };
}

}  // namespace mote::io
