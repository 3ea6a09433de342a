#pragma once
// The geometry of heightfield and mesh colliders in files (version 3): a
// heightfield's grid inline (JSON and binary); a mesh by the path of its
// file in JSON, and in binary its path plus the triangles, so that binary
// scenes stay self-contained.

#include <vector>

#include "mote/io/scene_file.hpp"
#include "mote/scene.hpp"

#include "binary_fields.hpp"
#include "json_reader.hpp"
#include "json_value.hpp"

namespace mote::io::detail {

/// Reads the members "heightfield" and "mesh" of the collider object being
/// read by `r` (call inside its read_object); `path` is the collider's.
void read_collider_geometry(JsonReader& r, const std::string& path, SceneCollider& c, const MeshResolver& meshes);
/// Adds them to the collider's object: the heightfield and the mesh's path, null when none.
void write_collider_geometry(Json& item, const SceneCollider& c);

/// One record per collider, after the colliders' list.
void put_collider_geometry(BinaryWriter& out, const std::vector<SceneCollider>& colliders);
void get_collider_geometry(BinaryReader& in, std::vector<SceneCollider>& colliders);

}  // namespace mote::io::detail
