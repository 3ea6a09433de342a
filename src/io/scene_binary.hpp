#pragma once
// The binary layout of a scene, shared by scene files and snapshots:
//   SceneWorld, the table of emitter descs (each stored once), the instances
//   (placement, emitter path, index into the table).
// A snapshot's table also holds the descs of its world state, so sharing
// between the scene and the running instances survives the trip.

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "mote/io/scene_file.hpp"
#include "mote/scene.hpp"

#include "binary_fields.hpp"

namespace mote::io::detail {

inline constexpr std::uint32_t kNoDesc = 0xFFFFFFFFu;

/// Distinct descs by address, in the order first added.
class DescTable {
public:
    std::uint32_t add(const std::shared_ptr<EmitterDesc>& desc);
    std::uint32_t index_of(const std::shared_ptr<EmitterDesc>& desc) const;
    void write(BinaryWriter& out) const;

private:
    std::vector<const EmitterDesc*> descs_;
    std::map<const EmitterDesc*, std::uint32_t> index_;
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
/// once however many instances share it); per instance the u32 index of its
/// look, kNoDesc for none.
void write_scene_render(BinaryWriter& out, const SceneFile& file);
/// Reads it when bytes are left after the scene; `file.scene` is read.
bool read_scene_render(BinaryReader& in, SceneFile& file);

}  // namespace mote::io::detail
