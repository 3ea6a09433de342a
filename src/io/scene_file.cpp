// Scene files: JSON (emitters by path or inline) and binary (self-contained).

#include "mote/io/scene_file.hpp"

#include <map>

#include "mote/io/resource_cache.hpp"

#include "binary_header.hpp"
#include "collider_geometry_io.hpp"
#include "file_access.hpp"
#include "json_header.hpp"
#include "json_writer.hpp"
#include "loading.hpp"
#include "look_mesh_io.hpp"
#include "look_ref.hpp"
#include "migrate.hpp"
#include "scene_binary.hpp"
#include "spawn_mesh_io.hpp"

namespace mote::io {

using namespace detail;

namespace {

// Reads the scene's body once the header has been accepted.
class SceneJsonReader {
public:
    SceneJsonReader(JsonReader& reader, const EmitterResolver& resolve, const MeshResolver& meshes,
                    const LookResolver& looks, bool check, std::filesystem::path folder)
        : r_(reader),
          resolve_(resolve),
          meshes_(meshes),
          look_meshes_(folder),
          spawn_meshes_(std::move(folder)),
          looks_(reader, looks, &look_meshes_),
          check_(check) {}

    void read(const Json& root, SceneFile& file) {
        SceneDesc& scene = file.scene;
        r_.read_object(root, "", kHeaderKeys, [&] {
            r_.field("world", scene.world);
            if (const Json* view = r_.take_member("view")) file.has_view = r_.read(*view, "view", file.view);
            if (const Json* list = r_.take_member("emitters")) read_emitters(*list, scene.emitters, file);
            if (const Json* list = r_.take_member("colliders")) read_colliders(*list, scene.colliders);
            if (const Json* list = r_.take_member("volumes")) read_volumes(*list, scene.volumes);
            if (const Json* list = r_.take_member("force_fields")) {  // version 7
                r_.read(*list, "force_fields", scene.force_fields);
            }
        });
        if (!check_) return;
        r_.report(validate(scene.world, "world"));
        if (file.has_view) r_.report(render::validate(file.view, "view"));
        for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
            const SceneEmitter& e = scene.emitters[k];
            const std::string path = element_path("emitters", k);
            r_.report(validate_placement(e, path));
            if (e.emitter != nullptr && e.emitter_path.empty()) {
                r_.report(validate(*e.emitter, path + ".emitter"));
                // A look file's problems were reported by its own reader.
                if (file.looks[k] != nullptr && file.look_paths[k].empty())
                    r_.report(render::validate(*file.looks[k], path + ".emitter.render"));
            }
        }
        r_.report(validate_totals(scene));
        for (std::size_t k = 0; k < scene.colliders.size(); ++k) {
            r_.report(validate(scene.colliders[k], element_path("colliders", k)));
        }
        for (std::size_t k = 0; k < scene.volumes.size(); ++k) {
            r_.report(validate(scene.volumes[k], element_path("volumes", k)));
        }
        for (std::size_t k = 0; k < scene.force_fields.size(); ++k) {
            r_.report(validate(scene.force_fields[k], element_path("force_fields", k)));
        }
    }

private:
    void read_colliders(const Json& list, std::vector<SceneCollider>& out) {
        if (!list.is_array()) {
            r_.type_error(list, "colliders", "must be an array");
            return;
        }
        if (list.size() > kMaxSceneColliders) {
            r_.error_at("colliders", "must hold at most " + std::to_string(kMaxSceneColliders) + " colliders",
                        std::to_string(list.size()));
            return;
        }
        out.assign(list.size(), SceneCollider{});
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string path = element_path("colliders", k);
            r_.read_object(list[k], path, {}, [&] {
                describe(r_, out[k]);
                read_collider_geometry(r_, path, out[k], meshes_);  // version 3
            });
        }
    }

    void read_volumes(const Json& list, std::vector<SceneVolume>& out) {
        if (!list.is_array()) {
            r_.type_error(list, "volumes", "must be an array");
            return;
        }
        if (list.size() > kMaxSceneVolumes) {
            r_.error_at("volumes", "must hold at most " + std::to_string(kMaxSceneVolumes) + " volumes",
                        std::to_string(list.size()));
            return;
        }
        out.assign(list.size(), SceneVolume{});
        for (std::size_t k = 0; k < list.size(); ++k) {
            r_.read_object(list[k], element_path("volumes", k), {}, [&] { describe(r_, out[k]); });
        }
    }

    void read_emitters(const Json& list, std::vector<SceneEmitter>& out, SceneFile& file) {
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
            std::shared_ptr<render::RenderDesc> look;
            std::string look_path;
            r_.read_object(list[k], path, {}, [&] {
                describe_placement(r_, e);
                if (const Json* emitter = r_.take_member("emitter")) {
                    read_emitter(*emitter, path + ".emitter", e, look, look_path);
                } else {
                    r_.error_at(path + ".emitter",
                                "is missing; it must be a path to an emitter file or an emitter object");
                }
            });
            out.push_back(std::move(e));
            file.looks.push_back(std::move(look));
            file.look_paths.push_back(std::move(look_path));
        }
    }

    void read_emitter(const Json& node, const std::string& path, SceneEmitter& e,
                      std::shared_ptr<render::RenderDesc>& look, std::string& look_path) {
        if (node.is_object()) {
            auto desc = std::make_shared<EmitterDesc>();
            r_.read_object(node, path, {}, [&] {
                describe(r_, *desc);
                if (const Json* render = r_.take_member("render"))
                    looks_.read(*render, path + ".render", look, look_path);
            });
            spawn_meshes_.resolve(r_, path, *desc);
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
        const Resolved& found = resolve(path, e.emitter_path);
        e.emitter = found.desc;
        look = found.render;
        look_path = found.look_path;
    }

    // Each path is resolved once per scene, so instances naming the same
    // file share its desc even when the resolver does not cache.
    struct Resolved {
        std::shared_ptr<EmitterDesc> desc;
        std::shared_ptr<render::RenderDesc> render;
        std::string look_path;
    };

    const Resolved& resolve(const std::string& path, const std::string& file) {
        if (const auto done = resolved_.find(file); done != resolved_.end()) {
            if (done->second.desc == nullptr) r_.mark_failed(path);
            return done->second;
        }
        ResolvedEmitter found;
        if (resolve_)
            found = resolve_(file);
        else
            found.error = "this reader was given no way to open emitter files";
        if (!found.error.empty()) r_.error_at(path, "cannot read \"" + file + "\": " + found.error);
        r_.sink().append(found.diagnostics);
        if (found.desc == nullptr) r_.mark_failed(path);
        return resolved_[file] = Resolved{found.desc, found.render, found.look_path};
    }

    JsonReader& r_;
    const EmitterResolver& resolve_;
    const MeshResolver& meshes_;
    LookMeshes look_meshes_;    // inline looks' meshes, against the scene's folder
    SpawnMeshes spawn_meshes_;  // inline emitters' mesh shapes, the same
    LookRefs looks_;
    bool check_;
    std::map<std::string, Resolved> resolved_;
};

}  // namespace

namespace {

// A scene with no view and no looks, for the SceneDesc-only functions.
SceneFile without_render(const SceneDesc& scene) {
    SceneFile file{scene, {}, false, {}};
    file.looks.resize(scene.emitters.size());
    return file;
}

Loaded<SceneDesc> scene_only(Loaded<SceneFile> loaded) {
    Loaded<SceneDesc> out;
    if (loaded.value) out.value = std::move(loaded.value->scene);
    out.diagnostics = std::move(loaded.diagnostics);
    out.generator = std::move(loaded.generator);
    return out;
}

const std::shared_ptr<render::RenderDesc>& look_of(const SceneFile& file, std::size_t k) {
    static const std::shared_ptr<render::RenderDesc> none;
    return k < file.looks.size() ? file.looks[k] : none;
}

}  // namespace

const std::string& look_path_of(const SceneFile& file, std::size_t k) {
    static const std::string none;
    return k < file.look_paths.size() ? file.look_paths[k] : none;
}

std::string write_scene_json(const SceneFile& file) {
    const SceneDesc& scene = file.scene;
    Json root = Json::object();
    write_header(root, "mote.scene", kSceneVersion);
    root["world"] = JsonWriter::to_json(scene.world);
    if (file.has_view) root["view"] = JsonWriter::to_json(file.view);
    Json list = Json::array();
    for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
        const SceneEmitter& e = scene.emitters[k];
        Json item = Json::object();
        JsonWriter writer(item);
        describe_placement(writer, e);
        if (!e.emitter_path.empty()) {
            item["emitter"] = e.emitter_path;
        } else if (e.emitter != nullptr) {
            item["emitter"] = JsonWriter::to_json(*e.emitter);
            if (const std::string& look_path = look_path_of(file, k); !look_path.empty())
                item["emitter"]["render"] = look_path;
            else if (const auto& look = look_of(file, k))
                item["emitter"]["render"] = JsonWriter::to_json(*look);
        } else {
            item["emitter"] = nullptr;
        }
        list.push_back(std::move(item));
    }
    root["emitters"] = std::move(list);
    Json colliders = Json::array();
    for (const SceneCollider& c : scene.colliders) {
        Json item = JsonWriter::to_json(c);
        write_collider_geometry(item, c);
        colliders.push_back(std::move(item));
    }
    root["colliders"] = std::move(colliders);
    Json volumes = Json::array();
    for (const SceneVolume& v : scene.volumes) volumes.push_back(JsonWriter::to_json(v));
    root["volumes"] = std::move(volumes);
    Json fields = Json::array();
    for (const SceneForceField& f : scene.force_fields) fields.push_back(JsonWriter::to_json(f));
    root["force_fields"] = std::move(fields);
    return to_text(root);
}

std::string write_scene_json(const SceneDesc& scene) { return write_scene_json(without_render(scene)); }

Loaded<SceneFile> read_scene_file_json(std::string_view text, const std::string& file_name,
                                       const EmitterResolver& resolve, const ReadOptions& options,
                                       const MeshResolver& meshes, const LookResolver& looks) {
    DiagnosticSink sink(file_name);
    std::optional<JsonDocument> doc = JsonDocument::parse(text, sink);
    if (!doc) return finish<SceneFile>(sink, std::nullopt);
    JsonReader reader(*doc, sink, options);
    std::string generator;
    const std::optional<std::uint32_t> version =
        read_header(reader, doc->root(), "mote.scene", kSceneVersion, generator);
    if (!version) return finish<SceneFile>(sink, std::nullopt);
    migrate(doc->mutable_root(), *version, scene_migrations());

    SceneFile file;
    SceneJsonReader(reader, resolve, meshes, looks, options.validate, folder_of(file_name)).read(doc->root(), file);
    return finish<SceneFile>(sink, std::move(file), generator);
}

Loaded<SceneDesc> read_scene_json(std::string_view text, const std::string& file_name, const EmitterResolver& resolve,
                                  const ReadOptions& options, const MeshResolver& meshes) {
    return scene_only(read_scene_file_json(text, file_name, resolve, options, meshes));
}

std::string encode_scene(const SceneFile& file) {
    DescTable table(DescTable::Sharing::by_content);
    for (const SceneEmitter& e : file.scene.emitters) table.add(e.emitter, e.emitter_path);
    ByteWriter out;
    BinaryWriter writer(out);
    write_scene(writer, file.scene, table);
    write_scene_render(writer, file);
    return wrap_payload(scene_kind(), out.bytes());
}

std::string encode_scene(const SceneDesc& scene) { return encode_scene(without_render(scene)); }

Loaded<SceneFile> decode_scene_file(std::string_view bytes, const std::string& file_name, const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    const std::optional<Payload> payload = unwrap_payload(bytes, scene_kind(), sink);
    if (!payload) return finish<SceneFile>(sink, std::nullopt);
    ByteReader in(payload->bytes, kHeaderSize);
    BinaryReader reader(in, payload->version);
    SceneFile file;
    std::vector<std::shared_ptr<EmitterDesc>> table;
    if (read_scene(reader, file.scene, table)) read_scene_render(reader, file);
    file.looks.resize(file.scene.emitters.size());
    file.look_paths.resize(file.scene.emitters.size());
    report_payload(in, sink);
    if (options.validate && !sink.has_errors()) {
        report_problems(validate(file.scene), sink);
        if (file.has_view) report_problems(render::validate(file.view, "view"), sink);
        for (std::size_t k = 0; k < file.looks.size(); ++k) {
            if (file.looks[k] == nullptr) continue;
            report_problems(render::validate(*file.looks[k], element_path("emitters", k) + ".emitter.render"), sink);
        }
    }
    return finish<SceneFile>(sink, std::move(file), payload->generator);
}

Loaded<SceneDesc> decode_scene(std::string_view bytes, const std::string& file_name, const ReadOptions& options) {
    return scene_only(decode_scene_file(bytes, file_name, options));
}

Loaded<SceneFile> load_scene_file(const std::filesystem::path& path, ResourceCache& cache, const ReadOptions& options) {
    const std::string name = path.string();
    FileContents file = read_mote_file(path);
    if (!file.ok()) {
        DiagnosticSink sink(name);
        sink.error({}, "", "cannot read the file: " + file.error);
        return finish<SceneFile>(sink, std::nullopt);
    }
    if (is_binary(file.bytes)) return decode_scene_file(file.bytes, name, options);
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    return read_scene_file_json(file.bytes, name, cache.resolver(folder, options), options, cache.mesh_resolver(folder),
                                cache.look_resolver(folder, options));
}

Loaded<SceneDesc> load_scene(const std::filesystem::path& path, ResourceCache& cache, const ReadOptions& options) {
    return scene_only(load_scene_file(path, cache, options));
}

SaveResult save_scene(const std::filesystem::path& path, const SceneFile& file, Format format) {
    return save_file(path, format == Format::json ? write_scene_json(file) : encode_scene(file));
}

SaveResult save_scene(const std::filesystem::path& path, const SceneDesc& scene, Format format) {
    return save_scene(path, without_render(scene), format);
}

}  // namespace mote::io
