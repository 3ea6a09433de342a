// Scene files: JSON (emitters by path or inline) and binary (self-contained).

#include "mote/io/scene_file.hpp"

#include <map>

#include "binary_header.hpp"
#include "file_access.hpp"
#include "json_header.hpp"
#include "json_writer.hpp"
#include "loading.hpp"
#include "migrate.hpp"
#include "mote/io/resource_cache.hpp"
#include "scene_binary.hpp"

namespace mote::io {

using namespace detail;

namespace {

// Reads the scene's body once the header has been accepted.
class SceneJsonReader {
public:
    SceneJsonReader(JsonReader& reader, const EmitterResolver& resolve, bool check)
        : r_(reader), resolve_(resolve), check_(check) {}

    void read(const Json& root, SceneDesc& scene) {
        r_.read_object(root, "", {"$schema", "format", "version"}, [&] {
            r_.field("world", scene.world);
            if (const Json* list = r_.take_member("emitters")) read_emitters(*list, scene.emitters);
        });
        if (!check_) return;
        r_.report(validate(scene.world, "world"));
        for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
            const SceneEmitter& e = scene.emitters[k];
            const std::string path = element_path("emitters", k);
            r_.report(validate_placement(e, path));
            if (e.emitter != nullptr && e.emitter_path.empty()) r_.report(validate(*e.emitter, path + ".emitter"));
        }
    }

private:
    void read_emitters(const Json& list, std::vector<SceneEmitter>& out) {
        if (!list.is_array()) {
            r_.type_error(list, "emitters", "must be an array");
            return;
        }
        if (list.size() > kMaxSceneEmitters) {
            r_.error_at("emitters", "must hold at most " + std::to_string(kMaxSceneEmitters) + " emitters",
                        std::to_string(list.size()));
            return;
        }
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string path = element_path("emitters", k);
            SceneEmitter e;
            r_.read_object(list[k], path, {}, [&] {
                describe_placement(r_, e);
                if (const Json* emitter = r_.take_member("emitter")) {
                    read_emitter(*emitter, path + ".emitter", e);
                } else {
                    r_.error_at(path + ".emitter", "is missing; it must be a path to an emitter file or an emitter object");
                }
            });
            out.push_back(std::move(e));
        }
    }

    void read_emitter(const Json& node, const std::string& path, SceneEmitter& e) {
        if (node.is_object()) {
            auto desc = std::make_shared<EmitterDesc>();
            r_.read_struct(node, path, *desc);
            e.emitter = std::move(desc);
            return;
        }
        if (!node.is_string()) {
            r_.type_error(node, path, "must be a path to an emitter file (a string) or an emitter object");
            return;
        }
        if (!r_.read(node, path, e.emitter_path)) return;
        if (e.emitter_path.empty()) {
            r_.error_at(path, "must not be an empty path", "\"\"");
            return;
        }
        e.emitter = resolve(path, e.emitter_path);
    }

    // Each path is resolved once per scene, so instances naming the same
    // file share its desc even when the resolver does not cache.
    std::shared_ptr<EmitterDesc> resolve(const std::string& path, const std::string& file) {
        if (const auto done = resolved_.find(file); done != resolved_.end()) {
            if (done->second == nullptr) r_.mark_failed(path);
            return done->second;
        }
        ResolvedEmitter found;
        if (resolve_) found = resolve_(file);
        else found.error = "this reader was given no way to open emitter files";
        if (!found.error.empty()) r_.error_at(path, "cannot read \"" + file + "\": " + found.error);
        r_.sink().append(found.diagnostics);
        if (found.desc == nullptr) r_.mark_failed(path);
        resolved_[file] = found.desc;
        return found.desc;
    }

    JsonReader& r_;
    const EmitterResolver& resolve_;
    bool check_;
    std::map<std::string, std::shared_ptr<EmitterDesc>> resolved_;
};

}  // namespace

std::string write_scene_json(const SceneDesc& scene) {
    Json root = Json::object();
    root["format"] = "mote.scene";
    root["version"] = kSceneVersion;
    root["world"] = JsonWriter::to_json(scene.world);
    Json list = Json::array();
    for (const SceneEmitter& e : scene.emitters) {
        Json item = Json::object();
        JsonWriter writer(item);
        describe_placement(writer, e);
        if (!e.emitter_path.empty()) item["emitter"] = e.emitter_path;
        else if (e.emitter != nullptr) item["emitter"] = JsonWriter::to_json(*e.emitter);
        else item["emitter"] = nullptr;
        list.push_back(std::move(item));
    }
    root["emitters"] = std::move(list);
    return to_text(root);
}

Loaded<SceneDesc> read_scene_json(std::string_view text, const std::string& file_name, const EmitterResolver& resolve,
                                  const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    std::optional<JsonDocument> doc = JsonDocument::parse(text, sink);
    if (!doc) return finish<SceneDesc>(sink, std::nullopt);
    JsonReader reader(*doc, sink, options);
    const std::optional<std::uint32_t> version = read_header(reader, doc->root(), "mote.scene", kSceneVersion);
    if (!version) return finish<SceneDesc>(sink, std::nullopt);
    migrate(doc->mutable_root(), *version, scene_migrations());

    SceneDesc scene;
    SceneJsonReader(reader, resolve, options.validate).read(doc->root(), scene);
    return finish<SceneDesc>(sink, std::move(scene));
}

std::string encode_scene(const SceneDesc& scene) {
    DescTable table;
    for (const SceneEmitter& e : scene.emitters) table.add(e.emitter);
    ByteWriter out;
    BinaryWriter writer(out);
    write_scene(writer, scene, table);
    return wrap_payload(scene_kind(), out.bytes());
}

Loaded<SceneDesc> decode_scene(std::string_view bytes, const std::string& file_name, const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    const std::optional<Payload> payload = unwrap_payload(bytes, scene_kind(), sink);
    if (!payload) return finish<SceneDesc>(sink, std::nullopt);
    ByteReader in(payload->bytes, kHeaderSize);
    BinaryReader reader(in);
    SceneDesc scene;
    std::vector<std::shared_ptr<EmitterDesc>> table;
    read_scene(reader, scene, table);
    report_payload(in, sink);
    if (options.validate && !sink.has_errors()) report_problems(validate(scene), sink);
    return finish<SceneDesc>(sink, std::move(scene));
}

Loaded<SceneDesc> load_scene(const std::filesystem::path& path, ResourceCache& cache, const ReadOptions& options) {
    const std::string name = path.string();
    FileContents file = read_mote_file(path);
    if (!file.ok()) {
        DiagnosticSink sink(name);
        sink.error({}, "", "cannot read the file: " + file.error);
        return finish<SceneDesc>(sink, std::nullopt);
    }
    if (is_binary(file.bytes)) return decode_scene(file.bytes, name, options);
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    return read_scene_json(file.bytes, name, cache.resolver(folder, options), options);
}

SaveResult save_scene(const std::filesystem::path& path, const SceneDesc& scene, Format format) {
    return save_file(path, format == Format::json ? write_scene_json(scene) : encode_scene(scene));
}

}  // namespace mote::io
