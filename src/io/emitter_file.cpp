// Emitter files: JSON and binary encodings of one EmitterDesc.

#include "mote/io/emitter_file.hpp"

#include "binary_fields.hpp"
#include "binary_header.hpp"
#include "file_access.hpp"
#include "json_header.hpp"
#include "json_writer.hpp"
#include "loading.hpp"
#include "migrate.hpp"
#include "mote/validate.hpp"

namespace mote::io {

using namespace detail;

std::string write_emitter_json(const EmitterDesc& desc) {
    Json root = Json::object();
    root["format"] = "mote.emitter";
    root["version"] = kEmitterVersion;
    JsonWriter writer(root);
    describe(writer, desc);
    return to_text(root);
}

Loaded<EmitterDesc> read_emitter_json(std::string_view text, const std::string& file_name, const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    std::optional<JsonDocument> doc = JsonDocument::parse(text, sink);
    if (!doc) return finish<EmitterDesc>(sink, std::nullopt);
    JsonReader reader(*doc, sink, options);
    const std::optional<std::uint32_t> version = read_header(reader, doc->root(), "mote.emitter", kEmitterVersion);
    if (!version) return finish<EmitterDesc>(sink, std::nullopt);
    migrate(doc->mutable_root(), *version, emitter_migrations());

    EmitterDesc desc;
    reader.read_object(doc->root(), "", {"$schema", "format", "version"}, [&] { describe(reader, desc); });
    if (options.validate) reader.report(validate(desc));
    return finish<EmitterDesc>(sink, desc);
}

std::string encode_emitter(const EmitterDesc& desc) {
    ByteWriter out;
    BinaryWriter writer(out);
    writer.put(desc);
    return wrap_payload(emitter_kind(), out.bytes());
}

Loaded<EmitterDesc> decode_emitter(std::string_view bytes, const std::string& file_name, const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    const std::optional<Payload> payload = unwrap_payload(bytes, emitter_kind(), sink);
    if (!payload) return finish<EmitterDesc>(sink, std::nullopt);
    ByteReader in(payload->bytes, kHeaderSize);
    BinaryReader reader(in);
    EmitterDesc desc;
    reader.get(desc);
    report_payload(in, sink);
    if (options.validate && !sink.has_errors()) report_problems(validate(desc), sink);
    return finish<EmitterDesc>(sink, desc);
}

Loaded<EmitterDesc> load_emitter(const std::filesystem::path& path, const ReadOptions& options) {
    const std::string name = path.string();
    FileContents file = read_mote_file(path);
    if (!file.ok()) {
        DiagnosticSink sink(name);
        sink.error({}, "", "cannot read the file: " + file.error);
        return finish<EmitterDesc>(sink, std::nullopt);
    }
    return is_binary(file.bytes) ? decode_emitter(file.bytes, name, options)
                                 : read_emitter_json(file.bytes, name, options);
}

SaveResult save_emitter(const std::filesystem::path& path, const EmitterDesc& desc, Format format) {
    return save_file(path, format == Format::json ? write_emitter_json(desc) : encode_emitter(desc));
}

}  // namespace mote::io
