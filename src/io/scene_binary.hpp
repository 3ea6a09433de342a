#pragma once
// The binary layout of a scene, shared by scene files and snapshots:
//   SceneWorld, the table of emitter descs (each stored once), the instances
//   (placement, emitter path, index into the table).
// A snapshot's table also holds the descs of its world state, so sharing
// between the scene and the running instances survives the trip.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mote/io/scene_file.hpp"
#include "mote/scene.hpp"

#include "binary_fields.hpp"

namespace mote::io::detail {

inline constexpr std::uint32_t kNoDesc = 0xFFFFFFFFu;

/// The descs a file stores, each once, in the order first added. By address
/// (snapshots: the sharing of the running instances survives the trip), or
/// by content (scene files: identical resources stored once): descs equal
/// in content_hash and then field by field, named by the same path (both
/// inline, or the same emitter file), are one entry, whatever their address.
class DescTable {
public:
    enum class Sharing { by_address, by_content };
    explicit DescTable(Sharing sharing = Sharing::by_address) : sharing_(sharing) {}

    std::uint32_t add(const std::shared_ptr<EmitterDesc>& desc, const std::string& path = {});
    std::uint32_t index_of(const std::shared_ptr<EmitterDesc>& desc, const std::string& path = {}) const;
    void write(BinaryWriter& out) const;
    std::size_t size() const { return descs_.size(); }

private:
    using Key = std::pair<const EmitterDesc*, std::string>;
    Key key(const std::shared_ptr<EmitterDesc>& desc, const std::string& path) const;

    Sharing sharing_;
    std::vector<const EmitterDesc*> descs_;
    std::map<Key, std::uint32_t> index_;
    // By content: the entries of each (content_hash, path), compared field by
    // field on a match, so a scene of many distinct descs stays linear.
    std::map<std::pair<std::uint64_t, std::string>, std::vector<std::uint32_t>> by_content_;
};

void write_scene(BinaryWriter& out, const SceneDesc& scene, const DescTable& table);
/// Reads what write_scene wrote; `table` receives the descs, shared by
/// index. False (with the error in the reader's bytes()) when damaged.
bool read_scene(BinaryReader& in, SceneDesc& scene, std::vector<std::shared_ptr<EmitterDesc>>& table);

/// A table index read from a file: kNoDesc or in range, else an error.
bool resolve_index(BinaryReader& in, std::uint32_t index, const std::vector<std::shared_ptr<EmitterDesc>>& table,
                   bool allow_none, std::shared_ptr<EmitterDesc>& out);

/// A scene file's render settings, after write_scene's bytes and only when
/// it has a view or a look (so files without them are version 1's bytes):
/// bool has_view, the ViewDesc when true; the table of looks (u32 count, each
/// once however many instances share it, and equal looks of the same look
/// path once); per instance the u32 index of its look, kNoDesc for none;
/// then (version 6) per instance the look's path (a string, "" inline).
void write_scene_render(BinaryWriter& out, const SceneFile& file);
/// Reads it when bytes are left after the scene; `file.scene` is read.
bool read_scene_render(BinaryReader& in, SceneFile& file);

}  // namespace mote::io::detail
