// A scene's sub-emitter links (mote/scene.hpp): names resolved to the scene's
// emitters (the first of that name), checked as validate(SceneDesc) checks
// everything else, and set on a built world's instances.

#include <string>

#include "mote/checker.hpp"
#include "mote/scene.hpp"
#include "mote/world.hpp"

namespace mote {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

std::string link_path(std::size_t emitter, std::size_t link) {
    return "emitters[" + std::to_string(emitter) + "].sub_emitters[" + std::to_string(link) + "]";
}

// Whether following the links from `from` comes back to `target`.
bool leads_to(const SceneDesc& scene, std::size_t from, std::size_t target, std::vector<std::uint8_t>& seen) {
    if (from == target) return true;
    if (seen[from] != 0) return false;
    seen[from] = 1;
    for (const SceneSubEmitter& l : scene.emitters[from].sub_emitters) {
        const std::size_t child = scene_emitter_named(scene, l.emitter);
        if (child != kNone && leads_to(scene, child, target, seen)) return true;
    }
    return false;
}

}  // namespace

std::size_t scene_emitter_named(const SceneDesc& scene, std::string_view name) {
    for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
        if (scene.emitters[k].name == name) return k;
    }
    return kNone;
}

std::vector<Problem> validate_sub_emitters(const SceneDesc& scene) {
    std::vector<Problem> problems;
    std::vector<std::uint8_t> seen;
    for (std::size_t k = 0; k < scene.emitters.size(); ++k) {
        const std::vector<SceneSubEmitter>& links = scene.emitters[k].sub_emitters;
        if (links.size() > kMaxSubEmitters) {
            problems.push_back({"emitters[" + std::to_string(k) + "].sub_emitters",
                                "must hold at most " + std::to_string(kMaxSubEmitters) + " links",
                                std::to_string(links.size())});
        }
        for (std::size_t j = 0; j < links.size(); ++j) {
            const std::string at = link_path(k, j);
            // The settings sit in the link itself.
            for (Problem& p : validate(links[j].settings, at)) problems.push_back(std::move(p));
            const std::size_t child = scene_emitter_named(scene, links[j].emitter);
            if (child == kNone) {
                problems.push_back(
                    {at + ".emitter", "must name an emitter of the scene", "\"" + links[j].emitter + "\""});
                continue;
            }
            seen.assign(scene.emitters.size(), 0);
            if (child == k) {
                problems.push_back(
                    {at + ".emitter", "must not name the emitter itself", "\"" + links[j].emitter + "\""});
            } else if (leads_to(scene, child, k, seen)) {
                problems.push_back({at + ".emitter", "must not lead back to this emitter (a cycle of sub-emitters)",
                                    "\"" + links[j].emitter + "\""});
            }
        }
    }
    return problems;
}

std::vector<Problem> link_sub_emitters(World& world, const SceneDesc& scene, std::span<const EmitterId> ids) {
    std::vector<Problem> problems;
    const std::size_t n = std::min(ids.size(), scene.emitters.size());
    for (std::size_t k = 0; k < n; ++k) {
        const std::vector<SceneSubEmitter>& links = scene.emitters[k].sub_emitters;
        if (links.empty() || !world.is_valid(ids[k])) continue;
        std::vector<SubEmitterLink> resolved;
        for (std::size_t j = 0; j < links.size(); ++j) {
            const std::size_t child = scene_emitter_named(scene, links[j].emitter);
            if (child == kNone || child >= n) {
                problems.push_back({link_path(k, j) + ".emitter", "must name an emitter of the scene",
                                    "\"" + links[j].emitter + "\""});
                continue;
            }
            resolved.push_back({ids[child], links[j].settings});
        }
        for (Problem& p : world.set_sub_emitters(ids[k], std::move(resolved))) {
            p.path = "emitters[" + std::to_string(k) + "].sub_emitters: " + p.path;
            problems.push_back(std::move(p));
        }
    }
    return problems;
}

}  // namespace mote
