#include "migrate.hpp"

#include <array>

#include "mote/io/emitter_file.hpp"
#include "mote/io/scene_file.hpp"

namespace mote::io::detail {
namespace {

// Version 2 added the world colliders: a scene's "colliders" list and a
// particle collider's layer_mask and friction. A version 1 file has none of
// them, and their defaults are what version 1 meant (no world colliders to
// meet), so the step has nothing to change.
void version_1_to_2(Json&) {}

// Version 3 added fields whose defaults are what version 2 meant (listed in
// docs/file-format.md), so this step has nothing to change either.
void version_2_to_3(Json&) {}

constexpr std::array<JsonMigration, 2> kEmitterSteps{{{1, version_1_to_2}, {2, version_2_to_3}}};
constexpr std::array<JsonMigration, 2> kSceneSteps{{{1, version_1_to_2}, {2, version_2_to_3}}};
static_assert(kEmitterSteps.size() == kEmitterVersion - 1, "one emitter migration per older version");
static_assert(kSceneSteps.size() == kSceneVersion - 1, "one scene migration per older version");

}  // namespace

void migrate(Json& root, std::uint32_t version, std::span<const JsonMigration> steps) {
    for (const JsonMigration& step : steps) {
        if (step.from_version == version) {
            step.apply(root);
            ++version;
        }
    }
}

std::span<const JsonMigration> emitter_migrations() { return kEmitterSteps; }
std::span<const JsonMigration> scene_migrations() { return kSceneSteps; }

}  // namespace mote::io::detail
