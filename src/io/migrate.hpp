#pragma once
// Migrations bring a file of an older version up to the current one before
// it is read, one version at a time: a file of version 1 read by a build at
// version 3 goes through the steps 1 -> 2 and 2 -> 3.
//
// JSON steps edit the parsed tree in place. Positions in the file are looked
// up by path, so messages about values a step leaves alone still point at
// the right line. Binary decoders branch on the payload's version instead
// (a field added in version N is read only when version >= N).
//
// Adding version N: bump kEmitterVersion (and kSceneVersion: scenes embed
// emitters), add the step from N-1 here, keep a sample of version N-1 under
// tests/data/v<N-1>/, and document the change in docs/file-format.md.

#include <cstdint>
#include <span>

#include "json_value.hpp"

namespace mote::io::detail {

struct JsonMigration {
    std::uint32_t from_version;  // the step turns this version into from_version + 1
    void (*apply)(Json& root);
};

/// Applies, in order, every step of `steps` from `version` on.
void migrate(Json& root, std::uint32_t version, std::span<const JsonMigration> steps);

/// The steps of each format, one per older version (none yet: version 1 is the first).
std::span<const JsonMigration> emitter_migrations();
std::span<const JsonMigration> scene_migrations();

}  // namespace mote::io::detail
