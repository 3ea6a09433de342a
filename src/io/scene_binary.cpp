#include "scene_binary.hpp"

#include <algorithm>

#include "mote/io/hash.hpp"
#include "mote/io/limits.hpp"

#include "collider_geometry_io.hpp"
#include "look_mesh_io.hpp"

namespace mote::io::detail {
namespace {

// The fewest bytes an encoded desc or instance can take, to check a count
// against the bytes left before making room for that many.
std::size_t min_desc_bytes(std::uint32_t version) {
    EmitterDesc desc;
    desc.spawning.interval.durations.clear();
    ByteWriter out;
    BinaryWriter(out, version).put(desc);
    return out.bytes().size();
}

std::size_t min_collider_bytes(std::uint32_t version) {
    ByteWriter out;
    BinaryWriter(out, version).put(SceneCollider{});
    return out.bytes().size();
}

std::size_t min_volume_bytes() {
    static const std::size_t size = [] {
        ByteWriter out;
        BinaryWriter(out).put(SceneVolume{});
        return out.bytes().size();
    }();
    return size;
}

std::size_t min_instance_bytes() {
    static const std::size_t size = [] {
        SceneEmitter e;
        ByteWriter out;
        BinaryWriter writer(out);
        describe_placement(writer, e);
        writer.put(e.emitter_path);
        writer.put(std::uint32_t{0});
        return out.bytes().size();
    }();
    return size;
}

}  // namespace

DescTable::Key DescTable::key(const std::shared_ptr<EmitterDesc>& desc, const std::string& path) const {
    return {desc.get(), sharing_ == Sharing::by_content ? path : std::string()};
}

std::uint32_t DescTable::add(const std::shared_ptr<EmitterDesc>& desc, const std::string& path) {
    if (desc == nullptr) return kNoDesc;
    const Key k = key(desc, path);
    if (const auto known = index_.find(k); known != index_.end()) return known->second;
    auto index = static_cast<std::uint32_t>(descs_.size());
    if (sharing_ == Sharing::by_content) {
        std::vector<std::uint32_t>& same_hash = by_content_[{content_hash(*desc), path}];
        for (const std::uint32_t j : same_hash) {
            if (*descs_[j] == *desc) {
                index = j;
                break;
            }
        }
        if (index == descs_.size()) same_hash.push_back(index);
    }
    if (index == descs_.size()) descs_.push_back(desc.get());
    index_.emplace(k, index);
    return index;
}

std::uint32_t DescTable::index_of(const std::shared_ptr<EmitterDesc>& desc, const std::string& path) const {
    if (desc == nullptr) return kNoDesc;
    const auto it = index_.find(key(desc, path));
    return it == index_.end() ? kNoDesc : it->second;
}

void DescTable::write(BinaryWriter& out) const {
    out.put(static_cast<std::uint32_t>(descs_.size()));
    for (const EmitterDesc* desc : descs_) out.put(*desc);
}

void write_scene(BinaryWriter& out, const SceneDesc& scene, const DescTable& table) {
    out.put(scene.world);
    table.write(out);
    out.put(static_cast<std::uint32_t>(scene.emitters.size()));
    for (const SceneEmitter& e : scene.emitters) {
        describe_placement(out, e);
        out.put(e.emitter_path);
        out.put(table.index_of(e.emitter, e.emitter_path));
    }
    out.put(scene.colliders);  // version 2; their motion version 3
    if (out.since(3)) put_collider_geometry(out, scene.colliders);
    out.put(scene.volumes);  // version 3
    if (out.since(7)) out.put(scene.force_fields);
}

bool resolve_index(BinaryReader& in, std::uint32_t index, const std::vector<std::shared_ptr<EmitterDesc>>& table,
                   bool allow_none, std::shared_ptr<EmitterDesc>& out) {
    if (index == kNoDesc && allow_none) {
        out = nullptr;
        return true;
    }
    if (index >= table.size()) {
        in.bytes().fail("must index the " + std::to_string(table.size()) + " stored emitters", std::to_string(index));
        return false;
    }
    out = table[index];
    return true;
}

namespace {

void read_colliders(BinaryReader& in, std::vector<SceneCollider>& out) {
    ByteReader& bytes = in.bytes();
    bytes.push("colliders");
    std::uint32_t count = 0;
    if (in.get(count)) {
        if (count > kMaxSceneColliders) {
            bytes.fail("must hold at most " + std::to_string(kMaxSceneColliders) + " colliders", std::to_string(count));
        } else if (bytes.fits(count, min_collider_bytes(in.version()), "colliders")) {
            out.assign(count, SceneCollider{});
            for (std::uint32_t k = 0; k < count && !bytes.failed(); ++k) {
                bytes.push("[" + std::to_string(k) + "]");
                in.get(out[k]);
                bytes.pop();
            }
        }
    }
    bytes.pop();
}

void read_volumes(BinaryReader& in, std::vector<SceneVolume>& out) {
    ByteReader& bytes = in.bytes();
    bytes.push("volumes");
    std::uint32_t count = 0;
    if (in.get(count)) {
        if (count > kMaxSceneVolumes) {
            bytes.fail("must hold at most " + std::to_string(kMaxSceneVolumes) + " volumes", std::to_string(count));
        } else if (bytes.fits(count, min_volume_bytes(), "volumes")) {
            out.assign(count, SceneVolume{});
            for (std::uint32_t k = 0; k < count && !bytes.failed(); ++k) {
                bytes.push("[" + std::to_string(k) + "]");
                in.get(out[k]);
                bytes.pop();
            }
        }
    }
    bytes.pop();
}

}  // namespace

bool read_scene(BinaryReader& in, SceneDesc& scene, std::vector<std::shared_ptr<EmitterDesc>>& table) {
    ByteReader& bytes = in.bytes();
    bytes.push("world");
    in.get(scene.world);
    bytes.pop();

    std::uint32_t count = 0;
    bytes.push("emitter_table");
    if (!in.get(count)) return false;
    if (count > 2 * kMaxSceneEmitters) {
        bytes.fail("must hold at most " + std::to_string(2 * kMaxSceneEmitters) + " emitters", std::to_string(count));
        return false;
    }
    if (!bytes.fits(count, min_desc_bytes(in.version()), "emitters")) return false;
    table.clear();
    for (std::uint32_t k = 0; k < count; ++k) {
        bytes.push("[" + std::to_string(k) + "]");
        auto desc = std::make_shared<EmitterDesc>();
        if (!in.get(*desc)) return false;
        table.push_back(std::move(desc));
        bytes.pop();
    }
    bytes.pop();

    bytes.push("emitters");
    if (!in.get(count)) return false;
    if (count > kMaxSceneEmitters) {
        bytes.fail("must hold at most " + std::to_string(kMaxSceneEmitters) + " emitters", std::to_string(count));
        return false;
    }
    if (!bytes.fits(count, min_instance_bytes(), "emitters")) return false;
    scene.emitters.clear();
    scene.emitters.reserve(count);
    for (std::uint32_t k = 0; k < count; ++k) {
        bytes.push("[" + std::to_string(k) + "]");
        SceneEmitter e;
        describe_placement(in, e);
        in.field("emitter_path", e.emitter_path);
        std::uint32_t index = 0;
        bytes.push(".emitter");
        if (!in.get(index) || !resolve_index(in, index, table, true, e.emitter)) return false;
        bytes.pop();
        if (bytes.failed()) return false;
        scene.emitters.push_back(std::move(e));
        bytes.pop();
    }
    bytes.pop();
    if (in.since(2)) read_colliders(in, scene.colliders);
    if (in.since(3)) get_collider_geometry(in, scene.colliders);
    if (in.since(3)) read_volumes(in, scene.volumes);
    if (in.since(7)) {
        bytes.push("force_fields");
        in.get(scene.force_fields);
        bytes.pop();
    }
    return !bytes.failed();
}

namespace {

// The looks a scene file stores, each once: equal in content (hash, then
// field by field) and named by the same look path, or the same pointer.
class LookTable {
public:
    std::uint32_t add(const std::shared_ptr<render::RenderDesc>& look, const std::string& path) {
        if (look == nullptr) return kNoDesc;
        const std::pair<const render::RenderDesc*, std::string> known{look.get(), path};
        if (const auto found = by_address_.find(known); found != by_address_.end()) return found->second;
        std::vector<std::uint32_t>& same_hash = by_content_[{content_hash(*look), path}];
        auto index = static_cast<std::uint32_t>(looks_.size());
        for (const std::uint32_t j : same_hash) {
            if (*looks_[j] == *look) {
                index = j;
                break;
            }
        }
        if (index == looks_.size()) {
            looks_.push_back(look.get());
            same_hash.push_back(index);
        }
        by_address_.emplace(known, index);
        return index;
    }
    const std::vector<const render::RenderDesc*>& looks() const { return looks_; }

private:
    std::vector<const render::RenderDesc*> looks_;
    std::map<std::pair<const render::RenderDesc*, std::string>, std::uint32_t> by_address_;
    std::map<std::pair<std::uint64_t, std::string>, std::vector<std::uint32_t>> by_content_;
};

}  // namespace

void write_scene_render(BinaryWriter& out, const SceneFile& file) {
    const auto has_look = [](const std::shared_ptr<render::RenderDesc>& look) { return look != nullptr; };
    if (!file.has_view && std::none_of(file.looks.begin(), file.looks.end(), has_look)) return;
    out.put(file.has_view);
    if (file.has_view) out.put(file.view);
    const std::size_t count = file.scene.emitters.size();
    LookTable table;
    std::vector<std::uint32_t> index(count, kNoDesc);
    for (std::size_t k = 0; k < count && k < file.looks.size(); ++k) {
        index[k] = table.add(file.looks[k], look_path_of(file, k));
    }
    out.put(static_cast<std::uint32_t>(table.looks().size()));
    for (const render::RenderDesc* look : table.looks()) out.put(*look);
    for (const std::uint32_t at : index) out.put(at);
    if (out.since(6)) {
        for (std::size_t k = 0; k < count; ++k) out.put(look_path_of(file, k));
    }
    put_look_meshes(out, table.looks());  // version 6
}

namespace {

bool read_render_settings(BinaryReader& in, SceneFile& file) {
    ByteReader& bytes = in.bytes();
    file.looks.assign(file.scene.emitters.size(), nullptr);
    // A scene without render settings ends here. Bytes that cannot start
    // them (has_view is 0 or 1; then a look count and one index per
    // instance) are no part of the file: left for the caller to report as
    // trailing bytes, not as a problem of render settings the file lacks.
    const std::size_t smallest = 1 + 4 + 4 * file.scene.emitters.size();
    if (bytes.remaining() < smallest || bytes.peek() > std::uint8_t{1}) return true;
    in.field("has_view", file.has_view);
    if (file.has_view) in.field("view", file.view);
    if (bytes.failed()) return false;

    std::uint32_t count = 0;
    bytes.push("looks");
    if (!in.get(count)) return false;
    if (count > kMaxSceneEmitters) {
        bytes.fail("must hold at most " + std::to_string(kMaxSceneEmitters) + " looks", std::to_string(count));
        return false;
    }
    if (!bytes.fits(count, 64, "looks")) return false;  // a look takes well over 64 bytes
    std::vector<std::shared_ptr<render::RenderDesc>> table;
    for (std::uint32_t k = 0; k < count; ++k) {
        bytes.push("[" + std::to_string(k) + "]");
        auto look = std::make_shared<render::RenderDesc>();
        if (!in.get(*look)) return false;
        table.push_back(std::move(look));
        bytes.pop();
    }
    bytes.pop();
    for (std::size_t k = 0; k < file.looks.size(); ++k) {
        bytes.push("emitters[" + std::to_string(k) + "].look");
        std::uint32_t at = 0;
        if (!in.get(at)) return false;
        if (at != kNoDesc && at >= table.size()) {
            bytes.fail("must index the " + std::to_string(table.size()) + " stored looks", std::to_string(at));
            return false;
        }
        if (at != kNoDesc) file.looks[k] = table[at];
        bytes.pop();
    }
    file.look_paths.assign(file.looks.size(), std::string());
    if (in.since(6)) {
        for (std::size_t k = 0; k < file.look_paths.size(); ++k) {
            bytes.push("emitters[" + std::to_string(k) + "].look_path");
            if (!in.get(file.look_paths[k])) return false;
            bytes.pop();
        }
        std::vector<render::RenderDesc*> looks;
        looks.reserve(table.size());
        for (const auto& look : table) looks.push_back(look.get());
        get_look_meshes(in, looks);
    }
    return !bytes.failed();
}

}  // namespace

bool read_scene_render(BinaryReader& in, SceneFile& file) {
    const bool ok = read_render_settings(in, file);
    // Before version 6 the renderer wrote linear values without the sRGB
    // curve: an older scene keeps looking as it did, with the default
    // colours it was drawn with (migrate.cpp's scene_5_to_6 for JSON).
    if (!in.since(6)) {
        if (!file.has_view) file.view = render::version5_view();
        file.has_view = true;
        file.view.output.srgb = false;
    }
    return ok;
}

}  // namespace mote::io::detail
