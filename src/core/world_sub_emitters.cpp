// World::set_sub_emitters and sub_emitters (mote/sub_emitter.hpp): a
// parent's links, checked as a whole before any is kept, and what they make
// the parent record (its event log's needs, its pool's sub_spawned column).

#include <string>

#include "mote/world.hpp"

#include "emitter_instance.hpp"
#include "world_impl.hpp"

namespace mote {
namespace {

std::string id_text(EmitterId id) { return std::to_string(id.index) + ":" + std::to_string(id.generation); }

// Whether `from` reaches `target` through the links, `parent`'s taken as
// `proposed` (the others as they are). Depth-first over at most every
// instance: links are few and set outside the step.
bool reaches(const World::Impl& w, EmitterId parent, const std::vector<SubEmitterLink>& proposed, EmitterId from,
             EmitterId target, std::vector<EmitterId>& seen) {
    if (from == target) return true;
    for (EmitterId s : seen) {
        if (s == from) return false;
    }
    seen.push_back(from);
    const detail::EmitterInstance* instance = w.find(from);
    if (instance == nullptr) return false;
    const std::vector<SubEmitterLink>& links = from == parent ? proposed : instance->links;
    for (const SubEmitterLink& link : links) {
        if (reaches(w, parent, proposed, link.child, target, seen)) return true;
    }
    return false;
}

std::vector<Problem> check_links(const World::Impl& w, EmitterId parent, const std::vector<SubEmitterLink>& links) {
    std::vector<Problem> problems;
    if (w.find(parent) == nullptr) {
        problems.push_back({"parent", "must be a live instance of this world", id_text(parent)});
        return problems;
    }
    if (links.size() > kMaxSubEmitters) {
        problems.push_back(
            {"links", "must hold at most " + std::to_string(kMaxSubEmitters) + " links", std::to_string(links.size())});
    }
    for (std::size_t k = 0; k < links.size(); ++k) {
        const std::string at = "links[" + std::to_string(k) + "]";
        const SubEmitterLink& link = links[k];
        for (Problem& p : validate(link.settings, at + ".settings")) problems.push_back(std::move(p));
        if (w.find(link.child) == nullptr) {
            problems.push_back({at + ".child", "must be a live instance of this world", id_text(link.child)});
        } else if (link.child == parent) {
            problems.push_back({at + ".child", "must not be the parent itself", id_text(link.child)});
        } else {
            std::vector<EmitterId> seen;
            if (reaches(w, parent, links, link.child, parent, seen)) {
                problems.push_back(
                    {at + ".child", "must not lead back to the parent (a cycle of links)", id_text(link.child)});
            }
        }
    }
    return problems;
}

}  // namespace

namespace detail {

void apply_links(EmitterInstance& parent) {
    SubEmitterNeeds needs;
    bool counts = false;  // a capped collision link counts each parent particle's children
    for (const SubEmitterLink& l : parent.links) {
        needs.deaths |= l.settings.trigger == SubEmitterTrigger::death;
        needs.hits |= l.settings.trigger == SubEmitterTrigger::collision;
        counts |= l.settings.trigger == SubEmitterTrigger::collision && l.settings.max_per_parent > 0;
    }
    parent.events.needs = needs;
    parent.pool.set_stored(parent.pool.sub_spawned, counts, 0.0f);
}

}  // namespace detail

std::vector<Problem> World::set_sub_emitters(EmitterId parent, std::vector<SubEmitterLink> links) {
    Impl& w = *impl_;
    std::vector<Problem> problems = check_links(w, parent, links);
    if (!problems.empty()) return problems;
    detail::EmitterInstance& instance = *w.find(parent);
    // Births from now on: the particles already there were born before the link.
    instance.birth_mark = instance.next_spawn;
    instance.links = std::move(links);
    detail::apply_links(instance);
    return problems;
}

std::span<const SubEmitterLink> World::sub_emitters(EmitterId parent) const {
    return impl_->get(parent, "World::sub_emitters: invalid EmitterId").links;
}

}  // namespace mote
