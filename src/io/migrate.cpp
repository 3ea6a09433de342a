#include "migrate.hpp"

#include <array>

#include "mote/io/emitter_file.hpp"
#include "mote/io/scene_file.hpp"

namespace mote::io::detail {
namespace {

constexpr std::array<JsonMigration, 0> kEmitterSteps{};
constexpr std::array<JsonMigration, 0> kSceneSteps{};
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
