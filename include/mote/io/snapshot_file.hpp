#pragma once
/// World snapshots (binary only): a scene plus the whole state of a running
/// world (particles, random streams, clocks), so a run can be saved and
/// resumed to give the very same bits as an uninterrupted one. The editor's
/// play/stop restores a scene from one; a long offline run checkpoints with one.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mote/io/diagnostic.hpp"
#include "mote/io/save.hpp"
#include "mote/scene.hpp"
#include "mote/validate_state.hpp"
#include "mote/world_state.hpp"

namespace mote::io {

inline constexpr std::uint32_t kSnapshotVersion = 7;

struct Snapshot {
    SceneDesc scene;
    WorldState state;   ///< World::capture_state(); its descs shared with the scene's where they were
    double time = 0.0;  ///< the scene clock that parent motion is evaluated at (unit: s)
};

/// Every problem that keeps a snapshot from being resumed: the scene's
/// (validate(scene)), the scene `time` (finite, in [0, kMaxStateTime]), one
/// state per scene instance (`state.emitters`), and the state's own rules
/// (validate(WorldState) under "state"). Reading a snapshot with validation
/// and resume() both ask this, so what `mote validate` accepts resumes.
std::vector<Problem> validate(const Snapshot& snapshot);

/// The scene and the world's state now, at scene time `time`.
Snapshot take_snapshot(const SceneDesc& scene, const World& world, double time);

/// Descs are stored once each: sharing between instances and the scene
/// survives the trip.
std::string encode_snapshot(const Snapshot& snapshot);
Loaded<Snapshot> decode_snapshot(std::string_view bytes, const std::string& file_name, const ReadOptions& options = {});

Loaded<Snapshot> load_snapshot(const std::filesystem::path& path, const ReadOptions& options = {});
SaveResult save_snapshot(const std::filesystem::path& path, const Snapshot& snapshot);

/// A world that carries on the snapshot's run bit for bit: ids[k] is
/// state.emitters[k]. Step it as the original would have been stepped (with
/// apply_motion from `time`). Nothing is built when validate(snapshot) finds
/// problems: they are returned.
BuiltWorld resume(const Snapshot& snapshot, TaskSystem* tasks = nullptr);

}  // namespace mote::io
